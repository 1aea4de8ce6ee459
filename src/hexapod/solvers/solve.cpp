// solve() (solvers/solve.hpp): the argument checks, the multistart points, the worker threads and
// the choice of the best start; one start is solved by solvers/ipopt_backend.hpp or
// solvers/nlopt_backend.hpp, a global start by isres and then the local polish.
#include "hexapod/solvers/solve.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "hexapod/core/sobol.hpp"
#include "hexapod/solvers/ipopt_backend.hpp"
#include "hexapod/solvers/nlopt_backend.hpp"

namespace hexapod {
namespace {

struct AlgorithmTraits {
  Algorithm algorithm;
  const char* name;
  bool gradients;
  bool constraints;
  bool global;
};

constexpr std::array<AlgorithmTraits, 6> kAlgorithms = {{
    {Algorithm::kIpopt, "ipopt", true, true, false},
    {Algorithm::kSlsqp, "slsqp", true, true, false},
    {Algorithm::kMma, "mma", true, true, false},
    {Algorithm::kCobyla, "cobyla", false, true, false},
    {Algorithm::kBobyqa, "bobyqa", false, false, false},
    {Algorithm::kIsres, "isres", false, true, true},
}};

const AlgorithmTraits& traits(Algorithm a) {
  for (const AlgorithmTraits& t : kAlgorithms) {
    if (t.algorithm == a) return t;
  }
  throw std::invalid_argument("solve: unknown algorithm " + std::to_string(int(a)));
}

std::string bounds_text(const Nlp& nlp, int j) {
  return "[" + std::to_string(nlp.variable_lower()[j]) + ", " +
         std::to_string(nlp.variable_upper()[j]) + "]";
}

// Throws unless every variable bound is finite (`why` says who needs them).
void require_finite_bounds(const Nlp& nlp, const std::string& why) {
  for (int j = 0; j < nlp.variables(); ++j) {
    if (!std::isfinite(nlp.variable_lower()[j]) || !std::isfinite(nlp.variable_upper()[j]))
      throw std::invalid_argument("solve: " + why + " needs finite bounds, and variable " +
                                  nlp.variable_name(j) + " has " + bounds_text(nlp, j));
  }
}

void check_arguments(const Nlp& nlp, const std::vector<double>& x0, const SolverOptions& options) {
  const int n = nlp.variables();
  const int m = nlp.constraints();
  if (int(x0.size()) != n)
    throw std::invalid_argument("solve: x0 has " + std::to_string(x0.size()) + " values for " +
                                std::to_string(n) + " variables");
  for (int j = 0; j < n; ++j) {
    // Written so that a NaN fails too.
    if (!(nlp.variable_lower()[j] <= x0[j] && x0[j] <= nlp.variable_upper()[j]))
      throw std::invalid_argument("solve: x0 of variable " + nlp.variable_name(j) + " = " +
                                  std::to_string(x0[j]) + " is outside its bounds " +
                                  bounds_text(nlp, j));
  }
  if (options.starts < 1) throw std::invalid_argument("solve: starts must be at least 1");
  if (options.max_evaluations < 1)
    throw std::invalid_argument("solve: max_evaluations must be at least 1");
  if (options.threads < 0) throw std::invalid_argument("solve: threads must be 0 (all) or more");
  if (!(options.tolerance > 0)) throw std::invalid_argument("solve: tolerance must be positive");
  if (!(options.constraint_tolerance >= 0))
    throw std::invalid_argument("solve: constraint_tolerance must not be negative");

  const bool global = is_global(options.algorithm);
  if (global && is_global(options.polish))
    throw std::invalid_argument(
        std::string("solve: the polish after ") + algorithm_name(options.algorithm) +
        " must be a local algorithm, not " + algorithm_name(options.polish));
  for (Algorithm used : {options.algorithm, global ? options.polish : options.algorithm}) {
    if (m > 0 && !handles_constraints(used))
      throw std::invalid_argument(std::string("solve: ") + algorithm_name(used) +
                                  " takes variable bounds only, and the problem has " +
                                  std::to_string(m) + " constraints");
  }
  if (global) {
    if (options.starts != 1)
      throw std::invalid_argument(std::string("solve: ") + algorithm_name(options.algorithm) +
                                  " runs as a single start (its random generator is NLopt's "
                                  "global state), not " +
                                  std::to_string(options.starts));
    require_finite_bounds(nlp, algorithm_name(options.algorithm));
  }
  if (options.starts > 1) {
    if (n > SobolSequence::kMaxDimension)
      throw std::invalid_argument("solve: a multistart samples at most " +
                                  std::to_string(SobolSequence::kMaxDimension) +
                                  " variables, and the problem has " + std::to_string(n));
    if (options.seed == 0)
      throw std::invalid_argument(
          "solve: the multistart seed must be at least 1 (Sobol point 0, "
          "the origin, is not used)");
    require_finite_bounds(nlp, "a multistart");
  }
}

// Start 0 is x0; start k >= 1 is Sobol point x_(seed + k - 1) mapped into the variable box, then
// completed by the Nlp (Nlp::complete_start).
std::vector<std::vector<double>> start_points(const Nlp& nlp, const std::vector<double>& x0,
                                              const SolverOptions& options) {
  std::vector<std::vector<double>> points = {x0};
  if (options.starts == 1) return points;
  const int n = nlp.variables();
  SobolSequence sobol(n);
  std::vector<double> u(n);
  while (sobol.next_index() < options.seed) sobol.next(u.data());
  for (int k = 1; k < options.starts; ++k) {
    sobol.next(u.data());
    std::vector<double> x(n);
    for (int j = 0; j < n; ++j) {
      const double lower = nlp.variable_lower()[j];
      const double upper = nlp.variable_upper()[j];
      x[j] = std::min(upper, lower + u[j] * (upper - lower));  // min: against rounding up
    }
    nlp.complete_start(x.data());  // auxiliary (epigraph) variables from the sampled ones
    points.push_back(std::move(x));
  }
  return points;
}

StartResult solve_locally(const Nlp& nlp, const std::vector<double>& x0, Algorithm algorithm,
                          const SolverOptions& options, int start, int starts,
                          const ProgressCallback& progress) {
  if (algorithm == Algorithm::kIpopt)
    return solve_with_ipopt(nlp, x0, options, start, starts, progress);
  return solve_with_nlopt(nlp, x0, algorithm, options, start, starts, progress);
}

// The global algorithm from x0, then the polish from its best point. The result describes the
// polished point; its history and counts are those of both runs, the polish's rows numbered on
// from the global run's.
StartResult solve_globally(const Nlp& nlp, const std::vector<double>& x0,
                           const SolverOptions& options, int start, int starts,
                           const ProgressCallback& progress) {
  StartResult global =
      solve_with_nlopt(nlp, x0, options.algorithm, options, start, starts, progress);
  if (!global.evaluated) return global;
  // After the global run's last evaluation; Ipopt numbers its starting point 0.
  const int offset = global.iterations + (options.polish == Algorithm::kIpopt ? 1 : 0);
  ProgressCallback renumbered;
  if (progress) {
    renumbered = [&](const Progress& row) {
      Progress shifted = row;
      shifted.iteration += offset;
      progress(shifted);
    };
  }
  StartResult polished =
      solve_locally(nlp, global.x, options.polish, options, start, starts, renumbered);
  for (Progress& row : polished.history) row.iteration += offset;
  global.history.insert(global.history.end(), polished.history.begin(), polished.history.end());
  polished.history = std::move(global.history);
  polished.x0 = x0;
  polished.iterations += global.iterations;
  polished.evaluations += global.evaluations;
  polished.status = std::string(algorithm_name(options.algorithm)) + " " +
                    std::to_string(global.evaluations) + " evaluations (" + global.status +
                    "), then " + algorithm_name(options.polish) + ": " + polished.status;
  return polished;
}

// Converged and feasible first, then the lowest objective, then the lowest index (the first
// found in index order wins ties); -1 when no start could be evaluated.
int best_start(const std::vector<StartResult>& starts, double constraint_tolerance) {
  const auto preferred = [&](const StartResult& s) {
    return s.converged && s.max_violation <= constraint_tolerance;
  };
  int best = -1;
  for (int k = 0; k < int(starts.size()); ++k) {
    const StartResult& s = starts[k];
    if (!s.evaluated) continue;
    if (best < 0) {
      best = k;
      continue;
    }
    const StartResult& b = starts[best];
    if (preferred(s) != preferred(b)) {
      if (preferred(s)) best = k;
    } else if (s.objective < b.objective) {
      best = k;
    }
  }
  return best;
}

}  // namespace

const char* algorithm_name(Algorithm a) { return traits(a).name; }

bool algorithm_from_name(const std::string& name, Algorithm* a) {
  for (const AlgorithmTraits& t : kAlgorithms) {
    if (name == t.name) {
      *a = t.algorithm;
      return true;
    }
  }
  return false;
}

bool uses_gradients(Algorithm a) { return traits(a).gradients; }
bool handles_constraints(Algorithm a) { return traits(a).constraints; }
bool is_global(Algorithm a) { return traits(a).global; }

bool SolveResult::feasible() const {
  return best >= 0 && starts[best].max_violation <= constraint_tolerance;
}

void evaluate_final_point(const Nlp& nlp, StartResult* result) {
  NlpEvaluation e;
  result->evaluated = nlp.evaluate(result->x.data(), false, &e);
  if (result->evaluated) {
    result->objective = e.objective;
    result->max_violation = max_violation(nlp, e.constraints);
  } else {
    result->objective = result->max_violation = std::numeric_limits<double>::infinity();
  }
}

SolveResult solve(const Nlp& nlp, const std::vector<double>& x0, const SolverOptions& options,
                  const ProgressCallback& progress) {
  check_arguments(nlp, x0, options);
  const std::vector<std::vector<double>> points = start_points(nlp, x0, options);
  const int starts = options.starts;

  std::mutex progress_mutex;
  ProgressCallback serialised;
  if (progress) {
    serialised = [&](const Progress& row) {
      const std::lock_guard<std::mutex> lock(progress_mutex);
      progress(row);
    };
  }

  std::vector<StartResult> results(starts);
  std::vector<std::exception_ptr> failures(starts);
  std::atomic<int> next_start = 0;
  std::atomic<bool> failed = false;  // no new starts after an exception
  const auto work = [&] {
    for (int k = next_start++; k < starts && !failed; k = next_start++) {
      try {
        results[k] =
            is_global(options.algorithm)
                ? solve_globally(nlp, points[k], options, k, starts, serialised)
                : solve_locally(nlp, points[k], options.algorithm, options, k, starts, serialised);
      } catch (...) {
        failures[k] = std::current_exception();
        failed = true;
      }
    }
  };
  const int hardware = std::max(1, int(std::thread::hardware_concurrency()));
  const int threads = std::clamp(options.threads == 0 ? hardware : options.threads, 1, starts);
  if (threads == 1) {
    work();
  } else {
    std::vector<std::jthread> pool;  // joined on destruction
    for (int t = 0; t < threads; ++t) pool.emplace_back(work);
  }
  for (const std::exception_ptr& failure : failures) {
    if (failure) std::rethrow_exception(failure);
  }

  SolveResult result;
  result.algorithm = options.algorithm;
  result.constraint_tolerance = options.constraint_tolerance;
  result.best = best_start(results, options.constraint_tolerance);
  result.starts = std::move(results);
  return result;
}

}  // namespace hexapod
