// The minimum distance between two 3D line segments (leg-to-leg and leg-to-strut clearance;
// docs/math.md, "Segment distance").
//
// clang-format off
//   P(s) = p0 + s d1,  d1 = p1 - p0;   Q(t) = q0 + t d2,  d2 = q1 - q0;   s, t in [0, 1]
//   distance = min |P(s) - Q(t)| over the unit square (a convex function), attained at (s, t)
// clang-format on
//
// Ericson's method ("Real-Time Collision Detection", 5.1.9) with the parameter of the nearest
// point on the infinite line from cross products, so that segments crossing at a small angle keep
// a distance accurate to a few ulps. At distance 0 the result is T(0) with a zero derivative part
// (a subgradient), never sqrt(0)'s inf or NaN. T is double or ceres::Jet; the branches compare
// values only. Lengths in m; s, t dimensionless.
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

// Squared-length ratios below which a segment is a point and a pair is parallel: a segment with
// |d|^2 <= kSegmentPoint (|d1|^2 + |d2|^2) (length below eps times the other's) is a point, its
// parameter 0; a pair with |n|^2 <= kSegmentParallel |d1|^2 |d2|^2 (sin(angle) <= 4 eps) is
// parallel, s = 0 (every s is optimal for the lines; the error is <= sin(angle) times the
// lengths).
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
