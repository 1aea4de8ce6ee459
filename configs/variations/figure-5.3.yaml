# Table 3 / Figure 5.3: configuration 1 with B = 200 mm.
# Gutierrez and Stefanik, "The math of the hexapod system" (Fermilab, 2008), Table 3 (garbled in our copy; values from the text of Section 3); every
# other value as in configs/decam-configuration-1.yaml (Tables 1 and 2).
name: "DECam configuration 1, Table 3 / Figure 5.3"
source: Gutierrez & Stefanik (2008), Tables 1 and 2 with Table 3 (garbled in our copy; values from the text of Section 3)
geometry:
  type: rings
  motion_ring_radius: 612.5 mm    # r
  fixed_ring_radius: 715.0 mm     # R
  plate_separation: 697 mm        # A
  joint_plane_separation: 697 mm  # A'
  motion_ring_angles: [0 deg, 120 deg, 120 deg, 240 deg, 240 deg, 360 deg]  # alpha_i
  fixed_ring_angles: [60 deg, 60 deg, 180 deg, 180 deg, 300 deg, 300 deg]   # beta_i
  ring_rotation: 0 deg             # delta0
  cm_above_motion_plate: 200 mm    # B
  focal_plane_above_cm: 578 mm    # C
payload:
  mass: 3000 kg                    # Section 5: "a camera weight of 3000 Kg"
  # Assumption, not from the note: the camera as a solid cylinder, for the vibration modes.
  # Replace with the camera's inertia tensor about its centre of mass when known.
  cylinder: {diameter: 1.2 m, length: 1.5 m}
legs:
  modulus: 200 GPa                 # Section 5: steel
  diameter: 1 in                   # Section 5: "an actuator is equivalent to a one inch diameter bar"
