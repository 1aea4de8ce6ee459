#include "hexapod/calibration/plan_run.hpp"

#include <algorithm>
#include <random>
#include <stdexcept>
#include <string>

namespace hexapod {

RangeOfMotionRequirement calibration_box(double translation, double rotation) {
  RangeOfMotionRequirement box;
  for (int k = 0; k < 6; ++k) {
    const double half = k < 3 ? translation : rotation;
    if (half > 0) box.axes[k] = AxisRange{-half, half};
  }
  return box;
}

std::vector<int> random_subset(int n, int count, std::uint64_t seed) {
  std::mt19937_64 engine(seed);
  std::vector<int> order(n);
  for (int k = 0; k < n; ++k) order[k] = k;
  for (int k = 0; k < count; ++k) {
    const int pick = k + static_cast<int>(engine() % static_cast<std::uint64_t>(n - k));
    std::swap(order[k], order[pick]);
  }
  order.resize(count);
  std::sort(order.begin(), order.end());
  return order;
}

void check_plan_size(int poses, const CalibrationOptions& model) {
  for (int i = 0; i < kLegs; ++i) {
    const std::array<bool, kLegParameters> free = free_parameters(model, i);
    const int needed = static_cast<int>(std::count(free.begin(), free.end(), true));
    if (poses < needed)
      throw std::invalid_argument(
          "plan-calibration: a plan of " + std::to_string(poses) +
          " poses cannot determine the parameters: it needs at least " + std::to_string(needed) +
          " poses (leg " + std::to_string(i + 1) + " has " + std::to_string(needed) +
          " free parameters); ask for more poses in the plan (--poses " + std::to_string(needed) +
          " or more, many more for a useful calibration), or hold parameters");
  }
}

CalibrationPlanRun run_calibration_plan(const Design& nominal, const CalibrationPlanRequest& r) {
  check_plan_size(r.poses, r.model);
  const Geometry<double>& g = nominal.geometry;
  const LegReadings& readings = nominal.readings;
  CalibrationPlanRun run;
  run.candidates = calibration_candidates(g, r.about, calibration_box(r.translation, r.rotation),
                                          r.candidates, r.limits);
  const std::vector<Pose<double>>& poses = run.candidates.poses;
  run.plan = plan_calibration(g, readings.offset, readings.gain, poses, r.poses, r.model);
  run.random = random_subset(static_cast<int>(poses.size()), r.poses, r.seed);
  std::vector<Pose<double>> random;
  for (const int k : run.random) random.push_back(poses[k]);
  run.baseline = predict_calibration(g, readings.offset, readings.gain, random, r.model);
  run.baseline_log_det = log_det_information(run.baseline);
  for (int i = 0; i < kLegs; ++i) {
    const std::array<double, kLegParameters>& planned = run.plan.predicted[i].sigma;
    const std::array<double, kLegParameters>& chance = run.baseline[i].sigma;
    const double worst_planned = *std::max_element(planned.begin(), planned.end());
    const double worst_random = *std::max_element(chance.begin(), chance.end());
    if (worst_planned > 0)
      run.worst_sigma_random_over_planned =
          std::max(run.worst_sigma_random_over_planned, worst_random / worst_planned);
    run.undetermined[i] = classify_null_directions(i, run.plan.predicted[i], g);
  }
  std::vector<Pose<double>> planned;
  for (const int c : run.plan.chosen) planned.push_back(poses[c]);
  run.expected = nominal_measurements(g, readings.offset, readings.gain, planned);
  return run;
}

}  // namespace hexapod
