// A calibration against the as-built design it should have found (simulate-metrology's
// truth.yaml), over every free parameter j of every leg i:
//
//   error_ij       = p_ij(fit) - p_ij(truth)        m; the gain's relative to the nominal gain,
//                                                   (g_fit - g_truth) / g_nominal
//   normalized_ij  = error_ij / sigma_ij            sigma the report's (reported_sigma)
//
// summarised by the RMS of the normalized errors, the largest in magnitude and how many lie
// beyond kTruthSigmas: of order 1, the largest a few, and about 0.3 % beyond 3 when the reported
// sigmas are right. Where the fit fixed a side's gauge (Calibration::base_gauge, platform_gauge:
// the joints moved onto the nominal ones by a rigid fit), the truth's joints on that side are
// moved the same way first, G = rigid_fit(truth -> nominal): the frames the data cannot see are
// not errors. The fitted frames themselves are not compared (a design has none). Legs 0-based.
#pragma once

#include <optional>
#include <vector>

#include "hexapod/calibration/fit.hpp"
#include "hexapod/core/design.hpp"

namespace hexapod {

inline constexpr double kTruthSigmas = 3;

struct TruthError {
  int leg = 0;        // 0-based
  int parameter = 0;  // LegParameter
  double error = 0;   // fitted - truth: m, the gain relative to its nominal
  // error / sigma; none when the sigma is not positive and finite.
  std::optional<double> normalized;
};

struct TruthComparison {
  std::vector<TruthError> errors;        // the free parameters, by leg, then LegParameter
  int normalized_count = 0;              // errors with a normalized value
  std::optional<double> normalized_rms;  // none when no error has a normalized value
  std::optional<TruthError> largest;     // the largest |normalized|
  int beyond = 0;                        // |normalized| > kTruthSigmas
};

// `nominal` the design the fit started from (its joints and gains), `a_priori` as reported_sigma
// takes it. Throws std::invalid_argument when a gauged side's truth joints are on one line.
TruthComparison compare_with_truth(const Calibration& fit, const Design& nominal,
                                   const Design& truth, bool a_priori);

}  // namespace hexapod
