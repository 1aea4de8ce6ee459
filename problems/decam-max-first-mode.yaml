# DECam: how stiff can the hexapod be made? The first eigenfrequency of the camera on its legs
# (Appendix C) sets how fast the system settles; this problem raises it as far as the geometry
# allows, with every other requirement kept and the worst leg load held to at most 0.6 of the
# camera's weight, so that stiffness is not bought with load (decam-rfi.yaml puts configuration 2's
# largest load near 18 kN, about 0.6 of the 29 kN weight).
name: "DECam: the highest first eigenfrequency"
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
  maximize: first_mode
constraints:
  - resolution
  - load
  - stroke
  - joint_angle
  - clearance
  - conditioning
  - {metric: max_force_per_weight, max: 0.6}
# Configuration 2 has equal pair half angles, and the problem is nearly symmetric under swapping
# them: from there a local solver converges to the saddle between the two mirror optima (wide
# motion pairs with narrow fixed pairs, or the reverse). Eight starts find the better one.
solver:
  algorithm: slsqp
  starts: 8
