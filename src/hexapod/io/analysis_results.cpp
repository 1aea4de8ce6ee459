#include "hexapod/io/analysis_results.hpp"

#include <utility>
#include <vector>

#include "hexapod/analysis/series.hpp"
#include "hexapod/core/units.hpp"
#include "hexapod/io/analysis_markdown.hpp"
#include "hexapod/io/elastic_figures.hpp"
#include "hexapod/io/force_figures.hpp"
#include "hexapod/io/html_report.hpp"
#include "hexapod/io/layout_figures.hpp"
#include "hexapod/io/plot.hpp"
#include "hexapod/io/series_csv.hpp"

namespace hexapod::io {
namespace {

constexpr double kSeriesStep = 1 * units::kDeg;  // gamma and delta0 steps of the CSV series

void write_series(OutputDirectory& dir, const Design& design, const DesignAnalysis& r,
                  const AnalysisResultsContext& context) {
  const RunProvenance& origin = context.provenance;
  dir.write("forces_vs_gamma.csv",
            force_series_csv(design, origin,
                             force_series(r.nominal.forces, note_series_thetas(), kSeriesStep)));
  dir.write("resolution_vs_delta0.csv",
            resolution_series_csv(
                design, origin, ReferencePoint::kFocalPlane,
                resolution_series(design.geometry, ReferencePoint::kFocalPlane, kSeriesStep)));
  const ElasticAnalysis& e = r.elastic;
  if (e.gravity)
    dir.write("deflection_vs_gamma.csv",
              deflection_series_csv(
                  design, origin,
                  "focal-plane motion from the elastic deformation of the legs under gravity "
                  "(note Figure 8)",
                  deflection_series(e.gravity->matrix, note_series_thetas(), kSeriesStep)));
  if (e.focus_move)
    dir.write("focus_move_vs_gamma.csv",
              deflection_series_csv(
                  design, origin,
                  "change of the focal-plane motion when the camera moves " + context.focus_move +
                      " along its axis (note Figure 9)",
                  deflection_series(e.focus_move->matrix, note_series_thetas(), kSeriesStep)));
  if (e.modal) dir.write("modes.csv", modes_csv(design, origin, *e.modal));
}

// Each figure with its caption in report.md.
std::vector<std::pair<Figure, std::string>> analysis_figures(
    const Design& design, const DesignAnalysis& r, const AnalysisResultsContext& context) {
  const FigureDesign figure_design{design.name, context.design_origin};
  const ElasticAnalysis& e = r.elastic;
  std::vector<std::pair<Figure, std::string>> figures;
  for (auto& figure : layout_figures(design, figure_design)) figures.push_back(std::move(figure));
  figures.emplace_back(figure_3(r.nominal.forces, figure_design),
                       "Actuator force per unit weight at theta = 90 deg over the rotation gamma "
                       "(note Figure 3)");
  figures.emplace_back(figure_4(r.nominal.forces, figure_design),
                       "Actuator force per unit weight of legs 1 and 6 over gamma for theta = 0, "
                       "30, 45, 60, 90 deg (note Figure 4)");
  figures.emplace_back(figure_7(design.geometry, figure_design),
                       "Full error interval h/S_L at the focal plane over the ring rotation delta0 "
                       "(note Figure 7)");
  if (e.gravity)
    figures.emplace_back(figure_8(*e.gravity, figure_design,
                                  tolerance_bands(r.nominal.steps.tolerances, context.band_source)),
                         "Gravity deflection of the plane over the orientations (note Figure 8)");
  if (e.focus_move)
    figures.emplace_back(
        figure_9(*e.focus_move, e.focus_move_distance, figure_design),
        "Change of the deflection for a focus move of " + context.focus_move + " (note Figure 9)");
  if (e.modal)
    figures.emplace_back(mode_summary(*e.modal, figure_design),
                         "The vibration modes: frequencies and shapes");
  return figures;
}

}  // namespace

void write_analysis_results(OutputDirectory& dir, const Design& design,
                            const DesignAnalysis& result, const AnalysisResultsContext& context,
                            const std::string& text, const std::string& json, std::ostream& log) {
  dir.write("analysis.txt", text);
  dir.write("analysis.json", json);
  write_series(dir, design, result, context);
  std::vector<ReportFigure> report_figures;
  if (gnuplot_available()) {
    for (auto& [figure, caption] : analysis_figures(design, result, context)) {
      render_figure(figure, dir.staging_path());
      report_figures.push_back({figure.file_stem + ".png", caption});
    }
  } else {
    log << "hexapod: gnuplot is not installed, so no figures were rendered and the report has "
           "none; the CSV series are written (install it with: apt-get install gnuplot-nox)\n";
  }
  const std::string markdown = analysis_markdown(
      design, result, {context.design_origin, context.tolerance_source, context.provenance},
      report_figures);
  dir.write("report.md", markdown);
  dir.write("report.html",
            markdown_to_html(markdown, design.name + ": analysis", dir.staging_path()));
}

}  // namespace hexapod::io
