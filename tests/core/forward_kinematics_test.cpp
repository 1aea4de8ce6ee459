// Verifies core/forward_kinematics.hpp: FK(IK(pose)) = pose over random poses of both note
// designs, convergence from the nominal seed for large poses, a failure status (never a pose) for
// lengths that no pose can have, kInvalidLengths for non-positive or non-finite lengths, the
// mirror-image assembly mode, a singular seed, and the status messages.
#include "hexapod/core/forward_kinematics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <string>

#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/ring_geometry.hpp"
#include "hexapod/core/rotation.hpp"
#include "hexapod/core/units.hpp"
#include "support/note_designs.hpp"
#include "support/pose_checks.hpp"
#include "support/random_poses.hpp"
#include "support/test_report.hpp"

namespace hexapod::forward_kinematics_test {
namespace {

using support::note_geometry;

using units::kDeg;
using units::kMm;

// 1e-9 mm in translation. FK stops once every residual is below 1e-13 of the longest leg (7e-14
// to 1e-13 m) and the inverse Jacobian amplifies that by at most a few: 1e-12 m. (Newton's last
// step usually lands far below the threshold; the measured worst is reported.)
constexpr double kTranslationTolerance = 1e-12;
// The same residual through the rotation rows of J^-1 (~2 rad/m): 1e-12 rad.
constexpr double kRotationTolerance = 1e-12;
constexpr int kSmallPoseCount = 1000;  // per configuration
constexpr int kLargePoseCount = 200;   // per configuration

// A lower bound on the largest leg-length residual of every pose. The platform and base are rigid,
// so for legs i, j with platform-joint distance d and base-joint distance D the triangle
// inequality gives |L_i - L_j| <= d + D and L_i + L_j >= |D - d|. If target lengths violate one
// by v, every pose misses two of the targets by v in total, so its largest residual is >= v / 2.
// A positive result proves the lengths unreachable.
double unreachability_bound(const Geometry<double>& g, const Vec6<double>& lengths) {
  double violation = 0;
  for (int i = 0; i < kLegs; ++i) {
    for (int j = i + 1; j < kLegs; ++j) {
      const double d = (g.b_platform[i] - g.b_platform[j]).norm();
      const double big_d = (g.a_base[i] - g.a_base[j]).norm();
      violation = std::max(violation, std::abs(lengths[i] - lengths[j]) - (d + big_d));
      violation = std::max(violation, std::abs(big_d - d) - (lengths[i] + lengths[j]));
    }
  }
  return violation / 2;
}

// The pose whose platform joints are the mirror images of the nominal ones in the plane of the
// base joints. Both joint sets are planar and parallel to that plane, so the mirror image is a
// proper rigid motion (a translation along z, the platform below the base) with the same lengths.
Pose<double> mirror_pose(const Geometry<double>& g) {
  const double base_plane = g.a_base[0].z();
  const double joints_z = g.r0_base(0).z();
  Pose<double> mirror = g.base_T_platform_nominal;
  mirror.translation.z() += 2 * (base_plane - joints_z);
  return mirror;
}

void expect_failure_not_pose(const FkResult<double>& result) {
  EXPECT_NE(result.status, FkStatus::kConverged);
  EXPECT_TRUE(result.status == FkStatus::kNoProgress ||
              result.status == FkStatus::kIterationLimit || result.status == FkStatus::kSingular)
      << fk_status_message(result.status);
}

TEST(ForwardKinematicsTest, RecoversSmallPosesToPicometres) {
  std::mt19937 rng(2024);
  double worst_translation = 0, worst_rotation = 0;
  for (const int which : {1, 2}) {
    const Geometry<double> g = note_geometry(which);
    for (int k = 0; k < kSmallPoseCount; ++k) {
      const Pose<double> pose = support::random_pose_about(
          g, g.reference(ReferencePoint::kMotionPlate), 5 * kMm, 0.5 * kDeg, rng);
      const FkResult<double> result =
          forward_kinematics(g, leg_lengths(g, pose), g.base_T_platform_nominal);
      ASSERT_EQ(result.status, FkStatus::kConverged) << fk_status_message(result.status);
      worst_translation =
          std::max(worst_translation, support::translation_error(result.pose, pose));
      worst_rotation = std::max(worst_rotation, support::rotation_error(result.pose, pose));
    }
  }
  support::report_measurement("worst_fk_translation_error", worst_translation, "m");
  support::report_measurement("worst_fk_rotation_error", worst_rotation, "rad");
  EXPECT_LT(worst_translation, kTranslationTolerance);
  EXPECT_LT(worst_rotation, kRotationTolerance);
}

TEST(ForwardKinematicsTest, ConvergesFromTheNominalSeedForLargePoses) {
  std::mt19937 rng(50);
  for (const int which : {1, 2}) {
    const Geometry<double> g = note_geometry(which);
    for (int k = 0; k < kLargePoseCount; ++k) {
      const Pose<double> pose = support::random_pose_about(
          g, g.reference(ReferencePoint::kMotionPlate), 50 * kMm, 5 * kDeg, rng);
      const FkResult<double> result =
          forward_kinematics(g, leg_lengths(g, pose), g.base_T_platform_nominal);
      ASSERT_EQ(result.status, FkStatus::kConverged) << fk_status_message(result.status);
      EXPECT_LT(support::translation_error(result.pose, pose), kTranslationTolerance);
      EXPECT_LT(support::rotation_error(result.pose, pose), kRotationTolerance);
    }
  }
}

TEST(ForwardKinematicsTest, DoubledLengthsAreReachableAndFound) {
  // Doubling every length is not an impossible input for these designs: by symmetry the platform
  // simply rises along z. FK must find that pose, not report a failure.
  for (const int which : {1, 2}) {
    const Geometry<double> g = note_geometry(which);
    const Vec6<double> target = 2 * leg_lengths(g, g.base_T_platform_nominal);
    const FkResult<double> result = forward_kinematics(g, target, g.base_T_platform_nominal);
    ASSERT_EQ(result.status, FkStatus::kConverged) << fk_status_message(result.status);
    EXPECT_LT((leg_lengths(g, result.pose) - target).cwiseAbs().maxCoeff(), kTranslationTolerance);
    EXPECT_GT(result.pose.translation.z(), g.base_T_platform_nominal.translation.z());
  }
}

TEST(ForwardKinematicsTest, HalvedLengthsFailWithoutAPose) {
  for (const int which : {1, 2}) {
    SCOPED_TRACE(which);
    const Geometry<double> g = note_geometry(which);
    const Vec6<double> target = 0.5 * leg_lengths(g, g.base_T_platform_nominal);
    const double bound = unreachability_bound(g, target);
    ASSERT_GT(bound, 0.0) << "precondition: these lengths must be provably unreachable";
    const FkResult<double> result = forward_kinematics(g, target, g.base_T_platform_nominal);
    expect_failure_not_pose(result);
    EXPECT_GE(result.max_residual, bound);
  }
}

TEST(ForwardKinematicsTest, OneLegMuchLongerFailsWithoutAPose) {
  // One leg 1 m longer is still reachable for configuration 1 (its legs can splay that far), so
  // the extra length is 1.5 m, which the triangle inequality rules out for both designs.
  for (const int which : {1, 2}) {
    SCOPED_TRACE(which);
    const Geometry<double> g = note_geometry(which);
    for (int leg = 0; leg < kLegs; ++leg) {
      Vec6<double> target = leg_lengths(g, g.base_T_platform_nominal);
      target[leg] += 1.5;
      const double bound = unreachability_bound(g, target);
      ASSERT_GT(bound, 0.0) << "precondition: these lengths must be provably unreachable";
      const FkResult<double> result = forward_kinematics(g, target, g.base_T_platform_nominal);
      expect_failure_not_pose(result);
      EXPECT_GE(result.max_residual, bound);
    }
  }
}

TEST(ForwardKinematicsTest, NonPositiveOrNonFiniteLengthsAreInvalid) {
  const Geometry<double> g = note_geometry(2);
  const Vec6<double> nominal = leg_lengths(g, g.base_T_platform_nominal);
  for (const double bad : {0.0, -0.5, std::numeric_limits<double>::quiet_NaN(),
                           std::numeric_limits<double>::infinity()}) {
    for (int leg = 0; leg < kLegs; ++leg) {
      Vec6<double> target = nominal;
      target[leg] = bad;
      EXPECT_EQ(forward_kinematics(g, target, g.base_T_platform_nominal).status,
                FkStatus::kInvalidLengths)
          << bad << " in leg " << leg;
    }
  }
}

TEST(ForwardKinematicsTest, MirrorAssemblyModeIsReportedNotReturned) {
  for (const int which : {1, 2}) {
    SCOPED_TRACE(which);
    const Geometry<double> g = note_geometry(which);
    const Vec6<double> nominal = leg_lengths(g, g.base_T_platform_nominal);
    const Pose<double> mirror = mirror_pose(g);
    // Precondition: the mirror pose is below the base and has exactly the nominal lengths.
    ASSERT_LT(mirror.translation.z(), 0.0);
    ASSERT_LT((leg_lengths(g, mirror) - nominal).cwiseAbs().maxCoeff(), kTranslationTolerance);

    // Seeds: the exact mirror, a perturbed mirror (so Newton has to iterate to it) and the
    // nominal platform reflected through the fixed plate z = 0.
    Pose<double> perturbed = mirror;
    perturbed.translation += Vec3<double>(10 * kMm, -20 * kMm, 15 * kMm);
    perturbed.rotation = tip_tilt_twist(1 * kDeg, -0.5 * kDeg, 2 * kDeg);
    Pose<double> reflected_in_plate = g.base_T_platform_nominal;
    reflected_in_plate.translation.z() = -reflected_in_plate.translation.z();
    for (const Pose<double>& seed : {mirror, perturbed, reflected_in_plate}) {
      const FkResult<double> result = forward_kinematics(g, nominal, seed);
      EXPECT_EQ(result.status, FkStatus::kOtherAssemblyMode) << fk_status_message(result.status);
    }
  }
}

TEST(ForwardKinematicsTest, SingularSeedIsReported) {
  // With the platform joints in the plane of the base joints every leg is horizontal: the z column
  // of the Jacobian vanishes.
  for (const int which : {1, 2}) {
    const Geometry<double> g = note_geometry(which);
    Pose<double> seed = g.base_T_platform_nominal;
    seed.translation.z() += g.a_base[0].z() - g.r0_base(0).z();
    const FkResult<double> result =
        forward_kinematics(g, leg_lengths(g, g.base_T_platform_nominal), seed);
    EXPECT_EQ(result.status, FkStatus::kSingular) << which;
  }
}

TEST(ForwardKinematicsTest, EveryStatusHasADistinctMessage) {
  std::set<std::string> messages;
  for (const FkStatus status :
       {FkStatus::kConverged, FkStatus::kInvalidLengths, FkStatus::kSingular, FkStatus::kNoProgress,
        FkStatus::kIterationLimit, FkStatus::kOtherAssemblyMode}) {
    const std::string message = fk_status_message(status);
    EXPECT_FALSE(message.empty());
    EXPECT_NE(message, "unknown");
    messages.insert(message);
  }
  EXPECT_EQ(messages.size(), 6u);
}

}  // namespace
}  // namespace hexapod::forward_kinematics_test
