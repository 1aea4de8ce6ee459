// report.md of `hexapod analyze --out` (io/analysis_results.hpp turns it into report.html too):
// the analysis as Markdown tables for a reader: a summary (the allowed actuator step, the largest
// actuator force and, with an elastic model, the largest deflection and the lowest mode), then the
// leg lengths, resolution and Jacobians at both planes, the forces, the loads on the rings
// (io/ring_loads_report.hpp), the allowed steps, and what the
// design allows of the elastic analysis (leg stiffness, gravity deflection, focus move, modes),
// then the figures by file name. Units as the text report: each deflection row in the unit its
// values read well in (io/display_columns.hpp), leg lengths in mm.
#pragma once

#include <string>
#include <vector>

#include "hexapod/analysis/design_analysis.hpp"
#include "hexapod/core/design.hpp"
#include "hexapod/io/check_report.hpp"
#include "hexapod/io/run_provenance.hpp"

namespace hexapod::io {

struct AnalysisMarkdownContext {
  std::string design_origin;     // the design file, or "built-in default (...)"
  std::string tolerance_source;  // io/analysis_report.hpp's tolerance source
  RunProvenance provenance{};    // the inputs read, the overrides, the command, version, revision
};

// `figures` (ReportFigure: file beside report.md, caption) are listed in the Figures section.
std::string analysis_markdown(const Design& design, const DesignAnalysis& result,
                              const AnalysisMarkdownContext& context,
                              const std::vector<ReportFigure>& figures);

}  // namespace hexapod::io
