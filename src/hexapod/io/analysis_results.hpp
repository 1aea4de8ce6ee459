// The results directory of `hexapod analyze` (filled into an io/output_dir.hpp directory, which
// the caller commits): analysis.txt and analysis.json (the report as given), report.md
// (io/analysis_markdown.hpp) and report.html (self-contained, the figures embedded:
// io/html_report.hpp), the CSV series (io/series_csv.hpp: forces against gamma, resolution
// against delta0, and where the design gives them the deflection and focus-move series and the
// modes, in 1 deg steps) and, when gnuplot is installed, the note's Figures 1 and 2 (the layout,
// io/layout_figures.hpp), 3, 4, 7, 8 (with the tolerances of the analysis as bands), 9 and the
// mode summary.
#pragma once

#include <ostream>
#include <string>

#include "hexapod/analysis/design_analysis.hpp"
#include "hexapod/core/design.hpp"
#include "hexapod/io/output_dir.hpp"
#include "hexapod/io/run_provenance.hpp"

namespace hexapod::io {

struct AnalysisResultsContext {
  std::string design_origin;       // the design file, or "built-in default (...)"
  std::string focus_move;          // the focus move as the user gave it: "10 mm"
  RunProvenance provenance{};      // the inputs read, the overrides, the command, version, revision
  std::string tolerance_source{};  // io/analysis_report.hpp's ReportContext::tolerance_source
  // Where the tolerances come from, in Figure 8's key (the band of each axis with one).
  std::string band_source = "RFI, as the note quotes it";
};

// Notes on `log` when gnuplot is missing. Throws InputError (a file that cannot be written,
// gnuplot failing).
void write_analysis_results(OutputDirectory& dir, const Design& design,
                            const DesignAnalysis& result, const AnalysisResultsContext& context,
                            const std::string& text, const std::string& json, std::ostream& log);

}  // namespace hexapod::io
