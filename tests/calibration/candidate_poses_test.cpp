// Verifies calibration/candidate_poses.hpp on the note's configuration 2: the candidates are the
// box's points as poses about the reference point, and with limits only the reachable ones
// within stroke and joint cone are kept, every one of them inside the limits.
#include "hexapod/calibration/candidate_poses.hpp"

#include <gtest/gtest.h>

#include "hexapod/analysis/errors.hpp"
#include "hexapod/analysis/note_values.hpp"
#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/ring_geometry.hpp"
#include "hexapod/core/units.hpp"
#include "support/requirement_fixtures.hpp"

namespace hexapod::calibration_poses_test {
namespace {

using units::kDeg;
using units::kMm;

RangeOfMotionRequirement cube(double translation, double rotation) {
  RangeOfMotionRequirement box{support::assumed(), {}};
  for (int k = 0; k < 6; ++k) {
    const double half = k < 3 ? translation : rotation;
    box.axes[k] = AxisRange{-half, half};
  }
  return box;
}

// The DECam requirements' limits (configs/requirements/decam-rfi.yaml): +-15 mm stroke about the
// nominal lengths, a 3 deg joint cone about the nominal legs.
Requirements decam_limits() {
  Requirements r;
  r.stroke = StrokeRequirement{support::assumed(), true, {}, {}};
  r.stroke->min.fill(-15 * kMm);
  r.stroke->max.fill(15 * kMm);
  r.joint_cone = JointConeRequirement{support::assumed(), 3 * kDeg, JointAxes::kNominalLeg};
  return r;
}

TEST(CalibrationPosesTest, WithoutLimitsEveryPointOfTheBoxIsAPoseAboutTheReferencePoint) {
  const Geometry<double> g = ring_geometry(note::configuration(2));
  const CalibrationCandidates c = calibration_candidates(
      g, ReferencePoint::kFocalPlane, cube(2 * kMm, 0.1 * kDeg), 100, std::nullopt);
  EXPECT_EQ(c.generated, 64 + 12 + 100);
  ASSERT_EQ(c.poses.size(), static_cast<std::size_t>(c.generated));
  const Vec3<double> p_platform = g.reference(ReferencePoint::kFocalPlane);
  for (std::size_t k = 0; k < c.poses.size(); ++k) {
    Vec3<double> dt;
    Mat3<double> rot;
    displacement_about(g, p_platform, c.poses[k], &dt, &rot);
    const Vec6<double>& d = c.displacements[k];
    EXPECT_LT((dt - d.head<3>()).norm(), 1e-15);
    EXPECT_LT((rot - tip_tilt_twist(d[3], d[4], d[5])).norm(), 1e-15);
  }
}

TEST(CalibrationPosesTest, LimitsDropThePosesOutsideStrokeAndJointConeAndKeepTheRest) {
  const Geometry<double> g = ring_geometry(note::configuration(2));
  const MotionLimits limits = placement_limits(g, decam_limits());
  EXPECT_FALSE(limits.max_condition.has_value());
  EXPECT_FALSE(limits.load_rating.has_value());
  const CalibrationCandidates c = calibration_candidates(g, ReferencePoint::kMotionPlate,
                                                         cube(20 * kMm, 1 * kDeg), 500, limits);
  const int dropped = c.dropped[static_cast<int>(MotionConstraint::kStroke)] +
                      c.dropped[static_cast<int>(MotionConstraint::kJointAngle)];
  EXPECT_GT(dropped, 0);  // +-20 mm, +-1 deg is more than +-15 mm of stroke allows
  EXPECT_GT(c.poses.size(), 0u);
  EXPECT_EQ(static_cast<int>(c.poses.size()) + dropped + c.unreachable, c.generated);
  const Vec6<double> nominal = leg_lengths(g, g.base_T_platform_nominal);
  for (const Pose<double>& pose : c.poses) {
    const Vec6<double> change = leg_lengths(g, pose) - nominal;
    EXPECT_LE(change.cwiseAbs().maxCoeff(), 15 * kMm);
  }
}

TEST(CalibrationPosesTest, ABoxEntirelyOutsideTheLimitsIsAnError) {
  const Geometry<double> g = ring_geometry(note::configuration(2));
  RangeOfMotionRequirement box{support::assumed(), {}};
  box.axes[2] = AxisRange{40 * kMm, 60 * kMm};  // every pose 40 mm or more up: beyond the stroke
  EXPECT_THROW(calibration_candidates(g, ReferencePoint::kMotionPlate, box, 10,
                                      placement_limits(g, decam_limits())),
               DesignError);
}

}  // namespace
}  // namespace hexapod::calibration_poses_test
