# A bound on the worst tip error per actuator step given as an angle: it is an angle per length
# of leg (arcsec/um, rad/m).
name: "DECam: the tip error per step, bounded in arcsec"
design: ../../../configs/decam-configuration-2.yaml
requirements: ../../../configs/requirements/decam-rfi.yaml
variables:
  motion_ring_radius: [450 mm, 700 mm]
objective:
  minimize: max_force_per_weight
constraints:
  - {metric: h_per_S_L.theta_x, max: 0.7 arcsec}
solver:
  algorithm: slsqp
