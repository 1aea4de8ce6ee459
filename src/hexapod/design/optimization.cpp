#include "hexapod/design/optimization.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "hexapod/core/ring_geometry.hpp"

namespace hexapod {
namespace {

OptimizationResult optimize_from(const OptimizationInput& input, bool require_feasible_start,
                                 const DesignProgressCallback& progress) {
  const DesignNlp nlp(input.spec, input.design, input.requirements,
                      kBackoffPerTolerance * input.solver.constraint_tolerance);
  const std::vector<double>& x0 = nlp.start();
  if (require_feasible_start && !is_global(input.solver.algorithm) && input.solver.starts == 1) {
    NlpEvaluation e;
    if (!nlp.evaluate(x0.data(), false, &e))
      throw DesignError("the starting design cannot be evaluated");
    if (max_violation(nlp, e.constraints) > input.solver.constraint_tolerance)
      throw InfeasibleStart(evaluate_design(input, nlp.design_values(x0.data()), input.design.name),
                            design_violations(nlp, e.constraints, kReportedViolations));
  }
  OptimizationResult r;
  ProgressCallback solver_progress;
  if (progress)
    solver_progress = [&](const Progress& p) { progress({p, nlp.objective_metric(p.objective)}); };
  r.solve = solve(nlp, x0, input.solver, solver_progress);
  r.start = evaluate_design(input, nlp.design_values(x0.data()), input.design.name);
  if (r.solve.best < 0) {
    r.optimum = r.start;
    return r;
  }
  const StartResult& best = r.solve.best_start();
  r.converged = best.converged;
  r.feasible = best.max_violation <= input.solver.constraint_tolerance;
  r.optimum = evaluate_design(input, nlp.design_values(best.x.data()),
                              input.design.name + " optimized for " + input.spec.name);
  r.check_pass = r.optimum.check.verdict == CheckVerdict::kPass;
  if (!r.feasible) {
    NlpEvaluation e;
    nlp.evaluate(best.x.data(), false, &e);
    r.violations = design_violations(nlp, e.constraints, kReportedViolations);
  }
  return r;
}

}  // namespace

std::string violations_text(const Violations& v) {
  std::ostringstream text;
  for (std::size_t k = 0; k < v.worst.size(); ++k) {
    const ConstraintViolation& c = v.worst[k];
    char buffer[160];
    std::snprintf(buffer, sizeof buffer, "%s%s = %.6g, allowed [%.6g, %.6g]", k ? "; " : "",
                  c.constraint.c_str(), c.value, c.lower, c.upper);
    text << buffer;
  }
  if (v.total > static_cast<int>(v.worst.size()))
    text << " (and " << v.total - static_cast<int>(v.worst.size()) << " more)";
  return text.str();
}

Violations worst_violations(const Nlp& nlp, const std::vector<double>& g, int count) {
  std::vector<std::pair<double, int>> violated;
  for (int i = 0; i < nlp.constraints(); ++i) {
    const double v = std::max(nlp.constraint_lower()[i] - g[i], g[i] - nlp.constraint_upper()[i]);
    if (v > 0) violated.emplace_back(v, i);
  }
  std::sort(violated.begin(), violated.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first > b.first : a.second < b.second;
  });
  Violations out;
  out.total = static_cast<int>(violated.size());
  for (int k = 0; k < std::min(count, out.total); ++k) {
    const int i = violated[k].second;
    out.worst.push_back(
        {nlp.constraint_name(i), g[i], nlp.constraint_lower()[i], nlp.constraint_upper()[i]});
  }
  return out;
}

Violations design_violations(const DesignNlp& nlp, const std::vector<double>& g, int count) {
  Violations out = worst_violations(nlp, g, count);
  for (int i = 0; i < nlp.constraints(); ++i) {
    if (!(g[i] < nlp.constraint_lower()[i] || g[i] > nlp.constraint_upper()[i])) continue;
    const DesignNlp::ConstraintOrigin origin = nlp.constraint_origin(i);
    if (origin.kind == DesignNlp::ConstraintKind::kFamily) {
      const ConstraintChoice& f = nlp.spec().constraints[origin.constraint];
      if (std::find(out.families.begin(), out.families.end(), f) == out.families.end())
        out.families.push_back(f);
    } else if (origin.kind == DesignNlp::ConstraintKind::kBound) {
      if (std::find(out.metric_bounds.begin(), out.metric_bounds.end(), origin.metric_bound) ==
          out.metric_bounds.end())
        out.metric_bounds.push_back(origin.metric_bound);
    }
  }
  return out;
}

DesignEvaluation evaluate_design(const OptimizationInput& input, const std::vector<double>& values,
                                 const std::string& name) {
  DesignEvaluation e;
  e.values = values;
  e.design =
      design_at(design_basis(input.spec.parametrization, input.design), input.design, values);
  e.design.name = name;
  // One evaluation per kind: the parts of a kind are the same group's pieces.
  std::optional<MetricKind> evaluated;
  std::optional<TermSetup> setup;
  TermPieces<double> pieces;
  bool defined = false;
  for (const MetricInfo& info : metric_infos()) {
    if (evaluated != info.metric.kind) {
      evaluated = info.metric.kind;
      ProblemSpec one;
      one.parametrization = input.spec.parametrization;
      one.deflection = input.spec.deflection;
      one.objective.terms = {{info.metric, 1}};
      try {
        setup = term_setup(one, e.design, input.requirements);
        setup->exact = true;
        defined = evaluate_terms<double>(*setup, values, &pieces);
      } catch (const DesignError&) {
        defined = false;  // the design or the requirements lack this metric's data: not reported
      }
    }
    std::optional<double> value;
    if (defined) {
      const std::vector<double> selected = metric_pieces(info.metric, *setup, pieces);
      if (!selected.empty()) value = worst_piece(info.metric, selected);
    }
    e.metrics.push_back(value);
  }
  e.check = run_check(e.design, input.requirements);
  return e;
}

OptimizationResult optimize(const OptimizationInput& input,
                            const DesignProgressCallback& progress) {
  return optimize_from(input, true, progress);
}

OptimizationInput pareto_point_input(const OptimizationInput& input, double bound) {
  if (!input.spec.pareto) throw std::invalid_argument("pareto_point_input: no sweep");
  const Metric metric = input.spec.pareto->metric;
  OptimizationInput point = input;
  point.spec.pareto.reset();
  MetricBound b{metric, std::nullopt, std::nullopt};
  (metric_info(metric).aggregate == Aggregate::kMin ? b.min : b.max) = bound;
  point.spec.metric_bounds.push_back(b);
  return point;
}

std::vector<ParetoPoint> pareto_sweep(const OptimizationInput& input,
                                      const DesignProgressCallback& progress) {
  if (!input.spec.pareto) throw std::invalid_argument("pareto_sweep: the problem has no sweep");
  const ParetoSweep& sweep = *input.spec.pareto;
  std::vector<ParetoPoint> points;
  OptimizationInput step = input;
  for (int k = 0; k < sweep.points; ++k) {
    const double bound = sweep.from + (sweep.to - sweep.from) * k / (sweep.points - 1);
    step.spec = pareto_point_input(input, bound).spec;
    // The first point starts from the problem's design, each next one from the last optimum.
    OptimizationResult result = optimize_from(step, false, progress);
    if (result.solve.best >= 0) step.design = result.optimum.design;
    step.design.name = input.design.name;
    points.push_back({bound, std::move(result)});
  }
  return points;
}

}  // namespace hexapod
