// Ipopt back end: an Ipopt::TNLP adapter over an Nlp. Ipopt asks for f, grad f, g and the
// Jacobian in separate calls, mostly at the same x, so the adapter keeps the last evaluation and
// its point; trial points of the line search are evaluated without derivatives.
#include "hexapod/solvers/ipopt_backend.hpp"

#include <algorithm>
#include <coin/IpIpoptApplication.hpp>
#include <coin/IpTNLP.hpp>
#include <exception>
#include <limits>
#include <mutex>
#include <string>

#include "hexapod/solvers/evaluation_cache.hpp"

namespace hexapod {
namespace {

using Ipopt::Index;
using Ipopt::Number;

// MUMPS 5.5 (dmumps_seq, Ipopt's linear solver here) keeps state in Fortran module variables
// (dmumps_load.F): two Ipopt solves at once in two threads abort the process with "Attempt to
// DEALLOCATE unallocated 'load_flops'". Ipopt solves, from the creation of the application to its
// destruction, are therefore serialised process-wide.
std::mutex ipopt_mutex;

// Ipopt's acceptable_tol (the KKT tolerance of a point it may stop at after 15 iterations without
// progress) relative to tol: Ipopt's own default ratio, 1e-6 / 1e-8.
constexpr double kAcceptableToleranceFactor = 100;

class NlpAdapter : public Ipopt::TNLP {
 public:
  NlpAdapter(const Nlp& nlp, const std::vector<double>& x0, int start, int starts,
             const ProgressCallback& progress, StartResult* result)
      : nlp_(nlp),
        x0_(x0),
        start_(start),
        starts_(starts),
        progress_(progress),
        result_(result),
        cache_(nlp, &result->evaluations) {}

  // The first exception thrown by the Nlp or the progress callback (null when none).
  const std::exception_ptr& failure() const { return failure_; }
  // Whether finalize_solution was called (it is not when Ipopt fails before its first iterate).
  bool finalized() const { return finalized_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = nlp_.variables();
    m = nlp_.constraints();
    nnz_jac_g = n * m;
    nnz_h_lag = 0;  // limited-memory Hessian
    index_style = C_STYLE;
    return true;
  }

  // Infinite bounds pass through: Ipopt reads any value beyond -/+1e19 as "no bound".
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    std::copy_n(nlp_.variable_lower().begin(), n, x_l);
    std::copy_n(nlp_.variable_upper().begin(), n, x_u);
    std::copy_n(nlp_.constraint_lower().begin(), m, g_l);
    std::copy_n(nlp_.constraint_upper().begin(), m, g_u);
    return true;
  }

  // Only x: Ipopt asks for multipliers only with warm-start options, which are not set.
  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*, Number*, Index,
                          bool init_lambda, Number*) override {
    if (init_z || init_lambda) return false;
    if (init_x) std::copy_n(x0_.begin(), n, x);
    return true;
  }

  bool eval_f(Index, const Number* x, bool, Number& obj_value) override {
    return guarded([&] {
      const NlpEvaluation* e = evaluation_at(x, false);
      if (e) obj_value = e->objective;
      return e != nullptr;
    });
  }

  bool eval_grad_f(Index n, const Number* x, bool, Number* grad_f) override {
    return guarded([&] {
      const NlpEvaluation* e = evaluation_at(x, true);
      if (e) std::copy_n(e->gradient.begin(), n, grad_f);
      return e != nullptr;
    });
  }

  bool eval_g(Index, const Number* x, bool, Index m, Number* g) override {
    return guarded([&] {
      const NlpEvaluation* e = evaluation_at(x, false);
      if (e) std::copy_n(e->constraints.begin(), m, g);
      return e != nullptr;
    });
  }

  // Dense and row-major: element k = i * n + j is d g_i / d x_j, as in NlpEvaluation::jacobian.
  bool eval_jac_g(Index n, const Number* x, bool, Index m, Index nele_jac, Index* iRow, Index* jCol,
                  Number* values) override {
    if (values == nullptr) {
      for (Index i = 0; i < m; ++i) {
        for (Index j = 0; j < n; ++j) {
          iRow[i * n + j] = i;
          jCol[i * n + j] = j;
        }
      }
      return true;
    }
    return guarded([&] {
      const NlpEvaluation* e = evaluation_at(x, true);
      if (e) std::copy_n(e->jacobian.begin(), nele_jac, values);
      return e != nullptr;
    });
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*,
                         const Number*, Index, const Number*, const Number*, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    result_->x.assign(x, x + n);
    finalized_ = true;
  }

  // A progress row per iteration; returning false stops Ipopt (User_Requested_Stop) after an
  // exception in an evaluation or in the progress callback.
  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number obj_value, Number inf_pr,
                             Number, Number, Number, Number, Number, Number, Index,
                             const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    if (failure_) return false;
    return guarded([&] {
      const Progress row{start_, starts_, iter, obj_value, inf_pr};
      result_->history.push_back(row);
      result_->iterations = iter;
      if (progress_) progress_(row);
      return true;
    });
  }

 private:
  // Runs a callback body so that no exception reaches Ipopt: the first is kept for
  // solve_with_ipopt to rethrow, and the callback reports failure.
  template <typename Body>
  bool guarded(const Body& body) {
    try {
      return body();
    } catch (...) {
      if (!failure_) failure_ = std::current_exception();
      return false;
    }
  }

  // The Nlp at x, with derivatives when asked; null where the Nlp is undefined. Reuses the last
  // evaluation when x is its point (and it has the derivatives asked for).
  const NlpEvaluation* evaluation_at(const Number* x, bool derivatives) {
    const NlpEvaluation* e = cache_.at(x, derivatives);
    return e;
  }

  const Nlp& nlp_;
  const std::vector<double>& x0_;
  const int start_;
  const int starts_;
  const ProgressCallback& progress_;
  StartResult* result_;
  std::exception_ptr failure_;
  bool finalized_ = false;

  EvaluationCache cache_;
};

// Ipopt's return status in its own words (the messages of IpoptApplication's final output).
std::string status_in_words(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
      return "Optimal Solution Found";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Solved To Acceptable Level";
    case Ipopt::Infeasible_Problem_Detected:
      return "Converged to a point of local infeasibility: problem may be infeasible";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "Search Direction is becoming Too Small";
    case Ipopt::Diverging_Iterates:
      return "Iterates diverging: problem might be unbounded";
    case Ipopt::User_Requested_Stop:
      return "Stopping optimization at current point as requested by user";
    case Ipopt::Feasible_Point_Found:
      return "Feasible point for square problem found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Maximum Number of Iterations Exceeded";
    case Ipopt::Restoration_Failed:
      return "Restoration Failed";
    case Ipopt::Error_In_Step_Computation:
      return "Error in step computation (regularization becomes too large?)";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "Maximum CPU time exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return "Problem has too few degrees of freedom";
    case Ipopt::Invalid_Problem_Definition:
      return "Problem has inconsistent variable bounds or constraint sides";
    case Ipopt::Invalid_Option:
      return "Invalid option";
    case Ipopt::Invalid_Number_Detected:
      return "Invalid number in NLP function or derivative detected (undefined at the start?)";
    case Ipopt::Unrecoverable_Exception:
      return "Unrecoverable exception in Ipopt";
    case Ipopt::NonIpopt_Exception_Thrown:
      return "Unknown exception caught in Ipopt";
    case Ipopt::Insufficient_Memory:
      return "Not enough memory";
    case Ipopt::Internal_Error:
      return "Unknown error in Ipopt (internal error)";
  }
  return "Ipopt return status " + std::to_string(int(status));
}

// Ipopt with the options of solve_with_ipopt on `adapter`, under ipopt_mutex.
Ipopt::ApplicationReturnStatus run_ipopt(const Ipopt::SmartPtr<NlpAdapter>& adapter,
                                         const SolverOptions& options) {
  const std::lock_guard<std::mutex> lock(ipopt_mutex);
  // Destroyed (with its MUMPS instance) before the lock is released.
  const Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  Ipopt::OptionsList& ipopt_options = *app->Options();
  ipopt_options.SetIntegerValue("print_level", 0);
  ipopt_options.SetStringValue("sb", "yes");  // no banner
  ipopt_options.SetStringValue("hessian_approximation", "limited-memory");
  ipopt_options.SetNumericValue("tol", options.tolerance);
  ipopt_options.SetNumericValue("acceptable_tol", kAcceptableToleranceFactor * options.tolerance);
  // An acceptable point must still be feasible by the caller's measure (Ipopt's default, 1e-2,
  // is not).
  ipopt_options.SetNumericValue("constr_viol_tol", options.constraint_tolerance);
  ipopt_options.SetNumericValue("acceptable_constr_viol_tol", options.constraint_tolerance);
  ipopt_options.SetIntegerValue("max_iter", options.max_evaluations);
  const Ipopt::ApplicationReturnStatus status = app->Initialize("");  // "": reads no ipopt.opt
  if (status != Ipopt::Solve_Succeeded) return status;
  return app->OptimizeTNLP(adapter);
}

}  // namespace

StartResult solve_with_ipopt(const Nlp& nlp, const std::vector<double>& x0,
                             const SolverOptions& options, int start, int starts,
                             const ProgressCallback& progress) {
  StartResult result;
  result.start = start;
  result.x0 = x0;
  result.x = x0;

  const Ipopt::SmartPtr<NlpAdapter> adapter =
      new NlpAdapter(nlp, x0, start, starts, progress, &result);
  const Ipopt::ApplicationReturnStatus status = run_ipopt(adapter, options);
  if (adapter->failure()) std::rethrow_exception(adapter->failure());
  result.converged =
      status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  result.status = status_in_words(status);
  if (!adapter->finalized()) result.status += " (no iterate: x is the start)";

  evaluate_final_point(nlp, &result);
  return result;
}

}  // namespace hexapod
