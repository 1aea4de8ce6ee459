// Verifies calibration/target_run.hpp: the run of the target bundle carries the bundle's legs and
// summaries as run_calibration does; fresh target-form data, turned into measured poses by the
// fit's targets and frame (or its own base targets), validates the calibration through
// calibration_run(); the poses come out exact on exact data; and data with other targets is
// refused.
#include "hexapod/calibration/target_run.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

#include "hexapod/core/units.hpp"
#include "support/tracker_metrology.hpp"

namespace hexapod::target_run_test {
namespace {

using units::kUm;

// Sums of the same squares in another order: rounding only.
constexpr double kSameSum = 1e-12;  // relative
// Horn's fit of exact points through an exact fit: rounding amplified by the fit (~1e4).
constexpr double kExactPose = 1e-9;  // m and rad

TEST(TargetRun, CarriesTheBundleAndValidatesOnFreshTargetData) {
  const Design d = support::note_design(2);
  const SimulationOptions o = support::tracker_options(80, 4, 0);
  const SimulatedMetrology s = simulate_metrology(d, o);
  SimulationOptions fresh_options = support::tracker_options(30, 4, 0, 9);
  const SimulatedMetrology fresh = simulate_metrology(d, fresh_options);
  TargetBundleOptions options;
  options.legs.reading_sigma = o.reading_noise;
  options.target_sigma = o.target_noise;
  TargetCalibrationRun r = run_target_calibration(d, s.target_measurements, s.survey, options);
  EXPECT_TRUE(r.run.converged);
  EXPECT_FALSE(r.run.validation.has_value());
  EXPECT_EQ(r.run.poses, 80);
  double before2 = 0;
  for (int i = 0; i < kLegs; ++i) {
    const LegCalibration& leg = r.run.fit.legs[i];
    EXPECT_EQ(leg.a_base, r.bundle.calibration.legs[i].a_base);
    double sum2 = 0;
    for (const double e : r.run.residuals_before[i]) sum2 += e * e;
    EXPECT_NEAR(std::sqrt(sum2 / 80), leg.rms_before, kSameSum * leg.rms_before) << i;
    before2 += leg.rms_before * leg.rms_before;
  }
  EXPECT_DOUBLE_EQ(r.run.rms_before, std::sqrt(before2 / kLegs));
  EXPECT_TRUE(r.run.down_weighted.empty());
  r.run = calibration_run(d, r.bundle.calibration, r.bundle.residuals_before,
                          tracked_measurements(r.bundle, s.survey, fresh.target_measurements));
  ASSERT_TRUE(r.run.validation.has_value());
  const CalibrationValidation& v = *r.run.validation;
  EXPECT_EQ(v.poses, 30);
  for (int i = 0; i < kLegs; ++i) EXPECT_LT(v.calibrated[i].rms, 0.2 * v.nominal[i].rms) << i;
  ASSERT_TRUE(v.pose_calibrated.position_rms && v.pose_nominal.position_rms);
  EXPECT_LT(*v.pose_calibrated.position_rms, 0.2 * *v.pose_nominal.position_rms);
}

TEST(TargetRun, TrackedPosesAreExactOnExactData) {
  const Design d = support::note_design(2);
  for (const int base_targets : {0, 3}) {
    SimulationOptions o = support::tracker_options(40, 4, base_targets);
    o.reading_noise = o.target_noise = 0;
    const SimulatedMetrology s = simulate_metrology(d, o);
    TargetBundleOptions options;
    const TargetBundle b =
        target_bundle(d.geometry, d.readings, s.target_measurements, s.survey, options);
    const support::GaugedTruth truth =
        support::gauged_truth(s, o, d.geometry, base_targets == 0, false);
    const std::vector<Measurement> m = tracked_measurements(b, s.survey, s.target_measurements);
    ASSERT_EQ(m.size(), s.true_poses.size());
    for (std::size_t k = 0; k < m.size(); ++k) {
      const Pose<double> e = truth.base_T_platform[k].inverse() * m[k].base_T_platform;
      EXPECT_LT(e.translation.norm(), kExactPose) << k;
      EXPECT_LT(Eigen::AngleAxisd(e.rotation).angle(), kExactPose) << k;
      EXPECT_EQ(m[k].readings, s.target_measurements[k].readings);
    }
  }
}

TEST(TargetRun, RefusesDataWithOtherTargets) {
  const Design d = support::note_design(2);
  const SimulationOptions o = support::tracker_options(20, 4, 0);
  const SimulatedMetrology s = simulate_metrology(d, o);
  const TargetBundle b = target_bundle(d.geometry, d.readings, s.target_measurements, s.survey, {});
  std::vector<TargetMeasurement> other = s.target_measurements;
  other[2].platform_tracker.pop_back();
  EXPECT_THROW(tracked_measurements(b, s.survey, other), std::invalid_argument);
  std::vector<TargetMeasurement> two = s.target_measurements;
  two[5].platform_tracker[0].reset();
  two[5].platform_tracker[1].reset();
  try {
    tracked_measurements(b, s.survey, two);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("pose 6 sees fewer than three targets"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace hexapod::target_run_test
