// A design problem (problem_spec.hpp) as the Nlp every back end solves (nlp.hpp), with the
// nonsmooth worst cases in epigraph form (docs/optimization.md, "Nonsmooth worst cases"):
//
// clang-format off
//   variables     u_j in [0, 1] per free design value, value_j = lower_j + u_j (upper_j - lower_j);
//                 t_c in [0, kEpigraphUpper] per objective term c of a metric with several pieces
//   objective     sum_c w_c t_c, or w_c m_c / n_c for a one-piece metric; negated to maximize;
//                 n_c = |m_c| at the start
//   constraints   every piece of every constraint family and every bounded metric, scaled;
//                 piece_k / n_c - t_c <= 0 (max-type metric) or >= 0 (min-type) per epigraph term
// clang-format on
//
// Gradients are exact (design_terms_jet.hpp), chained through the scaling of u.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "hexapod/analysis/requirements.hpp"
#include "hexapod/core/design.hpp"
#include "hexapod/design/design_terms.hpp"
#include "hexapod/design/problem_spec.hpp"
#include "hexapod/design/term_family.hpp"
#include "hexapod/design/term_setup.hpp"
#include "hexapod/solvers/nlp.hpp"

namespace hexapod {

inline constexpr double kEpigraphUpper = 100;  // t_c: the worst piece over its starting value

// The worst piece of a metric's group (max or min, metric_info(m).aggregate).
double worst_piece(Metric m, const std::vector<double>& pieces);
// The pieces of its group that a metric takes: all, or its part's (term_family.hpp, part_pieces).
std::vector<double> metric_pieces(Metric m, const TermSetup& s, const TermPieces<double>& pieces);

class DesignNlp : public Nlp {
 public:
  // Throws DesignError when the start cannot be evaluated or a term needs missing data. Every
  // finite bound of a constraint family or a metric bound is moved inwards by `backoff` times the
  // larger of 1 and its magnitude, so that a point feasible to a solver's tolerance below the
  // back-off meets the requirement itself.
  DesignNlp(ProblemSpec spec, const Design& design, const Requirements& requirements,
            double backoff = 0);

  int variables() const override { return static_cast<int>(lower_.size()); }
  int constraints() const override { return static_cast<int>(rows_.size()); }
  const std::vector<double>& variable_lower() const override { return lower_; }
  const std::vector<double>& variable_upper() const override { return upper_; }
  const std::vector<double>& constraint_lower() const override { return g_lower_; }
  const std::vector<double>& constraint_upper() const override { return g_upper_; }
  std::string variable_name(int j) const override;
  std::string constraint_name(int i) const override;
  bool evaluate(const double* x, bool derivatives, NlpEvaluation* out) const override;
  void complete_start(double* x) const override;

  // What constraint i holds: a piece of a constraint family, a piece of a bounded metric, or (the
  // epigraph) a piece tied to its objective variable t, the solver's bookkeeping of the objective.
  enum class ConstraintKind { kFamily, kBound, kEpigraph };
  struct ConstraintOrigin {
    ConstraintKind kind;
    TermGroup group;
    int metric_bound;  // into spec().metric_bounds (kBound), else -1
    int constraint;    // into spec().constraints (kFamily), else -1
  };
  ConstraintOrigin constraint_origin(int i) const;

  // The objective's metric at an iterate whose Nlp objective is `objective` (SI, the inverse of
  // its scaling; for an epigraph term the bound t, which equals the worst piece once the
  // epigraph rows hold); unset for a weighted sum of several metrics.
  std::optional<double> objective_metric(double objective) const;

  const ProblemSpec& spec() const { return spec_; }
  const TermSetup& setup() const { return setup_; }
  // x at the starting design (epigraph variables at their tightest).
  const std::vector<double>& start() const { return start_; }
  // The design values (design_variables order, SI) at x.
  std::vector<double> design_values(const double* x) const;
  // x for design values (the free ones read, epigraph variables tight).
  std::vector<double> point_of(const std::vector<double>& design_values) const;

 private:
  struct Row {
    enum Kind { kFamily, kBound, kEpigraph } kind;
    TermGroup group;
    int piece;     // index in the group's pieces
    double scale;  // the piece is divided by this
    int epigraph;  // the t variable (kEpigraph), else -1
    int metric;    // index into spec_.constraints (kFamily), spec_.metric_bounds (kBound) or the
                   // objective terms (kEpigraph)
  };
  struct ObjectivePart {
    TermGroup group;
    std::vector<int> pieces;  // the metric's pieces in the group
    Aggregate aggregate;
    double weight;
    double normalizer;  // |metric| at the start
    int epigraph;       // the t variable, or -1 for a one-piece metric (pieces[0])
  };

  void set_epigraph(const TermPieces<double>& pieces, double* x) const;

  ProblemSpec spec_;
  TermSetup setup_;
  std::vector<double> base_values_;  // the starting design's values
  std::vector<int> free_indices_;    // the free variables' indices into the values
  std::vector<double> lower_, upper_, g_lower_, g_upper_, start_;
  std::vector<Row> rows_;
  std::vector<ObjectivePart> objective_;
};

}  // namespace hexapod
