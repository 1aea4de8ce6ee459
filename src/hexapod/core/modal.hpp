// Stiffness, mass and vibration modes of the payload on its six legs (note Appendix C, Eqs. 45-51;
// docs/math.md, "Stiffness and vibration").
//
// clang-format off
//   coordinates about p   q_p = [dt (m); dtheta (rad)], base frame (kinematics.hpp)
//   stiffness             K_p = J_p^T diag(k) J_p,   k_i = 1 / c_i (compliance.hpp)
//   mass                  M_cm = diag(m, m, m) (+) I_cm (base frame),   M_p = T^T M_cm T,
//                         q_cm = T q_p,   T = [[I, -skew(r_cm - r_p)], [0, I]]
//   modes                 K_p v = omega^2 M_p v,   f = omega / (2 pi) Hz,   v^T M_p v = 1
//   cylinder estimate     I_xx = I_yy = m (3 r^2 + h^2) / 12,   I_zz = m r^2 / 2 (platform z axis)
// clang-format on
//
// The frequencies do not depend on p. A mode is named by its kinetic-energy shares at the CM;
// a degenerate pair is turned so its first vector has no y translation at p; shape signs are
// arbitrary. Units: m, rad, kg, kg m^2, N/m; Hz. K and M for any scalar T (Jet for gradients);
// the eigensolver is double only.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "hexapod/core/rotation.hpp"
#include "hexapod/core/types.hpp"
#include "hexapod/core/units.hpp"

namespace hexapod {

// K_p = J_p^T diag(k) J_p, with J_p the length Jacobian at p and k the leg stiffnesses (N/m).
template <typename T>
Mat6<T> stiffness_matrix(const Mat6<T>& jacobian_p, const Vec6<T>& leg_stiffnesses) {
  return jacobian_p.transpose() * leg_stiffnesses.asDiagonal() * jacobian_p;
}

// q_cm = T q_p: the motion of the centre of mass for a motion [dt; dtheta] about p (base frame).
template <typename T>
Mat6<T> point_to_cm_transform(const Vec3<T>& r_cm_base, const Vec3<T>& r_p_base) {
  Mat6<T> transform = Mat6<T>::Identity();
  transform.template topRightCorner<3, 3>() = -skew<T>(r_cm_base - r_p_base);
  return transform;
}

// M_p = T^T (diag(m, m, m) (+) I_cm) T, kg and kg m^2.
template <typename T>
Mat6<T> mass_matrix_at(const T& mass, const Mat3<T>& inertia_cm_base, const Vec3<T>& r_cm_base,
                       const Vec3<T>& r_p_base) {
  Mat6<T> mass_cm = Mat6<T>::Zero();
  mass_cm.template topLeftCorner<3, 3>() = mass * Mat3<T>::Identity();
  mass_cm.template bottomRightCorner<3, 3>() = inertia_cm_base;
  const Mat6<T> transform = point_to_cm_transform(r_cm_base, r_p_base);
  return transform.transpose() * mass_cm * transform;
}

// A solid cylinder of the given mass, radius and height (m) with its axis along the platform z,
// about its centre, in the base frame.
template <typename T>
Mat3<T> solid_cylinder_inertia(const T& mass, const T& radius, const T& height,
                               const Mat3<T>& base_R_platform) {
  const T transverse = mass * (T(3) * radius * radius + height * height) / T(12);
  const Vec3<T> principal(transverse, transverse, mass * radius * radius / T(2));
  return base_R_platform * principal.asDiagonal() * base_R_platform.transpose();
}

enum class ModalStatus { kOk, kStiffnessNotPositiveDefinite, kMassNotPositiveDefinite };

inline const char* modal_status_message(ModalStatus status) {
  switch (status) {
    case ModalStatus::kOk:
      return "ok";
    case ModalStatus::kStiffnessNotPositiveDefinite:
      return "the stiffness matrix is not positive definite: the design is singular (a mechanism)";
    case ModalStatus::kMassNotPositiveDefinite:
      return "the mass matrix is not positive definite: check the mass and the inertia tensor";
  }
  return "unknown";
}

struct ModalOptions {
  // K counts as singular when its smallest generalized eigenvalue is below this fraction of the
  // largest (a dimensionless ratio of omega^2): rounding leaves ~1e-16 in a mechanism's zero mode.
  double min_eigenvalue_ratio = 1e-12;
  // Eigenvalues this close (relative) form a degenerate pair. Exact symmetry splits them only by
  // rounding (~1e-15); joints written to 1 nm split them by ~1e-9; 1e-6 of omega^2 (5e-7 of the
  // frequency) is far below what any measurement or model of a real hexapod resolves.
  double degenerate_relative = 1e-6;
};

struct Modes {
  ModalStatus status = ModalStatus::kOk;
  Vec6<double> frequencies_hz = Vec6<double>::Zero();  // ascending; meaningful only when kOk
  Mat6<double> shapes_p = Mat6<double>::Zero();        // column j: mode j about p, v^T M_p v = 1
};

// The six modes of K_p v = omega^2 M_p v, both about the same point p.
inline Modes vibration_modes(const Mat6<double>& stiffness_p, const Mat6<double>& mass_p,
                             const ModalOptions& options = {}) {
  Modes modes;
  if (!mass_p.allFinite() || Eigen::LLT<Mat6<double>>(mass_p).info() != Eigen::Success) {
    modes.status = ModalStatus::kMassNotPositiveDefinite;
    return modes;
  }
  if (!stiffness_p.allFinite()) {
    modes.status = ModalStatus::kStiffnessNotPositiveDefinite;
    return modes;
  }
  const Eigen::GeneralizedSelfAdjointEigenSolver<Mat6<double>> solver(stiffness_p, mass_p);
  const Vec6<double> eigenvalues = solver.eigenvalues();  // omega^2, ascending
  if (solver.info() != Eigen::Success ||
      !(eigenvalues[0] > options.min_eigenvalue_ratio * eigenvalues[5])) {
    modes.status = ModalStatus::kStiffnessNotPositiveDefinite;
    return modes;
  }
  modes.shapes_p = solver.eigenvectors();
  for (int j = 0; j + 1 < kLegs; ++j) {
    if (eigenvalues[j + 1] - eigenvalues[j] > options.degenerate_relative * eigenvalues[j + 1])
      continue;
    const Vec6<double> a = modes.shapes_p.col(j), b = modes.shapes_p.col(j + 1);
    const double norm = std::hypot(a[1], b[1]);
    if (norm > 0) {
      modes.shapes_p.col(j) = (b[1] * a - a[1] * b) / norm;
      modes.shapes_p.col(j + 1) = (a[1] * a + b[1] * b) / norm;
    }
    ++j;  // a pair is turned once; the next pair starts after it
  }
  for (int j = 0; j < kLegs; ++j)
    modes.frequencies_hz[j] = std::sqrt(eigenvalues[j]) / (2 * units::kPi);
  return modes;
}

struct ModeDescription {
  std::string name;           // e.g. "lateral x (71%) with tilt theta_y (29%)"
  Vec6<double> energy_share;  // x, y, z, theta_x, theta_y, theta_z at the CM; sums to 1
};

// The kinetic-energy split of a mode shape given about p, and its name.
inline ModeDescription describe_mode(const Vec6<double>& shape_p, double mass,
                                     const Mat3<double>& inertia_cm_base,
                                     const Vec3<double>& r_cm_base, const Vec3<double>& r_p_base) {
  static constexpr std::array<const char*, 6> kNames = {
      "lateral x", "lateral y", "vertical z", "tip theta_x", "tilt theta_y", "twist theta_z"};
  constexpr double kListedShare = 0.05;
  const Vec6<double> shape_cm = point_to_cm_transform(r_cm_base, r_p_base) * shape_p;
  const Vec3<double> angular = inertia_cm_base * shape_cm.tail<3>();
  ModeDescription description;
  description.energy_share << mass * shape_cm.head<3>().cwiseAbs2(),
      shape_cm.tail<3>().cwiseProduct(angular);
  description.energy_share /= description.energy_share.sum();

  std::vector<std::pair<double, int>> listed;
  for (int k = 0; k < 6; ++k)
    if (description.energy_share[k] >= kListedShare)
      listed.emplace_back(description.energy_share[k], k);
  std::stable_sort(listed.begin(), listed.end(),
                   [](const auto& lhs, const auto& rhs) { return lhs.first > rhs.first; });
  for (size_t n = 0; n < listed.size(); ++n) {
    if (n > 0) description.name += n == 1 ? " with " : ", ";
    description.name += std::string(kNames[listed[n].second]) + " (" +
                        std::to_string(std::lround(100 * listed[n].first)) + "%)";
  }
  return description;
}

}  // namespace hexapod
