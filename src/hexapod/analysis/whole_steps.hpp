// Whole actuator steps (note Section 4): an actuator moves by whole steps of S_L, so the change of
// each leg from its nominal length is rounded to the nearest whole number of steps (halves away
// from zero), and the platform goes where the rounded lengths put it:
//
// clang-format off
//   n_i   = round((L_i - L0_i) / S_L),   L'_i = L0_i + n_i S_L
//   error = [dt' - dt; angles' - angles]   (fk of L', minus the requested pose, about the same point)
// clang-format on
//
// fk is core/forward_kinematics.hpp started from the requested pose (built with the exact
// Rx Ry Rz of the requested angles, Eq. 33, also when ik used the small-angle Eq. 36, which is not
// a rotation); dt' and angles' are read from its pose as analysis/reference_pose.hpp reads fk's.
// To first order error = J^-1 (L' - L) (Eq. 9). Lengths in m, angles in rad.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "hexapod/analysis/reference_pose.hpp"
#include "hexapod/core/forward_kinematics.hpp"
#include "hexapod/core/geometry.hpp"

namespace hexapod {

// The steps whole_steps accepts. From 1 nm the rounding error (S_L / sqrt(12) rms) stays over a
// thousand times what forward kinematics resolves (7e-14 m on a 0.7 m leg,
// core/forward_kinematics.hpp), so the pose error is the step's, not the solver's; above 10 mm it
// is no actuator's step but a coarse stroke.
inline constexpr double kMinActuatorStep = 1e-9;  // m
inline constexpr double kMaxActuatorStep = 1e-2;  // m

struct WholeSteps {
  double step = 0;                           // S_L, m
  std::array<std::int64_t, kLegs> counts{};  // n_i, steps from the nominal length
  Vec6<double> lengths;                      // L'_i, m
  FkResult<double> fk;                       // of L', from the requested pose
  // dx, dy, dz (m) and theta_x, theta_y, theta_z (rad); none when fk did not converge.
  std::optional<Vec6<double>> pose_error;
};

// The move `ik` (about `about`) in whole steps of `step`. Throws std::invalid_argument when the
// step is outside kMinActuatorStep .. kMaxActuatorStep (or not a number), or when a leg would move
// 2^53 steps or more (beyond the integers a double holds exactly).
WholeSteps whole_steps(const Geometry<double>& g, ReferencePoint about,
                       const LegLengthsForDisplacement& ik, double step);

}  // namespace hexapod
