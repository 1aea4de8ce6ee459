# DECam: is three-fold symmetry costing anything? The same question as decam-min-force.yaml (the
# smallest largest actuator load with every DECam requirement kept), but every ring value free:
# the two radii, both separations and all twelve joint angles (16 variables), each angle within
# +-8 deg of configuration 2's. A local solver from configuration 2 stays near the symmetric
# optimum, so this searches globally: 32 starts (configuration 2 and 31 Sobol points of the
# variable box), each polished by SLSQP, the best kept.
name: "DECam: the smallest largest actuator load, every ring value free"
description: >-
  Configuration 2 as the start; the free parametrization (r, R, A, A', alpha_1..6, beta_1..6);
  the ring rotation, the payload and the centre of mass stay.
design: ../configs/decam-configuration-2.yaml
requirements: ../configs/requirements/decam-rfi.yaml
parametrization: free
variables:
  motion_ring_radius: [450 mm, 700 mm]       # r (612.5 mm)
  fixed_ring_radius: [500 mm, 760 mm]        # R (715 mm)
  plate_separation: [600 mm, 800 mm]         # A (697 mm)
  joint_plane_separation: [350 mm, 650 mm]   # A' (500 mm)
  motion_ring_angles[1]: [2 deg, 18 deg]     # alpha_i (10, 110, 130, 230, 250, 350 deg)
  motion_ring_angles[2]: [102 deg, 118 deg]
  motion_ring_angles[3]: [122 deg, 138 deg]
  motion_ring_angles[4]: [222 deg, 238 deg]
  motion_ring_angles[5]: [242 deg, 258 deg]
  motion_ring_angles[6]: [342 deg, 358 deg]
  fixed_ring_angles[1]: [42 deg, 58 deg]     # beta_i (50, 70, 170, 190, 290, 310 deg)
  fixed_ring_angles[2]: [62 deg, 78 deg]
  fixed_ring_angles[3]: [162 deg, 178 deg]
  fixed_ring_angles[4]: [182 deg, 198 deg]
  fixed_ring_angles[5]: [282 deg, 298 deg]
  fixed_ring_angles[6]: [302 deg, 318 deg]
objective:
  minimize: max_force_per_weight
constraints:
  - resolution
  - load
  - stroke
  - joint_angle
  - clearance
  - conditioning
  - first_mode
solver:
  algorithm: slsqp
  starts: 32
  seed: 1
