# The theta_z resolution of the DECam problem: the requirement set tolerances x, y, z, theta_x and
# theta_y, not the twist, so there is no theta_z row to keep.
name: "DECam: the smallest largest actuator load, theta_z resolution"
design: ../../../configs/decam-configuration-2.yaml
requirements: ../../../configs/requirements/decam-rfi.yaml
variables:
  motion_ring_radius: [450 mm, 700 mm]
objective:
  minimize: max_force_per_weight
constraints:
  - load
  - resolution.theta_z
solver:
  algorithm: slsqp
