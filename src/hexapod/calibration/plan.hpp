// Planning a calibration (`hexapod plan-calibration`): which N of a set of candidate poses to
// measure so that calibrate (calibration/fit.hpp) determines the parameters best
// (docs/calibration.md, "Planning the poses").
//
// clang-format off
//   row of leg i at pose k   j_ik = [-n^T, (R_k^T n)^T, -1, -(L_ik - o_i)] / reading_sigma   (free
//                            columns; the gain as its ratio to the nominal, as calibrate fits it)
//                            n = (t_k + R_k b_i - a_i) / L_ik
//   information              M_i = sum_{k in S} j_ik j_ik^T + P_i,   P_i = diag(1 / sigma_prior^2)
//   criterion (D-optimal)    maximise sum_i log det M_i;   predicted covariance M_i^-1
// clang-format on
//
// The search is greedy (with a ridge of 1e-9 of a candidate's mean information until every leg is
// determined), then Fedorov exchange while a swap gains more than kPlanImprovement. A pose is
// chosen at most once; ties go to the lowest index, so a plan is deterministic.
#pragma once

#include <array>
#include <vector>

#include "hexapod/calibration/fit.hpp"

namespace hexapod {

// A swap is taken only if it raises sum_i log det M_i by more than this (a relative change of the
// determinant's product of 1e-9: below that the plan does not measurably change a sigma).
inline constexpr double kPlanImprovement = 1e-9;

struct CalibrationPlan {
  std::vector<int> chosen;  // indices into the candidates, ascending
  std::array<LegUncertainty, kLegs> predicted;
  double log_det = 0;      // sum_i log det M_i of the chosen poses (no ridge), SI units
  int exchanges = 0;       // swaps made after the greedy start
  bool converged = false;  // no swap improves (false: stopped at max_exchanges)
};

// What a hexapod at the nominal parameters reads at `poses` (weight 1, no noise): reading_i =
// (L_i - offset_i) / gain_i.
std::vector<Measurement> nominal_measurements(const Geometry<double>& nominal,
                                              const std::array<double, kLegs>& nominal_offsets,
                                              const std::array<double, kLegs>& nominal_gains,
                                              const std::vector<Pose<double>>& poses);

// The predicted uncertainty (a priori: the noise is options.reading_sigma) of calibrate with
// `options` from measurements at `poses` (weight 1) of a hexapod at the nominal parameters.
// Throws std::invalid_argument as calibrate does (fewer poses than a leg's free parameters, bad
// options) and when a leg is unreachable at a pose.
std::array<LegUncertainty, kLegs> predict_calibration(
    const Geometry<double>& nominal, const std::array<double, kLegs>& nominal_offsets,
    const std::array<double, kLegs>& nominal_gains, const std::vector<Pose<double>>& poses,
    const CalibrationOptions& options);

// Chooses `count` of `candidates`. Throws std::invalid_argument when count exceeds the candidates
// or is below a leg's free parameters, and as predict_calibration. max_exchanges < 0: no limit.
CalibrationPlan plan_calibration(const Geometry<double>& nominal,
                                 const std::array<double, kLegs>& nominal_offsets,
                                 const std::array<double, kLegs>& nominal_gains,
                                 const std::vector<Pose<double>>& candidates, int count,
                                 const CalibrationOptions& options, int max_exchanges = -1);

// sum_i sum_j log s_ij^2 over the legs' singular values: log det M_i summed (-infinity when a
// leg's information is singular).
double log_det_information(const std::array<LegUncertainty, kLegs>& predicted);

}  // namespace hexapod
