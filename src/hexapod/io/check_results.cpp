#include "hexapod/io/check_results.hpp"

#include <optional>
#include <utility>
#include <vector>

#include "hexapod/io/check_figures.hpp"
#include "hexapod/io/elastic_figures.hpp"
#include "hexapod/io/force_figures.hpp"
#include "hexapod/io/html_report.hpp"
#include "hexapod/io/layout_figures.hpp"
#include "hexapod/io/plot.hpp"

namespace hexapod::io {
namespace {

// Each figure with its caption in report.md.
std::vector<std::pair<Figure, std::string>> check_report_figures(const Design& design,
                                                                 const Requirements& requirements,
                                                                 const CheckResult& result,
                                                                 const CheckContext& context) {
  const FigureDesign figure_design{result.design_name, context.design_origin};
  std::vector<std::pair<Figure, std::string>> figures;
  for (auto& figure : layout_figures(design, figure_design)) figures.push_back(std::move(figure));
  if (result.range) {
    figures.emplace_back(check_legs_figure(*result.range, requirements.stroke, figure_design),
                         "Leg length change at every pose evaluated in the range of motion");
    figures.emplace_back(check_scales_figure(*result.range, figure_design),
                         "The largest scale of each required range that fits");
  }
  figures.emplace_back(figure_3(result.nominal.forces, figure_design),
                       "Actuator force per unit weight over the telescope's orientations "
                       "(note Figure 3)");
  if (result.elastic.gravity) {
    // The limits the check applied to the deflection, else the tolerances.
    std::optional<DeflectionBands> bands = check_deflection_bands(result, requirements.plane);
    if (!bands && requirements.tolerances)
      bands = tolerance_bands({requirements.plane, requirements.tolerances->half_width},
                              source_kind_name(requirements.tolerances->provenance.kind));
    figures.emplace_back(figure_8(*result.elastic.gravity, figure_design, bands),
                         "Gravity deflection of the plane over the orientations (note Figure 8)");
  }
  return figures;
}

}  // namespace

void write_check_results(OutputDirectory& dir, const Design& design,
                         const Requirements& requirements, const CheckResult& result,
                         const CheckContext& context, const std::string& text,
                         const std::string& json, std::ostream& log) {
  dir.write("check.txt", text);
  dir.write("check.json", json);
  std::vector<ReportFigure> report_figures;
  if (gnuplot_available()) {
    for (auto& [figure, caption] : check_report_figures(design, requirements, result, context)) {
      render_figure(figure, dir.staging_path());
      report_figures.push_back({figure.file_stem + ".png", caption});
    }
  } else {
    log << "hexapod: gnuplot is not installed, so the report has no figures (install it "
           "with: apt-get install gnuplot-nox)\n";
  }
  const std::string markdown = check_markdown(result, context, report_figures);
  dir.write("report.md", markdown);
  dir.write("report.html",
            markdown_to_html(markdown, result.design_name + " against " + result.requirements_name,
                             dir.staging_path()));
}

}  // namespace hexapod::io
