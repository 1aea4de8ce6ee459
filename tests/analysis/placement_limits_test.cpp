// Verifies analysis/placement_limits: the limits keep only stroke, joint cone and clearance, the
// nominal pose is within the DECam limits, and a pose 50 mm up violates the stroke on every leg
// with the least (most negative) margin on the leg it names.
#include "hexapod/analysis/placement_limits.hpp"

#include <gtest/gtest.h>

#include "hexapod/analysis/note_values.hpp"
#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/units.hpp"
#include "support/requirement_fixtures.hpp"

namespace hexapod::placement_limits_test {
namespace {

using units::kDeg;
using units::kMm;

// +-15 mm of stroke about the nominal lengths, a 3 deg joint cone, a conditioning limit (which
// placement leaves out).
Requirements limits_and_more() {
  Requirements r;
  r.stroke = StrokeRequirement{support::assumed(), true, {}, {}};
  r.stroke->min.fill(-15 * kMm);
  r.stroke->max.fill(15 * kMm);
  r.joint_cone = JointConeRequirement{support::assumed(), 3 * kDeg, JointAxes::kNominalLeg};
  r.conditioning = ConditioningRequirement{support::assumed(), 100, std::nullopt};
  return r;
}

TEST(PlacementLimits, KeepOnlyStrokeJointConeAndClearance) {
  const Geometry<double> g = note::design(2).geometry;
  const MotionLimits limits = placement_limits(g, limits_and_more());
  EXPECT_TRUE(limits.length_min.has_value());
  EXPECT_TRUE(limits.cone_half_angle.has_value());
  EXPECT_FALSE(limits.max_condition.has_value());
  EXPECT_FALSE(limits.load_rating.has_value());
}

TEST(PlacementLimits, TheNominalPoseIsWithinAndAPoseFarUpIsNot) {
  const Geometry<double> g = note::design(2).geometry;
  const MotionLimits limits = placement_limits(g, limits_and_more());
  const PlacementCheck nominal = check_placement(g, limits, ReferencePoint::kMotionPlate,
                                                 g.base_T_platform_nominal, Vec6<double>::Zero());
  EXPECT_TRUE(nominal.pass());
  Vec6<double> up = Vec6<double>::Zero();
  up[2] = 50 * kMm;
  const Pose<double> pose = displaced_pose(g, g.reference(ReferencePoint::kMotionPlate), up);
  const PlacementCheck far = check_placement(g, limits, ReferencePoint::kMotionPlate, pose, up);
  ASSERT_FALSE(far.pass());
  EXPECT_EQ(far.violated.front(), MotionConstraint::kStroke);
  const int k = static_cast<int>(MotionConstraint::kStroke);
  const int leg = far.evaluation.margin_leg[k];
  ASSERT_GE(leg, 0);
  EXPECT_DOUBLE_EQ(*far.evaluation.margin[k],
                   (*limits.length_max)[leg] - far.evaluation.leg_lengths[leg]);
  EXPECT_LT(*far.evaluation.margin[k], 0);
}

}  // namespace
}  // namespace hexapod::placement_limits_test
