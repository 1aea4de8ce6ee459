// NLopt back end: one nlopt_opt per run (so per thread), an objective callback and up to two
// mconstraint callbacks (inequalities, equalities) sharing the last evaluation and its point, since
// NLopt evaluates the objective and then the constraints at each point.
#include "hexapod/solvers/nlopt_backend.hpp"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include "hexapod/solvers/evaluation_cache.hpp"

namespace hexapod {
namespace {

nlopt_algorithm nlopt_algorithm_of(Algorithm algorithm) {
  switch (algorithm) {
    case Algorithm::kSlsqp:
      return NLOPT_LD_SLSQP;
    case Algorithm::kMma:
      return NLOPT_LD_MMA;
    case Algorithm::kCobyla:
      return NLOPT_LN_COBYLA;
    case Algorithm::kBobyqa:
      return NLOPT_LN_BOBYQA;
    case Algorithm::kIsres:
      return NLOPT_GN_ISRES;
    case Algorithm::kIpopt:
      break;
  }
  throw std::invalid_argument(std::string("solve_with_nlopt: ") + algorithm_name(algorithm) +
                              " is not an NLopt algorithm");
}

// One side of a constraint row as an NLopt inequality c <= 0: g_lower - g or g - g_upper.
struct InequalityRow {
  int row;
  bool upper;
};

// The state of one run, the `data` of every callback.
class Run {
 public:
  Run(const Nlp& nlp, std::vector<InequalityRow> inequalities, std::vector<int> equalities,
      int start, int starts, double constraint_tolerance, const ProgressCallback& progress,
      StartResult* result)
      : nlp_(nlp),
        inequalities_(std::move(inequalities)),
        equalities_(std::move(equalities)),
        start_(start),
        starts_(starts),
        constraint_tolerance_(constraint_tolerance),
        progress_(progress),
        result_(result),
        cache_(nlp, &result->evaluations) {}

  void set_opt(nlopt_opt opt) { opt_ = opt; }
  const std::vector<InequalityRow>& inequalities() const { return inequalities_; }
  const std::vector<int>& equalities() const { return equalities_; }
  const std::exception_ptr& failure() const { return failure_; }
  bool undefined_seen() const { return undefined_seen_; }
  bool has_best() const { return has_best_; }
  const std::vector<double>& best_x() const { return best_x_; }

  static double objective(unsigned n, const double* x, double* grad, void* data) {
    Run& run = *static_cast<Run*>(data);
    double value = std::numeric_limits<double>::quiet_NaN();
    run.guarded([&] {
      const NlpEvaluation* e = run.evaluation_at(x, grad != nullptr);
      if (!e) return;
      if (grad) std::copy_n(e->gradient.begin(), n, grad);
      value = e->objective;
      run.record(x, *e);
    });
    return value;
  }

  static void inequality(unsigned m, double* result, unsigned n, const double* x, double* grad,
                         void* data) {
    Run& run = *static_cast<Run*>(data);
    run.guarded([&] {
      const NlpEvaluation* e = run.evaluation_at(x, grad != nullptr);
      if (!e) {
        std::fill_n(result, m, std::numeric_limits<double>::quiet_NaN());
        return;
      }
      for (unsigned k = 0; k < m; ++k) {
        const InequalityRow side = run.inequalities_[k];
        const double sign = side.upper ? 1 : -1;
        const double bound = side.upper ? run.nlp_.constraint_upper()[side.row]
                                        : run.nlp_.constraint_lower()[side.row];
        result[k] = sign * (e->constraints[side.row] - bound);
        if (grad) {
          for (unsigned j = 0; j < n; ++j) grad[k * n + j] = sign * e->jacobian[side.row * n + j];
        }
      }
    });
  }

  static void equality(unsigned m, double* result, unsigned n, const double* x, double* grad,
                       void* data) {
    Run& run = *static_cast<Run*>(data);
    run.guarded([&] {
      const NlpEvaluation* e = run.evaluation_at(x, grad != nullptr);
      if (!e) {
        std::fill_n(result, m, std::numeric_limits<double>::quiet_NaN());
        return;
      }
      for (unsigned k = 0; k < m; ++k) {
        const int row = run.equalities_[k];
        result[k] = e->constraints[row] - run.nlp_.constraint_lower()[row];
        if (grad) std::copy_n(e->jacobian.begin() + row * n, n, grad + k * n);
      }
    });
  }

 private:
  // Runs a callback body so that no exception reaches NLopt: the first is kept for
  // solve_with_nlopt to rethrow, and the run is stopped. A body that finds the Nlp undefined
  // returns NaN values, the run being stopped by evaluation_at.
  template <typename Body>
  void guarded(const Body& body) {
    try {
      body();
    } catch (...) {
      if (!failure_) failure_ = std::current_exception();
      nlopt_force_stop(opt_);
    }
  }

  // The Nlp at x, with derivatives when asked; null (after stopping the run) where the Nlp is
  // undefined. Reuses the last evaluation when x is its point (and it has the derivatives).
  const NlpEvaluation* evaluation_at(const double* x, bool derivatives) {
    const NlpEvaluation* e = cache_.at(x, derivatives);
    if (e) return e;
    undefined_seen_ = true;
    nlopt_force_stop(opt_);
    return nullptr;
  }

  // A progress row for an objective evaluation, and the best point so far.
  void record(const double* x, const NlpEvaluation& e) {
    const double violation = max_violation(nlp_, e.constraints);
    const Progress row{start_, starts_, ++result_->iterations, e.objective, violation};
    const bool feasible = violation <= constraint_tolerance_;
    const bool best_feasible = best_violation_ <= constraint_tolerance_;
    const bool better = !has_best_ || (feasible && !best_feasible) ||
                        (feasible && best_feasible && e.objective < best_objective_) ||
                        (!feasible && !best_feasible && violation < best_violation_);
    if (better) {
      has_best_ = true;
      best_x_.assign(x, x + nlp_.variables());
      best_objective_ = e.objective;
      best_violation_ = violation;
    }
    result_->history.push_back(row);
    if (progress_) progress_(row);
  }

  const Nlp& nlp_;
  const std::vector<InequalityRow> inequalities_;  // the rows of the inequality mconstraint
  const std::vector<int> equalities_;              // the rows of the equality mconstraint
  const int start_;
  const int starts_;
  const double constraint_tolerance_;
  const ProgressCallback& progress_;
  StartResult* result_;
  nlopt_opt opt_ = nullptr;
  std::exception_ptr failure_;
  bool undefined_seen_ = false;

  EvaluationCache cache_;

  bool has_best_ = false;
  std::vector<double> best_x_;
  double best_objective_ = 0;
  double best_violation_ = 0;
};

// NLopt's result code and what it means here.
std::string status_in_words(nlopt_result code, int max_evaluations) {
  const std::string name = nlopt_result_to_string(code);
  switch (code) {
    case NLOPT_SUCCESS:
      return name + ": the algorithm reports convergence";
    case NLOPT_FTOL_REACHED:
      return name + ": the objective changed by less than the relative tolerance";
    case NLOPT_XTOL_REACHED:
      return name + ": the step is below the x tolerance";
    case NLOPT_MAXEVAL_REACHED:
      return name + ": stopped after " + std::to_string(max_evaluations) +
             " evaluations, not converged";
    case NLOPT_ROUNDOFF_LIMITED:
      return name + ": stopped by roundoff errors, not converged";
    case NLOPT_FAILURE:
      return name + ": the algorithm failed";
    case NLOPT_INVALID_ARGS:
      return name + ": NLopt rejected the problem or an option";
    default:
      return name;
  }
}

using OptPointer = std::unique_ptr<nlopt_opt_s, decltype(&nlopt_destroy)>;

}  // namespace

StartResult solve_with_nlopt(const Nlp& nlp, const std::vector<double>& x0, Algorithm algorithm,
                             const SolverOptions& options, int start, int starts,
                             const ProgressCallback& progress) {
  const int n = nlp.variables();
  const int m = nlp.constraints();
  StartResult result;
  result.start = start;
  result.x0 = x0;
  result.x = x0;

  std::vector<InequalityRow> inequalities;
  std::vector<int> equalities;
  for (int i = 0; i < m; ++i) {
    const double lower = nlp.constraint_lower()[i];
    const double upper = nlp.constraint_upper()[i];
    if (lower == upper) {
      equalities.push_back(i);
      continue;
    }
    if (std::isfinite(lower)) inequalities.push_back({i, false});
    if (std::isfinite(upper)) inequalities.push_back({i, true});
  }

  // MMA has no equality constraints: with any, it runs inside NLopt's augmented Lagrangian,
  // which moves the equalities into the objective and leaves MMA the inequalities.
  const bool augmented_lagrangian = algorithm == Algorithm::kMma && !equalities.empty();
  const OptPointer opt(
      nlopt_create(augmented_lagrangian ? NLOPT_AUGLAG_EQ : nlopt_algorithm_of(algorithm), n),
      nlopt_destroy);
  const OptPointer inner(augmented_lagrangian ? nlopt_create(NLOPT_LD_MMA, n) : nullptr,
                         nlopt_destroy);
  if (!opt || (augmented_lagrangian && !inner))
    throw std::runtime_error("solve_with_nlopt: nlopt_create failed");
  Run run(nlp, std::move(inequalities), std::move(equalities), start, starts,
          options.constraint_tolerance, progress, &result);
  run.set_opt(opt.get());

  nlopt_set_lower_bounds(opt.get(), nlp.variable_lower().data());
  nlopt_set_upper_bounds(opt.get(), nlp.variable_upper().data());
  nlopt_set_min_objective(opt.get(), &Run::objective, &run);
  const std::vector<double> inequality_tolerances(run.inequalities().size(),
                                                  options.constraint_tolerance);
  const std::vector<double> equality_tolerances(run.equalities().size(),
                                                options.constraint_tolerance);
  if (!run.inequalities().empty()) {
    nlopt_add_inequality_mconstraint(opt.get(), unsigned(run.inequalities().size()),
                                     &Run::inequality, &run, inequality_tolerances.data());
  }
  if (!run.equalities().empty()) {
    nlopt_add_equality_mconstraint(opt.get(), unsigned(run.equalities().size()), &Run::equality,
                                   &run, equality_tolerances.data());
  }
  if (algorithm != Algorithm::kIsres) nlopt_set_ftol_rel(opt.get(), options.tolerance);
  // The derivative-free ones also stop on their trust region's size: COBYLA's linear models
  // otherwise wander at ~1e-9 of the optimum until maxeval, and BOBYQA cannot meet a relative
  // objective change where the minimum is 0.
  if (!uses_gradients(algorithm) && algorithm != Algorithm::kIsres)
    nlopt_set_xtol_rel(opt.get(), options.tolerance);
  nlopt_set_maxeval(opt.get(), options.max_evaluations);
  if (augmented_lagrangian) {
    nlopt_set_ftol_rel(inner.get(), options.tolerance);
    nlopt_set_local_optimizer(opt.get(), inner.get());  // copies it
  }

  if (algorithm == Algorithm::kIsres) nlopt_srand(static_cast<unsigned long>(options.seed));
  std::vector<double> x = x0;
  double final_objective = 0;
  const nlopt_result code = nlopt_optimize(opt.get(), x.data(), &final_objective);
  if (run.failure()) std::rethrow_exception(run.failure());

  if (run.undefined_seen()) {
    result.status = "stopped: the model is undefined at a trial point";
    if (run.has_best()) result.x = run.best_x();
  } else {
    result.status = status_in_words(code, options.max_evaluations);
    result.converged =
        code == NLOPT_SUCCESS || code == NLOPT_FTOL_REACHED || code == NLOPT_XTOL_REACHED;
    result.x = x;
  }

  evaluate_final_point(nlp, &result);
  return result;
}

}  // namespace hexapod
