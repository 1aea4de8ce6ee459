# calibration: the metrology data model, simulated metrology, pose planning and the Ceres fit of
# the joints and the leg readings.
hexapod_layer(
  calibration
  SOURCES calibration_run.cpp
          frame_gauge.cpp
          candidate_poses.cpp
          fit.cpp
          null_direction.cpp
          plan.cpp
          plan_run.cpp
          plausibility.cpp
          schur_covariance.cpp
          simulated_metrology.cpp
          target_bundle.cpp
          target_residuals.cpp
          target_run.cpp
          target_start.cpp
          truth_comparison.cpp
  PUBLIC hexapod::analysis
  PRIVATE Ceres::ceres)
