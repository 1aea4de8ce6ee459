#include "hexapod/design/design_nlp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "hexapod/analysis/errors.hpp"
#include "hexapod/design/design_terms_jet.hpp"

namespace hexapod {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

int index_of(TermGroup g) { return static_cast<int>(g); }

// "allowed_step[theta_x, corner 3]", "clearance[legs 1-2, nominal pose]", "first_mode[mode 2]".
std::string piece_label(const TermSetup& s, TermGroup group, int q) {
  const TermFamily<double>& family = term_family(group);
  return std::string(family.name) + "[" + family.label(s, q) + "]";
}

}  // namespace

double worst_piece(Metric m, const std::vector<double>& pieces) {
  if (pieces.empty()) throw std::logic_error("worst_piece: no pieces");
  return metric_info(m).aggregate == Aggregate::kMax
             ? *std::max_element(pieces.begin(), pieces.end())
             : *std::min_element(pieces.begin(), pieces.end());
}

std::vector<double> metric_pieces(Metric m, const TermSetup& s, const TermPieces<double>& pieces) {
  const TermFamily<double>& family = term_family(m);
  const std::vector<double>& group = pieces[family.group];
  std::vector<double> selected;
  for (int q : part_pieces(family, s, static_cast<int>(group.size()), m.part))
    selected.push_back(group[q]);
  return selected;
}

DesignNlp::DesignNlp(ProblemSpec spec, const Design& design, const Requirements& requirements,
                     double backoff)
    : spec_(std::move(spec)), setup_(term_setup(spec_, design, requirements)) {
  base_values_ = values_of_design(spec_.parametrization, design);
  lower_.assign(spec_.variables.size(), 0.0);
  upper_.assign(spec_.variables.size(), 1.0);
  for (const VariableBound& v : spec_.variables) free_indices_.push_back(v.index);
  TermPieces<double> pieces;
  if (!evaluate_terms<double>(setup_, base_values_, &pieces))
    throw DesignError(
        "the starting design cannot be evaluated (a singular Jacobian or a "
        "degenerate geometry)");
  const auto group_of = [&](TermGroup g) -> const std::vector<double>& { return pieces[g]; };
  // The indices of the pieces of a metric or a family's part.
  const auto pieces_of = [&](const TermFamily<double>& family, int part) {
    return part_pieces(family, setup_, static_cast<int>(group_of(family.group).size()), part);
  };

  for (const ObjectiveTerm& term : spec_.objective.terms) {
    const MetricInfo& info = metric_info(term.metric);
    const TermGroup group = metric_group(term.metric);
    const std::vector<double> values = metric_pieces(term.metric, setup_, pieces);
    if (values.empty())
      throw DesignError(std::string(info.name) + " has nothing to evaluate in this problem");
    const double worst = worst_piece(term.metric, values);
    ObjectivePart part{
        group,       pieces_of(term_family(term.metric), term.metric.part), info.aggregate,
        term.weight, std::abs(worst) > 0 ? std::abs(worst) : 1.0,           -1};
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
  for (std::size_t c = 0; c < spec_.constraints.size(); ++c) {
    const TermFamily<double>& family = term_family(spec_.constraints[c].family);
    for (int q : pieces_of(family, spec_.constraints[c].part)) {
      const PieceBounds bounds = family.bounds(setup_, q);
      add_row({Row::kFamily, family.group, q, 1.0, -1, static_cast<int>(c)}, bounds.lower,
              bounds.upper);
    }
  }
  for (std::size_t b = 0; b < spec_.metric_bounds.size(); ++b) {
    const MetricBound& bound = spec_.metric_bounds[b];
    const TermGroup group = metric_group(bound.metric);
    const double scale =
        std::max(bound.min ? std::abs(*bound.min) : 0.0, bound.max ? std::abs(*bound.max) : 0.0);
    const double s = scale > 0 ? scale : 1.0;
    for (int q : pieces_of(term_family(bound.metric), bound.metric.part))
      add_row({Row::kBound, group, q, s, -1, static_cast<int>(b)},
              bound.min ? *bound.min / s : -kInfinity, bound.max ? *bound.max / s : kInfinity);
  }
  for (std::size_t c = 0; c < objective_.size(); ++c) {
    const ObjectivePart& part = objective_[c];
    if (part.epigraph < 0) continue;
    for (int q : part.pieces) {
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

DesignNlp::ConstraintOrigin DesignNlp::constraint_origin(int i) const {
  const Row& row = rows_.at(i);
  switch (row.kind) {
    case Row::kFamily:
      return {ConstraintKind::kFamily, row.group, -1, row.metric};
    case Row::kBound:
      return {ConstraintKind::kBound, row.group, row.metric, -1};
    case Row::kEpigraph:
      break;
  }
  return {ConstraintKind::kEpigraph, row.group, -1, -1};
}

std::optional<double> DesignNlp::objective_metric(double objective) const {
  if (objective_.size() != 1) return std::nullopt;
  const ObjectivePart& part = objective_.front();
  const double sign = spec_.objective.maximize ? -1.0 : 1.0;
  return sign * objective / part.weight * part.normalizer;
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
    const std::vector<double>& group = pieces[part.group];
    std::vector<double> values;
    for (int q : part.pieces) values.push_back(group[q]);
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
      const int q = part.pieces.front();
      out->objective += sign * part.weight * terms.values[part.group][q] / part.normalizer;
      if (derivatives) {
        std::vector<double> row(free, 0.0);
        piece_gradient(part.group, q, part.normalizer, row.data());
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
