# Table 3 / Figure 5.6: configuration 1 with R = r = 612.5 mm.
# Gutierrez and Stjus
, "The math3 (garbled in our copy; values from the text of Section 3)
geometry:
  type: rings
  motion_ring_radius: 612.5 mm    # r
  fixed_ring_radius: 612.5 mm      # R
  plate_separation: 697 mm        # A
  joint_plane_separation: 697 mm  # A'
  motion_ring_angles: [0 deg, 120 deg, 120 deg, 240 deg, 240 deg, 360 deg]  # alpha_i
  fixed_ring_angles: [60 deg, 60 deg, 180 deg, 180 deg, 300 deg, 300 deg]   # beta deg, 240 deg, 2 diameter bar"
