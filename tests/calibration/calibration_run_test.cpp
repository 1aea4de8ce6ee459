// Verifies calibration/calibration_run.hpp on simulated metrology of configuration 2: the run's
// summaries agree with the fit, the calibrated model beats the nominal one on fresh poses (leg
// residuals and forward-kinematics pose error), a gross reading error is reported as
// down-weighted under a robust loss, a small range of motion leaves undetermined directions, and
// the residual and pose-error summaries vanish at the truth on noise-free data.
#include "hexapod/calibration/calibration_run.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "hexapod/analysis/note_values.hpp"
#include "hexapod/calibration/simulated_metrology.hpp"
#include "hexapod/core/ring_geometry.hpp"
#include "hexapod/core/units.hpp"
#include "support/note_designs.hpp"

namespace hexapod::calibration_run_test {
namespace {

using units::kDeg;
using units::kMm;
using units::kUm;

// Sums of the same squares in another order: rounding only.
constexpr double kSameSum = 1e-12;  // relative
// Noise-free data at the truth: lengths of ~0.7 m to rounding, and forward kinematics converged
// to its tolerance (far below a nanometre).
constexpr double kExactLength = 1e-12;  // m
constexpr double kExactPose = 1e-9;     // m and rad

SimulatedMetrology simulate(int poses, std::uint64_t pose_seed, double translation = 20 * kMm,
                            double rotation = 1 * kDeg, double noise = 1 * kUm) {
  SimulationOptions o;
  o.poses = poses;
  o.seed = 3;
  o.pose_seed = pose_seed;
  o.translation_range = translation;
  o.rotation_range = rotation;
  o.reading_noise = noise;
  return simulate_metrology(support::note_design(2), o);
}

TEST(CalibrationRunTest, SummariesAgreeWithTheFitAndTheCalibratedModelValidates) {
  const std::vector<Measurement> data = simulate(60, 3).measurements;
  const std::vector<Measurement> fresh = simulate(30, 4).measurements;
  const CalibrationRun run = run_calibration(support::note_design(2), data, {}, fresh);
  EXPECT_EQ(run.poses, 60);
  EXPECT_TRUE(run.converged);
  double before2 = 0, after2 = 0;
  for (int i = 0; i < kLegs; ++i) {
    const LegCalibration& leg = run.fit.legs[i];
    ASSERT_EQ(run.residuals_before[i].size(), 60u);
    double sum2 = 0;
    for (const double e : run.residuals_before[i]) sum2 += e * e;
    EXPECT_NEAR(std::sqrt(sum2 / 60), leg.rms_before, kSameSum * leg.rms_before) << i;
    before2 += leg.rms_before * leg.rms_before;
    after2 += leg.rms_after * leg.rms_after;
    EXPECT_TRUE(run.undetermined[i].empty()) << "the wide range determines leg " << i + 1;
  }
  EXPECT_DOUBLE_EQ(run.rms_before, std::sqrt(before2 / kLegs));
  EXPECT_DOUBLE_EQ(run.rms_after, std::sqrt(after2 / kLegs));
  EXPECT_LT(run.rms_after, 2 * kUm);
  EXPECT_GT(run.rms_before, 100 * kUm);
  EXPECT_TRUE(run.down_weighted.empty()) << "no loss: every weight is 1";

  ASSERT_TRUE(run.validation.has_value());
  const CalibrationValidation& v = *run.validation;
  EXPECT_EQ(v.poses, 30);
  for (int i = 0; i < kLegs; ++i) EXPECT_LT(v.calibrated[i].rms, 0.1 * v.nominal[i].rms) << i;
  EXPECT_EQ(v.pose_nominal.failed, 0);
  EXPECT_EQ(v.pose_calibrated.failed, 0);
  ASSERT_TRUE(v.pose_nominal.position_rms && v.pose_calibrated.position_rms);
  EXPECT_LT(*v.pose_calibrated.position_rms, 0.1 * *v.pose_nominal.position_rms);
  EXPECT_LE(*v.pose_calibrated.position_rms, *v.pose_calibrated.position_max);
  EXPECT_LE(*v.pose_calibrated.angle_rms, *v.pose_calibrated.angle_max);
  // Over all legs: the RMS of the legs' RMS, the largest of their maxima.
  double nominal2 = 0, calibrated2 = 0, nominal_max = 0, calibrated_max = 0;
  for (int i = 0; i < kLegs; ++i) {
    nominal2 += v.nominal[i].rms * v.nominal[i].rms;
    calibrated2 += v.calibrated[i].rms * v.calibrated[i].rms;
    nominal_max = std::max(nominal_max, v.nominal[i].max);
    calibrated_max = std::max(calibrated_max, v.calibrated[i].max);
  }
  EXPECT_DOUBLE_EQ(v.all_nominal.rms, std::sqrt(nominal2 / kLegs));
  EXPECT_DOUBLE_EQ(v.all_calibrated.rms, std::sqrt(calibrated2 / kLegs));
  EXPECT_EQ(v.all_nominal.max, nominal_max);
  EXPECT_EQ(v.all_calibrated.max, calibrated_max);
  EXPECT_LE(v.all_calibrated.rms, v.all_calibrated.max);
  EXPECT_FALSE(has_undetermined(run));
  EXPECT_FALSE(run.truth) << "no truth given";

  EXPECT_FALSE(run_calibration(support::note_design(2), data, {}, std::nullopt).validation);
}

TEST(CalibrationRunTest, AGrossReadingErrorIsDownWeightedByARobustLoss) {
  std::vector<Measurement> data = simulate(60, 3).measurements;
  constexpr int kPose = 17, kLeg = 2;
  data[kPose].readings[kLeg] += 1 * kMm;
  CalibrationOptions options;
  options.loss = Loss::kHuber;
  options.loss_scale = 10 * kUm;
  const CalibrationRun run = run_calibration(support::note_design(2), data, options, std::nullopt);
  bool found = false;
  for (const DownWeightedPose& d : run.down_weighted) {
    EXPECT_LT(d.weight, kOutlierWeight);
    EXPECT_EQ(d.weight, run.fit.legs[d.leg].robust_weights[d.pose]);
    EXPECT_EQ(d.residual, run.fit.legs[d.leg].residuals_after[d.pose]);
    found = found || (d.pose == kPose && d.leg == kLeg);
  }
  EXPECT_TRUE(found);
}

TEST(CalibrationRunTest, ASmallRangeLeavesUndeterminedDirections) {
  const std::vector<Measurement> data = simulate(40, 5, 1 * kMm, 0.1 * kDeg).measurements;
  const CalibrationRun run = run_calibration(support::note_design(2), data, {}, std::nullopt);
  for (int i = 0; i < kLegs; ++i) {
    EXPECT_EQ(run.undetermined[i].size(),
              static_cast<std::size_t>(run.fit.legs[i].null_directions.cols()));
    for (const NullDirection& d : run.undetermined[i]) EXPECT_EQ(d.leg, i);
  }
  EXPECT_FALSE(run.undetermined[0].empty());
  EXPECT_TRUE(has_undetermined(run));
  // Priors on every parameter determine every direction.
  CalibrationOptions priors;
  priors.joint_prior_sigma = 1 * kMm;
  priors.offset_prior_sigma = 2 * kMm;
  EXPECT_FALSE(
      has_undetermined(run_calibration(support::note_design(2), data, priors, std::nullopt)));
}

TEST(CalibrationRunTest, ResidualsAndPoseErrorsVanishAtTheTruth) {
  const SimulatedMetrology sim = simulate(20, 3, 20 * kMm, 1 * kDeg, 0);
  for (int i = 0; i < kLegs; ++i) {
    const ResidualSummary r = leg_residuals(sim.truth, sim.truth_readings.offset[i],
                                            sim.truth_readings.gain[i], i, sim.measurements);
    EXPECT_LT(r.max, kExactLength) << i;
    EXPECT_LE(r.rms, r.max);
  }
  const PoseErrorSummary e =
      pose_errors(sim.truth, sim.truth_readings.offset, sim.truth_readings.gain, sim.measurements);
  EXPECT_EQ(e.failed, 0);
  ASSERT_TRUE(e.position_max && e.angle_max);
  EXPECT_LT(*e.position_max, kExactPose);
  EXPECT_LT(*e.angle_max, kExactPose);
}

TEST(CalibrationRunTest, APoseErrorForwardKinematicsCannotGiveIsNone) {
  // Readings of zero with offset 0 and gain 1: legs of zero length, which no pose has.
  std::vector<Measurement> impossible = simulate(5, 3).measurements;
  for (Measurement& m : impossible) m.readings.setZero();
  const Design nominal = support::note_design(2);
  const PoseErrorSummary e =
      pose_errors(nominal.geometry, nominal.readings.offset, nominal.readings.gain, impossible);
  EXPECT_EQ(e.failed, 5);
  EXPECT_FALSE(e.position_rms || e.position_max || e.angle_rms || e.angle_max)
      << "none, not 0: forward kinematics converged at no pose";
  const CalibrationRun run = run_calibration(nominal, simulate(60, 3).measurements, {}, impossible);
  EXPECT_FALSE(run.validation->pose_nominal.position_rms);
  EXPECT_FALSE(run.validation->pose_calibrated.angle_max);
}

TEST(CalibrationRunTest, ChecksReachThePlausibilityAndTheTruth) {
  const SimulatedMetrology sim = simulate(60, 3);
  CalibrationChecks checks;
  checks.change_bound = 1 * kMm;
  checks.alternatives = {sim.measurements};
  checks.truth = Design{};
  checks.truth->geometry = sim.truth;
  checks.truth->readings = sim.truth_readings;
  const CalibrationRun run =
      run_calibration(support::note_design(2), sim.measurements, {}, std::nullopt, checks);
  EXPECT_EQ(run.plausibility.change_bound, 1 * kMm);
  EXPECT_NEAR(run.plausibility.residual_rms, run.rms_before, kSameSum * run.rms_before);
  EXPECT_EQ(run.plausibility.as_read_rms, run.plausibility.residual_rms) << "no frames fitted";
  ASSERT_EQ(run.plausibility.alternative_rms.size(), 1u);
  EXPECT_NEAR(run.plausibility.alternative_rms[0], run.rms_before, kSameSum * run.rms_before)
      << "the same data: the same nominal residual";
  ASSERT_TRUE(run.truth.has_value());
  EXPECT_EQ(run.truth->errors.size(), 42u);
}

TEST(CalibrationRunTest, BadDataIsAnArgumentError) {
  EXPECT_THROW(run_calibration(support::note_design(2), {}, {}, std::nullopt),
               std::invalid_argument);
}

}  // namespace
}  // namespace hexapod::calibration_run_test
