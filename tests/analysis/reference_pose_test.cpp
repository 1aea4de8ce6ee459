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
  const Geometry<double> g = note::design(2).geometry;
  const Vec3<double> dt(25 * kUm, -1 * kMm, 5 * kUm);
  const Vec3<double> angles(1 * kArcsec, -30 * kArcsec, 200 * kArcsec);
  for (const ReferencePoint about :
       {ReferencePoint::kMotionPlate, ReferencePoint::kCentreOfMass, ReferencePoint::kFocalPlane}) {
    const LegLengthsForDisplacement ik = leg_lengths_for_displacement(g, about, dt, angles, false);
    EXPECT_EQ(ik.translation, dt);
    EXPECT_EQ(ik.angles, angles);
    EXPECT_FALSE(ik.small_angle);
    const DisplacementForLengths fk = displacement_for_lengths(g, about, ik.lengths, false);
    ASSERT_EQ(fk.fk.status, FkStatus::kConverged);
    EXPECT_EQ(fk.lengths, ik.lengths);
    EXPECT_LT((fk.translation - dt).cwiseAbs().maxCoeff(), kRoundTrip);
    EXPECT_LT((fk.angles - angles).cwiseAbs().maxCoeff(), kRoundTrip);
    const DisplacementForLengths changes =
        displacement_for_lengths(g, about, ik.lengths - ik.nominal_lengths, true);
    ASSERT_EQ(changes.fk.status, FkStatus::kConverged);
    EXPECT_LT((changes.translation - dt).cwiseAbs().maxCoeff(), kRoundTrip);
  }
}

TEST(ReferencePose, TheSmallAngleRotationDiffersAtSecondOrder) {
  const Geometry<double> g = note::design(2).geometry;
  const Vec3<double> angles(100 * kArcsec, 100 * kArcsec, 0);
  const LegLengthsForDisplacement exact = leg_lengths_for_displacement(
      g, ReferencePoint::kFocalPlane, Vec3<double>::Zero(), angles, false);
  const LegLengthsForDisplacement small = leg_lengths_for_displacement(
      g, ReferencePoint::kFocalPlane, Vec3<double>::Zero(), angles, true);
  EXPECT_TRUE(small.small_angle);
  // theta^2 ~ 2.4e-7 of the ~1 m lever arms: well under a micrometre, but not zero.
  const double difference = (exact.lengths - small.lengths).cwiseAbs().maxCoeff();
  EXPECT_LT(difference, 1 * kUm);
  EXPECT_GT(difference, 0);
  EXPECT_EQ(exact.nominal_lengths, small.nominal_lengths);
}

TEST(ReferencePose, LengthsNoPoseHasAreReported) {
  const Geometry<double> g = note::design(2).geometry;
  Vec6<double> changes = Vec6<double>::Zero();
  changes[0] = 900 * kMm;
  EXPECT_NE(displacement_for_lengths(g, ReferencePoint::kMotionPlate, changes, true).fk.status,
            FkStatus::kConverged);
  EXPECT_EQ(displacement_for_lengths(g, ReferencePoint::kMotionPlate, -Vec6<double>::Ones(), false)
                .fk.status,
            FkStatus::kInvalidLengths);
}

}  // namespace
}  // namespace hexapod::reference_pose_test
