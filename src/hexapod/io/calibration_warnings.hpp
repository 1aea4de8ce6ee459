// What `hexapod calibrate` warns about, in words, before its tables (and in the calibrated
// design.yaml's header, so that the file says it should not be believed as it stands):
//
//   - the nominal residual beyond the plausibility bound (calibration/plausibility.hpp), with the
//     likely causes: the wrong design file, the metrology frame not fitted, the pose convention;
//   - a reading of the orientation columns under another convention
//     (io/orientation_conventions.hpp) that fits the nominal model ten times better;
//   - the parameter changes beyond the bound, per leg and parameter;
//   - the directions the data cannot determine (exit status 1 unless --accept-undetermined).
//
// and the same as JSON: plausibility_json
//   {change_bound_mm, length_bound_mm[6], gain_bound, nominal_residual: {rms_mm (through the
//    fitted frames, when fitted), as_read_rms_mm, bound_mm, plausible}, changes: [{leg,
//    parameter, change, unit, bound}], pose_convention: {given, alternatives: [{convention,
//    residual_rms_mm}], better}}
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hexapod/calibration/calibration_run.hpp"
#include "hexapod/core/design.hpp"
#include "hexapod/io/metrology_csv.hpp"

namespace hexapod::io {

struct CalibrationWarning {
  std::string what;                // after "WARNING: "
  std::vector<std::string> items;  // one per line below it
  std::string advice;              // the closing line; may be empty
};

// `undetermined`: the directions the data cannot determine in words, a line each (empty when
// has_undetermined(run) is false); `change_bound` as the user gave it ("5 mm"); `accepted`:
// --accept-undetermined was given.
std::vector<CalibrationWarning> calibration_warnings(const MetrologyData& data,
                                                     const CalibrationRun& run,
                                                     const std::vector<std::string>& undetermined,
                                                     const std::string& change_bound,
                                                     bool accepted);

// "WARNING: what" and its items and advice indented below, wrapped to `width`.
std::string warning_text(const CalibrationWarning& warning, int width);

// The warning as one line (JSON).
std::string warning_line(const CalibrationWarning& warning);

nlohmann::json plausibility_json(const MetrologyData& data, const Plausibility& plausibility);

}  // namespace hexapod::io
