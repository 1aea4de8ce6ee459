// The range of motion (docs/check.md, "The range of motion"): a required box of displacements
// (dx, dy, dz, theta_x, theta_y, theta_z) about a reference point p, each the pose
// r = R (r0 - p) + p + dt with R = Rx Ry Rz (note Eqs. 3, 33), evaluated on its 2^k corners, the
// two ends of each of its k axes and a Sobol sample inside, against a requirement set's limits:
//
// clang-format off
//   stroke        L_min_i <= L_i <= L_max_i                                   (kinematics.hpp)
//   joint angles  every base and platform joint angle <= the cone half-angle  (joint_angles.hpp)
//   clearance     distance(segment i, segment j) - (d_i + d_j) / 2 >= gap     (segment_distance)
//   conditioning  kappa_2(J_p diag(I, I / l)) <= max                          (condition.hpp)
//   load          w max over orientations |F_i / w| <= rating                 (statics.hpp)
// clang-format on
//
// with h_i / S_L = sum_j |(J_p^-1)_ij| (Eq. 11) recorded at every pose. The largest box that
// fits: along the ray t u through each evaluated displacement u, the first t where a limit fails
// (steps of 1/16 up to the cap, then bisection); the box's scale is the least over its rays.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "hexapod/analysis/requirements.hpp"
#include "hexapod/core/geometry.hpp"
#include "hexapod/core/joint_angles.hpp"
#include "hexapod/core/statics.hpp"

namespace hexapod {

// The limits the poses must satisfy, resolved for one design (absolute lengths, N).
struct MotionLimits {
  std::optional<std::array<double, kLegs>> length_min, length_max;  // m
  std::optional<double> cone_half_angle;                            // rad
  JointAxisSet<double> axes;
  std::optional<std::array<double, kLegs>> leg_diameter;  // m
  double min_gap = 0;                                     // m
  std::optional<double> max_condition;
  double length_scale = 1;            // m, for the condition number
  std::optional<double> load_rating;  // N
  double weight = 0;                  // N; 0 when the payload mass is not given
  OrientationRange orientations;
};

// Resolves a requirement set against a design. Throws DesignError when a requirement needs data the
// design does not give (the load rating without payload.mass).
MotionLimits motion_limits(const Geometry<double>& geometry, const Requirements& requirements,
                           std::optional<double> payload_mass);

enum class MotionConstraint { kStroke, kJointAngle, kClearance, kConditioning, kLoad };
inline constexpr int kMotionConstraints = 5;

// "leg stroke", "joint angle", "leg clearance", "Jacobian condition", "actuator load".
const char* motion_constraint_name(MotionConstraint c);

// Everything about one displacement; margins are > 0 inside the limits (in the limit's unit).
struct PoseEvaluation {
  Vec6<double> displacement;                              // m, rad about p
  Vec6<double> leg_lengths;                               // m
  Vec6<double> base_joint_angles, platform_joint_angles;  // rad
  double min_gap;  // m, least surface gap between two legs (centre distance without diameters)
  std::array<int, 2> gap_legs;  // 0-based, the closest pair
  double condition;             // kappa_2, or an upper bound of it (see MotionEvaluator::evaluate)
  bool condition_exact;
  double max_force_per_weight;  // over the orientation range, worst leg
  int force_leg;
  Vec6<double> h_per_S_L;                                        // at p
  std::array<std::optional<double>, kMotionConstraints> margin;  // only for the limits given
  std::array<int, kMotionConstraints> margin_leg;  // the leg each margin is about, or -1
  bool reachable;  // false when the Jacobian is singular at this pose (every margin negative)
};

// The least margin over the constraints given, relative to each limit's size (dimensionless);
// +infinity when no limit is given.
double relative_margin(const PoseEvaluation& e, const MotionLimits& limits,
                       MotionConstraint* binding);

class MotionEvaluator {
 public:
  MotionEvaluator(const Geometry<double>& geometry, ReferencePoint plane, MotionLimits limits);
  // `condition` is exact when it exceeds condition_of_interest; below that it may be an upper
  // bound (condition_exact false), which is all a check against a larger limit needs.
  PoseEvaluation evaluate(const Vec6<double>& displacement, double condition_of_interest = 0) const;
  // The same at a pose given directly (ik's small-angle rotation, fk's solution); `displacement`
  // is recorded as given.
  PoseEvaluation evaluate_pose(const Pose<double>& base_T_platform,
                               const Vec6<double>& displacement,
                               double condition_of_interest = 0) const;
  const MotionLimits& limits() const { return limits_; }

 private:
  Geometry<double> geometry_;
  Vec3<double> p_platform_, cm_platform_;
  MotionLimits limits_;
  ZenithCap cap_;
  bool full_rotation_;
  Mat6<double> basis_;  // the nominal eigenvectors of J_h^T J_h (core/condition.hpp)
};

struct MotionExtreme {
  double value;
  Vec6<double> displacement;
  int index;  // the leg (0-based) or the first leg of the pair; -1 when not about a leg
};

struct ScaleResult {
  double scale;              // the largest s for which s * box fits, <= cap
  bool capped;               // nothing binds up to the cap
  MotionConstraint binding;  // what limits it (when !capped)
  // Where: the first violating pose, within scale_tolerance beyond.
  Vec6<double> displacement = Vec6<double>::Zero();
  int leg;                        // the leg or first leg of the pair involved, 0-based
  bool fails_at_nominal = false;  // the nominal pose itself violates `binding` (scale 0)
};

struct RangeOptions {
  int samples = 1000;    // Sobol points inside the box
  double scale_cap = 4;  // the largest scale searched
  int scan_steps_per_unit = 16;
  double scale_tolerance = 1e-4;
  bool largest_scales = true;  // false: only the extremes over the poses, no scale search
};

struct RangeOfMotionAnalysis {
  RangeOfMotionRequirement box;
  ReferencePoint plane;
  int corners = 0, axis_ends = 0, samples = 0;
  std::array<MotionExtreme, kLegs> length_min, length_max;                // per leg
  std::array<MotionExtreme, kLegs> length_change_min, length_change_max;  // from nominal
  MotionExtreme joint_angle;             // the largest, over both joints of every leg
  bool joint_angle_on_platform = false;  // the largest is at a platform joint
  MotionExtreme gap;                     // the least surface gap
  int gap_other_leg = -1;
  MotionExtreme condition;                                     // the largest
  MotionExtreme force_per_weight;                              // the largest over orientations
  std::array<MotionExtreme, 6> h_per_S_L;                      // the largest per axis
  std::array<MotionExtreme, kMotionConstraints> worst_margin;  // the least, per constraint given
  bool all_reachable = true;
  std::array<std::optional<ScaleResult>, 6> axis_scale;  // each axis with a range, alone
  ScaleResult box_scale;                                 // all axes together
  Vec6<double> nominal_lengths;                          // m
  std::vector<PoseEvaluation> poses;                     // every pose evaluated, in order
};

// The displacements evaluated: corners first, then axis ends, then the Sobol sample.
std::vector<Vec6<double>> range_points(const RangeOfMotionRequirement& box, int samples,
                                       int* corners, int* axis_ends);

// Throws DesignError when the box has no axis or the nominal pose is singular.
RangeOfMotionAnalysis analyze_range_of_motion(const MotionEvaluator& evaluator,
                                              const RangeOfMotionRequirement& box,
                                              ReferencePoint plane,
                                              const RangeOptions& options = {});

// The largest scale of the box spanned by the rays through `points` (see above).
ScaleResult largest_scale(const MotionEvaluator& evaluator, const std::vector<Vec6<double>>& points,
                          const RangeOptions& options);

}  // namespace hexapod
