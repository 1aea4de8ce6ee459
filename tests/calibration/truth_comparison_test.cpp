// Verifies calibration/truth_comparison.hpp on simulated metrology of configuration 2 (200 poses,
// 1 um noise, +-20 mm and +-1 deg): every free parameter's error is the fit minus the truth and
// its normalized error that over the reported sigma; the normalized errors are of order 1 (the
// sigmas are right), none beyond 3 sigma; held parameters are left out.
#include "hexapod/calibration/truth_comparison.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "hexapod/calibration/calibration_run.hpp"
#include "hexapod/calibration/simulated_metrology.hpp"
#include "hexapod/core/rigid_fit.hpp"
#include "hexapod/core/rotation.hpp"
#include "support/note_designs.hpp"

namespace hexapod::truth_comparison_test {
namespace {

struct Simulated {
  Design truth;
  std::vector<Measurement> data;
};

Simulated simulate() {
  SimulationOptions o;
  o.poses = 200;
  o.seed = 11;
  const SimulatedMetrology sim = simulate_metrology(support::note_design(2), o);
  Simulated s;
  s.truth.geometry = sim.truth;
  s.truth.readings = sim.truth_readings;
  s.data = sim.measurements;
  return s;
}

TEST(TruthComparison, NormalizedErrorsAreOfOrderOne) {
  const Simulated s = simulate();
  const CalibrationRun run = run_calibration(support::note_design(2), s.data, {}, std::nullopt);
  const TruthComparison t = compare_with_truth(run.fit, support::note_design(2), s.truth, false);
  ASSERT_EQ(t.errors.size(), 42u) << "7 free parameters per leg";
  EXPECT_EQ(t.normalized_count, 42);
  double sum2 = 0;
  for (const TruthError& e : t.errors) {
    const LegCalibration& leg = run.fit.legs[e.leg];
    const double fitted[] = {leg.a_base[0],     leg.a_base[1],     leg.a_base[2], leg.b_platform[0],
                             leg.b_platform[1], leg.b_platform[2], leg.offset};
    const Vec3<double>& a = s.truth.geometry.a_base[e.leg];
    const Vec3<double>& b = s.truth.geometry.b_platform[e.leg];
    const double truth[] = {a[0], a[1], a[2], b[0], b[1], b[2], s.truth.readings.offset[e.leg]};
    ASSERT_LT(e.parameter, kGain) << "the gain is held";
    EXPECT_EQ(e.error, fitted[e.parameter] - truth[e.parameter]);
    ASSERT_TRUE(e.normalized);
    EXPECT_DOUBLE_EQ(*e.normalized, e.error / reported_sigma(leg, e.parameter, false));
    sum2 += *e.normalized * *e.normalized;
  }
  ASSERT_TRUE(t.normalized_rms && t.largest);
  EXPECT_DOUBLE_EQ(*t.normalized_rms, std::sqrt(sum2 / 42));
  // 42 errors that are correlated within a leg: their RMS is within a factor 2 of 1.
  EXPECT_GT(*t.normalized_rms, 0.5);
  EXPECT_LT(*t.normalized_rms, 2.0);
  for (const TruthError& e : t.errors)
    EXPECT_LE(std::abs(*e.normalized), std::abs(*t.largest->normalized));
  EXPECT_EQ(t.beyond, 0) << "largest " << *t.largest->normalized;
  // The a priori sigmas instead: the same errors, over the unscaled sigmas.
  const TruthComparison a_priori =
      compare_with_truth(run.fit, support::note_design(2), s.truth, true);
  ASSERT_EQ(a_priori.errors.size(), t.errors.size());
  for (std::size_t k = 0; k < t.errors.size(); ++k) {
    const TruthError& e = a_priori.errors[k];
    EXPECT_EQ(e.error, t.errors[k].error);
    EXPECT_DOUBLE_EQ(*e.normalized, e.error / run.fit.legs[e.leg].sigma[e.parameter]);
  }
}

TEST(TruthComparison, HeldParametersAreLeftOut) {
  const Simulated s = simulate();
  CalibrationOptions options;
  options.held[2][kOffset] = true;
  options.held[4][kAz] = true;
  const CalibrationRun run =
      run_calibration(support::note_design(2), s.data, options, std::nullopt);
  const TruthComparison t = compare_with_truth(run.fit, support::note_design(2), s.truth, false);
  EXPECT_EQ(t.errors.size(), 40u);
  for (const TruthError& e : t.errors) {
    EXPECT_FALSE(e.leg == 2 && e.parameter == kOffset);
    EXPECT_FALSE(e.leg == 4 && e.parameter == kAz);
  }
  // A leg held at a wrong nominal shows it: the error is the as-built offset, many sigmas of the
  // others, which absorb it.
  EXPECT_GT(t.beyond, 0);
}

// With fitted frames the fit reports the joints in the gauge of the nominal joints' best fit: the
// truth's joints are compared after the same rigid motions, so the errors are those of the
// gauged truth and of order 1 in sigmas.
TEST(TruthComparison, WithFramesTheTruthIsComparedInTheFitsGauge) {
  SimulationOptions o;
  o.poses = 200;
  o.seed = 11;
  o.base_T_metrology.translation = Vec3<double>(0.012, -0.005, 0.03);
  o.base_T_metrology.rotation = tip_tilt_twist(0.003, -0.002, 0.008);
  o.platform_T_measured.translation = Vec3<double>(0, 0, 0.1);
  const Design nominal = support::note_design(2);
  const SimulatedMetrology sim = simulate_metrology(nominal, o);
  Design truth;
  truth.geometry = sim.truth;
  truth.readings = sim.truth_readings;
  CalibrationOptions options;
  options.fit_frames = true;
  const CalibrationRun run = run_calibration(nominal, sim.measurements, options, std::nullopt);
  ASSERT_TRUE(run.fit.base_gauge && run.fit.platform_gauge);
  const TruthComparison t = compare_with_truth(run.fit, nominal, truth, false);
  ASSERT_EQ(t.normalized_count, 42);
  const auto points = [](const std::array<Vec3<double>, kLegs>& p) {
    return std::vector<Vec3<double>>(p.begin(), p.end());
  };
  const Pose<double> g = *rigid_fit(points(sim.truth.a_base), points(nominal.geometry.a_base));
  for (const TruthError& e : t.errors)
    if (e.parameter < 3) {
      const double gauged = (g * sim.truth.a_base[e.leg])[e.parameter];
      EXPECT_NEAR(e.error, run.fit.legs[e.leg].a_base[e.parameter] - gauged, 1e-15);
    }
  ASSERT_TRUE(t.normalized_rms);
  EXPECT_LT(*t.normalized_rms, 2.0);
  EXPECT_EQ(t.beyond, 0) << "largest " << *t.largest->normalized;
}

}  // namespace
}  // namespace hexapod::truth_comparison_test
