// Verifies calibration/plan.hpp on the note's configuration 2: the analytic rows predict
// exactly the sigmas calibrate (Ceres autodiff) reports on data at those poses; the plan's poses
// beat random ones by the D-criterion and in every leg's worst sigma; no single swap improves the
// plan (checked by brute force, independent of the exchange formula); and the argument checks.
#include "hexapod/calibration/plan.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <stdexcept>
#include <vector>

#include "hexapod/analysis/note_values.hpp"
#include "hexapod/core/ring_geometry.hpp"
#include "hexapod/core/units.hpp"
#include "support/random_poses.hpp"

namespace hexapod::calibration_plan_test {
namespace {

using units::kDeg;
using units::kMm;
using units::kUm;

// Both sides compute the same Jacobian (analytic here, Ceres autodiff in calibrate) at the same
// point and take the same SVD: agreement to rounding, amplified by the conditioning of the worst
// direction squared (~1e8 over this range) on ~1e-16: 1e-6 relative leaves margin.
constexpr double kPredictionAgreement = 1e-6;
// A swap's log det change the brute force may find without the plan being wrong: the plan stops
// at kPlanImprovement; the brute force's log det sums rounding over 42 singular values.
constexpr double kSwapSlack = kPlanImprovement + 1e-9;

constexpr std::array<double, kLegs> kZeroOffsets{};
constexpr std::array<double, kLegs> kUnitGains = {1, 1, 1, 1, 1, 1};

Geometry<double> nominal_geometry() { return ring_geometry(note::configuration(2)); }

std::vector<Pose<double>> random_poses(const Geometry<double>& g, int count, double translation,
                                       double angle, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<Pose<double>> poses;
  for (int k = 0; k < count; ++k)
    poses.push_back(support::random_pose_about(g, g.reference(ReferencePoint::kMotionPlate),
                                               translation, angle, rng));
  return poses;
}

double worst_sigma(const LegUncertainty& leg) {
  return *std::max_element(leg.sigma.begin(), leg.sigma.end());
}

TEST(CalibrationPlanTest, PredictionEqualsCalibratesSigmasOnDataAtThePoses) {
  const Geometry<double> g = nominal_geometry();
  const std::vector<Pose<double>> poses = random_poses(g, 40, 20 * kMm, 1 * kDeg, 3);
  std::array<double, kLegs> offsets;
  offsets.fill(0.2 * kMm);
  CalibrationOptions plain;
  plain.reading_sigma = 2 * kUm;
  CalibrationOptions with_priors = plain;
  with_priors.fit_gains = true;
  with_priors.joint_prior_sigma = 0.5 * kMm;
  with_priors.offset_prior_sigma = 1 * kMm;
  with_priors.gain_prior_sigma = 1e-3;
  with_priors.held[2][kBz] = true;
  for (const CalibrationOptions& o : {plain, with_priors}) {
    const std::array<LegUncertainty, kLegs> predicted =
        predict_calibration(g, offsets, kUnitGains, poses, o);
    const Calibration fit =
        calibrate(g, offsets, kUnitGains, nominal_measurements(g, offsets, kUnitGains, poses), o);
    for (int i = 0; i < kLegs; ++i) {
      EXPECT_EQ(predicted[i].free, fit.legs[i].free);
      ASSERT_EQ(predicted[i].singular_values.size(), fit.legs[i].singular_values.size());
      for (int k = 0; k < predicted[i].singular_values.size(); ++k)
        EXPECT_NEAR(predicted[i].singular_values[k], fit.legs[i].singular_values[k],
                    kPredictionAgreement * fit.legs[i].singular_values[0]);
      for (int j = 0; j < kLegParameters; ++j)
        EXPECT_NEAR(predicted[i].sigma[j], fit.legs[i].sigma[j],
                    kPredictionAgreement * fit.legs[i].sigma[j])
            << "leg " << i + 1 << " " << leg_parameter_name(j);
    }
  }
}

TEST(CalibrationPlanTest, PlannedPosesBeatRandomOnesOfTheSameRange) {
  const Geometry<double> g = nominal_geometry();
  const std::vector<Pose<double>> candidates = random_poses(g, 600, 20 * kMm, 1 * kDeg, 5);
  CalibrationOptions o;
  o.reading_sigma = 1 * kUm;
  constexpr int kCount = 24;
  const CalibrationPlan plan = plan_calibration(g, kZeroOffsets, kUnitGains, candidates, kCount, o);
  EXPECT_TRUE(plan.converged);
  ASSERT_EQ(plan.chosen.size(), static_cast<std::size_t>(kCount));
  EXPECT_TRUE(std::is_sorted(plan.chosen.begin(), plan.chosen.end()));
  EXPECT_EQ(std::adjacent_find(plan.chosen.begin(), plan.chosen.end()), plan.chosen.end());
  std::mt19937 rng(9);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<int> order(candidates.size());
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), rng);
    std::vector<Pose<double>> random;
    for (int k = 0; k < kCount; ++k) random.push_back(candidates[order[k]]);
    const std::array<LegUncertainty, kLegs> r =
        predict_calibration(g, kZeroOffsets, kUnitGains, random, o);
    EXPECT_GT(plan.log_det, log_det_information(r));
    for (int i = 0; i < kLegs; ++i)
      EXPECT_LT(worst_sigma(plan.predicted[i]), worst_sigma(r[i])) << "leg " << i + 1;
  }
}

TEST(CalibrationPlanTest, NoSingleSwapImprovesThePlan) {
  const Geometry<double> g = nominal_geometry();
  const std::vector<Pose<double>> candidates = random_poses(g, 30, 20 * kMm, 1 * kDeg, 7);
  CalibrationOptions o;
  o.reading_sigma = 1 * kUm;
  constexpr int kCount = 9;
  const CalibrationPlan plan = plan_calibration(g, kZeroOffsets, kUnitGains, candidates, kCount, o);
  ASSERT_TRUE(plan.converged);
  std::vector<Pose<double>> chosen;
  for (const int c : plan.chosen) chosen.push_back(candidates[c]);
  EXPECT_NEAR(plan.log_det,
              log_det_information(predict_calibration(g, kZeroOffsets, kUnitGains, chosen, o)),
              1e-9);
  for (int k = 0; k < kCount; ++k) {
    for (int c = 0; c < static_cast<int>(candidates.size()); ++c) {
      if (std::find(plan.chosen.begin(), plan.chosen.end(), c) != plan.chosen.end()) continue;
      std::vector<Pose<double>> swapped = chosen;
      swapped[k] = candidates[c];
      const double log_det =
          log_det_information(predict_calibration(g, kZeroOffsets, kUnitGains, swapped, o));
      EXPECT_LE(log_det, plan.log_det + kSwapSlack) << "swap " << k << " for candidate " << c;
    }
  }
}

TEST(CalibrationPlanTest, TheExchangeImprovesOnTheGreedyStart) {
  const Geometry<double> g = nominal_geometry();
  const std::vector<Pose<double>> candidates = random_poses(g, 200, 20 * kMm, 1 * kDeg, 11);
  CalibrationOptions o;
  const CalibrationPlan greedy =
      plan_calibration(g, kZeroOffsets, kUnitGains, candidates, 16, o, 0);
  const CalibrationPlan full = plan_calibration(g, kZeroOffsets, kUnitGains, candidates, 16, o);
  EXPECT_EQ(greedy.exchanges, 0);
  EXPECT_FALSE(greedy.converged);
  EXPECT_GT(full.exchanges, 0);
  EXPECT_GT(full.log_det, greedy.log_det);
}

TEST(CalibrationPlanTest, ArgumentsAreChecked) {
  const Geometry<double> g = nominal_geometry();
  const std::vector<Pose<double>> candidates = random_poses(g, 10, 20 * kMm, 1 * kDeg, 13);
  CalibrationOptions o;
  EXPECT_THROW(plan_calibration(g, kZeroOffsets, kUnitGains, candidates, 11, o),
               std::invalid_argument);  // more than the candidates
  EXPECT_THROW(plan_calibration(g, kZeroOffsets, kUnitGains, candidates, 6, o),
               std::invalid_argument);  // fewer than the 7 free parameters of a leg
  o.reading_sigma = 0;
  EXPECT_THROW(predict_calibration(g, kZeroOffsets, kUnitGains, candidates, o),
               std::invalid_argument);
}

}  // namespace
}  // namespace hexapod::calibration_plan_test
