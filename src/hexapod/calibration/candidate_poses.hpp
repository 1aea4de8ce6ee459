// The poses a calibration campaign may use (`hexapod plan-calibration`): the displacements
// of a box about a reference point p (its 2^k corners, the ends of its k axes and a Sobol sample
// inside: range_points of range_of_motion.hpp), each the pose r = R (r0 - p) + p + dt with
// R = Rx Ry Rz (Eq. 3), kept only where the hexapod can go: every leg reachable and, when limits
// are given, inside the stroke, joint-angle and clearance limits (MotionEvaluator margins >= 0).
// SI units.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "hexapod/analysis/placement_limits.hpp"
#include "hexapod/analysis/range_of_motion.hpp"
#include "hexapod/analysis/requirements.hpp"
#include "hexapod/core/geometry.hpp"

namespace hexapod {

struct CalibrationCandidates {
  std::vector<Vec6<double>> displacements;  // m, rad about the reference point, kept poses only
  std::vector<Pose<double>> poses;          // base_T_platform of each kept displacement
  int generated = 0;                        // the box's points before the limits
  // Dropped poses by the limit with the least relative margin there (relative_margin).
  std::array<int, kMotionConstraints> dropped{};
  int unreachable = 0;  // dropped: a singular Jacobian there
};

// `limits`: a requirement set's placement_limits (analysis/placement_limits.hpp), or none.
// Throws DesignError when the box has no axis with a range, or when no pose is left.
CalibrationCandidates calibration_candidates(const Geometry<double>& geometry, ReferencePoint about,
                                             const RangeOfMotionRequirement& box, int samples,
                                             const std::optional<MotionLimits>& limits);

}  // namespace hexapod
