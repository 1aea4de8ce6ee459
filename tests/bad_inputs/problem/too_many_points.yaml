# DECam: what does stiffness cost in actuator quality? Maximizing the allowed actuator step (the
# cheapest actuators that keep every toleranced axis in tolerance, decam-max-step.yaml) and
# maximizing the first eigenfrequency (decam-max-first-mode.yaml) pull the geometry apart: the
# first opens the legs up (first mode ~24 Hz), the second closes the joint planes (~49 Hz, at the
# 3 um step). This epsilon-constraint sweep finds, for each required first mode from 25 Hz to
# 45 Hz, the geometry with the largest allowed step, every other requirement kept: the
# trade-off curve between the two.
name: "DECam: the allowed actuator step against the first eigenfrequency"
description: >-
  Configuration 2 as the start, the same free variables and bounds as decam-min-force.yaml; an
  epsilon-constraint sweep of first_mode (>= each value) while maximizing allowed_step.
design: ../../../configs/decam-configuration-2.yaml
requirements: ../../../configs/requirements/decam-rfi.yaml
parametrization: symmetric
variables:
  motion_ring_radius: [450 mm, 700 mm]       # r (612.5 mm)
  fixed_ring_radius: [500 mm, 760 mm]        # R (715 mm)
  joint_plane_separation: [350 mm, 650 mm]   # A' (500 mm)
  motion_pair_half_angle: [3 deg, 30 deg]    # h_m (10 deg)
  fixed_pair_half_angle: [3 deg, 30 deg]     # h_f (10 deg)
objective:
  maximize: allowed_step
constraints:
  - load
  - stroke
  - joint_angle
  - clearance
  - conditioning
pareto:
  metric: first_mode
  from: 25 Hz
  to: 45 Hz
  points: 100000
solver:
  algorithm: slsqp
