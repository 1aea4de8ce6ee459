# DECam hexapod, configuration 2, with actuators that report motor revolutions: the geometry,
# payload and legs of configs/decam-configuration-2.yaml (G. Gutierrez and A. Stefanik, "The math
# of the hexapod system", Fermilab, 2008: Tables 1 and 2), and a readings block for calibration.
# Assumption, not from the note: the readings block. The note gives no actuator readings; these
# are the example of docs/calibration.md (a leg of 600 mm at zero revolutions, 75.69 mm per
# revolution, the same for all six legs), for calibrating in the actuators' own unit. Replace it
# with the actuators' data sheet (or six measured offsets and leads) for a real hexapod.
name: DECam configuration 2 (readings in revolutions)
source: Gutierrez & Stefanik (2008), Tables 1 and 2; readings block assumed
geometry:
  type: rings
  motion_ring_radius: 612.5 mm     # r
  fixed_ring_radius: 715.0 mm      # R
  plate_separation: 697 mm         # A: fixed plate to motion plate
  joint_plane_separation: 500 mm   # A': between the planes of the joints
  motion_ring_angles: [10 deg, 110 deg, 130 deg, 230 deg, 250 deg, 350 deg]  # alpha_i
  fixed_ring_angles: [50 deg, 70 deg, 170 deg, 190 deg, 290 deg, 310 deg]    # beta_i
  ring_rotation: 0 deg             # delta0
  cm_above_motion_plate: 100 mm    # B: motion plate to the camera's centre of mass
  focal_plane_above_cm: 578 mm     # C: centre of mass to the focal plane
payload:
  mass: 3000 kg                    # Section 5: "a camera weight of 3000 Kg"
  # Assumption, not from the note: the camera as a solid cylinder, for the vibration modes.
  # Replace with the camera's inertia tensor about its centre of mass when known.
  cylinder: {diameter: 1.2 m, length: 1.5 m}
legs:
  modulus: 200 GPa                 # Section 5: steel
  diameter: 1 in                   # Section 5: "an actuator is equivalent to a one inch diameter bar"
readings:
  unit: rev                        # the actuators report motor revolutions (assumed)
  offset: 600 mm                   # the leg's length at zero revolutions (assumed)
  gain: 75.69 mm/rev               # the lead, one for all legs (assumed)
