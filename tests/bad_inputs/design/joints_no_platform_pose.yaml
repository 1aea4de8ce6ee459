# Base and platform joints each given at z = 0 of their own frame, and no platform_pose: at the
# identity pose every leg lies in one plane, and the missing pose is what the message names.
name: joints in frames apart
geometry:
  type: joints
  base_joints:
    - [459.593141 mm, 547.721777 mm, 0 mm]
    - [244.544402 mm, 671.880224 mm, 0 mm]
    - [-704.137543 mm, 124.158447 mm, 0 mm]
    - [-704.137543 mm, -124.158447 mm, 0 mm]
    - [244.544402 mm, -671.880224 mm, 0 mm]
    - [459.593141 mm, -547.721777 mm, 0 mm]
  platform_joints:
    - [603.194749 mm, 106.359509 mm, 0 mm]
    - [-209.487338 mm, 575.561730 mm, 0 mm]
    - [-393.707411 mm, 469.202221 mm, 0 mm]
    - [-393.707411 mm, -469.202221 mm, 0 mm]
    - [-209.487338 mm, -575.561730 mm, 0 mm]
    - [603.194749 mm, -106.359509 mm, 0 mm]
