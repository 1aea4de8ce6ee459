// calibrate --truth FILE in words and as JSON (calibration/truth_comparison.hpp): two tables with
// a column per free parameter, fitted minus truth (um or mm; the gain's relative to its nominal, in
// ppm or %) and the same in units of the reported 1 sigma, "held" where a leg holds one, "n/a"
// where a sigma is not positive and finite; then the summary line, "normalized errors over 42
// parameters: rms 0.98, largest -2.71 (leg 3, b_y), 0 beyond 3 sigma". JSON
//   {file, parameters: [{leg, parameter, error, unit (mm, or relative for a gain), normalized}],
//    count,
//    normalized_rms, largest: {leg, parameter, normalized}, beyond_3_sigma}
// with null for what cannot be computed.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "hexapod/calibration/fit.hpp"
#include "hexapod/calibration/truth_comparison.hpp"

namespace hexapod::io {

std::string truth_text(const Calibration& fit, const TruthComparison& truth,
                       const std::string& file);

nlohmann::json truth_json(const TruthComparison& truth, const std::string& file);

}  // namespace hexapod::io
