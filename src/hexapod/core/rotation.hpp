// Active, right-handed rotations (note Appendix A; docs/math.md, "Poses and rotations").
//
// clang-format off
//   Rx, Ry, Rz                                           Eqs. 25-26 (active: the object turns)
//   R(phi, theta, gamma) = Rz(phi) Ry(theta) Rz(gamma)   Eq. 27 (Euler angles of the telescope)
//   R_xyz(tx, ty, tz) = Rx(tx) Ry(ty) Rz(tz)             Eq. 33 (exact tip, tilt, twist)
//   R_xyz ~ I + Mx tx + My ty + Mz tz                    Eq. 36 (small-angle form)
// clang-format on
//
// Eq. 28 is not used: its element (1,3) is misprinted (s_phi s_theta for c_phi s_theta); the
// product of Eq. 27 is computed instead. Angles in rad.
#pragma once

#include <cmath>

#include "hexapod/core/types.hpp"

namespace hexapod {

template <typename T>
Mat3<T> rot_x(const T& angle) {
  using std::cos;
  using std::sin;
  const T c = cos(angle), s = sin(angle);
  Mat3<T> m;
  m << T(1), T(0), T(0), T(0), c, -s, T(0), s, c;
  return m;
}

template <typename T>
Mat3<T> rot_y(const T& angle) {
  using std::cos;
  using std::sin;
  const T c = cos(angle), s = sin(angle);
  Mat3<T> m;
  m << c, T(0), s, T(0), T(1), T(0), -s, T(0), c;
  return m;
}

template <typename T>
Mat3<T> rot_z(const T& angle) {
  using std::cos;
  using std::sin;
  const T c = cos(angle), s = sin(angle);
  Mat3<T> m;
  m << c, -s, T(0), s, c, T(0), T(0), T(0), T(1);
  return m;
}

// Eq. 27: the orientation of the whole assembly (cage and camera) as Euler angles.
template <typename T>
Mat3<T> euler_zyz(const T& phi, const T& theta, const T& gamma) {
  return rot_z(phi) * rot_y(theta) * rot_z(gamma);
}

// Eq. 33: exact tip, tilt and twist.
template <typename T>
Mat3<T> tip_tilt_twist(const T& theta_x, const T& theta_y, const T& theta_z) {
  return rot_x(theta_x) * rot_y(theta_y) * rot_z(theta_z);
}

// The cross-product matrix: skew(v) w = v x w. Mx, My, Mz of Eq. 32 are skew(e_x), skew(e_y),
// skew(e_z).
template <typename T>
Mat3<T> skew(const Vec3<T>& v) {
  Mat3<T> m;
  m << T(0), -v.z(), v.y(), v.z(), T(0), -v.x(), -v.y(), v.x(), T(0);
  return m;
}

// Eq. 36: the first-order tip, tilt and twist (not orthogonal; valid below ~400 arcsec, Eq. 35).
template <typename T>
Mat3<T> tip_tilt_twist_small(const T& theta_x, const T& theta_y, const T& theta_z) {
  return Mat3<T>::Identity() + skew(Vec3<T>(theta_x, theta_y, theta_z));
}

// Rodrigues' formula: the rotation by |v| about v / |v|. Used for multiplicative updates.
template <typename T>
Mat3<T> rotation_from_vector(const Vec3<T>& v) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T angle_sq = v.squaredNorm();
  const Mat3<T> k = skew(v);
  if (angle_sq < T(1e-16)) {
    // Second-order series; the neglected terms are O(|v|^3) < 1e-24.
    return Mat3<T>::Identity() + k + T(0.5) * k * k;
  }
  const T angle = sqrt(angle_sq);
  return Mat3<T>::Identity() + (sin(angle) / angle) * k + ((T(1) - cos(angle)) / angle_sq) * k * k;
}

// Inverse of euler_zyz: (phi, theta, gamma) with R = Rz(phi) Ry(theta) Rz(gamma), theta in
// [0, pi], phi and gamma in [-pi, pi]. From the product of Eq. 27: R(0,2) = c_phi s_theta,
// R(1,2) = s_phi s_theta, R(2,0) = -s_theta c_gamma, R(2,1) = s_theta s_gamma, R(2,2) = c_theta.
// Where s_theta vanishes only phi + gamma (theta = 0) or phi - gamma (theta = pi) is defined:
// gamma is then 0.
template <typename T>
Vec3<T> euler_zyz_angles(const Mat3<T>& r) {
  using std::atan2;
  using std::sqrt;
  const T sin_theta = sqrt(r(0, 2) * r(0, 2) + r(1, 2) * r(1, 2));
  const T theta = atan2(sin_theta, r(2, 2));
  if (sin_theta > T(1e-12))
    return Vec3<T>(atan2(r(1, 2), r(0, 2)), theta, atan2(r(2, 1), -r(2, 0)));
  if (r(2, 2) > T(0)) return Vec3<T>(atan2(r(1, 0), r(0, 0)), theta, T(0));  // Rz(phi + gamma)
  return Vec3<T>(atan2(-r(1, 0), -r(0, 0)), theta, T(0));  // Rz(phi) Ry(pi) Rz(gamma)
}

// Inverse of tip_tilt_twist: (theta_x, theta_y, theta_z) with R = Rx Ry Rz, theta_y in
// [-pi/2, pi/2]. R(0,2) = sin(ty), R(1,2) = -sin(tx) cos(ty), R(2,2) = cos(tx) cos(ty),
// R(0,1) = -cos(ty) sin(tz), R(0,0) = cos(ty) cos(tz).
template <typename T>
Vec3<T> tip_tilt_twist_angles(const Mat3<T>& r) {
  using std::asin;
  using std::atan2;
  using std::max;
  using std::min;
  const T sin_y = min(T(1), max(T(-1), r(0, 2)));
  return Vec3<T>(atan2(-r(1, 2), r(2, 2)), asin(sin_y), atan2(-r(0, 1), r(0, 0)));
}

}  // namespace hexapod
