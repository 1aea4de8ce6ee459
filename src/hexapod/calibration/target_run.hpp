// `hexapod calibrate` on laser-tracker data (calibration/target_measurement.hpp): the target
// bundle (target_bundle.hpp) and, from it, the CalibrationRun the calibrate report prints
// (calibration_run.hpp): the leg residuals before (the nominal legs at the start's poses) and
// after (the fit), the poses a leg loss down-weights and the undetermined directions classified.
// Validation data of the same form is turned into measured poses by the fit's targets, for
// calibration_run() to compare the nominal model with the calibrated one at them:
//   base_T_platform_k = W rigid_fit(t_j -> y_kj)
// W the fit's tracker frame, or the data's own when it sights base targets (the tracker may have
// moved between the two campaigns): W^-1 = rigid_fit(c_m -> z_km). SI units.
#pragma once

#include <optional>
#include <vector>

#include "hexapod/calibration/calibration_run.hpp"
#include "hexapod/calibration/target_bundle.hpp"

namespace hexapod {

struct TargetCalibrationRun {
  CalibrationRun run;  // residuals_before, fit and the rest as run_calibration gives them
  TargetBundle bundle;
};

// Throws as target_bundle() does.
TargetCalibrationRun run_target_calibration(const Design& nominal,
                                            const std::vector<TargetMeasurement>& data,
                                            const TargetSurvey& survey,
                                            const TargetBundleOptions& options);

// The poses of target-form data through a fit's targets (above), with the data's readings and
// weights. Throws std::invalid_argument (naming the pose, 1-based) when the data has other
// numbers of targets than the fit and the survey, or a pose sees fewer than three targets (or
// only collinear ones).
std::vector<Measurement> tracked_measurements(const TargetBundle& fit, const TargetSurvey& survey,
                                              const std::vector<TargetMeasurement>& data);

// The calibration data as measured poses: the poses the bundle found (base frame) with the data's
// readings and weights, one per pose (the plausibility's data: check_calibration_run).
std::vector<Measurement> tracked_poses(const TargetBundle& fit,
                                       const std::vector<TargetMeasurement>& data);

}  // namespace hexapod
