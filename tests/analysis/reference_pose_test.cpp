// Verifies analysis/reference_pose.hpp on configuration 2: fk of ik's leg lengths gives back the
// displacement about each reference point, absolute lengths and changes from nominal agree, the
// small-angle rotation differs from the exact one at second order only, and leg lengths no pose
// has are reported as such.
#include "hexapod/analysis/reference_pose.hpp"

#include <gtest/gtest.h>

#include "hexapod/analysis/note_values.hpp"
#include "hexapod/core/units.hpp"

namespace hexapod::reference_pose_test {
namespace {

using units::kArcsec;
using units::kMm;
using units::kUm;

// Newton converges to its tolerance on ~0.7 m legs: far below a nanometre and a nanoradian.
constexpr double kRoundTrip = 1e-10;  // m and rad

TEST(ReferencePose, FkOfIkGivesTheDisplacementBack) {
  const Design d = note::design(2);
  const Vec3<double> dt(25 * kUm, -1 * kMm, 5 * kUm);
  const Vec3<double> angles(1 * kArcsec, -30 * kArcsec, 200 * kArcsec);
  for (const ReferencePoint about :
       {ReferencePoint::kMotionPlate, ReferencePoint::kCentreOfMass, ReferencePoint::kFocalPlane}) {
    const LegLengthsForDisplacement ik = leg_lengths_for_displacement(d, about, dt, angles, false);
    EXPECT_EQ(ik.translation, dt);
    EXPECT_EQ(ik.angles, angles);
    EXPECT_FALSE(ik.small_angle);
    const DisplacementForLengths fk =
        displacement_for_legs(d, about, ik.lengths, LegInput::kLengths);
    ASSERT_EQ(fk.fk.status, FkStatus::kConverged);
    EXPECT_EQ(fk.lengths, ik.lengths);
    EXPECT_LT((fk.translation - dt).cwiseAbs().maxCoeff(), kRoundTrip);
    EXPECT_LT((fk.angles - angles).cwiseAbs().maxCoeff(), kRoundTrip);
    const DisplacementForLengths changes =
        displacement_for_legs(d, about, ik.lengths - ik.nominal_lengths, LegInput::kChanges);
    ASSERT_EQ(changes.fk.status, FkStatus::kConverged);
    EXPECT_LT((changes.translation - dt).cwiseAbs().maxCoeff(), kRoundTrip);
  }
}

TEST(ReferencePose, TheSmallAngleRotationDiffersAtSecondOrder) {
  const Design d = note::design(2);
  const Vec3<double> angles(100 * kArcsec, 100 * kArcsec, 0);
  const LegLengthsForDisplacement exact = leg_lengths_for_displacement(
      d, ReferencePoint::kFocalPlane, Vec3<double>::Zero(), angles, false);
  const LegLengthsForDisplacement small = leg_lengths_for_displacement(
      d, ReferencePoint::kFocalPlane, Vec3<double>::Zero(), angles, true);
  EXPECT_TRUE(small.small_angle);
  // theta^2 ~ 2.4e-7 of the ~1 m lever arms: well under a micrometre, but not zero.
  const double difference = (exact.lengths - small.lengths).cwiseAbs().maxCoeff();
  EXPECT_LT(difference, 1 * kUm);
  EXPECT_GT(difference, 0);
  EXPECT_EQ(exact.nominal_lengths, small.nominal_lengths);
}

TEST(ReferencePose, LengthsNoPoseHasAreReported) {
  const Design d = note::design(2);
  Vec6<double> changes = Vec6<double>::Zero();
  changes[0] = 900 * kMm;
  EXPECT_NE(
      displacement_for_legs(d, ReferencePoint::kMotionPlate, changes, LegInput::kChanges).fk.status,
      FkStatus::kConverged);
  EXPECT_EQ(displacement_for_legs(d, ReferencePoint::kMotionPlate, -Vec6<double>::Ones(),
                                  LegInput::kLengths)
                .fk.status,
            FkStatus::kInvalidLengths);
}

// The readings are the design's (L - offset) / gain, and fk from them finds the same pose.
TEST(ReferencePose, ReadingsFollowTheDesignsOffsetsAndGains) {
  Design d = note::design(2);
  for (int i = 0; i < kLegs; ++i) {
    d.readings.offset[i] = (600 + 10 * i) * kMm;
    d.readings.gain[i] = 1 + 0.01 * (i - 2);
  }
  const Vec3<double> dt(10 * kUm, 0, -20 * kUm), angles(0, 5 * kArcsec, 0);
  const LegLengthsForDisplacement ik =
      leg_lengths_for_displacement(d, ReferencePoint::kFocalPlane, dt, angles, false);
  for (int i = 0; i < kLegs; ++i) {
    EXPECT_NEAR(ik.readings[i], (ik.lengths[i] - d.readings.offset[i]) / d.readings.gain[i],
                kRoundTrip);
    EXPECT_NEAR(ik.readings[i] * d.readings.gain[i] + d.readings.offset[i], ik.lengths[i],
                kRoundTrip);
  }
  const DisplacementForLengths fk =
      displacement_for_legs(d, ReferencePoint::kFocalPlane, ik.readings, LegInput::kReadings);
  ASSERT_EQ(fk.fk.status, FkStatus::kConverged);
  EXPECT_LT((fk.lengths - ik.lengths).cwiseAbs().maxCoeff(), kRoundTrip);
  EXPECT_LT((fk.translation - dt).cwiseAbs().maxCoeff(), kRoundTrip);
  EXPECT_LT((fk.angles - angles).cwiseAbs().maxCoeff(), kRoundTrip);
  // Readings taken as lengths would be a different pose altogether.
  const DisplacementForLengths as_lengths =
      displacement_for_legs(d, ReferencePoint::kFocalPlane, ik.readings, LegInput::kLengths);
  EXPECT_GT((as_lengths.lengths - ik.lengths).cwiseAbs().maxCoeff(), 100 * kMm);
}

}  // namespace
}  // namespace hexapod::reference_pose_test
