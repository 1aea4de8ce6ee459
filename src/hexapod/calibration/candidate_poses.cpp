#include "hexapod/calibration/candidate_poses.hpp"

#include "hexapod/analysis/errors.hpp"
#include "hexapod/core/kinematics.hpp"

namespace hexapod {

CalibrationCandidates calibration_candidates(const Geometry<double>& geometry, ReferencePoint about,
                                             const RangeOfMotionRequirement& box, int samples,
                                             const std::optional<MotionLimits>& limits) {
  int corners = 0, axis_ends = 0;
  const std::vector<Vec6<double>> points = range_points(box, samples, &corners, &axis_ends);
  const MotionEvaluator evaluator(geometry, about, limits.value_or(MotionLimits{}));
  const Vec3<double>& p_platform = geometry.reference(about);
  CalibrationCandidates out;
  out.generated = static_cast<int>(points.size());
  for (const Vec6<double>& d : points) {
    const PoseEvaluation e = evaluator.evaluate(d);
    if (!e.reachable) {
      ++out.unreachable;
      continue;
    }
    if (limits) {
      MotionConstraint binding = MotionConstraint::kStroke;
      if (relative_margin(e, *limits, &binding) < 0) {
        ++out.dropped[static_cast<int>(binding)];
        continue;
      }
    }
    out.displacements.push_back(d);
    out.poses.push_back(displaced_pose(geometry, p_platform, d));
  }
  if (out.poses.empty())
    throw DesignError("no pose of the box is inside the limits: make the box smaller");
  return out;
}

}  // namespace hexapod
