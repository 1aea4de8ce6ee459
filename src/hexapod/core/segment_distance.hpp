// The minimum distance between two 3D line segments (leg-to-leg and leg-to-strut clearance).
//
//   P(s) = p0 + s d1,  d1 = p1 - p0;   Q(t) = q0 + t d2,  d2 = q1 - q0;   s, t in [0, 1]
//   D(s, t) = |P(s) - Q(t)|, convex on the unit square; distance = min D, attained at (s, t)
//
// The method is that of Ericson, "Real-Time Collision Detection", section 5.1.9:
//   1. s = clamp(s_line), where s_line is the parameter of P's point nearest the infinite line Q,
//      s_line = ((q0 - p0) x d2) . n / |n|^2 with n = d1 x d2;
//   2. t = (P(s) - q0) . d2 / |d2|^2, the projection of P(s) onto the line Q;
//   3. if t falls outside [0, 1], clamp it and put s = clamp((Q(t) - p0) . d1 / |d1|^2).
// Since D is convex this gives the global minimum: the minimum over the strip s in [0, 1] (all t)
// is at s = clamp(s_line); if its t is outside [0, 1], the segment joining it to any minimizer in
// the square crosses the edge t = 0 or 1, so a minimizer lies on that edge, and step 3 finds it.
//
// Robustness:
//   - s_line uses cross products, not the dot-product form (b f - c e) / (a e - b^2) with
//     a = |d1|^2, b = d1.d2, e = |d2|^2, c = d1.(p0 - q0), f = d2.(p0 - q0): there numerator and
//     denominator both cancel (a e - b^2 = |n|^2 loses ~eps a e), so the s error grows as
//     eps / sin^2(angle) and, for segments crossing at a small angle, the distance error as
//     eps / sin(angle). With n from a cross product the distance error stays a few ulps of the
//     coordinates down to the parallel cut-off below.
//   - Parallel: |n|^2 <= kSegmentParallel |d1|^2 |d2|^2, i.e. sin(angle) <= 4 eps. Every s is
//     then optimal for the infinite lines, so s = 0 is taken and steps 2-3 give the segment
//     minimum (treating such a pair as parallel errs by <= sin(angle) times the lengths).
//   - A segment with |d|^2 <= kSegmentPoint (|d1|^2 + |d2|^2) (length below eps times the
//     other's) is a point: its parameter is 0 and the other's is the clamped projection of it.
//   - At distance 0 (touching or crossing segments) sqrt is not differentiable; the distance is
//     then T(0) with a zero derivative part, a valid subgradient, rather than sqrt(0)'s inf/NaN.
//
// T is double or ceres::Jet; the branches compare values only. Lengths in m; s, t dimensionless.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "hexapod/core/types.hpp"

namespace hexapod {

// The closest points are P(s) and Q(t); distance = |P(s) - Q(t)|.
template <typename T>
struct SegmentClosestPoints {
  T distance;  // m
  T s;         // parameter of the closest point on P, in [0, 1]
  T t;         // parameter of the closest point on Q, in [0, 1]
};

namespace detail {

template <typename T>
T clamp_unit(const T& x) {
  if (x < T(0)) return T(0);
  if (x > T(1)) return T(1);
  return x;
}

// Squared-length ratios below which a segment is a point and a pair is parallel (see above).
inline constexpr double kSegmentEpsilon = std::numeric_limits<double>::epsilon();
inline constexpr double kSegmentPoint = kSegmentEpsilon * kSegmentEpsilon;
inline constexpr double kSegmentParallel = 16.0 * kSegmentEpsilon * kSegmentEpsilon;

}  // namespace detail

// The closest points of segments p0-p1 and q0-q1 and their distance.
template <typename T>
SegmentClosestPoints<T> segment_closest_points(const Vec3<T>& p0, const Vec3<T>& p1,
                                               const Vec3<T>& q0, const Vec3<T>& q1) {
  using std::sqrt;
  const Vec3<T> d1 = p1 - p0;
  const Vec3<T> d2 = q1 - q0;
  const T length1_squared = d1.squaredNorm();
  const T length2_squared = d2.squaredNorm();
  const T length_scale_squared = length1_squared + length2_squared;
  const bool p_is_point = length1_squared <= T(detail::kSegmentPoint) * length_scale_squared;
  const bool q_is_point = length2_squared <= T(detail::kSegmentPoint) * length_scale_squared;

  T s(0);
  T t(0);
  if (p_is_point && q_is_point) {
    // Both points: s = t = 0.
  } else if (p_is_point) {
    t = detail::clamp_unit((p0 - q0).dot(d2) / length2_squared);
  } else if (q_is_point) {
    s = detail::clamp_unit((q0 - p0).dot(d1) / length1_squared);
  } else {
    const Vec3<T> normal = d1.cross(d2);
    const T normal_squared = normal.squaredNorm();
    if (normal_squared > T(detail::kSegmentParallel) * length1_squared * length2_squared) {
      const Vec3<T> q0_minus_p0 = q0 - p0;
      s = detail::clamp_unit(q0_minus_p0.cross(d2).dot(normal) / normal_squared);
    }  // else parallel: s = 0 is as good as any for the infinite lines.
    const Vec3<T> p_s = p0 + s * d1;
    t = (p_s - q0).dot(d2) / length2_squared;
    if (t < T(0)) {
      t = T(0);
      s = detail::clamp_unit((q0 - p0).dot(d1) / length1_squared);
    } else if (t > T(1)) {
      t = T(1);
      s = detail::clamp_unit((q1 - p0).dot(d1) / length1_squared);
    }
  }

  const Vec3<T> gap = (p0 + s * d1) - (q0 + t * d2);
  const T distance_squared = gap.squaredNorm();
  const T distance = distance_squared > T(0) ? sqrt(distance_squared) : T(0);
  return SegmentClosestPoints<T>{distance, s, t};
}

// The minimum distance between segments p0-p1 and q0-q1, m.
template <typename T>
T segment_distance(const Vec3<T>& p0, const Vec3<T>& p1, const Vec3<T>& q0, const Vec3<T>& q1) {
  return segment_closest_points(p0, p1, q0, q1).distance;
}

}  // namespace hexapod
