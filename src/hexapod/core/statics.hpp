// Actuator forces under gravity (note Section 3 and Appendix B, Eqs. 37-44; docs/math.md,
// "Forces").
//
// clang-format off
//   equilibrium (Eqs. 38-41)   J_cm^T F = -w [g; 0]    (J_cm: kinematics.hpp at the centre of mass)
//   forces                     F / w = -J_cm^-T [g; 0] = U^T g,   U = -(J_cm^-1)_{rows x, y, z}
//   gravity                    g = R^T (0, 0, -1)
//                                = (sin(theta) cos(gamma), -sin(theta) sin(gamma), -cos(theta))
//   zenith (Eq. 44)            F_i / w = (J_cm^-1)_{z, i}
// clang-format on
//
// Positive F = compression; R = R(0, theta, gamma) (Eq. 27) turns cage and camera together. The
// extremes of u . g over an orientation range are exact, in closed form: u . g =
// p cos(theta) + sin(theta) s(gamma) with p = -u_z, s(gamma) = u_x cos(gamma) - u_y sin(gamma),
// maximized over gamma first (sin(theta) >= 0), then over theta. Angles in rad.
#pragma once

#include <algorithm>
#include <cmath>

#include "hexapod/core/types.hpp"
#include "hexapod/core/units.hpp"

namespace hexapod {

// The telescope's orientation range: zenith angle theta and rotation gamma about the camera axis.
struct OrientationRange {
  double theta_min = 0.0;
  double theta_max = units::kPi / 2;
  double gamma_min = 0.0;
  double gamma_max = 2 * units::kPi;

  bool full_rotation() const { return gamma_max - gamma_min >= 2 * units::kPi; }
};

template <typename T>
Vec3<T> gravity_direction(const T& theta, const T& gamma) {
  using std::cos;
  using std::sin;
  return Vec3<T>(sin(theta) * cos(gamma), -sin(theta) * sin(gamma), -cos(theta));
}

// U = -(J_cm^-1) top three rows: column i is the vector u_i with F_i / w = u_i . g.
template <typename T>
Eigen::Matrix<T, 3, 6> force_per_weight_vectors(const Mat6<T>& inverse_jacobian_cm) {
  return -inverse_jacobian_cm.template topRows<3>();
}

template <typename T>
Vec6<T> forces_per_weight(const Eigen::Matrix<T, 3, 6>& u, const Vec3<T>& gravity) {
  return u.transpose() * gravity;
}

template <typename T>
struct OrientationExtremum {
  T value;  // the extreme of u . g
  T theta;  // where it is reached, rad
  T gamma;
};

// The maximum of u . g over the orientation range, exactly.
template <typename T>
OrientationExtremum<T> max_over_orientations(const Vec3<T>& u, const OrientationRange& range) {
  using std::atan2;
  using std::cos;
  using std::floor;
  using std::sin;
  using std::sqrt;
  const T p = -u.z();
  const auto s_of = [&](const T& gamma) { return u.x() * cos(gamma) - u.y() * sin(gamma); };
  // Best rotation, independent of theta.
  T gamma_best = atan2(-u.y(), u.x());
  T s_best = sqrt(u.x() * u.x() + u.y() * u.y());
  if (!range.full_rotation()) {
    // gamma_best shifted into [gamma_min, gamma_min + 2 pi) (with floor: ceres::Jet has no fmod).
    const T offset = gamma_best - T(range.gamma_min), turn = T(2 * units::kPi);
    T shifted = offset - turn * floor(offset / turn);
    if (shifted < T(0)) shifted += T(2 * units::kPi);
    if (shifted > T(range.gamma_max - range.gamma_min)) {
      const T s_lo = s_of(T(range.gamma_min)), s_hi = s_of(T(range.gamma_max));
      gamma_best = s_lo >= s_hi ? T(range.gamma_min) : T(range.gamma_max);
      s_best = s_lo >= s_hi ? s_lo : s_hi;
    } else {
      gamma_best = shifted + T(range.gamma_min);
    }
  }
  // p cos(theta) + S sin(theta) = rho cos(theta - beta) peaks at rho for theta = beta; when beta
  // lies outside the range the maximum is at an end (the other critical point, beta + pi, is the
  // minimum).
  const T beta = atan2(s_best, p);
  if (beta >= T(range.theta_min) && beta <= T(range.theta_max))
    return {sqrt(p * p + s_best * s_best), beta, gamma_best};
  const T f_min_end = p * T(std::cos(range.theta_min)) + s_best * T(std::sin(range.theta_min));
  const T f_max_end = p * T(std::cos(range.theta_max)) + s_best * T(std::sin(range.theta_max));
  if (f_min_end >= f_max_end) return {f_min_end, T(range.theta_min), gamma_best};
  return {f_max_end, T(range.theta_max), gamma_best};
}

template <typename T>
OrientationExtremum<T> min_over_orientations(const Vec3<T>& u, const OrientationRange& range) {
  OrientationExtremum<T> e = max_over_orientations<T>(-u, range);
  e.value = -e.value;
  return e;
}

// The larger of |max| and |min|: the worst |u . g| over the range, and where it is reached.
template <typename T>
OrientationExtremum<T> max_abs_over_orientations(const Vec3<T>& u, const OrientationRange& range) {
  const OrientationExtremum<T> hi = max_over_orientations(u, range);
  OrientationExtremum<T> lo = min_over_orientations(u, range);
  if (hi.value >= -lo.value) return hi;
  return lo;  // value < 0: the worst case is tension
}

// The largest |u . g| over an orientation range with every rotation gamma, value only and
// without trigonometry per call (for sweeps over many poses): with S = |u_xy| and p = -u_z,
// max u . g = max over theta of p cos(theta) + S sin(theta), which is rho = |u| when the
// direction (p, S) lies between the range's end directions (cos, sin)(theta_min/max), else the
// better end; the minimum is the same for p = u_z, negated. theta_max - theta_min < pi.
struct ZenithCap {
  double cos_min, sin_min, cos_max, sin_max;
  explicit ZenithCap(const OrientationRange& range)
      : cos_min(std::cos(range.theta_min)),
        sin_min(std::sin(range.theta_min)),
        cos_max(std::cos(range.theta_max)),
        sin_max(std::sin(range.theta_max)) {}
};

template <typename T>
T max_over_zenith_cap(const T& p, const T& s, const ZenithCap& cap) {
  using std::sqrt;
  // (p, s) between the end directions: cross products of the ends with (p, s) have the right
  // signs (s >= 0, so (p, s) is in the upper half plane, as are both ends).
  if (cap.cos_min * s - cap.sin_min * p >= T(0) && p * cap.sin_max - s * cap.cos_max >= T(0))
    return sqrt(p * p + s * s);
  const T at_min = p * cap.cos_min + s * cap.sin_min;
  const T at_max = p * cap.cos_max + s * cap.sin_max;
  return at_min >= at_max ? at_min : at_max;
}

template <typename T>
T max_abs_over_full_rotation(const Vec3<T>& u, const ZenithCap& cap) {
  using std::sqrt;
  const T s = sqrt(u.x() * u.x() + u.y() * u.y());
  const T hi = max_over_zenith_cap<T>(-u.z(), s, cap);
  const T lo = max_over_zenith_cap<T>(u.z(), s, cap);  // -(the minimum of u . g)
  return hi >= lo ? hi : lo;
}

}  // namespace hexapod
