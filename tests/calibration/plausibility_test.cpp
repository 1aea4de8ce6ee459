// Verifies calibration/plausibility.hpp on simulated metrology of the note's configuration 2:
// the bounds (5 mm, or 1 % of the leg's length when smaller; 1 % for a gain), a calibration of
// configuration 2's data from configuration 1's design has an implausible nominal residual and
// flags exactly the changes beyond the bound, its own design flags nothing, a gain off by more
// than 1 % is flagged, and of the alternative readings of the data the one that fits the nominal
// ten times better is named.
#include "hexapod/calibration/plausibility.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "hexapod/calibration/calibration_run.hpp"
#include "hexapod/calibration/simulated_metrology.hpp"
#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/rotation.hpp"
#include "hexapod/core/units.hpp"
#include "support/note_designs.hpp"

namespace hexapod::plausibility_test {
namespace {

using units::kMm;
using units::kUm;

// Sums of the same squares in another order: rounding only.
constexpr double kSameSum = 1e-12;  // relative

std::vector<Measurement> simulate(int poses, double joint_error = 0.5 * kMm,
                                  double offset_error = 1 * kMm, double gain_error = 0) {
  SimulationOptions o;
  o.poses = poses;
  o.seed = 7;
  o.joint_error = joint_error;
  o.offset_error = offset_error;
  o.gain_error = gain_error;
  return simulate_metrology(support::note_design(2), o).measurements;
}

TEST(Plausibility, TheNominalResidualIsTheRunsResidualBefore) {
  const std::vector<Measurement> data = simulate(60);
  const CalibrationRun run = run_calibration(support::note_design(2), data, {}, std::nullopt);
  EXPECT_NEAR(nominal_residual_rms(support::note_design(2), data), run.rms_before,
              kSameSum * run.rms_before);
  EXPECT_THROW(nominal_residual_rms(support::note_design(2), {}), std::invalid_argument);
}

TEST(Plausibility, ItsOwnDesignIsPlausible) {
  const std::vector<Measurement> data = simulate(120);
  const CalibrationRun run = run_calibration(support::note_design(2), data, {}, std::nullopt);
  const Plausibility& p = run.plausibility;
  // DECam's legs are ~700 mm long: 1 % is 7 mm, so the 5 mm bound holds for each.
  for (const double b : p.length_bound) EXPECT_EQ(b, kDefaultChangeBound);
  EXPECT_EQ(p.residual_bound, kDefaultChangeBound);
  EXPECT_EQ(p.gain_bound, kGainBound);
  EXPECT_FALSE(p.residual_implausible) << "as-built errors of a millimetre: " << p.residual_rms;
  EXPECT_TRUE(p.changes.empty());
  EXPECT_TRUE(p.alternative_rms.empty());
  EXPECT_FALSE(p.better_alternative);
}

TEST(Plausibility, ConfigurationOnesDesignOnConfigurationTwosDataIsImplausible) {
  const std::vector<Measurement> data = simulate(120);
  const Design wrong = support::note_design(1);
  const CalibrationRun run = run_calibration(wrong, data, {}, std::nullopt);
  const Plausibility& p = run.plausibility;
  EXPECT_TRUE(p.residual_implausible);
  EXPECT_GT(p.residual_rms, 100 * kMm) << "the two designs differ by about 280 mm";
  // Exactly the free parameters whose change exceeds the bound, by leg then parameter.
  std::size_t next = 0;
  for (int i = 0; i < kLegs; ++i) {
    const LegCalibration& leg = run.fit.legs[i];
    const Vec3<double> da = leg.a_base - wrong.geometry.a_base[i];
    const Vec3<double> db = leg.b_platform - wrong.geometry.b_platform[i];
    const double changes[] = {da[0], da[1], da[2], db[0], db[1], db[2], leg.offset};
    for (int j = 0; j <= kOffset; ++j) {
      if (std::abs(changes[j]) <= p.length_bound[i]) continue;
      ASSERT_LT(next, p.changes.size());
      EXPECT_EQ(p.changes[next].leg, i);
      EXPECT_EQ(p.changes[next].parameter, j);
      EXPECT_EQ(p.changes[next].change, changes[j]);
      EXPECT_EQ(p.changes[next].bound, p.length_bound[i]);
      ++next;
    }
  }
  EXPECT_EQ(next, p.changes.size());
  EXPECT_GE(p.changes.size(), 30u) << "the joints move by about 100 mm";
}

TEST(Plausibility, TheLengthBoundIsOnePercentOfTheLegWhenThatIsSmaller) {
  const std::vector<Measurement> data = simulate(60);
  const Design nominal = support::note_design(2);
  const CalibrationRun run = run_calibration(nominal, data, {}, std::nullopt);
  const Plausibility p = assess_plausibility(nominal, run.fit, data, 1.0, {});
  const Vec6<double> lengths =
      leg_lengths(nominal.geometry, nominal.geometry.base_T_platform_nominal);
  for (int i = 0; i < kLegs; ++i) EXPECT_DOUBLE_EQ(p.length_bound[i], 0.01 * lengths[i]);
  EXPECT_EQ(p.change_bound, 1.0);
  // A bound below the as-built errors flags changes; none is flagged twice.
  const Plausibility tight = assess_plausibility(nominal, run.fit, data, 10 * kUm, {});
  EXPECT_FALSE(tight.changes.empty());
  EXPECT_TRUE(tight.residual_implausible);
  EXPECT_THROW(assess_plausibility(nominal, run.fit, data, 0, {}), std::invalid_argument);
  EXPECT_THROW(assess_plausibility(nominal, run.fit, data, NAN, {}), std::invalid_argument);
}

TEST(Plausibility, AGainOffByMoreThanOnePercentIsFlagged) {
  // Gains off by 3 % (1 sigma): most beyond the 1 % bound, each flagged exactly then.
  const std::vector<Measurement> data = simulate(120, 0.5 * kMm, 1 * kMm, 0.03);
  CalibrationOptions options;
  options.fit_gains = true;
  const CalibrationRun run = run_calibration(support::note_design(2), data, options, std::nullopt);
  int flagged = 0, expected = 0;
  for (const ImplausibleChange& c : run.plausibility.changes) {
    if (c.parameter != kGain) continue;
    ++flagged;
    EXPECT_EQ(c.change, run.fit.legs[c.leg].gain - 1);
    EXPECT_EQ(c.bound, kGainBound);
  }
  for (const LegCalibration& leg : run.fit.legs) expected += std::abs(leg.gain - 1) > kGainBound;
  EXPECT_EQ(flagged, expected);
  EXPECT_GT(expected, 0);
}

// Poses measured in a metrology frame 100 mm and 0.6 deg from the base frame: read as they are the
// nominal misses by far more than the bound; through the frames --fit-frames finds it is as
// plausible as ever.
TEST(Plausibility, WithFittedFramesTheResidualIsThroughThem) {
  std::vector<Measurement> data = simulate(120);
  Pose<double> base_T_metrology;
  base_T_metrology.rotation = rot_z(0.01) * rot_x(-0.004);
  base_T_metrology.translation = Vec3<double>(0.1, -0.05, 0.02);
  for (Measurement& m : data) m.base_T_platform = base_T_metrology.inverse() * m.base_T_platform;
  CalibrationOptions options;
  options.fit_frames = true;
  const CalibrationRun run = run_calibration(support::note_design(2), data, options, std::nullopt);
  ASSERT_TRUE(run.fit.frames);
  const Plausibility& p = run.plausibility;
  EXPECT_GT(p.as_read_rms, 10 * kMm);
  EXPECT_NEAR(p.as_read_rms, nominal_residual_rms(support::note_design(2), data),
              kSameSum * p.as_read_rms);
  EXPECT_LT(p.residual_rms, 5 * kMm) << "the as-built errors, a millimetre or so";
  EXPECT_FALSE(p.residual_implausible);
}

TEST(Plausibility, TheAlternativeThatFitsTenTimesBetterIsNamed) {
  // As built as designed: the nominal residual is the 1 um noise. Read with R^T it is mm.
  const std::vector<Measurement> right = simulate(60, 0, 0);
  std::vector<Measurement> passive = right;
  for (Measurement& m : passive) m.base_T_platform.rotation.transposeInPlace();
  const Design nominal = support::note_design(2);
  const CalibrationRun run = run_calibration(nominal, passive, {}, std::nullopt);
  const Plausibility p =
      assess_plausibility(nominal, run.fit, passive, kDefaultChangeBound, {passive, right});
  ASSERT_EQ(p.alternative_rms.size(), 2u);
  EXPECT_NEAR(p.alternative_rms[0], run.rms_before, kSameSum * run.rms_before);
  EXPECT_LT(p.alternative_rms[1], 2 * kUm);
  ASSERT_TRUE(p.better_alternative);
  EXPECT_EQ(*p.better_alternative, 1);
  // Not ten times better: not named.
  const Plausibility same =
      assess_plausibility(nominal, run.fit, passive, kDefaultChangeBound, {passive});
  EXPECT_FALSE(same.better_alternative);
  EXPECT_THROW(assess_plausibility(nominal, run.fit, passive, kDefaultChangeBound, {{}}),
               std::invalid_argument);
}

}  // namespace
}  // namespace hexapod::plausibility_test
