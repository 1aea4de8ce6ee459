# DECam: how small can the largest actuator load be? The leg forces of the note's configuration 2
# over the telescope's orientations (Section 5) set the actuators' load rating; this problem moves
# the rings and the joint pairs to make the worst leg force over all orientations, per unit camera
# weight, as small as it can be, while every requirement of the DECam RFI set (with its stated
# assumptions) still holds: resolution at the 3 um actuator step, the load rating, stroke, joint
# cones, leg clearance, Jacobian conditioning and the first eigenfrequency.
name: "DECam: the smallest largest actuator load"
description: >-
  Configuration 2 as the start; the ring radii, the joint-plane separation and the pair half
  angles free within physically sensible bounds; the plate separation and the payload stay.
design: ../../../configs/decam-configuration-2.yaml
requirements: ../../../configs/requirements/decam-rfi.yaml
parametrization: symmetric
variables:
  motion_ring_radius: [450 mm, 700 mm]       # r (612.5 mm)
  fixed_ring_radius: [500 mm, 760 mm]        # R (715 mm)
  joint_plane_separation: [350 mm, 650 mm]   # A' (500 mm)
  motion_pair_half_angle: [3 deg, 30 deg]    # h_m (10 deg)
  fixed_pair_half_angle: [3 deg, 30 deg]     # h_f (10 deg)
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
  starts: 1000000000
