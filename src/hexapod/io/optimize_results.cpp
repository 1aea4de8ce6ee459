#include "hexapod/io/optimize_results.hpp"

#include "hexapod/io/design_loader.hpp"
#include "hexapod/io/design_writer.hpp"
#include "hexapod/io/figure_style.hpp"
#include "hexapod/io/layout_figures.hpp"
#include "hexapod/io/optimize_report.hpp"
#include "hexapod/io/plot.hpp"

namespace hexapod::io {
namespace {

// The optimized design's file: the starting design's text with the rings replaced, headed by
// what came of the run (optimize_report.hpp, optimized_design_line).
std::string optimized_design_yaml(const LoadedProblem& problem, const DesignEvaluation& e,
                                  const std::string& verdict_line, const OptimizeContext& context) {
  std::string start = problem.design_path;
  for (const Override& o : problem.design_overrides) start += " --set " + o.text;
  const std::string start_yaml = design_text_with_overrides(
      problem.design_text, problem.design_path, problem.design_overrides);
  const std::string source = "hexapod optimize " + problem.path;
  const std::vector<std::string> header =
      with_provenance({verdict_line, "from the starting design " + start,
                       "against the requirements " + problem.requirements_path,
                       "payload and legs as in the starting design"},
                      context.provenance);
  if (e.design.rings)
    return ring_design_yaml(start_yaml, e.design.name, source, *e.design.rings, header);
  return joints_design_yaml(start_yaml, e.design.name, source, e.design.geometry, e.design.readings,
                            header, e.design.reference_points_given);
}

// Renders the figure into the directory when gnuplot is installed and lists it for report.md.
void render_optional(const Figure& figure, OutputDirectory& dir, const std::string& caption,
                     std::vector<ReportFigure>* figures) {
  if (!gnuplot_available()) return;
  render_figure(figure, dir.staging_path());
  figures->push_back({figure.file_stem + ".png", caption});
}

FigureDesign problem_figure_design(const LoadedProblem& problem) {
  return {problem.spec.name, problem.path};
}

}  // namespace

void write_optimize_results(OutputDirectory& dir, const LoadedProblem& problem,
                            const OptimizationInput& input, const OptimizationResult& result,
                            const OptimizeContext& context, const std::string& text) {
  std::vector<ReportFigure> figures;
  render_optional(convergence_figure(result.solve, problem_figure_design(problem)), dir,
                  "Convergence: the objective and the largest constraint violation per iteration",
                  &figures);
  for (const auto& [figure, caption] :
       layout_figures(result.optimum.design, problem_figure_design(problem), &input.design))
    render_optional(figure, dir, caption, &figures);
  dir.write("design.yaml",
            optimized_design_yaml(problem, result.optimum,
                                  optimized_design_line(input, result, problem.path), context));
  dir.write("history.csv",
            provenance_comment_block(context.provenance) + history_csv(result.solve));
  dir.write("optimize.txt", text);
  dir.write("report.md", optimize_markdown(input, result, context, figures));
}

void write_pareto_results(OutputDirectory& dir, const LoadedProblem& problem,
                          const OptimizationInput& input, const std::vector<ParetoPoint>& points,
                          const OptimizeContext& context, const std::string& text) {
  std::vector<ReportFigure> figures;
  render_optional(pareto_figure(input, points, problem_figure_design(problem)), dir, "Pareto front",
                  &figures);
  dir.write("pareto.csv", provenance_comment_block(context.provenance) + pareto_csv(input, points));
  dir.write("pareto.txt", text);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const std::string name = "pareto-" + std::to_string(k + 1);
    const OptimizationInput point = pareto_point_input(input, points[k].bound);
    dir.write(name + ".yaml", optimized_design_yaml(
                                  problem, points[k].result.optimum,
                                  "Pareto point " + std::to_string(k + 1) + ": " +
                                      optimized_design_line(point, points[k].result, problem.path),
                                  context));
    dir.write(name + ".txt", optimize_text(point, points[k].result, context));
  }
  dir.write("report.md", "# " + problem.spec.name + "\n\n" +
                             provenance_markdown(context.provenance) + "```\n" + text + "```\n\n" +
                             (figures.empty() ? "" : "![Pareto front](pareto.png)\n"));
}

}  // namespace hexapod::io
