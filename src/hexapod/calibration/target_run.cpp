#include "hexapod/calibration/target_run.hpp"

#include <stdexcept>
#include <string>

#include "hexapod/core/rigid_fit.hpp"

namespace hexapod {

std::vector<Measurement> tracked_measurements(const TargetBundle& fit, const TargetSurvey& survey,
                                              const std::vector<TargetMeasurement>& data) {
  std::vector<Vec3<double>> base_from, base_to;
  for (std::size_t k = 0; k < data.size(); ++k) {
    const TargetMeasurement& m = data[k];
    if (m.platform_tracker.size() != fit.targets_platform.size() ||
        m.base_tracker.size() != survey.base.size())
      throw std::invalid_argument("pose " + std::to_string(k + 1) +
                                  " has other targets than the calibration data");
    for (std::size_t c = 0; c < m.base_tracker.size(); ++c)
      if (m.base_tracker[c]) {
        base_from.push_back(survey.base[c]);
        base_to.push_back(*m.base_tracker[c]);
      }
  }
  Pose<double> base_T_tracker = fit.base_T_tracker;
  if (!base_from.empty()) {
    const std::optional<Pose<double>> tracker_T_base = rigid_fit(base_from, base_to);
    if (!tracker_T_base)
      throw std::invalid_argument(
          "the base targets seen are fewer than three or on one line: they cannot fix the "
          "tracker frame");
    base_T_tracker = tracker_T_base->inverse();
  }
  std::vector<Measurement> measured;
  for (std::size_t k = 0; k < data.size(); ++k) {
    std::vector<Vec3<double>> from, to;
    for (std::size_t j = 0; j < fit.targets_platform.size(); ++j)
      if (data[k].platform_tracker[j]) {
        from.push_back(fit.targets_platform[j]);
        to.push_back(*data[k].platform_tracker[j]);
      }
    const std::optional<Pose<double>> tracker_T_platform = rigid_fit(from, to);
    if (!tracker_T_platform)
      throw std::invalid_argument("pose " + std::to_string(k + 1) +
                                  " sees fewer than three targets, or only targets on one line");
    measured.push_back({base_T_tracker * *tracker_T_platform, data[k].readings, data[k].weight});
  }
  return measured;
}

std::vector<Measurement> tracked_poses(const TargetBundle& fit,
                                       const std::vector<TargetMeasurement>& data) {
  std::vector<Measurement> measured;
  for (std::size_t k = 0; k < data.size(); ++k)
    measured.push_back({fit.poses[k].base_T_platform, data[k].readings, data[k].weight});
  return measured;
}

TargetCalibrationRun run_target_calibration(const Design& nominal,
                                            const std::vector<TargetMeasurement>& data,
                                            const TargetSurvey& survey,
                                            const TargetBundleOptions& options) {
  TargetCalibrationRun out;
  out.bundle = target_bundle(nominal.geometry, nominal.readings, data, survey, options);
  out.run =
      calibration_run(nominal, out.bundle.calibration, out.bundle.residuals_before, std::nullopt);
  return out;
}

}  // namespace hexapod
