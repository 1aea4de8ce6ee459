#include "hexapod/design/design_nlp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "hexapod/analysis/analysis.hpp"
#include "hexapod/analysis/elastic.hpp"
#include "hexapod/analysis/errors.hpp"
#include "hexapod/analysis/range_of_motion.hpp"
#include "hexapod/core/units.hpp"
#include "hexapod/design/design_terms_jet.hpp"

namespace hexapod {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

int index_of(TermGroup g) { return static_cast<int>(g); }

std::vector<int> toleranced_axes(const TermSetup& s) {
  std::vector<int> axes;
  for (int a = 0; a < 6; ++a)
    if (s.half_width[a]) axes.push_back(a);
  return axes;
}

std::string pose_label(int pose) {
  return pose == 0 ? std::string("nominal pose") : "corner " + std::to_string(pose);
}

// A group's name: its metric's or its constraint family's (metric_infos, constraint_family_name).
std::string group_name(TermGroup group) {
  for (const MetricInfo& info : metric_infos())
    if (metric_group(info.metric) == group) return info.name;
  for (int f = 0; f <= static_cast<int>(ConstraintFamily::kFirstMode); ++f)
    if (family_group(static_cast<ConstraintFamily>(f)) == group)
      return constraint_family_name(static_cast<ConstraintFamily>(f));
  throw std::logic_error("group_name: a group of neither a metric nor a family");
}

// "allowed_step[theta_x, corner 3]", "clearance[legs 1-2, nominal pose]", "first_mode[mode 2]".
std::string piece_label(const TermSetup& s, TermGroup group, int q) {
  std::string label = group_name(group) + "[";
  const std::vector<int> axes = toleranced_axes(s);
  const auto leg = [](int i) { return "leg " + std::to_string(i + 1); };
  switch (group) {
    case TermGroup::kForcePerWeight:
      label += leg(q);
      break;
    case TermGroup::kAllowedStep:
    case TermGroup::kResolution: {
      const int n = static_cast<int>(axes.size());
      label += std::string(kAxisNames[axes[q % n]]) + ", " + pose_label(q / n);
      break;
    }
    case TermGroup::kFrequency:
    case TermGroup::kFirstMode:
      label += "mode " + std::to_string(q + 1);
      break;
    case TermGroup::kStrokeUse:
      label += leg((q % 12) / 2) + (q % 2 == 0 ? " extending, " : " retracting, ") +
               pose_label(q / 12 + 1);
      break;
    case TermGroup::kIsotropyDefect:
      label += "nominal pose";
      break;
    case TermGroup::kLoad:
    case TermGroup::kStroke:
      label += leg(q % 6) + ", " + pose_label(q / 6);
      break;
    case TermGroup::kJointAngle:
      label += leg((q % 12) / 2) + (q % 2 == 0 ? " base joint, " : " platform joint, ") +
               pose_label(q / 12);
      break;
    case TermGroup::kClearance: {
      int pair = q % 15, i = 0;
      while (pair >= kLegs - 1 - i) pair -= kLegs - 1 - i++;
      label += "legs " + std::to_string(i + 1) + "-" + std::to_string(i + 2 + pair) + ", " +
               pose_label(q / 15);
      break;
    }
    case TermGroup::kConditioning:
      label += pose_label(q);
      break;
  }
  return label + "]";
}

}  // namespace

TermGroup metric_group(Metric m) {
  switch (m) {
    case Metric::kMaxForcePerWeight:
      return TermGroup::kForcePerWeight;
    case Metric::kAllowedStep:
      return TermGroup::kAllowedStep;
    case Metric::kFirstMode:
      return TermGroup::kFrequency;
    case Metric::kStrokeUse:
      return TermGroup::kStrokeUse;
    case Metric::kIsotropyDefect:
      return TermGroup::kIsotropyDefect;
  }
  return TermGroup::kForcePerWeight;
}

TermGroup family_group(ConstraintFamily f) {
  switch (f) {
    case ConstraintFamily::kResolution:
      return TermGroup::kResolution;
    case ConstraintFamily::kLoad:
      return TermGroup::kLoad;
    case ConstraintFamily::kStroke:
      return TermGroup::kStroke;
    case ConstraintFamily::kJointAngle:
      return TermGroup::kJointAngle;
    case ConstraintFamily::kClearance:
      return TermGroup::kClearance;
    case ConstraintFamily::kConditioning:
      return TermGroup::kConditioning;
    case ConstraintFamily::kFirstMode:
      return TermGroup::kFirstMode;
  }
  return TermGroup::kResolution;
}

double worst_piece(Metric m, const std::vector<double>& pieces) {
  if (pieces.empty()) throw std::logic_error("worst_piece: no pieces");
  return metric_info(m).aggregate == Aggregate::kMax
             ? *std::max_element(pieces.begin(), pieces.end())
             : *std::min_element(pieces.begin(), pieces.end());
}

TermSetup term_setup(const ProblemSpec& spec, const Design& design,
                     const Requirements& requirements) {
  TermSetup s;
  s.parametrization = spec.parametrization;
  s.plane = requirements.plane;
  s.orientations = requirements.orientations.range;
  s.displacements.push_back(Vec6<double>::Zero());
  if (requirements.range_of_motion) {
    int corners = 0, axis_ends = 0;
    const std::vector<Vec6<double>> points =
        range_points(*requirements.range_of_motion, 0, &corners, &axis_ends);
    s.displacements.insert(s.displacements.end(), points.begin(), points.begin() + corners);
  }
  const auto want = [&](TermGroup g) { s.wanted[index_of(g)] = true; };
  for (const ObjectiveTerm& t : spec.objective.terms) want(metric_group(t.metric));
  for (const MetricBound& b : spec.metric_bounds) want(metric_group(b.metric));
  if (spec.pareto) want(metric_group(spec.pareto->metric));
  for (ConstraintFamily f : spec.constraints) want(family_group(f));
  const auto wanted = [&](TermGroup g) { return s.wanted[index_of(g)]; };
  const auto need = [](bool present, const std::string& what) {
    if (!present) throw DesignError(what);
  };

  if (wanted(TermGroup::kAllowedStep) || wanted(TermGroup::kResolution)) {
    need(requirements.tolerances.has_value(),
         "the allowed step and the resolution need tolerances");
    s.half_width = requirements.tolerances->half_width;
  }
  if (wanted(TermGroup::kResolution)) {
    need(requirements.actuator && requirements.actuator->step,
         "the resolution constraint needs actuator.step");
    s.step = *requirements.actuator->step;
  }
  if (wanted(TermGroup::kLoad)) {
    need(requirements.actuator && requirements.actuator->load_rating,
         "the load constraint needs actuator.load_rating");
    need(design.payload.mass.has_value(), "the load constraint needs payload.mass");
    s.load_rating = *requirements.actuator->load_rating;
    s.weight = *design.payload.mass * units::kStandardGravity;
  }
  if (wanted(TermGroup::kStroke) || wanted(TermGroup::kStrokeUse)) {
    need(requirements.stroke.has_value(), "stroke terms need the stroke requirement");
    need(requirements.range_of_motion.has_value(), "stroke terms need the range of motion");
    s.stroke = requirements.stroke;
  }
  if (wanted(TermGroup::kJointAngle)) {
    need(requirements.joint_cone.has_value(), "the joint-angle constraint needs joint_cone");
    s.cone_half_angle = requirements.joint_cone->half_angle;
    s.joint_axes = requirements.joint_cone->axes;
  }
  if (wanted(TermGroup::kClearance)) {
    need(requirements.clearance.has_value(), "the clearance constraint needs clearance");
    s.leg_diameter = requirements.clearance->leg_diameter;
    s.min_gap = requirements.clearance->min_gap;
  }
  if (wanted(TermGroup::kConditioning)) {
    need(requirements.conditioning.has_value(), "the conditioning constraint needs conditioning");
    s.max_condition = requirements.conditioning->max_condition;
    s.condition_length = requirements.conditioning->length_scale;
  }
  if (wanted(TermGroup::kFrequency) || wanted(TermGroup::kFirstMode)) {
    need(design.payload.mass.has_value(), "eigenfrequencies need payload.mass");
    const auto inertia = payload_inertia(design);
    need(inertia.has_value(), "eigenfrequencies need payload.inertia or payload.cylinder");
    need(design.legs.has_value(), "eigenfrequencies need the legs' elastic properties (legs)");
    s.mass = *design.payload.mass;
    s.inertia_cm = inertia->first;
    s.legs = *design.legs;
  }
  if (wanted(TermGroup::kFirstMode)) {
    need(requirements.first_mode.has_value(), "the first-mode constraint needs first_mode");
    s.min_frequency = requirements.first_mode->min_frequency;
  }
  return s;
}

DesignNlp::DesignNlp(ProblemSpec spec, const Design& design, const Requirements& requirements,
                     double backoff)
    : spec_(std::move(spec)), setup_(term_setup(spec_, design, requirements)) {
  if (!design.rings) throw DesignError("optimization needs a design given as rings");
  base_values_ = values_from_rings(spec_.parametrization, *design.rings);
  lower_.assign(spec_.variables.size(), 0.0);
  upper_.assign(spec_.variables.size(), 1.0);
  for (const VariableBound& v : spec_.variables) free_indices_.push_back(v.index);
  TermPieces<double> pieces;
  if (!evaluate_terms<double>(setup_, base_values_, &pieces))
    throw DesignError(
        "the starting design cannot be evaluated (a singular Jacobian or a "
        "degenerate geometry)");
  const auto group_of = [&](TermGroup g) -> const std::vector<double>& { return pieces[g]; };

  for (const ObjectiveTerm& term : spec_.objective.terms) {
    const MetricInfo& info = metric_info(term.metric);
    const TermGroup group = metric_group(term.metric);
    const std::vector<double>& values = group_of(group);
    if (values.empty())
      throw DesignError(std::string(info.name) + " has nothing to evaluate in this problem");
    const double worst = worst_piece(term.metric, values);
    ObjectivePart part{group, info.aggregate, term.weight,
                       std::abs(worst) > 0 ? std::abs(worst) : 1.0, -1};
    if (values.size() > 1) {
      part.epigraph = static_cast<int>(lower_.size());
      lower_.push_back(0);
      upper_.push_back(kEpigraphUpper);
    }
    objective_.push_back(part);
  }

  const auto add_row = [&](Row row, double lo, double hi) {
    if (row.kind != Row::kEpigraph) {
      if (std::isfinite(lo)) lo += backoff * std::max(1.0, std::abs(lo));
      if (std::isfinite(hi)) hi -= backoff * std::max(1.0, std::abs(hi));
    }
    rows_.push_back(row);
    g_lower_.push_back(lo);
    g_upper_.push_back(hi);
  };
  for (ConstraintFamily f : spec_.constraints) {
    const TermGroup group = family_group(f);
    const int n = static_cast<int>(group_of(group).size());
    double mean_diameter = 0;
    for (double d : setup_.leg_diameter) mean_diameter += d / kLegs;
    for (int q = 0; q < n; ++q) {
      double lo = -kInfinity, hi = 1;
      if (group == TermGroup::kStroke) {
        const int leg = q % kLegs;
        const double span = setup_.stroke->max[leg] - setup_.stroke->min[leg];
        lo = setup_.stroke->min[leg] / span;
        hi = setup_.stroke->max[leg] / span;
      } else if (group == TermGroup::kClearance) {
        lo = setup_.min_gap / mean_diameter;
        hi = kInfinity;
      } else if (group == TermGroup::kFirstMode) {
        lo = 1;
        hi = kInfinity;
      }
      add_row({Row::kFamily, group, q, 1.0, -1, -1}, lo, hi);
    }
  }
  for (std::size_t b = 0; b < spec_.metric_bounds.size(); ++b) {
    const MetricBound& bound = spec_.metric_bounds[b];
    const TermGroup group = metric_group(bound.metric);
    const double scale =
        std::max(bound.min ? std::abs(*bound.min) : 0.0, bound.max ? std::abs(*bound.max) : 0.0);
    const double s = scale > 0 ? scale : 1.0;
    const int n = static_cast<int>(group_of(group).size());
    for (int q = 0; q < n; ++q)
      add_row({Row::kBound, group, q, s, -1, static_cast<int>(b)},
              bound.min ? *bound.min / s : -kInfinity, bound.max ? *bound.max / s : kInfinity);
  }
  for (std::size_t c = 0; c < objective_.size(); ++c) {
    const ObjectivePart& part = objective_[c];
    if (part.epigraph < 0) continue;
    const int n = static_cast<int>(group_of(part.group).size());
    for (int q = 0; q < n; ++q) {
      if (part.aggregate == Aggregate::kMax)
        add_row(
            {Row::kEpigraph, part.group, q, part.normalizer, part.epigraph, static_cast<int>(c)},
            -kInfinity, 0);
      else
        add_row(
            {Row::kEpigraph, part.group, q, part.normalizer, part.epigraph, static_cast<int>(c)}, 0,
            kInfinity);
    }
  }
  start_ = point_of(base_values_);
}

std::string DesignNlp::variable_name(int j) const {
  const int free = static_cast<int>(spec_.variables.size());
  if (j < free) return design_variables(spec_.parametrization)[spec_.variables[j].index].name;
  for (std::size_t c = 0; c < objective_.size(); ++c)
    if (objective_[c].epigraph == j)
      return std::string("t[") + metric_info(spec_.objective.terms[c].metric).name + "]";
  throw std::out_of_range("DesignNlp::variable_name: no variable " + std::to_string(j));
}

std::string DesignNlp::constraint_name(int i) const {
  const Row& row = rows_.at(i);
  const std::string label = piece_label(setup_, row.group, row.piece);
  if (row.kind == Row::kEpigraph) return label + " - t";
  if (row.kind == Row::kBound) return label + " (bound)";
  return label;
}

std::vector<double> DesignNlp::design_values(const double* x) const {
  std::vector<double> values = base_values_;
  for (std::size_t j = 0; j < spec_.variables.size(); ++j) {
    const VariableBound& v = spec_.variables[j];
    values[v.index] = v.lower + x[j] * (v.upper - v.lower);
  }
  return values;
}

void DesignNlp::set_epigraph(const TermPieces<double>& pieces, double* x) const {
  for (const ObjectivePart& part : objective_) {
    if (part.epigraph < 0) continue;
    const std::vector<double>& values = pieces[part.group];
    const double worst = part.aggregate == Aggregate::kMax
                             ? *std::max_element(values.begin(), values.end())
                             : *std::min_element(values.begin(), values.end());
    x[part.epigraph] = std::clamp(worst / part.normalizer, 0.0, kEpigraphUpper);
  }
}

std::vector<double> DesignNlp::point_of(const std::vector<double>& design_values) const {
  std::vector<double> x(lower_.size(), 0.0);
  for (std::size_t j = 0; j < spec_.variables.size(); ++j) {
    const VariableBound& v = spec_.variables[j];
    // Clamped: a solver may end a rounding error outside its bounds.
    x[j] = std::clamp((design_values[v.index] - v.lower) / (v.upper - v.lower), 0.0, 1.0);
  }
  TermPieces<double> pieces;
  if (evaluate_terms<double>(setup_, design_values, &pieces)) set_epigraph(pieces, x.data());
  return x;
}

void DesignNlp::complete_start(double* x) const {
  TermPieces<double> pieces;
  if (evaluate_terms<double>(setup_, design_values(x), &pieces)) set_epigraph(pieces, x);
}

bool DesignNlp::evaluate(const double* x, bool derivatives, NlpEvaluation* out) const {
  const int n = variables();
  const int free = static_cast<int>(spec_.variables.size());
  const std::vector<double> values = design_values(x);
  TermDerivatives terms;
  if (derivatives) {
    if (!evaluate_terms_with_gradients(setup_, values, free_indices_, &terms)) return false;
  } else if (!evaluate_terms<double>(setup_, values, &terms.values)) {
    return false;
  }
  // d piece / d x_j for the free variables (the chain through value = lower + x (upper - lower)).
  const auto piece_gradient = [&](TermGroup group, int q, double scale, double* row) {
    const std::vector<double>& gradient = terms.gradients[index_of(group)];
    for (int j = 0; j < free; ++j) {
      const VariableBound& v = spec_.variables[j];
      row[j] += gradient[q * free + j] * (v.upper - v.lower) / scale;
    }
  };

  out->objective = 0;
  if (derivatives) out->gradient.assign(n, 0.0);
  const double sign = spec_.objective.maximize ? -1.0 : 1.0;
  for (const ObjectivePart& part : objective_) {
    if (part.epigraph >= 0) {
      out->objective += sign * part.weight * x[part.epigraph];
      if (derivatives) out->gradient[part.epigraph] += sign * part.weight;
    } else {
      out->objective += sign * part.weight * terms.values[part.group][0] / part.normalizer;
      if (derivatives) {
        std::vector<double> row(free, 0.0);
        piece_gradient(part.group, 0, part.normalizer, row.data());
        for (int j = 0; j < free; ++j) out->gradient[j] += sign * part.weight * row[j];
      }
    }
  }

  const int m = constraints();
  out->constraints.assign(m, 0.0);
  if (derivatives) out->jacobian.assign(static_cast<std::size_t>(m) * n, 0.0);
  for (int i = 0; i < m; ++i) {
    const Row& row = rows_[i];
    out->constraints[i] = terms.values[row.group][row.piece] / row.scale;
    if (derivatives) piece_gradient(row.group, row.piece, row.scale, &out->jacobian[i * n]);
    if (row.kind == Row::kEpigraph) {
      out->constraints[i] -= x[row.epigraph];
      if (derivatives) out->jacobian[i * n + row.epigraph] = -1;
    }
  }
  if (!std::isfinite(out->objective)) return false;
  for (double g : out->constraints)
    if (!std::isfinite(g)) return false;
  return true;
}

}  // namespace hexapod
