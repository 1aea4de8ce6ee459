#include "hexapod/analysis/step_rounding_statistics.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "hexapod/analysis/reference_pose.hpp"
#include "hexapod/analysis/whole_steps.hpp"
#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/resolution.hpp"
#include "hexapod/core/seeded_draws.hpp"

namespace hexapod {

StepRoundingStatistics step_rounding_statistics(const Design& design, ReferencePoint about,
                                                const StepRoundingMoves& moves) {
  StepRoundingStatistics s;
  SeededDraws draw(moves.seed);
  Vec6<double> sum_squares = Vec6<double>::Zero();
  for (int n = 0; n < moves.samples; ++n) {
    // One draw per statement, in a fixed order: the moves must not depend on the compiler.
    Vec3<double> dt, angles;
    for (int k = 0; k < 3; ++k) dt[k] = draw.symmetric(moves.max_translation);
    for (int k = 0; k < 3; ++k) angles[k] = draw.symmetric(moves.max_angle);
    const LegLengthsForDisplacement ik =
        leg_lengths_for_displacement(design, about, dt, angles, false);
    const WholeSteps rounded = whole_steps(design.geometry, about, ik, moves.step);
    if (!rounded.pose_error) {
      ++s.failed;
      continue;
    }
    sum_squares += rounded.pose_error->cwiseAbs2();
    ++s.samples;
  }
  if (s.samples > 0) s.rms = (sum_squares / s.samples).cwiseSqrt();
  const Mat6<double> d = nominal_jacobian(design.geometry, about).inverse();
  s.first_order = sigma_per_sigma_L(d) * moves.step / std::sqrt(12.0);
  for (int a = 0; a < kLegs; ++a) {
    const double squares = d.row(a).cwiseAbs2().sum();
    const double excess_kurtosis = -1.2 * d.row(a).array().pow(4).sum() / (squares * squares);
    s.relative_standard_error[a] = 0.5 * std::sqrt((2 + excess_kurtosis) / std::max(s.samples, 1));
  }
  return s;
}

}  // namespace hexapod
