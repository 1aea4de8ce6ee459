#include "hexapod/io/analysis_results.hpp"

#include <vector>

#include "hexapod/analysis/series.hpp"
#include "hexapod/core/units.hpp"
#include "hexapod/io/elastic_figures.hpp"
#include "hexapod/io/force_figures.hpp"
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

std::vector<Figure> analysis_figures(const Design& design, const DesignAnalysis& r,
                                     const AnalysisResultsContext& context) {
  const FigureDesign figure_design{design.name, context.design_origin};
  const ElasticAnalysis& e = r.elastic;
  std::vector<Figure> figures = {figure_3(r.nominal.forces, figure_design),
                                 figure_4(r.nominal.forces, figure_design),
                                 figure_7(design.geometry, figure_design)};
  if (e.gravity)
    figures.push_back(
        figure_8(*e.gravity, figure_design,
                 tolerance_bands(r.nominal.steps.tolerances, context.tolerance_source)));
  if (e.focus_move)
    figures.push_back(figure_9(*e.focus_move, e.focus_move_distance, figure_design));
  if (e.modal) figures.push_back(mode_summary(*e.modal, figure_design));
  return figures;
}

}  // namespace

void write_analysis_results(OutputDirectory& dir, const Design& design,
                            const DesignAnalysis& result, const AnalysisResultsContext& context,
                            const std::string& text, const std::string& json, std::ostream& log) {
  dir.write("analysis.txt", text);
  dir.write("analysis.json", json);
  write_series(dir, design, result, context);
  if (gnuplot_available()) {
    for (const Figure& figure : analysis_figures(design, result, context))
      render_figure(figure, dir.staging_path());
  } else {
    log << "hexapod: gnuplot is not installed, so no figures were rendered; the CSV series "
           "are written (install it with: apt-get install gnuplot-nox)\n";
  }
}

}  // namespace hexapod::io
