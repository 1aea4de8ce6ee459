// The results directory of `hexapod check` (filled into an io/output_dir.hpp directory, which the
// caller commits): check.txt and check.json (the
// report as given), report.md (io/check_report.hpp) and report.html (self-contained, the figures
// embedded: io/html_report.hpp) and, when gnuplot is installed, the figures: the design's layout
// (the note's Figures 1 and 2, io/layout_figures.hpp), the leg lengths and the largest scales over
// the range of motion, the note's Figure 3 and, with a payload, Figure 8.
#pragma once

#include <ostream>
#include <string>

#include "hexapod/analysis/check.hpp"
#include "hexapod/core/design.hpp"
#include "hexapod/io/check_report.hpp"
#include "hexapod/io/output_dir.hpp"

namespace hexapod::io {

// Notes on `log` when gnuplot is missing. Throws InputError (a file that cannot be written,
// gnuplot failing).
// `design` is the one `result` checked.
void write_check_results(OutputDirectory& dir, const Design& design,
                         const Requirements& requirements, const CheckResult& result,
                         const CheckContext& context, const std::string& text,
                         const std::string& json, std::ostream& log);

}  // namespace hexapod::io
