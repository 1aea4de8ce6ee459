#include "hexapod/io/calibration_results.hpp"

#include <sstream>

#include "hexapod/io/calibration_figures.hpp"
#include "hexapod/io/design_writer.hpp"
#include "hexapod/io/html_report.hpp"
#include "hexapod/io/plot.hpp"
#include "hexapod/io/text_wrap.hpp"

namespace hexapod::io {
namespace {

// The header's comment lines ("# " and the text) fit the terminal's 100 columns.
constexpr int kHeaderWidth = kTerminalWidth - 2;

std::vector<std::string> comment_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

}  // namespace

void write_calibration_results(OutputDirectory& dir, const std::string& start_yaml,
                               const Design& nominal, const MetrologyData& data,
                               const CalibrationRun& run, const CalibrationContext& context,
                               const std::string& text, const std::string& json) {
  LegReadings readings = nominal.readings;  // the reading unit is the design's
  readings.offset = run.fit.offsets;
  readings.gain = run.fit.gains;
  std::vector<std::string> header = {"Calibrated by hexapod calibrate from " + data.source + " (" +
                                         std::to_string(run.poses) + " poses)",
                                     "starting from the design " + context.design_origin};
  const std::vector<CalibrationWarning> warnings = calibration_report_warnings(data, run, context);
  if (!warnings.empty())
    header.push_back("This design should not be believed as it stands: the calibration warned");
  for (const CalibrationWarning& w : warnings)
    for (const std::string& line : comment_lines(warning_text(w, kHeaderWidth)))
      header.push_back(line);
  dir.write("design.yaml", joints_design_yaml(start_yaml, nominal.name + " as calibrated",
                                              "hexapod calibrate " + data.source, run.fit.geometry,
                                              readings, with_provenance(header, context.provenance),
                                              nominal.reference_points_given));
  dir.write("calibrate.txt", text);
  dir.write("calibrate.json", json);
  const bool figures = gnuplot_available();
  if (figures)
    render_figure(calibration_residual_figure(nominal, data, run, context), dir.staging_path());
  const std::string markdown =
      "# " + nominal.name + " calibrated from " + data.source + "\n\n" +
      provenance_markdown(context.provenance) + "```\n" + text + "```\n" +
      (figures ? "\n![Leg-length residuals before and after the calibration, per leg against its "
                 "extension, and their histograms](residuals.png)\n"
               : "");
  dir.write("report.md", markdown);
  dir.write("report.html",
            markdown_to_html(markdown, nominal.name + " calibrated from " + data.source,
                             dir.staging_path()));
}

}  // namespace hexapod::io
