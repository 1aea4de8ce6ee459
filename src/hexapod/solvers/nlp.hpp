// A nonlinear program as every back end sees it (terms as lb <= g(x) <= ub):
//
//   minimize f(x)   subject to   x_lower <= x <= x_upper,   g_lower <= g(x) <= g_upper
//
// with exact first derivatives. A bound may be -/+infinity (std::numeric_limits<double>). The
// Jacobian is dense, row-major, m x n: jacobian[i * n + j] = d g_i / d x_j. An Nlp is immutable
// and its evaluate() is const and thread-safe, so that starts run in parallel on one instance.
// evaluate() returns false, and writes nothing it cannot compute, where the model is undefined
// (a singular geometry): solvers treat such a point as a failed step, never as a number.
#pragma once

#include <string>
#include <vector>

namespace hexapod {

struct NlpEvaluation {
  double objective = 0;
  std::vector<double> gradient;     // n, when asked for
  std::vector<double> constraints;  // m
  std::vector<double> jacobian;     // m * n, row-major, when asked for
};

class Nlp {
 public:
  virtual ~Nlp() = default;
  virtual int variables() const = 0;
  virtual int constraints() const = 0;
  virtual const std::vector<double>& variable_lower() const = 0;
  virtual const std::vector<double>& variable_upper() const = 0;
  virtual const std::vector<double>& constraint_lower() const = 0;
  virtual const std::vector<double>& constraint_upper() const = 0;
  // For progress and reports: "motion_ring_radius", "stroke[leg 3, corner 7]".
  virtual std::string variable_name(int j) const = 0;
  virtual std::string constraint_name(int i) const = 0;
  // f and g at x (size n); with gradients when `derivatives` (gradient and jacobian sized n and
  // m * n). Resizes the vectors of `out`. False when the model is undefined at x.
  virtual bool evaluate(const double* x, bool derivatives, NlpEvaluation* out) const = 0;
  // Sets the auxiliary variables of a start point (epigraph variables) to their tightest values
  // for its other variables; a multistart calls it on each sampled start. Default: nothing.
  virtual void complete_start(double* /*x*/) const {}
};

// The largest violation of the bounds on g by a constraint vector (0 when feasible), in the
// constraints' own (scaled) units.
inline double max_violation(const Nlp& nlp, const std::vector<double>& g) {
  double worst = 0;
  for (int i = 0; i < nlp.constraints(); ++i) {
    const double below = nlp.constraint_lower()[i] - g[i];
    const double above = g[i] - nlp.constraint_upper()[i];
    if (below > worst) worst = below;
    if (above > worst) worst = above;
  }
  return worst;
}

}  // namespace hexapod
