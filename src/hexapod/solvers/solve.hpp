// Solving an Nlp (solvers/nlp.hpp) with Ipopt or NLopt, from one start or many
// (docs/optimization.md, "Solvers"):
//
// clang-format off
//   local, exact gradients   ipopt (limited-memory Hessian), slsqp, mma (NLopt LD_SLSQP, LD_MMA)
//   local, derivative-free   cobyla (LN_COBYLA), bobyqa (LN_BOBYQA: an Nlp without constraints)
//   global                   isres (GN_ISRES, a single start), then a local polish from its best
//   multistart               start 0 is x0; start k >= 1 the Sobol point x_(seed + k - 1)
//                            (core/sobol.hpp) mapped into the variable box, then
//                            Nlp::complete_start; each solved by the local algorithm
// clang-format on
//
// Starts run in parallel on `threads` threads (0: all cores), Ipopt solves one at a time
// process-wide (its MUMPS is not thread-safe); the result is the same for a given seed whatever
// the thread count. No exception crosses a solver callback: an undefined evaluation is a failed
// step, and an exception from the Nlp or the progress callback stops the run and is rethrown by
// solve() once every thread has finished. A start's objective and max_violation are recomputed
// at its final x.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "hexapod/solvers/nlp.hpp"

namespace hexapod {

enum class Algorithm { kIpopt, kSlsqp, kMma, kCobyla, kBobyqa, kIsres };

// "ipopt", "slsqp", "mma", "cobyla", "bobyqa", "isres" (the names in problem files and options).
const char* algorithm_name(Algorithm a);
bool algorithm_from_name(const std::string& name, Algorithm* a);
bool uses_gradients(Algorithm a);
bool handles_constraints(Algorithm a);  // false for bobyqa
bool is_global(Algorithm a);            // isres

struct SolverOptions {
  Algorithm algorithm = Algorithm::kIpopt;
  Algorithm polish = Algorithm::kSlsqp;  // the local algorithm after a global one
  double tolerance = 1e-8;               // relative change of the objective (ftol_rel / Ipopt tol)
  double constraint_tolerance = 1e-6;    // in the Nlp's scaled constraint units
  int max_evaluations = 2000;            // per start (Ipopt: iterations)
  int starts = 1;                        // multistart: number of starts including x0
  std::uint64_t seed = 1;                // Sobol skip: start k uses point seed + k - 1
  int threads = 0;                       // 0: std::thread::hardware_concurrency()
};

struct Progress {
  int start;         // 0-based
  int starts;        // total
  int iteration;     // within the start: Ipopt's iteration count (0: the starting point); for
                     // NLopt the objective evaluation count, from 1
  double objective;  // at the current iterate
  double max_violation;
};
// Called from solver threads, serialised by the solver (never concurrently).
using ProgressCallback = std::function<void(const Progress&)>;

struct StartResult {
  int start = 0;
  std::vector<double> x0, x;
  double objective = 0;
  double max_violation = 0;
  int iterations = 0;   // Ipopt iterations; NLopt objective evaluations
  int evaluations = 0;  // calls of Nlp::evaluate, the final re-evaluation excluded
  // The Nlp is defined at x, so that objective and max_violation are its values there; when
  // false both are +infinity (the run could not evaluate even its starting point).
  bool evaluated = false;
  bool converged = false;         // the solver reports success (a KKT point / tolerance met)
  std::string status;             // the solver's own status in words: "Optimal Solution Found", ...
  std::vector<Progress> history;  // one row per iteration
};

struct SolveResult {
  Algorithm algorithm = Algorithm::kIpopt;  // solve() sets the one it ran
  std::vector<StartResult> starts;          // in start order
  // Index into starts; -1 when no start could be evaluated. Among evaluated starts: converged and
  // feasible first, then the lowest objective, then the lowest index.
  int best = -1;
  bool feasible() const;  // best exists and its max_violation <= constraint_tolerance
  const StartResult& best_start() const { return starts.at(best); }
  double constraint_tolerance = 0;
};

// The reported objective and max_violation of a start, never the solver's internals: evaluated
// at result->x (+infinity, with evaluated false, where the Nlp is undefined). Every back end ends
// with it.
void evaluate_final_point(const Nlp& nlp, StartResult* result);

// Throws std::invalid_argument for an option the Nlp cannot take: x0 of the wrong size or outside
// the variable bounds, bobyqa (also as the polish) with constraints, isres as the polish, isres
// with starts != 1 or an infinite bound, starts > 1 with an infinite bound or more than 21
// variables, seed 0 with starts > 1, or a non-positive starts, max_evaluations or tolerance.
SolveResult solve(const Nlp& nlp, const std::vector<double>& x0, const SolverOptions& options,
                  const ProgressCallback& progress = {});

}  // namespace hexapod
