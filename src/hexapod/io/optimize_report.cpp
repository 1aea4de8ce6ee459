#include "hexapod/io/optimize_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "hexapod/analysis/analysis.hpp"
#include "hexapod/core/units.hpp"
#include "hexapod/io/check_row_text.hpp"
#include "hexapod/io/format.hpp"
#include "hexapod/io/text_wrap.hpp"

namespace hexapod::io {
namespace {

const char* kStartColors[] = {kBlue, kGreen, kMagenta, kLightBlue, kBlack};

std::string variable_text(const DesignVariable& v, double si) {
  return v.angle ? fixed(si / units::kDeg, 4) + " deg" : fixed(si / units::kMm, 3) + " mm";
}

std::string metric_text(const MetricInfo& info, const std::optional<double>& si) {
  if (!si) return "n/a";
  const double shown = *si / info.unit_si;
  const std::string number = std::string(info.unit).empty() ? fixed(shown, 4) : fixed(shown, 3);
  return std::string(info.unit).empty() ? number : number + " " + info.unit;
}

std::string change_text(const std::optional<double>& start, const std::optional<double>& end) {
  if (!start || !end || *start == 0) return "";
  const double percent = 100 * (*end - *start) / std::abs(*start);
  return std::string(percent >= 0 ? "+" : "").append(fixed(percent, 1)).append(" %");
}

bool in_objective(const OptimizationInput& input, Metric m) {
  for (const ObjectiveTerm& t : input.spec.objective.terms)
    if (t.metric == m) return true;
  return false;
}

std::string objective_words(const OptimizationInput& input) {
  std::string words = input.spec.objective.maximize ? "maximize " : "minimize ";
  const auto& terms = input.spec.objective.terms;
  for (std::size_t k = 0; k < terms.size(); ++k) {
    if (k) words += " + ";
    if (terms.size() > 1) words += fixed(terms[k].weight, 3) + " x ";
    words += metric_info(terms[k].metric).name;
    if (terms.size() > 1) words += " / start";
  }
  return words;
}

// "the lateral deflection |(x, y)|, from the alignment orientation": what max_deflection and
// focus_move_change measure (the focus-move change is absolute).
std::string measure_words(const OptimizationInput& input) {
  const DeflectionMeasure& m = input.spec.deflection;
  std::string words;
  if (m.axes == DeflectionAxes::kWeighted) {
    for (int k = 0; k < 6; ++k) {
      if (m.weights[k] == 0) continue;
      words += std::string(words.empty() ? "" : ", ") +
               (m.weights[k] == 1 ? "" : significant(m.weights[k], 4) + " ") + "|" + kAxisNames[k] +
               "|";
    }
    words = "the largest of " + words;
  } else {
    words = m.axes == DeflectionAxes::kTilt ? "the tilt |(theta_x, theta_y)|"
                                            : "the lateral deflection |(x, y)|";
  }
  if (m.absolute) return words + ", absolute";
  const Requirements& r = input.requirements;
  const double theta = r.deflection ? r.deflection->aligned_theta : 0;
  const double gamma = r.deflection ? r.deflection->aligned_gamma : 0;
  return words + ", from the alignment orientation (theta " + fixed(theta / units::kDeg, 1) +
         " deg, gamma " + turn_degrees_text(gamma, 1) + " deg)";
}

// The solver's own words (its status, the best start) only when verbose.
std::string solver_words(const OptimizationInput& input, const OptimizationResult& r,
                         bool verbose) {
  std::ostringstream out;
  out << algorithm_name(r.solve.algorithm) << ", " << input.solver.starts
      << (input.solver.starts == 1 ? " start" : " starts");
  if (r.solve.best < 0) return out.str();
  const StartResult& best = r.solve.best_start();
  if (verbose)
    out << "; best start " << best.start + 1 << ": " << best.status << " after " << best.iterations
        << " iterations (" << best.evaluations << " evaluations)";
  else
    out << "; the best " << (best.converged ? "converged" : "stopped before converging")
        << " after " << best.iterations << (best.iterations == 1 ? " iteration" : " iterations");
  return out.str();
}

bool is_row_of(const CheckRow& row, const std::string& family) {
  return row.id == family || row.id.rfind(family + ".", 0) == 0;
}

// Failing rows of the optimum's check named from their requirement, in its units.
std::vector<std::string> failing_rows_text(const CheckResult& check,
                                           const std::vector<std::string>& families) {
  std::vector<std::string> words;
  for (const CheckRow& row : check.rows) {
    if (row.status != CheckStatus::kFail) continue;
    const bool wanted =
        families.empty() || std::any_of(families.begin(), families.end(),
                                        [&](const std::string& f) { return is_row_of(row, f); });
    if (wanted) words.push_back(check_shortfall_text(row));
  }
  return words;
}

std::string joined(const std::vector<std::string>& parts, const char* separator) {
  std::string text;
  for (std::size_t k = 0; k < parts.size(); ++k) text += (k ? separator : "") + parts[k];
  return text;
}

// What the best point violates, in the requirements' units: the rows of the check for each
// violated constraint family (or, when the full check passes it at its limit, the family at the
// solver's tolerance), and each violated metric bound.
std::vector<std::string> violation_words(const OptimizationInput& input,
                                         const OptimizationResult& r) {
  std::vector<std::string> words;
  for (const ConstraintChoice& f : r.violations.families) {
    // resolution.theta_x is a check row of its own; first_mode.2 is held by the first_mode row.
    const std::string rows_of = f.family == ConstraintFamily::kFirstMode
                                    ? constraint_family_name(f.family)
                                    : constraint_name(f);
    const std::vector<std::string> rows = failing_rows_text(r.optimum.check, {rows_of});
    if (rows.empty())
      words.push_back(constraint_name(f) +
                      " at its limit, within the solver's tolerance (the check passes it)");
    words.insert(words.end(), rows.begin(), rows.end());
  }
  for (const int b : r.violations.metric_bounds) {
    const MetricBound& bound = input.spec.metric_bounds[b];
    const MetricInfo info = metric_info(input.spec, bound.metric);
    const std::optional<double>& value = r.optimum.metrics[metric_index(bound.metric)];
    std::string text = std::string(info.name) + " " + metric_text(info, value);
    if (bound.min) text += ", required >= " + metric_text(info, bound.min);
    if (bound.max) text += ", allowed <= " + metric_text(info, bound.max);
    words.push_back(text);
  }
  return words;
}

struct Table {
  std::vector<std::vector<std::string>> rows;
  std::string text() const {
    std::vector<std::size_t> width;
    for (const auto& row : rows)
      for (std::size_t c = 0; c < row.size(); ++c) {
        if (width.size() <= c) width.push_back(0);
        width[c] = std::max(width[c], row[c].size());
      }
    std::ostringstream out;
    for (const auto& row : rows) {
      std::string line;
      for (std::size_t c = 0; c < row.size(); ++c) {
        const int w = static_cast<int>(width[c]);
        line += (c == 0 ? pad_right(row[c], w) : pad_left(row[c], w)) + "  ";
      }
      while (!line.empty() && line.back() == ' ') line.pop_back();
      out << line << "\n";
    }
    return out.str();
  }
  std::string markdown() const {
    std::ostringstream out;
    for (std::size_t r = 0; r < rows.size(); ++r) {
      out << "|";
      for (const std::string& cell : rows[r]) {
        std::string escaped;
        for (char ch : cell) escaped += ch == '|' ? std::string("\\|") : std::string(1, ch);
        out << " " << escaped << " |";
      }
      out << "\n";
      if (r == 0) {
        out << "|";
        for (std::size_t c = 0; c < rows[r].size(); ++c) out << (c == 0 ? " --- |" : " ---: |");
        out << "\n";
      }
    }
    return out.str();
  }
};

Table variable_table(const OptimizationInput& input, const OptimizationResult& r) {
  Table t{{{"variable", "start", "optimum", "lower bound", "upper bound", ""}}};
  const auto& variables = design_variables(input.spec.parametrization);
  for (const VariableBound& b : input.spec.variables) {
    const DesignVariable& v = variables[b.index];
    const double at = r.optimum.values[b.index];
    const double span = b.upper - b.lower;
    const bool at_bound = std::min(at - b.lower, b.upper - at) <= 1e-6 * span;
    t.rows.push_back({v.name, variable_text(v, r.start.values[b.index]), variable_text(v, at),
                      variable_text(v, b.lower), variable_text(v, b.upper),
                      at_bound ? "at a bound" : ""});
  }
  return t;
}

Table metric_table(const OptimizationInput& input, const OptimizationResult& r) {
  Table t{{{"metric", "start", "optimum", "change", ""}}};
  for (std::size_t k = 0; k < metric_infos().size(); ++k) {
    const MetricInfo info = metric_info(input.spec, metric_infos()[k].metric);
    if (!reported_metric(input.spec, info.metric)) continue;
    if (!r.start.metrics[k] && !r.optimum.metrics[k]) continue;
    t.rows.push_back({info.name, metric_text(info, r.start.metrics[k]),
                      metric_text(info, r.optimum.metrics[k]),
                      change_text(r.start.metrics[k], r.optimum.metrics[k]),
                      in_objective(input, info.metric) ? "objective" : ""});
  }
  return t;
}

Table check_table(const OptimizationResult& r) {
  Table t{{{"requirement", "required", "start", "optimum", "margin", "result"}}};
  for (std::size_t k = 0; k < r.optimum.check.rows.size(); ++k) {
    const CheckRow& row = r.optimum.check.rows[k];
    const CheckRow* before = nullptr;
    for (const CheckRow& s : r.start.check.rows)
      if (s.id == row.id) before = &s;
    t.rows.push_back({row.id, check_required_text(row),
                      before ? check_value_text(before->achieved, *before) : "",
                      check_value_text(row.achieved, row), check_margin_text(row),
                      check_status_text(row.status)});
  }
  return t;
}

const char* kNotes =
    "Metrics are re-evaluated exactly at the optimum (no smoothing), at the nominal pose and the "
    "corners of the range of motion; the check uses its full sample of the range. allowed_step "
    "is the allowed actuator step, the worst over the nominal pose and the box's corners (check: "
    "the worst over its full sample; analyze: at the nominal pose).\n";

}  // namespace

std::string check_shortfall_text(const CheckRow& row) {
  const bool at_most = row.sense == Sense::kAtMost;
  return check_requirement_text(row) + " is " + check_value_text(row.achieved, row) +
         (at_most ? ", allowed " : ", required ") + check_required_text(row) +
         (at_most ? ": exceeded" : ": not reached");
}

std::string optimize_outcome(const OptimizationInput& input, const OptimizationResult& r) {
  if (r.solve.best < 0) return "no start could be evaluated by the solver";
  if (r.success())
    return "the solver converged, the point meets every constraint, and the optimized design "
           "passes every requirement of the check";
  std::vector<std::string> why;
  std::vector<std::string> worded;
  if (!r.feasible) {
    worded = violation_words(input, r);
    why.push_back("NOT feasible: " +
                  (worded.empty() ? std::string("the solver's bound on the objective is behind it")
                                  : joined(worded, "; ")));
  }
  if (!r.converged) why.push_back("the solver stopped before converging");
  if (r.optimum.check.verdict == CheckVerdict::kFail) {
    std::vector<std::string> more;
    for (const std::string& row : failing_rows_text(r.optimum.check, {}))
      if (std::find(worded.begin(), worded.end(), row) == worded.end()) more.push_back(row);
    if (!more.empty()) why.push_back("fails the check: " + joined(more, "; "));
  } else if (r.optimum.check.verdict == CheckVerdict::kIncomplete) {
    why.push_back("the check is incomplete (" + check_verdict(r.optimum.check) + ")");
  }
  return joined(why, "; ");
}

std::string optimize_verdict(const OptimizationInput& input, const OptimizationResult& r) {
  if (r.solve.best < 0) return "FAILED: " + optimize_outcome(input, r);
  if (r.success()) return "OPTIMAL: " + optimize_outcome(input, r);
  return "NOT OPTIMAL: best point found; " + optimize_outcome(input, r);
}

std::string infeasible_start_text(const OptimizationInput& input, const InfeasibleStart& refusal) {
  OptimizationResult at_start;
  at_start.optimum = refusal.start;
  at_start.violations = refusal.violations;
  const std::vector<std::string> worded = violation_words(input, at_start);
  return "the starting design violates the problem's constraints" +
         (worded.empty() ? std::string() : " (" + joined(worded, "; ") + ")") +
         ", and a local solver (" + algorithm_name(input.solver.algorithm) +
         ") from one start needs a feasible one: start from a design that meets them, or search "
         "with solver.starts > 1 or isres";
}

std::string optimized_design_line(const OptimizationInput& input, const OptimizationResult& r,
                                  const std::string& problem_path) {
  if (r.success())
    return "Optimized by hexapod optimize " + problem_path +
           " (optimal: converged, feasible, passes the check)";
  return "best point found by hexapod optimize " + problem_path + ", " + optimize_outcome(input, r);
}

std::string progress_line(const OptimizationInput& input, const DesignProgress& p, bool verbose) {
  std::ostringstream out;
  if (verbose) out << "start " << p.solver.start + 1 << "/" << p.solver.starts << "  ";
  out << "iteration " << p.solver.iteration << ": ";
  if (p.metric) {
    const MetricInfo info = metric_info(input.spec, input.spec.objective.terms.front().metric);
    out << info.name << " " << metric_text(info, p.metric);
  } else {
    out << "weighted objective " << fixed(p.solver.objective, 4) << " (each metric 1 at the start)";
  }
  if (p.solver.max_violation <= input.solver.constraint_tolerance)
    out << ", constraints met";
  else
    out << ", constraints exceeded by up to " << fixed(100 * p.solver.max_violation, 2)
        << " % of their limits";
  if (verbose)
    out << "  (objective " << p.solver.objective << ", max violation " << p.solver.max_violation
        << ")";
  return out.str();
}

std::string optimize_text(const OptimizationInput& input, const OptimizationResult& r,
                          const OptimizeContext& context) {
  std::ostringstream out;
  out << wrapped("hexapod optimize: " + context.problem_name, "")
      << provenance_text(context.provenance, "") << wrapped("start: " + input.design.name, "")
      << wrapped("requirement set: " + input.requirements.name, "")
      << "objective: " << objective_words(input) << "\n"
      << (uses_deflection_measure(input.spec)
              ? wrapped("deflection measure: " + measure_words(input), "")
              : std::string())
      << wrapped("solver: " + solver_words(input, r, context.verbose), "") << "\n"
      << variable_table(input, r).text() << "\n"
      << metric_table(input, r).text() << "\n"
      << check_table(r).text() << "\n"
      << wrapped(kNotes, "") << "check of the optimum: " << check_verdict(r.optimum.check) << "\n\n"
      << wrapped(optimize_verdict(input, r), "", 100);
  if (context.verbose && !r.violations.worst.empty())
    out << wrapped(
        "solver's view of the violated constraints (scaled): " + violations_text(r.violations), "");
  return out.str();
}

std::string history_csv(const SolveResult& solve) {
  std::ostringstream out;
  out << "start,iteration,objective,max_violation\n";
  out.precision(12);
  for (const StartResult& s : solve.starts)
    for (const Progress& p : s.history)
      out << p.start + 1 << "," << p.iteration << "," << p.objective << "," << p.max_violation
          << "\n";
  return out.str();
}

Figure convergence_figure(const SolveResult& solve, const FigureDesign& design) {
  Panel objective{
      "Objective (relative to its value at the start)", "iteration", "objective", {}, {}, {}, {}};
  Panel violation{
      "Largest constraint violation (scaled)", "iteration", "violation", {}, {}, {}, {}};
  for (std::size_t k = 0; k < solve.starts.size(); ++k) {
    const StartResult& s = solve.starts[k];
    if (s.history.empty()) continue;
    const bool best = static_cast<int>(k) == solve.best;
    // Many starts: the best in red, the others in turn through a few colours.
    const char* color = best ? kRed : kStartColors[k % 5];
    Curve o{"start " + std::to_string(k + 1) + (best ? " (best)" : ""), color, {}, {}};
    Curve v = o;
    for (const Progress& p : s.history) {
      if (!std::isfinite(p.objective) || !std::isfinite(p.max_violation)) continue;
      o.x.push_back(p.iteration);
      o.y.push_back(p.objective);
      v.x.push_back(p.iteration);
      v.y.push_back(p.max_violation);
    }
    if (o.x.empty()) continue;
    objective.curves.push_back(o);
    violation.curves.push_back(v);
  }
  return Figure{"convergence", "Convergence", 2, {objective, violation}, named(design)};
}

std::string optimize_markdown(const OptimizationInput& input, const OptimizationResult& r,
                              const OptimizeContext& context,
                              const std::vector<ReportFigure>& figures) {
  std::ostringstream out;
  out << "# " << context.problem_name << "\n\n"
      << "- problem: `" << context.problem_origin << "`\n"
      << "- start: " << input.design.name << " (`" << context.design_origin << "`)\n"
      << "- requirements: " << input.requirements.name << " (`" << context.requirements_origin
      << "`)\n"
      << "- objective: " << objective_words(input) << "\n"
      << "- solver: " << solver_words(input, r, context.verbose) << "\n\n"
      << provenance_markdown(context.provenance) << "**" << optimize_verdict(input, r) << "**\n\n"
      << "## Variables\n\n"
      << variable_table(input, r).markdown() << "\n## Metrics\n\n"
      << metric_table(input, r).markdown() << "\n"
      << kNotes << "\n## Check\n\n"
      << check_table(r).markdown() << "\n"
      << check_verdict(r.optimum.check) << "\n\n"
      << "The optimized design is `design.yaml` beside this report; `hexapod check design.yaml "
         "--requirements ...` reproduces the table above.\n";
  for (const ReportFigure& f : figures)
    out << "\n![" << f.caption << "](" << f.file << ")\n\n*" << f.caption << "*\n";
  return out.str();
}

std::string pareto_text(const OptimizationInput& input, const std::vector<ParetoPoint>& points,
                        const OptimizeContext& context) {
  const ParetoSweep& sweep = *input.spec.pareto;
  const MetricInfo swept = metric_info(input.spec, sweep.metric);
  const MetricInfo objective = metric_info(input.spec, input.spec.objective.terms.front().metric);
  std::ostringstream out;
  out << wrapped("hexapod optimize: " + context.problem_name, "")
      << provenance_text(context.provenance, "") << "Pareto sweep: " << objective_words(input)
      << " with " << swept.name << (swept.aggregate == Aggregate::kMin ? " >= " : " <= ")
      << "each bound\n"
      << (uses_deflection_measure(input.spec)
              ? wrapped("deflection measure: " + measure_words(input), "")
              : std::string())
      << "\n";
  Table t{{{"bound", objective.name, swept.name, "converged", "feasible", "check"}}};
  for (const ParetoPoint& p : points) {
    t.rows.push_back(
        {metric_text(swept, p.bound),
         metric_text(objective, p.result.optimum.metrics[metric_index(objective.metric)]),
         metric_text(swept, p.result.optimum.metrics[metric_index(swept.metric)]),
         p.result.converged ? "yes" : "no", p.result.feasible ? "yes" : "no",
         p.result.check_pass ? "PASS" : "FAIL"});
  }
  out << t.text();
  return out.str();
}

std::string pareto_csv(const OptimizationInput& input, const std::vector<ParetoPoint>& points) {
  const MetricInfo swept = metric_info(input.spec, input.spec.pareto->metric);
  const MetricInfo objective = metric_info(input.spec, input.spec.objective.terms.front().metric);
  const auto column = [](const MetricInfo& info) {
    return std::string(info.name) + (std::string(info.unit).empty() ? "" : "_") + info.unit;
  };
  std::ostringstream out;
  out.precision(12);
  out << "bound_" << column(swept) << "," << column(objective) << "," << column(swept)
      << ",converged,feasible,check\n";
  // A metric the point's design cannot give is an empty cell, never a number.
  const auto cell = [&out](const std::optional<double>& value, const MetricInfo& info) {
    if (value) out << *value / info.unit_si;
  };
  for (const ParetoPoint& p : points) {
    out << p.bound / swept.unit_si << ",";
    cell(p.result.optimum.metrics[metric_index(objective.metric)], objective);
    out << ",";
    cell(p.result.optimum.metrics[metric_index(swept.metric)], swept);
    out << "," << (p.result.converged ? "yes" : "no") << "," << (p.result.feasible ? "yes" : "no")
        << "," << (p.result.check_pass ? "pass" : "fail") << "\n";
  }
  return out.str();
}

Figure pareto_figure(const OptimizationInput& input, const std::vector<ParetoPoint>& points,
                     const FigureDesign& design) {
  const MetricInfo swept = metric_info(input.spec, input.spec.pareto->metric);
  const MetricInfo objective = metric_info(input.spec, input.spec.objective.terms.front().metric);
  const auto label = [](const MetricInfo& info) {
    return std::string(info.name) + (std::string(info.unit).empty() ? "" : " (") + info.unit +
           (std::string(info.unit).empty() ? "" : ")");
  };
  Panel panel{"Pareto front (epsilon constraint)", label(swept), label(objective), {}, {}, {}, {}};
  // The front joined in the order of the sweep; the other points alone.
  Curve good{"optimal and passing the check", kBlue, {}, {}, CurveStyle::kLinesPoints};
  Curve bad{"not optimal or failing the check", kRed, {}, {}, CurveStyle::kPoints};
  for (const ParetoPoint& p : points) {
    const std::optional<double>& o = p.result.optimum.metrics[metric_index(objective.metric)];
    const std::optional<double>& s = p.result.optimum.metrics[metric_index(swept.metric)];
    if (!o || !s) continue;
    Curve& c = p.result.success() ? good : bad;
    c.x.push_back(*s / swept.unit_si);
    c.y.push_back(*o / objective.unit_si);
  }
  if (!good.x.empty()) panel.curves.push_back(good);
  if (!bad.x.empty()) panel.curves.push_back(bad);
  // The starting design, for comparison (the same for every point: the first one's start).
  if (!points.empty()) {
    const DesignEvaluation& start = points.front().result.start;
    const std::optional<double>& o = start.metrics[metric_index(objective.metric)];
    const std::optional<double>& s = start.metrics[metric_index(swept.metric)];
    if (o && s)
      panel.curves.push_back({"start: " + start.design.name,
                              kBlack,
                              {*s / swept.unit_si},
                              {*o / objective.unit_si},
                              CurveStyle::kPoints});
  }
  return Figure{"pareto", "Pareto front", 1, {panel}, named(design)};
}

}  // namespace hexapod::io
