// The results directory of `hexapod optimize` (filled into an io/output_dir.hpp directory, which
// the caller commits): design.yaml (the optimum as a ring design that analyze and check load,
// io/design_writer.hpp), history.csv, optimize.txt (the text as given) and report.md
// (io/optimize_report.hpp) with the convergence figure and the optimum's layout, the note's
// Figures 1 and 2 with the starting design faint and dashed under it (io/layout_figures.hpp); for a
// Pareto sweep pareto.csv, pareto.txt, one pareto-K.yaml and pareto-K.txt per point and report.md
// with the front's figure. Figures only when gnuplot is installed.
#pragma once

#include <string>
#include <vector>

#include "hexapod/design/optimization.hpp"
#include "hexapod/io/optimize_report.hpp"
#include "hexapod/io/output_dir.hpp"
#include "hexapod/io/problem_loader.hpp"

namespace hexapod::io {

// Throws InputError (a file that cannot be written, gnuplot failing).
void write_optimize_results(OutputDirectory& dir, const LoadedProblem& problem,
                            const OptimizationInput& input, const OptimizationResult& result,
                            const OptimizeContext& context, const std::string& text);

void write_pareto_results(OutputDirectory& dir, const LoadedProblem& problem,
                          const OptimizationInput& input, const std::vector<ParetoPoint>& points,
                          const OptimizeContext& context, const std::string& text);

}  // namespace hexapod::io
