// Positioning resolution from finite actuator steps (note Section 4, Eqs. 9-11, 13-15, 17-19;
// docs/math.md, "Resolution").
//
// With the inverse Jacobian D = J^-1 in the note's units (um and arcsec per um of leg length):
// clang-format off
//   rms error        sigma_i = sqrt(sum_j D_ij^2) sigma_L,   sigma_L = S_L / sqrt(12)   (Eq. 10)
//   error interval   h_i     = (sum_j |D_ij|) S_L                                       (Eq. 11)
//   largest step     S_L <= W_i / (h_i / S_L)      (every error inside a full tolerance width W_i)
// clang-format on
// That largest step is the allowed actuator step, one definition (allowed_actuator_step) wherever
// it is evaluated: at the nominal pose (analyze), the worst over the range of motion (check), the
// worst over the nominal pose and the box's corners (optimize).
// Jacobians here are converted from SI (m/m, m/rad) to the note's units (um/um, um/arcsec).
#pragma once

#include <cmath>

#include "hexapod/core/types.hpp"
#include "hexapod/core/units.hpp"

namespace hexapod {

// um of leg length per arcsec of rotation, for each m of lever arm: (1 arcsec in rad) / (1 um in
// m).
inline constexpr double kUmPerArcsecPerM = units::kArcsec / units::kUm;

// J in SI (columns: m/m for translation, m/rad for rotation) to the note's um/um and um/arcsec.
template <typename T>
Mat6<T> jacobian_in_note_units(const Mat6<T>& jacobian_si) {
  Mat6<T> j = jacobian_si;
  j.template rightCols<3>() *= T(kUmPerArcsecPerM);
  return j;
}

// Eq. 10: sigma_i / sigma_L, the root-sum-square of each row of D.
template <typename T>
Vec6<T> sigma_per_sigma_L(const Mat6<T>& inverse_note_units) {
  return inverse_note_units.rowwise().norm();
}

// Eq. 11: h_i / S_L, the absolute row sums of D.
template <typename T>
Vec6<T> h_per_S_L(const Mat6<T>& inverse_note_units) {
  return inverse_note_units.cwiseAbs().rowwise().sum();
}

// The allowed actuator step of one axis, m of leg length: 2 half_width / (h_i / S_L), with the
// half-width and h_i / S_L in SI (m and m/m for a translation, rad and rad/m for a rotation).
template <typename T>
T allowed_actuator_step(double half_width, const T& h_per_step) {
  return T(2 * half_width) / h_per_step;
}

}  // namespace hexapod
