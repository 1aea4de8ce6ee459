# DECam: the geometry stiffest against gravity. The note's Section 5 (Figures 8 and 9) finds that
# the focal plane of configuration 2 moves by hundreds of microns as the telescope turns, an order
# of magnitude beyond the tolerances, so an active loop corrects it. A stiffer geometry leaves the
# loop less to correct: this problem minimizes the worst lateral deflection of the focal plane
# (the length of its x, y motion) from the alignment orientation (the zenith), over every
# orientation of the telescope, under every other DECam requirement: resolution, load, stroke,
# joint angles, clearance, conditioning, the first mode, the correction range and the focus move.
name: "DECam: the smallest lateral gravity deflection"
description: >-
  Configuration 2 as the start, the same free variables and bounds as decam-min-force.yaml; the
  worst lateral deflection |(dx, dy)| of the focal plane from the zenith minimized.
design: ../../../configs/decam-configuration-2.yaml
requirements: ../../../configs/requirements/decam-rfi.yaml
parametrization: symmetric
variables:
  motion_ring_radius: [450 mm, 700 mm]       # r (612.5 mm)
  fixed_ring_radius: [500 mm, 760 mm]        # R (715 mm)
  joint_plane_separation: [350 mm, 650 mm]   # A' (500 mm)
  motion_pair_half_angle: [3 deg, 30 deg]    # h_m (10 deg)
  fixed_pair_half_angle: [3 deg, 30 deg]     # h_f (10 deg)
deflection_measure:
  axes: tilt
objective:
  minimize: max_force_per_weight
