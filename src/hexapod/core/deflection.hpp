// Elastic deflection of a reference plane under gravity (note Section 5, Eqs. 17 and 20, with the
// forces of Appendix B, Eqs. 37-44, and Figures 8-9; docs/math.md, "Elastic deflection").
//
// clang-format off
//   leg forces (statics.hpp)   F = w U^T g,   U = -(J_cm^-1)_{rows x, y, z},   F > 0 compression
//   leg changes (Eq. 20)       dL_i = -c_i F_i                   (compression shortens the leg)
//   plane motion (Eq. 17)      dx = D_p dL,   D_p = J_p^-1 at the reference point p
//   so                         dx = V g,      V = -w D_p diag(c) U^T                      (6 x 3)
//   focus move (Figure 9)      (V(moved by d along the camera axis) - V(nominal)) g
// clang-format on
//
// w = m g0 the payload weight, g the unit gravity direction in the hexapod frame (statics.hpp).
// Each axis is linear in g, so its extremes over an orientation range are exact (the closed form
// of statics.hpp). Units: dx in m and rad, V the same per unit of g, w in N, c in m/N, d in m.
#pragma once

#include <Eigen/LU>
#include <array>

#include "hexapod/core/compliance.hpp"
#include "hexapod/core/geometry.hpp"
#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/pose_kinematics.hpp"
#include "hexapod/core/statics.hpp"
#include "hexapod/core/types.hpp"
#include "hexapod/core/units.hpp"

namespace hexapod {

// dx = V g: column j is the plane motion per unit of the gravity component g_j.
template <typename T>
using DeflectionMatrix = Eigen::Matrix<T, 6, 3>;

// V = -w D_p diag(c) U^T.
template <typename T>
DeflectionMatrix<T> deflection_matrix(const Mat6<T>& inverse_jacobian_plane,
                                      const Vec6<T>& compliances,
                                      const Eigen::Matrix<T, 3, 6>& force_vectors,
                                      const T& weight_newton) {
  return -weight_newton * inverse_jacobian_plane * compliances.asDiagonal() *
         force_vectors.transpose();
}

// V at a pose of the platform: Jacobians at the centre of mass and at the plane, leg lengths and
// compliances all at that pose.
template <typename T>
DeflectionMatrix<T> deflection_matrix_at(const Geometry<T>& g, const Pose<T>& base_T_platform,
                                         const std::array<LegCompliance<T>, kLegs>& legs,
                                         ReferencePoint plane, const T& weight_newton) {
  PoseKinematics<T> k = pose_kinematics(g, base_T_platform, g.reference(plane));
  invert_jacobians(&k);  // NaN where the pose is unreachable: the callers check V is finite
  // D_p from J_p's own LU: the shift of J_cm^-1 (k.inverse_p) agrees to rounding only, and V is
  // reported to the last digit.
  return deflection_matrix<T>(k.jacobian_p.inverse(), leg_compliances(legs, k.legs.lengths),
                              k.force_vectors(), weight_newton);
}

// The nominal pose moved by d along the camera axis (the platform's z), about the plane's point.
template <typename T>
Pose<T> focus_moved_pose(const Geometry<T>& g, ReferencePoint plane, const T& focus_move_m) {
  const Vec3<T> camera_axis_base = g.base_T_platform_nominal.rotation * Vec3<T>::UnitZ();
  return pose_about(g, g.reference(plane), (focus_move_m * camera_axis_base).eval(),
                    Mat3<T>::Identity().eval());
}

// The focus-move matrix V(moved by d along the camera axis) - V(nominal).
template <typename T>
DeflectionMatrix<T> focus_move_deflection_matrix(const Geometry<T>& g,
                                                 const std::array<LegCompliance<T>, kLegs>& legs,
                                                 ReferencePoint plane, const T& weight_newton,
                                                 const T& focus_move_m = T(10 * units::kMm)) {
  return deflection_matrix_at(g, focus_moved_pose(g, plane, focus_move_m), legs, plane,
                              weight_newton) -
         deflection_matrix_at(g, g.base_T_platform_nominal, legs, plane, weight_newton);
}

// The extremes of one axis of dx over an orientation range.
template <typename T>
struct AxisExtremes {
  OrientationExtremum<T> max;  // the largest value, m or rad, and where (theta, gamma)
  OrientationExtremum<T> min;  // the smallest
  T range;                     // max - min, peak to peak
  T max_abs;                   // max(|max|, |min|)
};

namespace detail {
template <typename T>
AxisExtremes<T> axis_extremes(const Vec3<T>& row, const OrientationRange& range) {
  AxisExtremes<T> e{max_over_orientations(row, range), min_over_orientations(row, range), T(0),
                    T(0)};
  e.range = e.max.value - e.min.value;
  e.max_abs = e.max.value >= -e.min.value ? e.max.value : -e.min.value;
  return e;
}
}  // namespace detail

// Exact extremes of each axis of dx = V g over the range (Figure 8 for V, Figure 9 for the
// focus-move matrix).
template <typename T>
std::array<AxisExtremes<T>, 6> deflection_extremes(const DeflectionMatrix<T>& v,
                                                   const OrientationRange& range) {
  std::array<AxisExtremes<T>, 6> extremes;
  for (int k = 0; k < 6; ++k) extremes[k] = detail::axis_extremes<T>(v.row(k).transpose(), range);
  return extremes;
}

// The extremes of dx - V g_ref, the motion from where the camera was aligned, from those of dx:
// every value shifts by V_k . g_ref, the places and the ranges stay.
template <typename T>
std::array<AxisExtremes<T>, 6> shifted_extremes(const std::array<AxisExtremes<T>, 6>& absolute,
                                                const DeflectionMatrix<T>& v,
                                                const Vec3<T>& gravity_reference) {
  std::array<AxisExtremes<T>, 6> extremes = absolute;
  for (int k = 0; k < 6; ++k) {
    const T offset = v.row(k).dot(gravity_reference);
    AxisExtremes<T>& e = extremes[k];
    e.max.value -= offset;
    e.min.value -= offset;
    e.max_abs = e.max.value >= -e.min.value ? e.max.value : -e.min.value;
  }
  return extremes;
}

// The same for dx - V g_ref directly (default: aligned at the zenith).
template <typename T>
std::array<AxisExtremes<T>, 6> deflection_extremes_relative(
    const DeflectionMatrix<T>& v, const OrientationRange& range,
    const Vec3<T>& gravity_reference = Vec3<T>(T(0), T(0), T(-1))) {
  return shifted_extremes(deflection_extremes(v, range), v, gravity_reference);
}

}  // namespace hexapod
