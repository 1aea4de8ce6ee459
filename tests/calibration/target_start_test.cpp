// Verifies calibration/target_start.hpp on noiseless simulated tracker data: the Horn start of
// every pose is the truth; the tracker frame from base targets is the truth, and from forward
// kinematics (surveyed targets) or the hand-eye solution (estimated targets) it is the truth when
// the nominal model is; the estimated targets are the truth; and a pose or a motion that cannot
// give the start is refused by name.
#include "hexapod/calibration/target_start.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <stdexcept>
#include <string>

#include "hexapod/core/units.hpp"
#include "support/tracker_metrology.hpp"

namespace hexapod::target_start_test {
namespace {

// Horn's closed form on exact points of ~1 m: rounding only (~1e-16 per product, amplified by the
// spread of four targets ~0.6 m).
constexpr double kExact = 1e-12;  // m and rad
// Through forward kinematics (converged to 1e-13 of a leg) and the least-squares hand-eye
// translation, whose (R_A - I) of turns of ~1 deg amplifies rounding by ~1e2.
constexpr double kThroughKinematics = 1e-9;  // m and rad

double pose_distance(const Pose<double>& a, const Pose<double>& b) {
  const Pose<double> d = a.inverse() * b;
  return std::max(d.translation.norm(), Eigen::AngleAxisd(d.rotation).angle());
}

SimulationOptions noiseless(int targets, int base_targets, bool exact_model) {
  SimulationOptions o = support::tracker_options(30, targets, base_targets);
  o.reading_noise = 0;
  o.target_noise = 0;
  if (exact_model) o.joint_error = o.offset_error = 0;
  return o;
}

TEST(TargetStart, HornStartIsTheTruthOnNoiselessData) {
  const Design d = support::note_design(2);
  const SimulationOptions o = noiseless(4, 0, false);
  const SimulatedMetrology s = simulate_metrology(d, o);
  const TargetStart start = target_start(d.geometry, d.readings, s.target_measurements, s.survey);
  ASSERT_EQ(start.tracker_T_platform.size(), s.true_poses.size());
  for (std::size_t k = 0; k < s.true_poses.size(); ++k)
    EXPECT_LT(
        pose_distance(start.tracker_T_platform[k], o.base_T_tracker.inverse() * s.true_poses[k]),
        kExact)
        << k;
  EXPECT_EQ(start.targets_platform, s.survey.platform);
  // The nominal model is off by the simulated errors: the frame from forward kinematics is near,
  // within the millimetres the joints and offsets are off by.
  EXPECT_LT(pose_distance(start.base_T_tracker, o.base_T_tracker), 10 * units::kMm);
}

TEST(TargetStart, BaseTargetsGiveTheTrackerFrame) {
  const Design d = support::note_design(2);
  const SimulationOptions o = noiseless(3, 3, false);
  const SimulatedMetrology s = simulate_metrology(d, o);
  const TargetStart start = target_start(d.geometry, d.readings, s.target_measurements, s.survey);
  EXPECT_LT(pose_distance(start.base_T_tracker, o.base_T_tracker), kExact);
}

TEST(TargetStart, ForwardKinematicsGivesTheFrameWhenTheNominalModelIsTrue) {
  const Design d = support::note_design(2);
  const SimulationOptions o = noiseless(4, 0, true);
  const SimulatedMetrology s = simulate_metrology(d, o);
  const TargetStart start = target_start(d.geometry, d.readings, s.target_measurements, s.survey);
  EXPECT_LT(pose_distance(start.base_T_tracker, o.base_T_tracker), kThroughKinematics);
}

TEST(TargetStart, EstimatedTargetsComeOutTrueWhenTheNominalModelIs) {
  const Design d = support::note_design(2);
  for (const int base_targets : {0, 3}) {
    const SimulationOptions o = noiseless(5, base_targets, true);
    const SimulatedMetrology s = simulate_metrology(d, o);
    TargetSurvey survey = s.survey;
    survey.platform.clear();
    const TargetStart start = target_start(d.geometry, d.readings, s.target_measurements, survey);
    EXPECT_LT(pose_distance(start.base_T_tracker, o.base_T_tracker), kThroughKinematics)
        << base_targets;
    for (std::size_t j = 0; j < s.survey.platform.size(); ++j)
      EXPECT_LT((start.targets_platform[j] - s.survey.platform[j]).norm(), kThroughKinematics) << j;
    for (std::size_t k = 0; k < s.true_poses.size(); ++k)
      EXPECT_LT(
          pose_distance(start.tracker_T_platform[k], o.base_T_tracker.inverse() * s.true_poses[k]),
          kThroughKinematics)
          << k;
  }
}

TEST(TargetStart, EstimatedTargetsArePlacedThroughOtherPoses) {
  // Target 5 is not seen at the first pose, target 1 only there and at the last: each is placed
  // through the poses that share three targets with those placed before.
  const Design d = support::note_design(2);
  const SimulationOptions o = noiseless(5, 0, true);
  SimulatedMetrology s = simulate_metrology(d, o);
  for (std::size_t k = 0; k < s.target_measurements.size(); ++k) {
    if (k == 0) s.target_measurements[k].platform_tracker[4].reset();
    if (k != 0 && k + 1 != s.target_measurements.size())
      s.target_measurements[k].platform_tracker[0].reset();
  }
  TargetSurvey survey;
  const TargetStart start = target_start(d.geometry, d.readings, s.target_measurements, survey);
  for (std::size_t j = 0; j < s.survey.platform.size(); ++j)
    EXPECT_LT((start.targets_platform[j] - s.survey.platform[j]).norm(), kThroughKinematics) << j;
}

void expect_refused(const std::vector<TargetMeasurement>& data, const TargetSurvey& survey,
                    const std::string& words) {
  const Design d = support::note_design(2);
  try {
    target_start(d.geometry, d.readings, data, survey);
    ADD_FAILURE() << "no error; expected: " << words;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(TargetStart, RefusesWhatCannotStart) {
  const Design d = support::note_design(2);
  SimulatedMetrology s = simulate_metrology(d, noiseless(4, 0, false));
  std::vector<TargetMeasurement> two = s.target_measurements;
  two[2].platform_tracker[0].reset();
  two[2].platform_tracker[1].reset();
  expect_refused(two, s.survey, "pose 3 sees fewer than three targets");
  expect_refused(two, {}, "pose 3 sees fewer than three targets that other poses place");

  // Translations only: the motions turn about no axis, so the hand-eye solution has nothing to
  // turn.
  SimulationOptions shift = noiseless(4, 0, false);
  shift.rotation_range = 0;
  const SimulatedMetrology shifted = simulate_metrology(d, shift);
  expect_refused(shifted.target_measurements, {}, "do not turn the platform about two axes");

  // Readings no pose of the design gives (negative lengths).
  std::vector<TargetMeasurement> wild = s.target_measurements;
  for (TargetMeasurement& m : wild) m.readings.setConstant(-1.0);
  expect_refused(wild, s.survey, "forward kinematics of the nominal model fails at every pose");
}

}  // namespace
}  // namespace hexapod::target_start_test
