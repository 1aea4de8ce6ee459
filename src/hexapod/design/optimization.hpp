// A design optimization from start to verdict (docs/optimization.md):
//
//   1. the problem as an Nlp (design_nlp.hpp); a local solver from one start needs that start
//      to be feasible (InfeasibleStart otherwise: use several starts or a global algorithm);
//   2. the solve (solvers/solve.hpp), from one start or many;
//   3. the best point re-evaluated with the exact metrics (design_terms.hpp with |x| exact, the
//      same poses) and the optimized design checked against every requirement of the set with the
//      full range-of-motion sample (analysis/check.hpp), as the starting design is.
//
// A run succeeds only when the solver converged, the point is feasible for the Nlp and the
// optimized design passes the check; otherwise the result says which failed (io words the
// verdict). A Pareto sweep
// repeats 2-3 with the sweep metric bounded at each value in turn, each solve starting from the
// previous optimum (continuation).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hexapod/analysis/check.hpp"
#include "hexapod/analysis/errors.hpp"
#include "hexapod/analysis/requirements.hpp"
#include "hexapod/core/design.hpp"
#include "hexapod/design/design_nlp.hpp"
#include "hexapod/design/problem_spec.hpp"
#include "hexapod/solvers/solve.hpp"

namespace hexapod {

// The constraints are imposed this many constraint tolerances inside the requirements
// (DesignNlp's back-off): a point the solver accepts within its tolerance then meets them.
inline constexpr double kBackoffPerTolerance = 10;

struct OptimizationInput {
  ProblemSpec spec;
  SolverOptions solver;
  Design design;
  Requirements requirements;
};

struct DesignEvaluation {
  std::vector<double> values;  // design_variables order, SI
  Design design;
  // Per metric_infos() entry, exact (no smoothing); empty where the design lacks the data.
  std::vector<std::optional<double>> metrics;
  CheckResult check;
};

// A constraint a point violates: its Nlp name ("resolution[theta_x, corner 3]"), value and bounds
// (in the Nlp's scaling).
struct ConstraintViolation {
  std::string constraint;
  double value = 0, lower = 0, upper = 0;
};

// The constraints a point violates: the `count` worst (by the amount outside the bounds, ties to
// the lower index) and how many in all, in the Nlp's names and scaling (for the solver's side of
// the report); and what they are about, for the user's side: the requirements (constraint
// families) and the metric bounds with a violated piece, each once, in the Nlp's order. Epigraph
// rows are in neither list: they bound no requirement.
struct Violations {
  std::vector<ConstraintViolation> worst;
  int total = 0;
  std::vector<ConstraintChoice> families;
  std::vector<int> metric_bounds;  // into ProblemSpec::metric_bounds
};

Violations worst_violations(const Nlp& nlp, const std::vector<double>& constraints, int count);
// worst_violations, with the families and metric bounds violated.
Violations design_violations(const DesignNlp& nlp, const std::vector<double>& constraints,
                             int count);
// "resolution[theta_x, corner 3] = 1.2, allowed [-inf, 1]; ... (and 4 more)": the solver's view,
// for the InfeasibleStart message and --verbose.
std::string violations_text(const Violations& v);

// How many violated constraints a result keeps (OptimizationResult::violations).
inline constexpr int kReportedViolations = 3;

struct OptimizationResult {
  SolveResult solve;  // solve.best < 0: no start could be evaluated (start kept as the optimum)
  DesignEvaluation start, optimum;
  bool converged = false;   // the best start's solver status
  bool feasible = false;    // the best point within the Nlp's constraints
  bool check_pass = false;  // the optimized design passes every requirement (verdict pass)
  bool success() const { return converged && feasible && check_pass; }
  Violations violations;  // the best point's, when it is not feasible
};

// The starting design violates the problem's constraints and a local solver from one start needs
// a feasible one: the start (evaluated exactly, with its check) and what it violates, as data for
// io to word; what() is the solver's view (violations_text).
class InfeasibleStart : public DesignError {
 public:
  InfeasibleStart(DesignEvaluation start_design, Violations start_violations)
      : DesignError("the starting design violates the problem's constraints: " +
                    violations_text(start_violations)),
        start(std::move(start_design)),
        violations(std::move(start_violations)) {}
  DesignEvaluation start;
  Violations violations;
};

// A progress report in the user's terms: the solver's, with the objective's metric at the
// iterate (SI; unset for a weighted sum of metrics, DesignNlp::objective_metric).
struct DesignProgress {
  Progress solver;
  std::optional<double> metric;
};
using DesignProgressCallback = std::function<void(const DesignProgress&)>;

// The exact metrics, the check and the design for design values. Throws DesignError when the
// design is singular.
DesignEvaluation evaluate_design(const OptimizationInput& input, const std::vector<double>& values,
                                 const std::string& name);

// Throws InfeasibleStart, DesignError (a term needs missing data; a singular start) or
// std::invalid_argument (solver options the problem cannot take).
OptimizationResult optimize(const OptimizationInput& input,
                            const DesignProgressCallback& progress = {});

struct ParetoPoint {
  double bound;  // the sweep metric's bound, SI
  OptimizationResult result;
};

// The problem of one point of input.spec.pareto: the sweep removed, its metric bounded by `bound`
// (SI) as the last metric bound; what a point's result is reported against.
OptimizationInput pareto_point_input(const OptimizationInput& input, double bound);

// The epsilon-constraint sweep of input.spec.pareto (which must be set).
std::vector<ParetoPoint> pareto_sweep(const OptimizationInput& input,
                                      const DesignProgressCallback& progress = {});

}  // namespace hexapod
