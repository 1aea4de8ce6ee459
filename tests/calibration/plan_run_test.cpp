// Verifies calibration/plan_run.hpp on configuration 2: the box, the random baseline (distinct,
// ascending, the same for a seed), and a run whose planned poses beat the random ones, whose
// expected readings are the nominal design's at the planned poses, and whose tiny box leaves
// undetermined directions.
#include "hexapod/calibration/plan_run.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "hexapod/analysis/note_values.hpp"
#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/ring_geometry.hpp"
#include "hexapod/core/units.hpp"
#include "support/note_designs.hpp"

namespace hexapod::plan_run_test {
namespace {

using units::kDeg;
using units::kMm;

// Lengths of ~0.7 m recomputed in another order: a few ulps.
constexpr double kSameLength = 1e-14;  // m

TEST(PlanRunTest, TheBoxLeavesOutTheAxesWithoutARange) {
  const RangeOfMotionRequirement box = calibration_box(2 * kMm, 0);
  for (int k = 0; k < 3; ++k) {
    ASSERT_TRUE(box.axes[k].has_value());
    EXPECT_EQ(box.axes[k]->min, -2 * kMm);
    EXPECT_EQ(box.axes[k]->max, 2 * kMm);
  }
  for (int k = 3; k < 6; ++k) EXPECT_FALSE(box.axes[k].has_value());
}

TEST(PlanRunTest, TheRandomSubsetIsDistinctAscendingAndFixedBySeed) {
  const std::vector<int> a = random_subset(100, 30, 7);
  EXPECT_EQ(a.size(), 30u);
  EXPECT_TRUE(std::is_sorted(a.begin(), a.end()));
  EXPECT_EQ(std::adjacent_find(a.begin(), a.end()), a.end());
  EXPECT_GE(a.front(), 0);
  EXPECT_LT(a.back(), 100);
  EXPECT_EQ(random_subset(100, 30, 7), a);
  EXPECT_NE(random_subset(100, 30, 8), a);
  EXPECT_EQ(random_subset(5, 5, 1), (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_TRUE(random_subset(5, 0, 1).empty());
}

TEST(PlanRunTest, ThePlanBeatsTheBaselineAndItsReadingsAreTheNominalOnes) {
  const Design design = support::note_design(2);
  CalibrationPlanRequest request;
  request.poses = 20;
  request.candidates = 200;
  const CalibrationPlanRun run = run_calibration_plan(design, request);
  EXPECT_EQ(run.plan.chosen.size(), 20u);
  EXPECT_EQ(run.random, random_subset(static_cast<int>(run.candidates.poses.size()), 20, 1));
  EXPECT_GE(run.plan.log_det, run.baseline_log_det);
  EXPECT_DOUBLE_EQ(run.baseline_log_det, log_det_information(run.baseline));
  EXPECT_GE(run.worst_sigma_random_over_planned, 1);
  ASSERT_EQ(run.expected.size(), run.plan.chosen.size());
  for (std::size_t k = 0; k < run.expected.size(); ++k) {
    const Pose<double>& pose = run.candidates.poses[run.plan.chosen[k]];
    EXPECT_EQ(run.expected[k].base_T_platform.translation, pose.translation);
    const Vec6<double> lengths = leg_lengths(design.geometry, pose);
    for (int i = 0; i < kLegs; ++i)
      EXPECT_NEAR(run.expected[k].readings[i], lengths[i], kSameLength) << "offset 0, gain 1";
  }
  for (int i = 0; i < kLegs; ++i) EXPECT_TRUE(run.undetermined[i].empty()) << i;
}

TEST(PlanRunTest, ATinyBoxLeavesUndeterminedDirections) {
  CalibrationPlanRequest request;
  request.poses = 15;
  request.candidates = 200;
  request.translation = 1 * kMm;
  request.rotation = 0.1 * kDeg;
  const CalibrationPlanRun run = run_calibration_plan(support::note_design(2), request);
  std::size_t count = 0;
  for (int i = 0; i < kLegs; ++i) {
    EXPECT_EQ(run.undetermined[i].size(),
              static_cast<std::size_t>(run.plan.predicted[i].null_directions.cols()));
    count += run.undetermined[i].size();
  }
  EXPECT_GT(count, 0u);
}

TEST(PlanRunTest, MorePosesThanCandidatesIsAnArgumentError) {
  CalibrationPlanRequest request;
  request.poses = 1000;
  request.candidates = 10;
  EXPECT_THROW(run_calibration_plan(support::note_design(2), request), std::invalid_argument);
}

}  // namespace
}  // namespace hexapod::plan_run_test
