#include "hexapod/io/optimize_results.hpp"

#include "hexapod/io/design_writer.hpp"
#include "hexapod/io/figure_style.hpp"
#include "hexapod/io/input_file.hpp"
#include "hexapod/io/plot.hpp"

namespace hexapod::io {
namespace {

// The optimized design's file: the starting design's text with the rings replaced.
std::string optimized_design_yaml(const LoadedProblem& problem, const DesignEvaluation& e,
                                  const std::string& what) {
  return ring_design_yaml(read_input_file(problem.design_path, TextFormat::kYaml), e.design.name,
                          "hexapod optimize " + problem.path, *e.design.rings,
                          {"Optimized by hexapod optimize " + problem.path + " (" + what + ")",
                           "from the starting design " + problem.design_path,
                           "against the requirements " + problem.requirements_path,
                           "payload and legs as in the starting design"});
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
  dir.write("design.yaml", optimized_design_yaml(problem, result.optimum, "optimum"));
  dir.write("history.csv", history_csv(result.solve));
  dir.write("optimize.txt", text);
  dir.write("report.md", optimize_markdown(input, result, context, figures));
}

void write_pareto_results(OutputDirectory& dir, const LoadedProblem& problem,
                          const OptimizationInput& input, const std::vector<ParetoPoint>& points,
                          const OptimizeContext& context, const std::string& text) {
  std::vector<ReportFigure> figures;
  render_optional(pareto_figure(input, points, problem_figure_design(problem)), dir, "Pareto front",
                  &figures);
  dir.write("pareto.csv", pareto_csv(input, points));
  dir.write("pareto.txt", text);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const std::string name = "pareto-" + std::to_string(k + 1);
    dir.write(name + ".yaml", optimized_design_yaml(problem, points[k].result.optimum,
                                                    "Pareto point " + std::to_string(k + 1)));
    dir.write(name + ".txt", optimize_text(input, points[k].result, context));
  }
  dir.write("report.md", "# " + problem.spec.name + "\n\n```\n" + text + "```\n\n" +
                             (figures.empty() ? "" : "![Pareto front](pareto.png)\n"));
}

}  // namespace hexapod::io
