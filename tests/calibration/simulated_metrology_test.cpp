// The synthetic as-built hexapod (src/hexapod/calibration/simulated_metrology.hpp): a seed gives
// the same data every time; without noise the readings satisfy the model exactly; the drawn errors
// have the requested sizes; every pose lies in the requested box; given poses are measured as
// given.
#include "hexapod/calibration/simulated_metrology.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "hexapod/analysis/note_values.hpp"
#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/ring_geometry.hpp"
#include "hexapod/core/rotation.hpp"
#include "hexapod/core/units.hpp"
#include "support/note_designs.hpp"

namespace hexapod::simulated_metrology_test {
namespace {

using units::kDeg;

// Lengths of ~0.8 m recomputed in another order: a few ulps.
constexpr double kModelExact = 1e-14;  // m

TEST(SimulatedMetrology, SameSeedSameDataOtherSeedOther) {
  SimulationOptions o;
  o.poses = 20;
  const SimulatedMetrology a = simulate_metrology(support::note_design(2), o);
  const SimulatedMetrology b = simulate_metrology(support::note_design(2), o);
  o.seed = 2;
  const SimulatedMetrology c = simulate_metrology(support::note_design(2), o);
  for (int n = 0; n < o.poses; ++n) {
    EXPECT_EQ(a.measurements[n].readings, b.measurements[n].readings);
    EXPECT_NE(a.measurements[n].readings, c.measurements[n].readings);
  }
  EXPECT_EQ(a.truth.a_base[3], b.truth.a_base[3]);
}

TEST(SimulatedMetrology, WithoutNoiseTheReadingsSatisfyTheModel) {
  SimulationOptions o;
  o.poses = 50;
  o.reading_noise = 0;
  o.gain_error = 1e-4;
  const SimulatedMetrology s = simulate_metrology(support::note_design(2), o);
  for (const Measurement& m : s.measurements) {
    const Vec6<double> lengths = leg_lengths(s.truth, m.base_T_platform);
    for (int i = 0; i < kLegs; ++i)
      EXPECT_NEAR(s.truth_readings.offset[i] + s.truth_readings.gain[i] * m.readings[i], lengths[i],
                  kModelExact);
  }
  // Without any error the readings are the nominal lengths.
  SimulationOptions none = o;
  none.joint_error = none.offset_error = none.gain_error = 0;
  const Design d = support::note_design(2);
  const SimulatedMetrology exact = simulate_metrology(d, none);
  for (const Measurement& m : exact.measurements)
    for (int i = 0; i < kLegs; ++i)
      EXPECT_EQ(m.readings[i], leg_lengths(d.geometry, m.base_T_platform)[i]);
}

TEST(SimulatedMetrology, ErrorsHaveTheirSizesAndPosesStayInTheBox) {
  // 200 seeds x 36 joint coordinates: the sample standard deviation of 7200 normal draws is
  // within 3 % of sigma with probability > 0.99 (its relative error is ~ 1 / sqrt(2 n) = 0.8 %).
  SimulationOptions o;
  o.poses = 5;
  o.joint_error = 0.3e-3;
  o.reading_noise = 2e-6;
  const Design d = support::note_design(2);
  double joint_sum2 = 0, noise_sum2 = 0;
  int joints = 0, readings = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    o.seed = seed;
    const SimulatedMetrology s = simulate_metrology(d, o);
    for (int i = 0; i < kLegs; ++i) {
      joint_sum2 += (s.truth.a_base[i] - d.geometry.a_base[i]).squaredNorm() +
                    (s.truth.b_platform[i] - d.geometry.b_platform[i]).squaredNorm();
      joints += 6;
    }
    for (const Measurement& m : s.measurements) {
      const Vec6<double> lengths = leg_lengths(s.truth, m.base_T_platform);
      for (int i = 0; i < kLegs; ++i) {
        const double model = (lengths[i] - s.truth_readings.offset[i]) / s.truth_readings.gain[i];
        noise_sum2 += std::pow(m.readings[i] - model, 2);
        ++readings;
      }
      Vec3<double> dt;
      Mat3<double> rot;
      displacement_about(d.geometry, d.geometry.reference(o.about), m.base_T_platform, &dt, &rot);
      EXPECT_LE(dt.cwiseAbs().maxCoeff(), o.translation_range);
      EXPECT_LE(tip_tilt_twist_angles(rot).cwiseAbs().maxCoeff(), o.rotation_range * (1 + 1e-12));
    }
  }
  EXPECT_NEAR(std::sqrt(joint_sum2 / joints), o.joint_error, 0.03 * o.joint_error);
  EXPECT_NEAR(std::sqrt(noise_sum2 / readings), o.reading_noise, 0.05 * o.reading_noise);
}

// Readings in motor revolutions: the truth keeps the design's unit, the readings are in rev
// (the model holds with the gain in m/rev) and the noise, a leg length, is noise / gain in rev.
TEST(SimulatedMetrology, ReadingsInTheDesignsUnitWithTheNoiseAsALegLength) {
  Design d = support::note_design(2);
  d.readings.unit = ReadingUnit::kRevolution;
  d.readings.offset.fill(0.6);
  d.readings.gain.fill(75.69e-3);
  SimulationOptions o;
  o.poses = 400;
  o.joint_error = o.offset_error = 0;  // the readings near the nominal's, to tell rev from m
  o.gain_error = 1e-3;
  o.reading_noise = 2e-6;
  const SimulatedMetrology s = simulate_metrology(d, o);
  EXPECT_EQ(s.truth_readings.unit, ReadingUnit::kRevolution);
  double length_sum2 = 0;
  for (const Measurement& m : s.measurements) {
    const Vec6<double> lengths = leg_lengths(s.truth, m.base_T_platform);
    for (int i = 0; i < kLegs; ++i) {
      EXPECT_NEAR(m.readings[i], (lengths[i] - 0.6) / 75.69e-3, 0.01) << "rev, not m";
      length_sum2 += std::pow(
          s.truth_readings.offset[i] + s.truth_readings.gain[i] * m.readings[i] - lengths[i], 2);
    }
  }
  // 2400 draws: the sample deviation is within 5 % of sigma (its relative error is ~1.4 %).
  EXPECT_NEAR(std::sqrt(length_sum2 / (6 * o.poses)), o.reading_noise, 0.05 * o.reading_noise);
}

TEST(SimulatedMetrology, GivenPosesAreMeasuredAsTheyAreWithTheSameHexapod) {
  SimulationOptions o;
  o.poses = 5;
  o.reading_noise = 0;
  const SimulatedMetrology drawn = simulate_metrology(support::note_design(2), o);
  o.at = {drawn.true_poses[3], drawn.true_poses[1]};
  const SimulatedMetrology given = simulate_metrology(support::note_design(2), o);
  ASSERT_EQ(given.measurements.size(), 2u);
  EXPECT_EQ(given.truth.a_base[2], drawn.truth.a_base[2]);  // the as-built errors: same seed
  EXPECT_EQ(given.true_poses[0].translation, drawn.true_poses[3].translation);
  EXPECT_EQ(given.true_poses[1].rotation, drawn.true_poses[1].rotation);
  for (int i = 0; i < kLegs; ++i)
    EXPECT_NEAR(given.measurements[0].readings[i], drawn.measurements[3].readings[i], kModelExact);
}

TEST(SimulatedMetrology, PosesAreWrittenInTheMetrologyFrameOfTheMeasuredFrame) {
  SimulationOptions o;
  o.poses = 8;
  const SimulatedMetrology plain = simulate_metrology(support::note_design(2), o);
  o.base_T_metrology = {tip_tilt_twist(0.2 * kDeg, -0.1 * kDeg, 0.5 * kDeg),
                        Vec3<double>(12e-3, -5e-3, 30e-3)};
  o.platform_T_measured = {tip_tilt_twist(0.0, 0.3 * kDeg, -1.0 * kDeg),
                           Vec3<double>(1e-3, 2e-3, 100e-3)};
  const SimulatedMetrology framed = simulate_metrology(support::note_design(2), o);
  for (int k = 0; k < o.poses; ++k) {
    const Pose<double> expected =
        o.base_T_metrology.inverse() * plain.true_poses[k] * o.platform_T_measured;
    const Pose<double>& m = framed.measurements[k].base_T_platform;
    EXPECT_LT((m.translation - expected.translation).norm(), kModelExact) << k;
    EXPECT_LT((m.rotation - expected.rotation).norm(), kModelExact) << k;
    EXPECT_EQ(framed.measurements[k].readings, plain.measurements[k].readings) << k;
  }
}

TEST(SimulatedMetrology, TargetsAreSightedFromTheTracker) {
  SimulationOptions o;
  o.poses = 6;
  o.targets = 4;
  o.base_targets = 3;
  o.target_noise = 0;
  o.base_T_tracker = {tip_tilt_twist(0.01, -0.02, 0.5), Vec3<double>(2.0, -0.5, 0.3)};
  const Design d = support::note_design(2);
  const SimulatedMetrology s = simulate_metrology(d, o);
  EXPECT_TRUE(s.measurements.empty());
  ASSERT_EQ(s.target_measurements.size(), 6u);
  ASSERT_EQ(s.survey.platform.size(), 4u);
  ASSERT_EQ(s.survey.base.size(), 3u);
  SimulationOptions pose_form = o;
  pose_form.targets = pose_form.base_targets = 0;
  const SimulatedMetrology p = simulate_metrology(d, pose_form);
  const Pose<double> tracker_T_base = o.base_T_tracker.inverse();
  for (int k = 0; k < o.poses; ++k) {
    const TargetMeasurement& m = s.target_measurements[k];
    EXPECT_EQ(m.readings, p.measurements[k].readings) << "the same readings as the pose form";
    for (int j = 0; j < 4; ++j)
      EXPECT_LT((*m.platform_tracker[j] - tracker_T_base * (s.true_poses[k] * s.survey.platform[j]))
                    .norm(),
                kModelExact);
    for (int c = 0; c < 3; ++c)
      EXPECT_LT((*m.base_tracker[c] - tracker_T_base * s.survey.base[c]).norm(), kModelExact);
  }
  // The default layouts: on the motion plate's circle through the joints, and on the base plane
  // outside the base joints.
  const Vec3<double> plate = d.geometry.reference(ReferencePoint::kMotionPlate);
  double joint_radius = 0, base_radius = 0;
  for (int i = 0; i < kLegs; ++i) {
    joint_radius += (d.geometry.b_platform[i] - plate).head<2>().norm() / kLegs;
    base_radius += d.geometry.a_base[i].head<2>().norm() / kLegs;
  }
  for (int j = 0; j < 4; ++j) {
    const Vec3<double> t = s.survey.platform[j] - plate;
    EXPECT_NEAR(t.head<2>().norm(), joint_radius, 1e-12);
    EXPECT_NEAR(t.z(), 0, 1e-15);
    EXPECT_NEAR(std::atan2(t.y(), t.x()), j * 90 * kDeg - (j == 3 ? 360 * kDeg : 0), 1e-12);
  }
  for (const Vec3<double>& c : s.survey.base) {
    EXPECT_NEAR(c.head<2>().norm(), 1.1 * base_radius, 1e-12);
    EXPECT_EQ(c.z(), 0);
  }
  // The noise has its size, over 200 poses x 4 targets x 3 coordinates.
  o.target_noise = 10e-6;
  o.poses = 200;
  const SimulatedMetrology noisy = simulate_metrology(d, o);
  double sum2 = 0;
  int n = 0;
  for (std::size_t k = 0; k < noisy.target_measurements.size(); ++k)
    for (int j = 0; j < 4; ++j) {
      sum2 += (*noisy.target_measurements[k].platform_tracker[j] -
               tracker_T_base * (noisy.true_poses[k] * noisy.survey.platform[j]))
                  .squaredNorm();
      n += 3;
    }
  // 2400 draws: the sample sigma within 5 % (its relative error is ~1.4 %).
  EXPECT_NEAR(std::sqrt(sum2 / n), 10e-6, 0.05 * 10e-6);
}

}  // namespace
}  // namespace hexapod::simulated_metrology_test
