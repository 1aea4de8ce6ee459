# The Rubin camera hexapod's published motion limits, all at once, within its +-14.1 mm stroke:
# how far does moving its flexures bring the box? Every flexure of one pair (legs 1 and 2) moves
# within +-50 mm of where it is built, and the other pairs follow by three-fold symmetry; the
# Jacobian's conditioning at the pivot stays within the requirement set's 50. The shipped
# requirement set cannot be met this way (docs/optimization.md says by how much), so the run ends
# "NOT OPTIMAL ... fails the check" and exits 1, as it should.
name: "Rubin camera hexapod: the least stroke for its whole motion box"
description: "minimize the largest leg-length change over the range box's corners, as a fraction of the stroke, with the flexures of legs 1-2 (and by symmetry all) within +-50 mm of the built ones"
design: ../configs/rubin-camera-hexapod.yaml
requirements: ../configs/requirements/rubin-camera-hexapod.yaml
parametrization: symmetric_joints
variables:
  joints: 50 mm
objective:
  minimize: stroke_use
constraints:
  - conditioning
solver:
  algorithm: slsqp
