// The JSON of `hexapod optimize` (--json, and optimize.json in its results directory): the
// problem and its files (with the --set overrides of the starting design), the solver's status
// per start, the verdict, every design variable and every metric at the start and at the optimum,
// the worst violated constraints and the check of the optimum (io/check_report.hpp's JSON).
// Values in SI units (m, rad, N, Hz, ...), named by each entry's "unit"; a value the design
// cannot give is null. A Pareto sweep: one such result per point with its bound. An object at the
// top, so that keys can be added.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "hexapod/design/optimization.hpp"
#include "hexapod/io/optimize_report.hpp"
#include "hexapod/io/problem_loader.hpp"

namespace hexapod::io {

nlohmann::json optimize_json(const LoadedProblem& problem, const OptimizationInput& input,
                             const OptimizationResult& result, const OptimizeContext& context);

nlohmann::json pareto_json(const LoadedProblem& problem, const OptimizationInput& input,
                           const std::vector<ParetoPoint>& points, const OptimizeContext& context);

}  // namespace hexapod::io
