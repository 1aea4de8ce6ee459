// The Ipopt back end of solve() (solvers/solve.hpp): one local solve of an Nlp by Ipopt's
// interior-point method with exact first derivatives (a dense Jacobian) and a limited-memory
// (L-BFGS) Hessian of the Lagrangian. Ipopt solves are serialised process-wide by a mutex: the
// MUMPS build it uses (dmumps_seq) crashes when two instances run at once.
#pragma once

#include <vector>

#include "hexapod/solvers/nlp.hpp"
#include "hexapod/solvers/solve.hpp"

namespace hexapod {

// Solves `nlp` from `x0` (inside the variable bounds) with tol = options.tolerance,
// constr_viol_tol = options.constraint_tolerance and max_iter = options.max_evaluations. Each
// iteration appends a row, with the given start and starts, to the result's history and passes
// it to `progress` (when set; the caller serialises it across threads). Rethrows an exception of
// the Nlp or of `progress` after stopping Ipopt.
StartResult solve_with_ipopt(const Nlp& nlp, const std::vector<double>& x0,
                             const SolverOptions& options, int start, int starts,
                             const ProgressCallback& progress);

}  // namespace hexapod
