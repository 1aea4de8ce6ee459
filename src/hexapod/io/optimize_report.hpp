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
  RunProvenance provenance{};  // the inputs read, the overrides, the command, version, revision
  bool verbose = false;        // add the solver's words: its status, the best start, the
                               // violated constraints in its names and scaling
};

// A failing check row from its requirement, in its units: "first eigenfrequency is 44.21 Hz,
// required >= 80.00 Hz: not reached", "actuator load is 30521 N, allowed <= 25000 N: exceeded".
std::string check_shortfall_text(const CheckRow& row);

// What came of the run, in the requirements' units: "the solver converged, ...", or each of what
// failed ("NOT feasible: " and each violated requirement or metric bound; "the solver stopped
// before converging"; "fails the check: " and its failing rows).
std::string optimize_outcome(const OptimizationInput& input, const OptimizationResult& result);
// One line: "OPTIMAL: " or "NOT OPTIMAL: best point found; " and the outcome, or "FAILED: no
// start could be evaluated by the solver".
std::string optimize_verdict(const OptimizationInput& input, const OptimizationResult& result);
// Why a local solver refused the start, in the requirements' units, and what to do: "the starting
// design violates the problem's constraints (first_mode 35.59 Hz, required >= 60.00 Hz), and a
// local solver (slsqp) from one start needs a feasible one: start from a design that meets them,
// or search with solver.starts > 1 or isres".
std::string infeasible_start_text(const OptimizationInput& input, const InfeasibleStart& refusal);
// The first line of the optimized design's file: "Optimized by hexapod optimize P (optimal: ...)"
// or "best point found by hexapod optimize P, NOT feasible: ...".
std::string optimized_design_line(const OptimizationInput& input, const OptimizationResult& result,
                                  const std::string& problem_path);
// A progress line: "iteration 10: max_force_per_weight 0.5712, constraints met"; verbose adds the
// start and the solver's scaled objective and violation.
std::string progress_line(const OptimizationInput& input, const DesignProgress& progress,
                          bool verbose);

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
