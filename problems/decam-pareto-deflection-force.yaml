# DECam: what a stiffer geometry costs in actuator load. The geometry with the smallest largest
# load (decam-min-force.yaml) deflects about 125 um laterally as the telescope turns; the stiffest
# one (decam-min-deflection.yaml) about 102 um, with a larger load. This sweep bounds the worst
# lateral deflection of the focal plane from the zenith at each value between the two and
# minimizes the largest actuator load under every other DECam requirement: the front between them.
name: "DECam: the lateral gravity deflection against the largest actuator load"
description: >-
  Configuration 2 as the start, the same free variables and bounds as decam-min-force.yaml; an
  epsilon-constraint sweep of max_deflection (the lateral deflection from the zenith, <= each
  value) while minimizing max_force_per_weight.
design: ../configs/decam-configuration-2.yaml
requirements: ../configs/requirements/decam-rfi.yaml
parametrization: symmetric
variables:
  motion_ring_radius: [450 mm, 700 mm]       # r (612.5 mm)
  fixed_ring_radius: [500 mm, 760 mm]        # R (715 mm)
  joint_plane_separation: [350 mm, 650 mm]   # A' (500 mm)
  motion_pair_half_angle: [3 deg, 30 deg]    # h_m (10 deg)
  fixed_pair_half_angle: [3 deg, 30 deg]     # h_f (10 deg)
deflection_measure:
  axes: lateral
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
  - correction
  - focus_move
pareto:
  metric: max_deflection
  from: 125 um
  to: 102 um
  points: 6
solver:
  # Ipopt: near the stiff end, SLSQP from the previous point stalls short of the bound (at 104 um
  # with the resolution constraint becoming active), where Ipopt's interior point moves on.
  algorithm: ipopt
