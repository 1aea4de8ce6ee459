#include "hexapod/io/problem_loader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "hexapod/analysis/analysis.hpp"
#include "hexapod/core/units.hpp"
#include "hexapod/design/term_family.hpp"
#include "hexapod/io/design_loader.hpp"
#include "hexapod/io/format.hpp"
#include "hexapod/io/input_file.hpp"
#include "hexapod/io/input_limits.hpp"
#include "hexapod/io/quoted.hpp"
#include "hexapod/io/requirements_loader.hpp"
#include "hexapod/io/yaml_document.hpp"

namespace hexapod::io {
namespace {

constexpr std::string_view kParametrizations[] = {"symmetric", "free", "joints",
                                                  "symmetric_joints"};  // Parametrization
constexpr int kParametrizationCount = 4;
constexpr std::string_view kObjectiveKeys[] = {"minimize", "maximize"};
constexpr std::string_view kTermKeys[] = {"metric", "weight"};
constexpr std::string_view kBoundKeys[] = {"metric", "min", "max"};
constexpr std::string_view kParetoKeys[] = {"metric", "from", "to", "points"};
constexpr std::string_view kSolverKeys[] = {
    "algorithm",       "polish", "starts", "seed", "tolerance", "constraint_tolerance",
    "max_evaluations", "threads"};
// The variables the design file requires to be positive (io/design_loader.cpp).
constexpr std::string_view kPositiveVariables[] = {"motion_ring_radius", "fixed_ring_radius",
                                                   "plate_separation", "joint_plane_separation"};

constexpr ConstraintFamily kLastFamily = ConstraintFamily::kFocusMove;
constexpr std::string_view kMeasureKeys[] = {"axes", "absolute"};
constexpr std::string_view kPairMeasures[] = {"lateral", "tilt"};  // DeflectionAxes
constexpr Algorithm kLastAlgorithm = Algorithm::kIsres;

std::vector<std::string_view> metric_names() {
  std::vector<std::string_view> names;
  for (const MetricInfo& info : metric_infos()) names.push_back(info.name);
  return names;
}

// The metrics as an error lists them: a parameterised kind once, "h_per_S_L.<axis>".
std::string metric_list() {
  std::vector<std::string> names;
  for (const MetricInfo& info : metric_infos()) {
    if (info.metric.part == kWhole) {
      names.push_back(info.name);
    } else if (info.metric.part == 0) {
      const std::string kind = info.name.substr(0, info.name.find('.'));
      names.push_back(kind +
                      (metric_parts(info.metric.kind) == PartKind::kAxis ? ".<axis>" : ".<1-6>"));
    }
  }
  return join(std::vector<std::string_view>(names.begin(), names.end()));
}

std::vector<std::string_view> family_names() {
  std::vector<std::string_view> names;
  for (int f = 0; f <= static_cast<int>(kLastFamily); ++f)
    names.push_back(constraint_family_name(static_cast<ConstraintFamily>(f)));
  return names;
}

// Every constraint a file may name: the families, and the parts of those that have them
// ("resolution.theta_x", "first_mode.2").
std::vector<std::string> choice_names() {
  std::vector<std::string> names;
  for (int f = 0; f <= static_cast<int>(kLastFamily); ++f) {
    const auto family = static_cast<ConstraintFamily>(f);
    names.push_back(constraint_family_name(family));
    if (family_parts(family) == PartKind::kNone) continue;
    for (int part = 0; part < 6; ++part) names.push_back(constraint_name({family, part}));
  }
  return names;
}

std::vector<std::string_view> algorithm_names() {
  std::vector<std::string_view> names;
  for (int a = 0; a <= static_cast<int>(kLastAlgorithm); ++a)
    names.push_back(algorithm_name(static_cast<Algorithm>(a)));
  return names;
}

std::vector<std::string_view> variable_names(Parametrization p) {
  std::vector<std::string_view> names;
  for (const DesignVariable& v : design_variables(p)) names.push_back(v.name);
  return names;
}

std::string parametrization_name(Parametrization p) {
  return std::string(kParametrizations[static_cast<int>(p)]);
}

// One of `names`, as its index; else "unknown WHAT 'x', did you mean 'y'? (LIST: ...)", the
// names listed as `listed` says (all of them when it is empty).
std::size_t read_name(const Document& doc, const Value& value, Keys names, std::string_view what,
                      std::string_view list, const std::string& listed = "") {
  const std::string text = read_text(doc, value);
  const auto found = std::find(names.begin(), names.end(), text);
  if (found != names.end()) return static_cast<std::size_t>(found - names.begin());
  doc.fail(value.place, "unknown " + std::string(what) + " " + quote_value(text) +
                            did_you_mean(text, names) + " (" + std::string(list) + ": " +
                            (listed.empty() ? join(names) : listed) + ")");
}

Metric read_metric(const Document& doc, const Value& value) {
  return metric_infos()[read_name(doc, value, metric_names(), "metric", "metrics", metric_list())]
      .metric;
}

Algorithm read_algorithm(const Document& doc, const Value& value) {
  return static_cast<Algorithm>(
      read_name(doc, value, algorithm_names(), "algorithm", "algorithms"));
}

// An integer in [min, max] (starts, seed, points, ...).
std::int64_t read_integer(const Document& doc, const Value& value, std::int64_t min,
                          std::int64_t max) {
  const std::string text = read_text(doc, value);
  std::int64_t n = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), n);
  if (error == std::errc::invalid_argument || end != text.data() + text.size())
    doc.fail(value.place, "expected an integer, got " + describe(value.node));
  if (error == std::errc::result_out_of_range || n > max)
    doc.fail(value.place,
             "must be at most " + std::to_string(max) + ", got " + describe(value.node));
  if (n < min)
    doc.fail(value.place,
             "must be at least " + std::to_string(min) + ", got " + describe(value.node));
  return n;
}

// An integer in [min, max] that a CLI option may also give (io/input_limits.hpp).
int read_int(const Document& doc, const Value& value, int min, int max) {
  return static_cast<int>(read_integer(doc, value, min, max));
}

// The dimension of a metric's values in files, from its display unit in the problem.
Dimension metric_dimension(const ProblemSpec& spec, Metric m) {
  const std::string_view unit = metric_info(spec, m).unit;
  if (unit.empty()) return Dimension::kDimensionless;
  if (unit == "um") return Dimension::kLength;
  if (unit == "arcsec") return Dimension::kAngle;
  if (unit == "Hz") return Dimension::kFrequency;
  if (unit == "mm") return Dimension::kLength;
  if (unit == "um/um") return Dimension::kDimensionless;
  if (unit == "arcsec/um") return Dimension::kAnglePerLength;
  throw std::logic_error("metric_dimension: no dimension for the unit '" + std::string(unit) + "'");
}

// "612.5 mm", "10 deg": a variable's SI value as messages show it.
std::string variable_text(double si, bool angle) {
  return significant(si / (angle ? units::kDeg : units::kMm), 10) + (angle ? " deg" : " mm");
}

// --- What the constraint families and the metrics need -------------------------------------

// Fails at `place` when a metric's or a constraint family's entry (design/term_families.hpp)
// needs a datum that the design and the requirement set do not give, naming the file to add it to:
// "the load constraint needs payload.mass in the design d.yaml".
void check_needs(const Document& doc, const Place& place, const LoadedProblem& problem,
                 const TermFamily<double>& family) {
  const std::optional<TermDatum> missing =
      first_missing(family, problem.design, problem.requirements);
  if (!missing) return;
  doc.fail(place,
           term_user(family) + " needs " + term_datum_name(*missing) +
               (in_design(*missing) ? " in the design " + problem.design_path
                                    : " in the requirement set " + problem.requirements_path));
}

// --- The blocks ------------------------------------------------------------------------------

// A file named at `value`, relative to `base_dir`, loaded by `load`; an error in it is reported
// at the key that names it.
template <typename Loaded, typename Load>
Loaded load_named_file(const Document& doc, const Value& value, const std::string& base_dir,
                       std::string_view what, Load load, std::string* resolved) {
  const std::string file = read_text(doc, value);
  if (file.empty()) doc.fail(value.place, "must not be empty");
  *resolved = (std::filesystem::path(base_dir) / file).lexically_normal().string();
  try {
    return load(*resolved);
  } catch (const InputError& e) {
    doc.fail(value.place, "cannot load the " + std::string(what) + ": " + e.what());
  }
}

// The variables a key of `variables` names: the one of that name, or a group: every variable
// whose name continues the key with "[" or "." ("base_joints", "platform_joints[2]",
// "motion_ring_angles"), and "joints" for both joint sides.
std::vector<int> selected_variables(const std::vector<std::string_view>& names,
                                    const std::string& key) {
  std::vector<int> selected;
  const auto continues = [](std::string_view name, std::string_view prefix) {
    return name.size() > prefix.size() && name.substr(0, prefix.size()) == prefix &&
           (name[prefix.size()] == '[' || name[prefix.size()] == '.');
  };
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == key || continues(names[i], key) ||
        (key == "joints" &&
         (continues(names[i], "base_joints") || continues(names[i], "platform_joints"))))
      selected.push_back(static_cast<int>(i));
  return selected;
}

// Fails at an unknown variable key, naming the parametrization that has it if one does.
[[noreturn]] void fail_unknown_variable(const Document& doc, const Place& place,
                                        const std::string& key, Parametrization p) {
  for (int other = 0; other < kParametrizationCount; ++other) {
    const Parametrization q = static_cast<Parametrization>(other);
    if (q != p && !selected_variables(variable_names(q), key).empty())
      doc.fail(place, key + " is a variable of the " + parametrization_name(q) +
                          " parametrization (this problem's is " + parametrization_name(p) + ")");
  }
  const std::vector<std::string_view> names = variable_names(p);
  doc.fail(place, "unknown variable " + quote_value(key) + did_you_mean(key, names) +
                      " (variables of the " + parametrization_name(p) +
                      " parametrization: " + join(names) + ")");
}

// Each entry frees a variable within [lower, upper], or a variable or group within a box
// "+-half-width" about the design's values.
std::vector<VariableBound> read_variables(const Document& doc, const Value& value,
                                          Parametrization p, std::vector<double>* start) {
  const Mapping map(doc, value);
  const std::vector<DesignVariable>& variables = design_variables(p);
  const std::vector<std::string_view> names = variable_names(p);
  if (map.entries().empty())
    doc.fail(value.place, "give at least one variable or group to free (" + join(names) + ")");
  std::vector<VariableBound> bounds;
  std::vector<std::string> freed_by(names.size());
  for (const Mapping::Entry& entry : map.entries()) {
    const Place key_place = {entry.value.place.path, entry.key_mark};
    const std::vector<int> selected = selected_variables(names, entry.key);
    if (selected.empty()) fail_unknown_variable(doc, key_place, entry.key, p);
    const bool box = entry.value.node.IsScalar();
    if (!box && selected.size() > 1)
      doc.fail(entry.value.place, entry.key + " names " + std::to_string(selected.size()) +
                                      " variables: give a half-width (\"" + entry.key +
                                      ": 5 mm\" frees each within +-5 mm of the design's value) "
                                      "or bound each variable by its own name");
    for (const int index : selected) {
      const std::string name(names[index]);
      if (!freed_by[index].empty())
        doc.fail(key_place, name + " is already freed by " + quote_value(freed_by[index]));
      freed_by[index] = entry.key;
      const bool angle = variables[index].angle;
      const Dimension dimension = angle ? Dimension::kAngle : Dimension::kLength;
      double& x = (*start)[index];
      VariableBound bound{index, 0, 0};
      std::string lower, upper;
      Place lower_place = entry.value.place;
      if (box) {
        const double half_width = read_positive(doc, entry.value, dimension);
        bound.lower = x - half_width;
        bound.upper = x + half_width;
        lower = variable_text(bound.lower, angle);
        upper = variable_text(bound.upper, angle);
      } else {
        const std::vector<Value> items = read_items(doc, entry.value, 2, "bounds [lower, upper]");
        bound.lower = read_quantity(doc, items[0], dimension);
        bound.upper = read_quantity(doc, items[1], dimension);
        lower = items[0].node.Scalar();
        lower_place = items[0].place;
        upper = items[1].node.Scalar();
        if (bound.lower > bound.upper)
          doc.fail(entry.value.place,
                   "lower bound " + lower + " is above the upper bound " + upper);
        if (bound.lower == bound.upper)
          doc.fail(entry.value.place, "lower and upper bound are both " + lower +
                                          ": a fixed variable: leave it out of variables");
      }
      if (std::find(std::begin(kPositiveVariables), std::end(kPositiveVariables), name) !=
              std::end(kPositiveVariables) &&
          !(bound.lower > 0))
        doc.fail(lower_place,
                 name + " must stay positive: the lower bound " +
                     (box ? lower + " must be above 0 (the box is +-" + entry.value.node.Scalar() +
                                " about the design's " + variable_text(x, angle) + ")"
                          : "must be above 0"));
      const double slack =
          kBoundRounding * std::max({1.0, std::abs(bound.lower), std::abs(bound.upper)});
      if (x < bound.lower - slack || x > bound.upper + slack)
        doc.fail(entry.value.place, name + " starts at " + variable_text(x, angle) +
                                        " (the design's value), outside the bounds [" + lower +
                                        ", " + upper + "]");
      x = std::clamp(x, bound.lower, bound.upper);
      bounds.push_back(bound);
    }
  }
  return bounds;
}

// "first_mode is a lowest value: it can only be maximized" when `maximize` goes against the
// metric's aggregate.
void check_direction(const Document& doc, const Value& value, Metric m, bool maximize) {
  const MetricInfo& info = metric_info(m);
  if (info.aggregate == Aggregate::kMin && !maximize)
    doc.fail(value.place, std::string(info.name) + " is a lowest value: it can only be maximized");
  if (info.aggregate == Aggregate::kMax && maximize)
    doc.fail(value.place, std::string(info.name) + " is a largest value: it can only be minimized");
}

Objective read_objective(const Document& doc, const Value& value, const LoadedProblem& problem) {
  const Mapping map(doc, value);
  map.check_known(kObjectiveKeys);
  const std::optional<Value> minimize = map.optional("minimize");
  const std::optional<Value> maximize = map.optional("maximize");
  if (minimize && maximize) doc.fail(maximize->place, "give either minimize or maximize, not both");
  if (!minimize && !maximize)
    doc.fail(value.place, "missing required key 'minimize' (or maximize)");
  Objective objective;
  objective.maximize = maximize.has_value();
  const Value& goal = objective.maximize ? *maximize : *minimize;
  const auto add_term = [&](const Value& metric_value, double weight) {
    const Metric m = read_metric(doc, metric_value);
    check_direction(doc, metric_value, m, objective.maximize);
    for (const ObjectiveTerm& term : objective.terms) {
      if (term.metric == m)
        doc.fail(metric_value.place,
                 std::string(metric_info(m).name) + " is in the sum twice: give it one weight");
    }
    check_needs(doc, metric_value.place, problem, term_family(m));
    objective.terms.push_back({m, weight});
  };
  if (!goal.node.IsSequence()) {
    add_term(goal, 1);
    return objective;
  }
  const std::vector<Value> items = read_sequence(doc, goal, "{metric, weight} terms");
  if (items.empty()) doc.fail(goal.place, "give a metric or at least one {metric, weight} term");
  for (const Value& item : items) {
    const Mapping term(doc, item);
    term.check_known(kTermKeys);
    double weight = 1;
    if (const std::optional<Value> w = term.optional("weight")) {
      weight = read_quantity(doc, *w, Dimension::kDimensionless);
      if (!(weight > 0)) doc.fail(w->place, "a weight must be positive, got " + describe(w->node));
    }
    add_term(term.required("metric"), weight);
  }
  return objective;
}

// axes: lateral, tilt, one axis or {axis: weight, ...} (one kind); absolute: true or false.
DeflectionMeasure read_deflection_measure(const Document& doc, const Value& value) {
  const Mapping map(doc, value);
  map.check_known(kMeasureKeys);
  DeflectionMeasure measure;
  const std::vector<std::string_view> axis_names(std::begin(kAxisNames), std::end(kAxisNames));
  if (const std::optional<Value> axes = map.optional("axes")) {
    if (axes->node.IsMap()) {
      measure.axes = DeflectionAxes::kWeighted;
      const Mapping weights(doc, *axes);
      if (weights.entries().empty())
        doc.fail(axes->place, "give at least one axis weight (" + join(axis_names) + ")");
      for (const Mapping::Entry& entry : weights.entries()) {
        const auto found = std::find(axis_names.begin(), axis_names.end(), entry.key);
        if (found == axis_names.end())
          doc.fail({entry.value.place.path, entry.key_mark},
                   "unknown axis " + quote_value(entry.key) + did_you_mean(entry.key, axis_names) +
                       " (axes: " + join(axis_names) + ")");
        const double weight = read_quantity(doc, entry.value, Dimension::kDimensionless);
        if (!(weight > 0))
          doc.fail(entry.value.place,
                   "a weight must be positive, got " + describe(entry.value.node));
        measure.weights[found - axis_names.begin()] = weight;
      }
      bool translation = false, rotation = false;
      for (int k = 0; k < 6; ++k) (k < 3 ? translation : rotation) |= measure.weights[k] != 0;
      if (translation && rotation)
        doc.fail(axes->place,
                 "the weights mix translations (x, y, z) and rotations (theta_x, theta_y, "
                 "theta_z), whose deflections have different units: weight one kind");
    } else {
      const std::string text = read_text(doc, *axes);
      const auto axis = std::find(axis_names.begin(), axis_names.end(), text);
      if (axis != axis_names.end()) {
        measure.axes = DeflectionAxes::kWeighted;
        measure.weights[axis - axis_names.begin()] = 1;
      } else {
        std::vector<std::string_view> names(std::begin(kPairMeasures), std::end(kPairMeasures));
        names.insert(names.end(), axis_names.begin(), axis_names.end());
        measure.axes = static_cast<DeflectionAxes>(read_name(
            doc, *axes, names, "deflection axes", "lateral, tilt, an axis or {axis: weight}"));
      }
    }
  }
  if (const std::optional<Value> absolute = map.optional("absolute"))
    measure.absolute = read_bool(doc, *absolute);
  return measure;
}

MetricBound read_metric_bound(const Document& doc, const Value& value,
                              const LoadedProblem& problem) {
  const Mapping map(doc, value);
  map.check_known(kBoundKeys);
  const Value metric_value = map.required("metric");
  MetricBound bound{read_metric(doc, metric_value), std::nullopt, std::nullopt};
  check_needs(doc, metric_value.place, problem, term_family(bound.metric));
  const Dimension dimension = metric_dimension(problem.spec, bound.metric);
  const std::optional<Value> min = map.optional("min");
  const std::optional<Value> max = map.optional("max");
  if (!min && !max) doc.fail(value.place, "missing required key 'min' (or max, or both)");
  if (min) bound.min = read_quantity(doc, *min, dimension);
  if (max) bound.max = read_quantity(doc, *max, dimension);
  if (min && max && *bound.min > *bound.max)
    doc.fail(max->place, "min " + min->node.Scalar() + " is above max " + max->node.Scalar());
  return bound;
}

// A constraint family, whole or one part ("resolution.theta_x": an axis the requirement set
// tolerances; "first_mode.2").
ConstraintChoice read_choice(const Document& doc, const Value& item, const std::string& name,
                             const LoadedProblem& problem) {
  const std::vector<std::string> all = choice_names();
  const std::vector<std::string_view> names(all.begin(), all.end());
  const auto found = std::find(names.begin(), names.end(), name);
  if (found == names.end()) {
    const std::vector<std::string_view> metrics = metric_names();
    if (std::find(metrics.begin(), metrics.end(), name) != metrics.end())
      doc.fail(item.place, name + " is a metric, not a constraint family: bound it as {metric: " +
                               name + ", min: ..., max: ...}");
    doc.fail(item.place, "unknown constraint family " + quote_value(name) +
                             did_you_mean(name, names) + " (families: " + join(family_names()) +
                             "; resolution.<axis> and first_mode.<1-6> keep one part; or a "
                             "metric bound {metric: NAME, min: ..., max: ...})");
  }
  const std::size_t dot = name.find('.');
  ConstraintFamily family;
  constraint_family_from_name(name.substr(0, dot), &family);
  if (dot == std::string::npos) return family;
  const std::vector<std::string_view> axes(std::begin(kAxisNames), std::end(kAxisNames));
  const std::string suffix = name.substr(dot + 1);
  if (family_parts(family) == PartKind::kMode) return {family, std::stoi(suffix) - 1};
  const int axis = static_cast<int>(std::find(axes.begin(), axes.end(), suffix) - axes.begin());
  const std::optional<ToleranceRequirement>& tolerances = problem.requirements.tolerances;
  if (tolerances && !tolerances->half_width[axis]) {
    std::vector<std::string_view> given;
    for (int a = 0; a < 6; ++a)
      if (tolerances->half_width[a]) given.push_back(axes[a]);
    doc.fail(item.place, name + " needs a tolerance on " + suffix + " in the requirement set " +
                             problem.requirements_path + " (its tolerances give " + join(given) +
                             ")");
  }
  return {family, axis};
}

void read_constraints(const Document& doc, const Value& value, const LoadedProblem& problem,
                      ProblemSpec* spec) {
  std::vector<YAML::Mark> family_marks, bound_marks;  // where each entry of spec was given
  for (const Value& item : read_sequence(doc, value, "constraints")) {
    if (item.node.IsMap()) {
      const MetricBound bound = read_metric_bound(doc, item, problem);
      for (std::size_t k = 0; k < spec->metric_bounds.size(); ++k) {
        if (spec->metric_bounds[k].metric == bound.metric)
          doc.fail(item.place, std::string(metric_info(bound.metric).name) +
                                   " is bounded twice (first at line " +
                                   std::to_string(bound_marks[k].line + 1) +
                                   "): give min and max in one entry");
      }
      spec->metric_bounds.push_back(bound);
      bound_marks.push_back(item.place.mark);
      continue;
    }
    const std::string name = read_text(doc, item);
    const ConstraintChoice choice = read_choice(doc, item, name, problem);
    for (std::size_t k = 0; k < spec->constraints.size(); ++k) {
      const ConstraintChoice& earlier = spec->constraints[k];
      const std::string first = " (first at line " + std::to_string(family_marks[k].line + 1) + ")";
      if (earlier == choice) doc.fail(item.place, name + " is listed twice" + first);
      if (earlier.family == choice.family && (earlier.part == kWhole || choice.part == kWhole))
        doc.fail(item.place, name + " and " + constraint_name(earlier) + " overlap" + first + ": " +
                                 constraint_family_name(choice.family) +
                                 " keeps every part; list it alone or only its parts");
    }
    check_needs(doc, item.place, problem, term_family(choice.family));
    spec->constraints.push_back(choice);
    family_marks.push_back(item.place.mark);
  }
}

ParetoSweep read_pareto(const Document& doc, const Value& value, const LoadedProblem& problem) {
  const Mapping map(doc, value);
  map.check_known(kParetoKeys);
  const Value metric_value = map.required("metric");
  ParetoSweep sweep{read_metric(doc, metric_value), 0, 0, 0};
  const std::string name = metric_info(sweep.metric).name;
  for (const ObjectiveTerm& term : problem.spec.objective.terms) {
    if (term.metric == sweep.metric)
      doc.fail(metric_value.place, name + " is in the objective: sweep another metric");
  }
  for (const MetricBound& bound : problem.spec.metric_bounds) {
    if (bound.metric == sweep.metric)
      doc.fail(metric_value.place,
               name + " is bounded in constraints: the sweep sets its bound, leave that out");
  }
  check_needs(doc, metric_value.place, problem, term_family(sweep.metric));
  const Dimension dimension = metric_dimension(problem.spec, sweep.metric);
  sweep.from = read_quantity(doc, map.required("from"), dimension);
  const Value to = map.required("to");
  sweep.to = read_quantity(doc, to, dimension);
  if (sweep.from == sweep.to) doc.fail(to.place, "from and to are equal: a sweep needs a range");
  sweep.points = read_int(doc, map.required("points"), 2, kMaxParetoPoints);
  return sweep;
}

// "bobyqa takes bounds only; this problem has constraints" when `algorithm` cannot take them.
void check_constraints_allowed(const Document& doc, const Value& value, Algorithm algorithm,
                               bool constrained) {
  if (constrained && !handles_constraints(algorithm))
    doc.fail(value.place, std::string(algorithm_name(algorithm)) +
                              " takes bounds only; this problem has constraints (families, "
                              "metric bounds or a pareto sweep)");
}

SolverOptions read_solver(const Document& doc, const Value& value, bool constrained) {
  const Mapping map(doc, value);
  map.check_known(kSolverKeys);
  SolverOptions s;
  if (const std::optional<Value> algorithm = map.optional("algorithm")) {
    s.algorithm = read_algorithm(doc, *algorithm);
    check_constraints_allowed(doc, *algorithm, s.algorithm, constrained);
  }
  if (const std::optional<Value> polish = map.optional("polish")) {
    if (!is_global(s.algorithm))
      doc.fail(polish->place, std::string("only a global algorithm (isres) is polished; ") +
                                  algorithm_name(s.algorithm) + " is local");
    s.polish = read_algorithm(doc, *polish);
    if (is_global(s.polish))
      doc.fail(polish->place, std::string("the polish must be a local algorithm, not ") +
                                  algorithm_name(s.polish));
    check_constraints_allowed(doc, *polish, s.polish, constrained);
  }
  if (const std::optional<Value> starts = map.optional("starts")) {
    s.starts = read_int(doc, *starts, 1, kMaxStarts);
    if (is_global(s.algorithm) && s.starts > 1)
      doc.fail(starts->place, std::string(algorithm_name(s.algorithm)) +
                                  " is global and runs once: give starts: 1 (or a local "
                                  "algorithm for a multistart)");
  }
  if (const std::optional<Value> seed = map.optional("seed"))
    s.seed = static_cast<std::uint64_t>(
        read_integer(doc, *seed, 0, std::numeric_limits<std::int64_t>::max()));
  if (const std::optional<Value> tolerance = map.optional("tolerance"))
    s.tolerance = read_positive(doc, *tolerance, Dimension::kDimensionless);
  if (const std::optional<Value> tolerance = map.optional("constraint_tolerance"))
    s.constraint_tolerance = read_positive(doc, *tolerance, Dimension::kDimensionless);
  if (const std::optional<Value> evaluations = map.optional("max_evaluations"))
    s.max_evaluations = read_int(doc, *evaluations, 1, kMaxEvaluations);
  if (const std::optional<Value> threads = map.optional("threads"))
    s.threads = read_int(doc, *threads, 0, kMaxThreads);
  return s;
}

LoadedProblem read_problem(const Document& doc, const YAML::Node& root, const std::string& path,
                           const std::string& base_dir,
                           const std::vector<Override>& design_overrides) {
  const Mapping top(doc, {root, {"", root.Mark()}});
  top.check_known(kProblemKeys);
  LoadedProblem problem;
  problem.path = path;
  problem.design_overrides = design_overrides;
  ProblemSpec& spec = problem.spec;
  const Value name = top.required("name");
  spec.name = read_text(doc, name);
  if (spec.name.empty()) doc.fail(name.place, "must not be empty");
  if (const std::optional<Value> description = top.optional("description"))
    spec.description = read_text(doc, *description);

  const Value design = top.required("design");
  problem.design = load_named_file<Design>(
      doc, design, base_dir, "design",
      [&problem, &design_overrides](const std::string& file) {
        const std::string bytes = read_input_bytes(file, TextFormat::kYaml);
        problem.inputs.push_back(file_input("design", file, bytes));
        problem.design_text = input_text(bytes, file, TextFormat::kYaml);
        return load_design_text(problem.design_text, file, design_overrides);
      },
      &problem.design_path);
  problem.requirements = load_named_file<Requirements>(
      doc, top.required("requirements"), base_dir, "requirement set",
      [&problem](const std::string& file) {
        const std::string text = read_input_bytes(file, TextFormat::kYaml);
        problem.inputs.push_back(file_input("requirements", file, text));
        return load_requirements_text(text, file);
      },
      &problem.requirements_path);
  const std::optional<Value> parametrization = top.optional("parametrization");
  if (parametrization)
    spec.parametrization = static_cast<Parametrization>(
        read_name(doc, *parametrization, kParametrizations, "parametrization", "parametrizations"));
  if (!joint_form(spec.parametrization) && !problem.design.rings)
    doc.fail(parametrization ? parametrization->place : design.place,
             "the " + parametrization_name(spec.parametrization) +
                 " parametrization needs a ring design (geometry.type: rings); " +
                 problem.design_path +
                 " gives explicit joints (parametrization: joints or symmetric_joints frees the "
                 "joint coordinates of any design)");
  try {
    design_basis(spec.parametrization, problem.design);
    problem.start_values = values_of_design(spec.parametrization, problem.design);
  } catch (const std::invalid_argument& e) {
    if (!parametrization)
      doc.fail(design.place, std::string("the design does not fit the default symmetric "
                                         "parametrization: ") +
                                 e.what() + " (give parametrization: free)");
    doc.fail(parametrization->place,
             std::string("the design does not fit: ") + e.what() +
                 (joint_form(spec.parametrization)
                      ? " (parametrization: joints frees every joint coordinate)"
                      : " (parametrization: free frees every ring angle, joints every joint "
                        "coordinate)"));
  }
  spec.variables =
      read_variables(doc, top.required("variables"), spec.parametrization, &problem.start_values);

  const std::optional<Value> measure = top.optional("deflection_measure");
  if (measure) spec.deflection = read_deflection_measure(doc, *measure);
  spec.objective = read_objective(doc, top.required("objective"), problem);
  if (const std::optional<Value> constraints = top.optional("constraints"))
    read_constraints(doc, *constraints, problem, &spec);
  if (const std::optional<Value> pareto = top.optional("pareto"))
    spec.pareto = read_pareto(doc, *pareto, problem);
  if (measure && !uses_deflection_measure(spec))
    doc.fail(measure->place,
             "deflection_measure is given but nothing uses it: it says what max_deflection and "
             "focus_move_change measure, and neither is in the objective, the constraints or the "
             "pareto sweep");
  if (const std::optional<Value> solver = top.optional("solver")) {
    const bool constrained =
        !spec.constraints.empty() || !spec.metric_bounds.empty() || spec.pareto.has_value();
    problem.solver = read_solver(doc, *solver, constrained);
  }
  return problem;
}

}  // namespace

LoadedProblem load_problem_text(const std::string& yaml_text, const std::string& display_name,
                                const std::string& base_dir,
                                const std::vector<Override>& design_overrides) {
  const YAML::Node root = load_mapping_document(yaml_text, display_name, FileKind::kProblem);
  return read_problem(Document(display_name, kNoOverrides), root, display_name, base_dir,
                      design_overrides);
}

LoadedProblem load_problem_file(const std::string& path,
                                const std::vector<Override>& design_overrides) {
  const std::string text = read_input_file(path, TextFormat::kYaml);
  LoadedProblem problem = load_problem_text(
      text, path, std::filesystem::path(path).parent_path().string(), design_overrides);
  problem.inputs.insert(problem.inputs.begin(), file_input("problem", path, text));
  return problem;
}

}  // namespace hexapod::io
