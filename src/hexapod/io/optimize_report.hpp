// The report of `hexapod optimize` (design/optimization.hpp): every free variable and every metric
// at the start and at the optimum, the check of both designs row by row (achieved value and
// margin), the solver's status and the verdict; as text, as Markdown (report.md, with the
// convergence figure), and the iteration history as CSV (history.csv); a Pareto sweep adds
// pareto.csv and its figure. The CSV columns: docs/formats.md, "Problem files (YAML)".
#pragma once

#include <string>
#include <vector>

#include "hexapod/design/optimization.hpp"
#include "hexapod/io/check_report.hpp"
#include "hexapod/io/figure_style.hpp"
#include "hexapod/io/plot.hpp"
#include "hexapod/io/run_provenance.hpp"

namespace hexapod::io {

struct OptimizeContext {
  std::string problem_name;
  std::string problem_origin;       // the problem file as given
  std::string design_origin;        // the starting design's file
  std::string requirements_origin;  // the requirement set's file
  RunProvenance provenance;  // the inputs read, the overrides, the command, version, revision
};

// One line: "OPTIMAL: the solver converged (STATUS), ...", "NOT OPTIMAL: " and each of what
// failed (the solver did not converge, the worst violated constraints, the check), or "FAILED: no
// start could be evaluated by the solver".
std::string optimize_verdict(const OptimizationResult& result);

std::string optimize_text(const OptimizationInput& input, const OptimizationResult& result,
                          const OptimizeContext& context);
std::string history_csv(const SolveResult& solve);
// The objective and the largest violation against the iteration, one curve per start.
Figure convergence_figure(const SolveResult& solve, const FigureDesign& design);
std::string optimize_markdown(const OptimizationInput& input, const OptimizationResult& result,
                              const OptimizeContext& context,
                              const std::vector<ReportFigure>& figures);

std::string pareto_text(const OptimizationInput& input, const std::vector<ParetoPoint>& points,
                        const OptimizeContext& context);
std::string pareto_csv(const OptimizationInput& input, const std::vector<ParetoPoint>& points);
Figure pareto_figure(const OptimizationInput& input, const std::vector<ParetoPoint>& points,
                     const FigureDesign& design);

}  // namespace hexapod::io
