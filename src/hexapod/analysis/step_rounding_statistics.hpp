// The pose errors whole actuator steps leave over many moves (note Section 4, Eq. 10): moves drawn
// uniformly in a box about a reference point (seeded, the same on every platform:
// core/seeded_draws.hpp), each rounded to whole steps and its error found by forward kinematics
// (analysis/whole_steps.hpp), against the first order, which takes each leg's rounding error as
// independent and uniform on [-S_L/2, S_L/2] (variance S_L^2 / 12):
//
// clang-format off
//   rms_a     = sqrt(mean over the moves of error_a^2)
//   sigma_a   = sqrt(sum_j D_aj^2) S_L / sqrt(12)            D = J^-1 at the nominal pose (Eq. 10)
//   SE_a      = (1/2) sqrt((2 + g_a) / N)                    expected relative standard error of rms_a
//   g_a       = -1.2 sum_j D_aj^4 / (sum_j D_aj^2)^2         excess kurtosis of sum_j D_aj e_j
// clang-format on
//
// (Var(error^2) = sigma^4 (2 + g); -1.2 is a uniform's excess kurtosis, 0 would be a normal's.)
// SI units: m and rad.
#pragma once

#include <cstdint>

#include "hexapod/core/design.hpp"
#include "hexapod/core/geometry.hpp"
#include "hexapod/core/units.hpp"

namespace hexapod {

// The rms agrees with the first order when they differ by at most this many expected standard
// errors: a normal statistic strays further with a chance of 6e-5.
inline constexpr double kAgreementStandardErrors = 4;

struct StepRoundingMoves {
  double step = units::kUm;                  // S_L, m
  double max_translation = 50 * units::kUm;  // each of dx, dy, dz uniform in +-this, m
  double max_angle = 10 * units::kArcsec;    // each of theta_x, theta_y, theta_z in +-this, rad
  int samples = 10000;
  std::uint64_t seed = 1;
};

struct StepRoundingStatistics {
  int samples = 0;  // moves whose forward kinematics converged (the rms is over these)
  int failed = 0;   // moves whose forward kinematics did not
  Vec6<double> rms = Vec6<double>::Zero();
  Vec6<double> first_order = Vec6<double>::Zero();              // sigma_a
  Vec6<double> relative_standard_error = Vec6<double>::Zero();  // SE_a, for `samples` moves
};

StepRoundingStatistics step_rounding_statistics(const Design& design, ReferencePoint about,
                                                const StepRoundingMoves& moves);

}  // namespace hexapod
