// The results directory of `hexapod calibrate` (filled into an io/output_dir.hpp directory, which
// the caller commits): design.yaml (the calibrated design, explicit joints and readings, that
// analyze and check load: io/design_writer.hpp; its header comment carries the report's warnings,
// io/calibration_warnings.hpp, after a line saying the design should not be believed as it
// stands, and it has reference points only if the nominal did), calibrate.txt and calibrate.json
// (the report as given), report.md (the text in a code block) and report.html (the same page, the
// figure embedded) and, when gnuplot is installed, the residual figure
// (io/calibration_figures.hpp).
#pragma once

#include <string>

#include "hexapod/io/calibration_report.hpp"
#include "hexapod/io/output_dir.hpp"

namespace hexapod::io {

// `start_yaml`: the nominal design's file text, whose payload and legs blocks design.yaml keeps.
// Throws InputError (a file that cannot be written, gnuplot failing).
void write_calibration_results(OutputDirectory& dir, const std::string& start_yaml,
                               const Design& nominal, const MetrologyData& data,
                               const CalibrationRun& run, const CalibrationContext& context,
                               const std::string& text, const std::string& json);

}  // namespace hexapod::io
