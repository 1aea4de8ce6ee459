# calibration: the metrology data model, simulated metrology, pose planning and the Ceres fit of
# the joints and the leg readings.
hexapod_layer(
  calibration
  SOURCES candidate_poses.cpp fit.cpp plan.cpp simulated_metrology.cpp
  PUBLIC hexapod::analysis
  PRIVATE Ceres::ceres)
