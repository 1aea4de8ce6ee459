#include "hexapod/analysis/range_of_motion.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "hexapod/analysis/errors.hpp"
#include "hexapod/analysis/geometry_checks.hpp"
#include "hexapod/core/condition.hpp"
#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/pose_kinematics.hpp"
#include "hexapod/core/rotation.hpp"
#include "hexapod/core/segment_distance.hpp"
#include "hexapod/core/sobol.hpp"
#include "hexapod/core/statics.hpp"
#include "hexapod/core/units.hpp"

namespace hexapod {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

int index_of(MotionConstraint c) { return static_cast<int>(c); }

}  // namespace

const char* motion_constraint_name(MotionConstraint c) {
  switch (c) {
    case MotionConstraint::kStroke:
      return "leg stroke";
    case MotionConstraint::kJointAngle:
      return "joint angle";
    case MotionConstraint::kClearance:
      return "leg clearance";
    case MotionConstraint::kConditioning:
      return "Jacobian condition";
    case MotionConstraint::kLoad:
      return "actuator load";
  }
  return "";
}

MotionLimits motion_limits(const Geometry<double>& geometry, const Requirements& requirements,
                           std::optional<double> payload_mass) {
  MotionLimits limits;
  const Vec6<double> nominal = leg_lengths(geometry, geometry.base_T_platform_nominal);
  if (const auto& stroke = requirements.stroke) {
    std::array<double, kLegs> lo, hi;
    for (int i = 0; i < kLegs; ++i) {
      const double base = stroke->relative_to_nominal ? nominal[i] : 0.0;
      lo[i] = base + stroke->min[i];
      hi[i] = base + stroke->max[i];
    }
    limits.length_min = lo;
    limits.length_max = hi;
  }
  const JointAxes convention =
      requirements.joint_cone ? requirements.joint_cone->axes : JointAxes::kNominalLeg;
  limits.axes = joint_axes(geometry, convention);
  if (requirements.joint_cone) limits.cone_half_angle = requirements.joint_cone->half_angle;
  if (const auto& clearance = requirements.clearance) {
    limits.leg_diameter = clearance->leg_diameter;
    limits.min_gap = clearance->min_gap;
  }
  const Vec3<double>& p = geometry.reference(requirements.plane);
  limits.length_scale = mean_joint_distance(geometry, p);
  if (const auto& conditioning = requirements.conditioning) {
    limits.max_condition = conditioning->max_condition;
    if (conditioning->length_scale) limits.length_scale = *conditioning->length_scale;
  }
  if (payload_mass) limits.weight = *payload_mass * units::kStandardGravity;
  if (requirements.actuator && requirements.actuator->load_rating) {
    if (!payload_mass)
      throw DesignError(
          "the actuator load rating needs the payload mass (payload.mass in the design)");
    limits.load_rating = requirements.actuator->load_rating;
  }
  limits.orientations = requirements.orientations.range;
  return limits;
}

double relative_margin(const PoseEvaluation& e, const MotionLimits& limits,
                       MotionConstraint* binding) {
  double least = kInfinity;
  MotionConstraint which = MotionConstraint::kConditioning;
  const auto consider = [&](MotionConstraint c, double size) {
    const std::optional<double>& m = e.margin[index_of(c)];
    if (!m) return;
    const double relative = *m / size;
    if (relative < least) {
      least = relative;
      which = c;
    }
  };
  if (limits.length_min) {
    double half_stroke = 0;
    for (int i = 0; i < kLegs; ++i)
      half_stroke += ((*limits.length_max)[i] - (*limits.length_min)[i]) / (2 * kLegs);
    consider(MotionConstraint::kStroke, half_stroke);
  }
  if (limits.cone_half_angle) consider(MotionConstraint::kJointAngle, *limits.cone_half_angle);
  if (limits.leg_diameter) {
    double mean_diameter = 0;
    for (const double d : *limits.leg_diameter) mean_diameter += d / kLegs;
    consider(MotionConstraint::kClearance, std::max(limits.min_gap, mean_diameter));
  }
  if (limits.max_condition) consider(MotionConstraint::kConditioning, *limits.max_condition);
  if (limits.load_rating) consider(MotionConstraint::kLoad, *limits.load_rating);
  if (!e.reachable) {
    least = -1;
    which = MotionConstraint::kConditioning;
  }
  if (binding) *binding = which;
  return least;
}

MotionEvaluator::MotionEvaluator(const Geometry<double>& geometry, ReferencePoint plane,
                                 MotionLimits limits)
    : geometry_(geometry),
      p_platform_(geometry.reference(plane)),
      cm_platform_(geometry.reference(ReferencePoint::kCentreOfMass)),
      limits_(std::move(limits)),
      cap_(limits_.orientations),
      full_rotation_(limits_.orientations.full_rotation()) {
  // Every pose's condition number starts from the nominal pose's eigenvectors (core/condition).
  Mat6<double> j_h = length_jacobian(geometry_, geometry_.base_T_platform_nominal, p_platform_);
  j_h.rightCols<3>() /= limits_.length_scale;
  basis_ = gram_eigenvectors(j_h);
}

PoseEvaluation MotionEvaluator::evaluate(const Vec6<double>& displacement,
                                         double condition_of_interest) const {
  return evaluate_pose(displaced_pose(geometry_, p_platform_, displacement), displacement,
                       condition_of_interest);
}

PoseEvaluation MotionEvaluator::evaluate_pose(const Pose<double>& base_T_platform,
                                              const Vec6<double>& displacement,
                                              double condition_of_interest) const {
  const Geometry<double>& g = geometry_;
  PoseEvaluation e;
  e.displacement = displacement;
  PoseKinematics<double> k = pose_kinematics(g, base_T_platform, p_platform_);
  const std::array<Vec3<double>, kLegs>& r = k.legs.joint_base;
  e.leg_lengths = k.legs.lengths;
  const JointAngles<double> angles = joint_angles(limits_.axes, k.legs, k.base_T_platform.rotation);
  e.base_joint_angles = angles.base;
  e.platform_joint_angles = angles.platform;

  // Leg clearance: the legs as segments between their joint centres.
  e.min_gap = kInfinity;
  e.gap_legs = {0, 1};
  for (int i = 0; i < kLegs; ++i) {
    for (int m = i + 1; m < kLegs; ++m) {
      double gap = segment_distance<double>(g.a_base[i], r[i], g.a_base[m], r[m]);
      if (limits_.leg_diameter)
        gap -= ((*limits_.leg_diameter)[i] + (*limits_.leg_diameter)[m]) / 2;
      if (gap < e.min_gap) {
        e.min_gap = gap;
        e.gap_legs = {i, m};
      }
    }
  }

  // Forces (closed form over the orientations), h at the plane and the conditioning of J_p with
  // rotations scaled to lengths, all from one LU of J_cm.
  e.max_force_per_weight = 0;
  e.force_leg = 0;
  e.h_per_S_L.setZero();
  e.condition = kInfinity;
  e.reachable = invert_jacobians(&k);
  if (e.reachable) {
    e.h_per_S_L = k.inverse_p.cwiseAbs().rowwise().sum();
    Mat6<double> j_h = k.jacobian_p;
    j_h.rightCols<3>() /= limits_.length_scale;
    e.condition = condition_upper_bound(j_h, basis_);
    e.condition_exact = false;
    if (e.condition > condition_of_interest || !(e.condition * kSingularRcond < 1)) {
      e.condition = condition_number(j_h, basis_);
      e.condition_exact = true;
    }
    e.reachable = e.condition * kSingularRcond < 1;
  }
  if (e.reachable) {
    const Eigen::Matrix<double, 3, 6> u = k.force_vectors();
    for (int i = 0; i < kLegs; ++i) {
      const Vec3<double> u_i = u.col(i);
      const double f =
          full_rotation_
              ? max_abs_over_full_rotation<double>(u_i, cap_)
              : std::abs(max_abs_over_orientations<double>(u_i, limits_.orientations).value);
      if (f > e.max_force_per_weight) {
        e.max_force_per_weight = f;
        e.force_leg = i;
      }
    }
  } else {
    e.condition = kInfinity;
  }

  // Margins, > 0 inside the limits; the leg each is about.
  e.margin_leg.fill(-1);
  if (limits_.length_min) {
    double least = kInfinity;
    for (int i = 0; i < kLegs; ++i) {
      const double m = std::min(e.leg_lengths[i] - (*limits_.length_min)[i],
                                (*limits_.length_max)[i] - e.leg_lengths[i]);
      if (m < least) {
        least = m;
        e.margin_leg[index_of(MotionConstraint::kStroke)] = i;
      }
    }
    e.margin[index_of(MotionConstraint::kStroke)] = least;
  }
  if (limits_.cone_half_angle) {
    int leg = 0;
    const double base_max = e.base_joint_angles.maxCoeff(&leg);
    int platform_leg = 0;
    const double platform_max = e.platform_joint_angles.maxCoeff(&platform_leg);
    e.margin[index_of(MotionConstraint::kJointAngle)] =
        *limits_.cone_half_angle - std::max(base_max, platform_max);
    e.margin_leg[index_of(MotionConstraint::kJointAngle)] =
        base_max >= platform_max ? leg : platform_leg;
  }
  if (limits_.leg_diameter) {
    e.margin[index_of(MotionConstraint::kClearance)] = e.min_gap - limits_.min_gap;
    e.margin_leg[index_of(MotionConstraint::kClearance)] = e.gap_legs[0];
  }
  if (limits_.max_condition)
    e.margin[index_of(MotionConstraint::kConditioning)] =
        e.reachable ? *limits_.max_condition - e.condition : -*limits_.max_condition;
  if (limits_.load_rating) {
    e.margin[index_of(MotionConstraint::kLoad)] =
        *limits_.load_rating - limits_.weight * e.max_force_per_weight;
    e.margin_leg[index_of(MotionConstraint::kLoad)] = e.force_leg;
  }
  return e;
}

std::vector<Vec6<double>> range_points(const RangeOfMotionRequirement& box, int samples,
                                       int* corners, int* axis_ends) {
  std::vector<int> active;
  for (int k = 0; k < 6; ++k) {
    if (box.axes[k] && box.axes[k]->max > box.axes[k]->min) active.push_back(k);
  }
  if (active.empty()) throw DesignError("the range of motion has no axis with a range (min < max)");
  std::vector<Vec6<double>> points;
  const int n = static_cast<int>(active.size());
  for (int mask = 0; mask < (1 << n); ++mask) {
    Vec6<double> d = Vec6<double>::Zero();
    for (int a = 0; a < n; ++a) {
      const AxisRange& range = *box.axes[active[a]];
      d[active[a]] = (mask >> a) & 1 ? range.max : range.min;
    }
    points.push_back(d);
  }
  *corners = static_cast<int>(points.size());
  for (const int k : active) {
    for (const double end : {box.axes[k]->max, box.axes[k]->min}) {
      if (end == 0) continue;
      Vec6<double> d = Vec6<double>::Zero();
      d[k] = end;
      points.push_back(d);
    }
  }
  *axis_ends = static_cast<int>(points.size()) - *corners;
  SobolSequence sobol(n);
  std::vector<double> u(n);
  for (int s = 0; s < samples; ++s) {
    sobol.next(u.data());
    Vec6<double> d = Vec6<double>::Zero();
    for (int a = 0; a < n; ++a) {
      const AxisRange& range = *box.axes[active[a]];
      d[active[a]] = range.min + u[a] * (range.max - range.min);
    }
    points.push_back(d);
  }
  return points;
}

ScaleResult largest_scale(const MotionEvaluator& evaluator, const std::vector<Vec6<double>>& points,
                          const RangeOptions& options) {
  ScaleResult result{options.scale_cap, true, MotionConstraint::kStroke, Vec6<double>::Zero(), -1};
  const auto record = [&](const PoseEvaluation& e, double scale) {
    result.scale = scale;
    result.capped = false;
    relative_margin(e, evaluator.limits(), &result.binding);
    result.displacement = e.displacement;
    result.leg = e.margin_leg[index_of(result.binding)];
  };
  // Only a condition number above the limit can violate it.
  const double condition_limit = evaluator.limits().max_condition.value_or(kInfinity);
  const auto violated = [&](const Vec6<double>& d, PoseEvaluation* out) {
    *out = evaluator.evaluate(d, condition_limit);
    return relative_margin(*out, evaluator.limits(), nullptr) <= 0;
  };
  PoseEvaluation e;
  if (violated(Vec6<double>::Zero(), &e)) {
    record(e, 0);
    result.fails_at_nominal = true;
    return result;
  }
  const double step = 1.0 / options.scan_steps_per_unit;
  for (const Vec6<double>& u : points) {
    if (u.isZero()) continue;
    // Scan t = step, 2 step, ... up to the best scale so far, then the best itself.
    double t_ok = 0, t_bad = -1;
    for (int k = 1;; ++k) {
      const double t = std::min(k * step, result.scale);
      if (violated(t * u, &e)) {
        t_bad = t;
        break;
      }
      t_ok = t;
      if (t >= result.scale) break;
    }
    if (t_bad < 0) continue;
    PoseEvaluation bad = e;
    while (t_bad - t_ok > options.scale_tolerance) {
      const double t = (t_ok + t_bad) / 2;
      if (violated(t * u, &e)) {
        t_bad = t;
        bad = e;
      } else {
        t_ok = t;
      }
    }
    record(bad, t_ok);
  }
  return result;
}

namespace {

void keep_min(MotionExtreme* x, double value, const Vec6<double>& d, int index) {
  if (value < x->value) *x = {value, d, index};
}
void keep_max(MotionExtreme* x, double value, const Vec6<double>& d, int index) {
  if (value > x->value) *x = {value, d, index};
}

}  // namespace

RangeOfMotionAnalysis analyze_range_of_motion(const MotionEvaluator& evaluator,
                                              const RangeOfMotionRequirement& box,
                                              ReferencePoint plane, const RangeOptions& options) {
  RangeOfMotionAnalysis a;
  a.box = box;
  a.plane = plane;
  const std::vector<Vec6<double>> points =
      range_points(box, options.samples, &a.corners, &a.axis_ends);
  a.samples = static_cast<int>(points.size()) - a.corners - a.axis_ends;
  const PoseEvaluation nominal = evaluator.evaluate(Vec6<double>::Zero());
  if (!nominal.reachable) throw DesignError("the Jacobian is singular at the nominal pose");

  const MotionExtreme low{kInfinity, Vec6<double>::Zero(), -1};
  const MotionExtreme high{-kInfinity, Vec6<double>::Zero(), -1};
  a.length_min.fill(low);
  a.length_max.fill(high);
  a.length_change_min.fill(low);
  a.length_change_max.fill(high);
  a.joint_angle = a.condition = a.force_per_weight = high;
  a.gap = low;
  a.h_per_S_L.fill(high);
  a.worst_margin.fill(low);
  a.nominal_lengths = nominal.leg_lengths;
  a.poses.reserve(points.size());
  for (const Vec6<double>& d : points) {
    // Exact where it can raise the largest condition number so far (corners come first).
    const PoseEvaluation& e = a.poses.emplace_back(evaluator.evaluate(d, a.condition.value));
    for (int i = 0; i < kLegs; ++i) {
      keep_min(&a.length_min[i], e.leg_lengths[i], d, i);
      keep_max(&a.length_max[i], e.leg_lengths[i], d, i);
      const double change = e.leg_lengths[i] - nominal.leg_lengths[i];
      keep_min(&a.length_change_min[i], change, d, i);
      keep_max(&a.length_change_max[i], change, d, i);
    }
    int leg = 0;
    const double base_max = e.base_joint_angles.maxCoeff(&leg);
    if (base_max > a.joint_angle.value) {
      a.joint_angle = {base_max, d, leg};
      a.joint_angle_on_platform = false;
    }
    const double platform_max = e.platform_joint_angles.maxCoeff(&leg);
    if (platform_max > a.joint_angle.value) {
      a.joint_angle = {platform_max, d, leg};
      a.joint_angle_on_platform = true;
    }
    if (e.min_gap < a.gap.value) {
      a.gap = {e.min_gap, d, e.gap_legs[0]};
      a.gap_other_leg = e.gap_legs[1];
    }
    if (!e.reachable) {
      a.all_reachable = false;
      keep_max(&a.condition, e.condition, d, -1);
      continue;
    }
    keep_max(&a.condition, e.condition, d, -1);
    keep_max(&a.force_per_weight, e.max_force_per_weight, d, e.force_leg);
    for (int k = 0; k < 6; ++k) keep_max(&a.h_per_S_L[k], e.h_per_S_L[k], d, -1);
    for (int c = 0; c < kMotionConstraints; ++c) {
      if (e.margin[c]) keep_min(&a.worst_margin[c], *e.margin[c], d, e.margin_leg[c]);
    }
  }
  if (!options.largest_scales) return a;
  for (int k = 0; k < 6; ++k) {
    if (!box.axes[k] || !(box.axes[k]->max > box.axes[k]->min)) continue;
    std::vector<Vec6<double>> rays;
    for (const double end : {box.axes[k]->max, box.axes[k]->min}) {
      Vec6<double> d = Vec6<double>::Zero();
      d[k] = end;
      rays.push_back(d);
    }
    a.axis_scale[k] = largest_scale(evaluator, rays, options);
  }
  a.box_scale = largest_scale(evaluator, points, options);
  return a;
}

}  // namespace hexapod
