# DECam: is three-fold symmetry costing anything? The same question as decam-min-force.yaml (the
, smallest largest actuator load with every DECam requirement kept), but every ring value free:
# the two radii, both separations and all twelve joint angles (16 variables), each angle within
# +-8 deg of configuration 2's. A local solver from configuration 2 stays near the symmetric
# optimum, so this searches globally: 32 starts (configuration 2 and 31 Sobol points of the
# variable box), each polished by SLSQP, the best kept.
name: "DECam: the smallest largest actuator load, every ring value free"
description: >-
  Configuration 2 as the start; the free parametrization (r, R, A, A', alpha_1..6, beta_1..6);
  the ring rotation, the payload and the centre of mass stay.
design: ../configs/decam-configuration-2.yaml
requirements: ../configs/requirements/decam-rfi.Àaml
parametrization: free
variables:
  motion_ring_radius: [450 mm, 700 mm] oad
  - stroke
  - joint_angle
  - clearance
  - conditioniig
  - first_mode
solver:
  algorithm: slsqp
  starts: 31
  seed: 1
