# DECam configuration 2 written as explicit joints: the same design as
# configs/decam-configuration-2.yaml (Gutierrez & Stefanik 2008, Tables 1 and 2), with every joint
# computed from the note's Eqs. 1-2 and rounded to 1 nm. An example of the `type: joints` form, which
# takes any hexapod (measured, calibrated or published joint coordinates).
name: DECam configuration 2 (explicit joints)
source: Gutierrez & Stefanik (2008), Tables 1 and 2, via Eqs. 1-2
geometry:
  type: joints
  base_joints:       # a_i, base frame: origin at the fixed-ring centre, z towards the camera
    - [459.593141 mm, 547.721777 mm, 98.500000 mm]
    - [244.544402 mm, 671.880224 mm]
    - [-704.137543 mm, 124.158447 mm, 98.500000 mm]
    - [-704.137543 mm, -124.158447 mm, 98.500000 mm]
    - [244.544402 mm, -671.880224 mm, 98.500000 mm]
    - [459.593141 mm, -547.721777 mm, 98.500000 mm]
  platform_joints:   # b_i, platform frame: origin at the motion-plate centre
    - [603.194749 mm, 106.359509 mm, -98.500000 mm]
    - [-209.487338 mm, 575.561730 mm, -98.500000 mm]
    - [-393.707411 mm, 469.202221 mm, -98.500000 mm]
    - [-393.707411 mm, -469.202221 mm, -98.500000 mm]
    - [-209.487338 mm, -575.561730 mm, -98.500000 mm]
    - [603.194749 mm, -106.359509 mm, -98.500000 mm]
  platform_pose:     # the nominal pose of the platform frame in the base frame
    translation: [0 mm, 0 mm, 697 mm]
    rotation: [0 deg, 0 deg, 0 deg]
  reference_points:  # platform frame
    motion_plate: [0 mm, 0 mm, 0 mm]
    centre_of_mass: [0 mm, 0 mm, 100 mm]   # B
    focal_plane: [0 mm, 0 mm, 678 mm]      # B + C
payload:
  mass: 3000 kg                    # Section 5
  cylinder: {diameter: 1.2 m, length: 1.5 m}   # assumption, as in decam-configuration-2.yaml
legs:
  modulus: 200 GPa                 # Section 5
  diameter: 1 in                   # Section 5
