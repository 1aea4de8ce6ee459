#include "hexapod/io/optimize_json.hpp"

#include <cmath>

#include "hexapod/analysis/analysis.hpp"
#include "hexapod/design/parametrization.hpp"
#include "hexapod/io/check_report.hpp"
#include "hexapod/io/run_provenance.hpp"

namespace hexapod::io {
namespace {

nlohmann::json finite_or_null(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json optional_value(const std::optional<double>& value) {
  return value ? finite_or_null(*value) : nlohmann::json(nullptr);
}

// What max_deflection and focus_move_change measure: "lateral", "tilt" or {axis: weight}.
nlohmann::json measure_entry(const DeflectionMeasure& m) {
  nlohmann::json axes;
  if (m.axes == DeflectionAxes::kWeighted) {
    axes = nlohmann::json::object();
    for (int k = 0; k < 6; ++k)
      if (m.weights[k] != 0) axes[kAxisNames[k]] = m.weights[k];
  } else {
    axes = m.axes == DeflectionAxes::kTilt ? "tilt" : "lateral";
  }
  return {{"axes", axes}, {"absolute", m.absolute}};
}

nlohmann::json problem_entry(const LoadedProblem& problem, const OptimizeContext& context) {
  nlohmann::json overrides = nlohmann::json::array();
  for (const Override& o : problem.design_overrides) overrides.push_back(o.text);
  return {{"name", context.problem_name},
          {"file", context.problem_origin},
          {"design", context.design_origin},
          {"design_overrides", overrides},
          {"requirements", context.requirements_origin},
          {"deflection_measure", measure_entry(problem.spec.deflection)}};
}

nlohmann::json solver_entry(const SolveResult& solve) {
  nlohmann::json starts = nlohmann::json::array();
  for (const StartResult& s : solve.starts)
    starts.push_back({{"start", s.start + 1},
                      {"evaluated", s.evaluated},
                      {"converged", s.converged},
                      {"status", s.status},
                      {"objective", finite_or_null(s.objective)},
                      {"max_violation", finite_or_null(s.max_violation)},
                      {"iterations", s.iterations},
                      {"evaluations", s.evaluations}});
  return {{"algorithm", algorithm_name(solve.algorithm)},
          {"best_start", solve.best >= 0 ? nlohmann::json(solve.best + 1) : nlohmann::json()},
          {"constraint_tolerance", solve.constraint_tolerance},
          {"starts", starts}};
}

nlohmann::json result_entry(const LoadedProblem& problem, const OptimizationInput& input,
                            const OptimizationResult& result, const OptimizeContext& context) {
  nlohmann::json variables = nlohmann::json::array();
  const std::vector<DesignVariable>& all = design_variables(input.spec.parametrization);
  for (std::size_t k = 0; k < all.size(); ++k) {
    bool free = false;
    for (const VariableBound& b : input.spec.variables)
      free = free || b.index == static_cast<int>(k);
    variables.push_back({{"name", all[k].name},
                         {"unit", all[k].angle ? "rad" : "m"},
                         {"free", free},
                         {"start", result.start.values.at(k)},
                         {"optimum", result.optimum.values.at(k)}});
  }
  nlohmann::json metrics = nlohmann::json::array();
  for (std::size_t m = 0; m < metric_infos().size(); ++m) {
    const MetricInfo info = metric_info(input.spec, metric_infos()[m].metric);
    if (!reported_metric(input.spec, info.metric)) continue;
    const auto value = [&](const DesignEvaluation& e) {
      return m < e.metrics.size() ? optional_value(e.metrics[m]) : nlohmann::json(nullptr);
    };
    metrics.push_back({{"name", info.name},
                       {"display_unit_si", info.unit_si},
                       {"display_unit", info.unit},
                       {"start", value(result.start)},
                       {"optimum", value(result.optimum)}});
  }
  nlohmann::json worst = nlohmann::json::array();
  for (const ConstraintViolation& v : result.violations.worst)
    worst.push_back(
        {{"constraint", v.constraint}, {"value", v.value}, {"lower", v.lower}, {"upper", v.upper}});
  const CheckContext check_context{"the optimum of " + problem.path, context.requirements_origin};
  return {{"verdict", optimize_verdict(input, result)},
          {"success", result.success()},
          {"converged", result.converged},
          {"feasible", result.feasible},
          {"check_pass", result.check_pass},
          {"solver", solver_entry(result.solve)},
          {"variables", variables},
          {"metrics", metrics},
          {"violations", {{"total", result.violations.total}, {"worst", worst}}},
          {"check", check_json(result.optimum.check, check_context)}};
}

}  // namespace

nlohmann::json optimize_json(const LoadedProblem& problem, const OptimizationInput& input,
                             const OptimizationResult& result, const OptimizeContext& context) {
  nlohmann::json out = {{"problem", problem_entry(problem, context)},
                        {"provenance", provenance_json(context.provenance)}};
  out.update(result_entry(problem, input, result, context));
  return out;
}

nlohmann::json pareto_json(const LoadedProblem& problem, const OptimizationInput& input,
                           const std::vector<ParetoPoint>& points, const OptimizeContext& context) {
  nlohmann::json list = nlohmann::json::array();
  for (const ParetoPoint& p : points) {
    nlohmann::json point = {{"bound", p.bound}};
    point.update(result_entry(problem, pareto_point_input(input, p.bound), p.result, context));
    list.push_back(point);
  }
  return {{"problem", problem_entry(problem, context)},
          {"provenance", provenance_json(context.provenance)},
          {"pareto", list}};
}

}  // namespace hexapod::io
