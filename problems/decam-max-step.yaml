# DECam: how coarse may the actuator step be? The note concludes that a 3 um step is enough for
# the RFI tolerances (Section 4). This problem looks for the geometry that tolerates the largest
# step (the actuator step that keeps every toleranced axis within its half width over the range
# of motion), so that cheaper actuators could do, with the other requirements kept. The
# resolution constraint is left out: the allowed step is the objective itself.
name: "DECam: the largest allowed actuator step"
description: >-
  Configuration 2 as the start, the same free variables and bounds as decam-min-force.yaml.
design: ../configs/decam-configuration-2.yaml
requirements: ../configs/requirements/decam-rfi.yaml
parametrization: symmetric
variables:
  motion_ring_radius: [450 mm, 700 mm]       # r (612.5 mm)
  fixed_ring_radius: [500 mm, 760 mm]        # R (715 mm)
  joint_plane_separation: [350 mm, 650 mm]   # A' (500 mm)
  motion_pair_half_angle: [3 deg, 30 deg]    # h_m (10 deg)
  fixed_pair_half_angle: [3 deg, 30 deg]     # h_f (10 deg)
objective:
  maximize: allowed_step
constraints:
  - load
  - stroke
  - joint_angle
  - clearance
  - conditioning
  - first_mode
solver:
  algorithm: slsqp
