// Where the hexapod may be placed, from a requirement set: its stroke, joint cone and clearance,
// the limits of range_of_motion.hpp without the conditioning and load limits (those are about
// operation under load, not about where the hexapod may be moved: calibration metrology, ik, fk).
// One pose is checked with the evaluator `check` uses (MotionEvaluator): a limit is violated when
// its margin is negative (stroke L_min_i <= L_i <= L_max_i, every joint angle <= the cone
// half-angle, every leg pair's surface gap >= the minimum gap). SI units.
#pragma once

#include <vector>

#include "hexapod/analysis/range_of_motion.hpp"
#include "hexapod/analysis/requirements.hpp"
#include "hexapod/core/geometry.hpp"

namespace hexapod {

// Throws DesignError as motion_limits.
MotionLimits placement_limits(const Geometry<double>& geometry, const Requirements& requirements);

struct PlacementCheck {
  MotionLimits limits;
  PoseEvaluation evaluation;               // the pose with its margins (only the limits given)
  std::vector<MotionConstraint> violated;  // in MotionConstraint order
  bool pass() const { return violated.empty(); }
};

// The pose `base_T_platform` (recorded with `displacement` about `about`) against `limits`.
PlacementCheck check_placement(const Geometry<double>& geometry, const MotionLimits& limits,
                               ReferencePoint about, const Pose<double>& base_T_platform,
                               const Vec6<double>& displacement);

}  // namespace hexapod
