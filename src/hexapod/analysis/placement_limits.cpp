#include "hexapod/analysis/placement_limits.hpp"

namespace hexapod {

MotionLimits placement_limits(const Geometry<double>& geometry, const Requirements& requirements) {
  Requirements kept;
  kept.plane = requirements.plane;
  kept.stroke = requirements.stroke;
  kept.joint_cone = requirements.joint_cone;
  kept.clearance = requirements.clearance;
  return motion_limits(geometry, kept, std::nullopt);
}

PlacementCheck check_placement(const Geometry<double>& geometry, const MotionLimits& limits,
                               ReferencePoint about, const Pose<double>& base_T_platform,
                               const Vec6<double>& displacement) {
  const MotionEvaluator evaluator(geometry, about, limits);
  PlacementCheck check;
  check.limits = limits;
  check.evaluation = evaluator.evaluate_pose(base_T_platform, displacement);
  for (int c = 0; c < kMotionConstraints; ++c) {
    const std::optional<double>& margin = check.evaluation.margin[c];
    if (margin && !(*margin >= 0)) check.violated.push_back(static_cast<MotionConstraint>(c));
  }
  return check;
}

}  // namespace hexapod
