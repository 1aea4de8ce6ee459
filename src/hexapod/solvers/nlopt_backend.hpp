// The NLopt back end of solve() (solvers/solve.hpp): one run of LD_SLSQP, LD_MMA, LN_COBYLA,
// LN_BOBYQA or GN_ISRES through NLopt's C API, with the Nlp's two-sided constraints
// g_lower <= g(x) <= g_upper written as NLopt's c(x) <= 0 (one row per finite side) and
// c(x) = 0 (rows with g_lower == g_upper; MMA, which has no equality constraints, then runs inside
// NLopt's augmented Lagrangian AUGLAG_EQ).
#pragma once

#include <vector>

#include "hexapod/solvers/nlp.hpp"
#include "hexapod/solvers/solve.hpp"

namespace hexapod {

// Solves `nlp` from `x0` (inside the variable bounds) with `algorithm` (not kIpopt): ftol_rel =
// options.tolerance (not for isres, which runs for all its evaluations), maxeval =
// options.max_evaluations, every constraint row with tolerance options.constraint_tolerance.
// isres is seeded with nlopt_srand(options.seed), NLopt's process-wide generator: the caller must
// not run two isres solves at once if it wants them repeatable. Each objective evaluation appends
// a row, with the given start and starts, to the result's history and passes it to `progress`
// (when set; the caller serialises it across threads). Where the Nlp is undefined the run stops,
// and the result is the best point it evaluated (feasible first, then the lowest objective; the
// lowest violation among infeasible ones). Rethrows an exception of the Nlp or of `progress` after
// stopping NLopt.
StartResult solve_with_nlopt(const Nlp& nlp, const std::vector<double>& x0, Algorithm algorithm,
                             const SolverOptions& options, int start, int starts,
                             const ProgressCallback& progress);

}  // namespace hexapod
