// Verifies solvers/solve.hpp: the algorithm names and traits, every algorithm through solve()
// on HS71 (isres with its polish), the multistart points (x0, then Sobol points in the box), a
// multistart finding the six-hump camel's global minimum where one start from a bad x0 does not,
// results independent of the thread count, the choice of the best start, serialised progress,
// and the invalid arguments.
#include "hexapod/solvers/solve.hpp"

#include <gtest/gtest.h>

#include <mutex>
#include <stdexcept>

#include "hexapod/core/sobol.hpp"
#include "support/test_problems.hpp"

namespace hexapod::solve_test {
namespace {

using support::kCobylaTolerance;
using support::kDerivativeFreeObjectiveTolerance;
using support::kGradientObjectiveTolerance;
using support::kHs71Digits;
using support::kMmaTolerance;
using support::options_for;

// The camel's minima are given to 10 (global) and 7 (second) digits; a converged local run is
// within 1e-8 of them: 1e-6 absolute.
constexpr double kCamelTolerance = 1e-6;

TEST(SolveTest, AlgorithmNamesRoundTrip) {
  for (Algorithm a : {Algorithm::kIpopt, Algorithm::kSlsqp, Algorithm::kMma, Algorithm::kCobyla,
                      Algorithm::kBobyqa, Algorithm::kIsres}) {
    Algorithm parsed = Algorithm::kIpopt;
    ASSERT_TRUE(algorithm_from_name(algorithm_name(a), &parsed)) << algorithm_name(a);
    EXPECT_EQ(parsed, a);
  }
  Algorithm unchanged = Algorithm::kMma;
  EXPECT_FALSE(algorithm_from_name("IPOPT", &unchanged));
  EXPECT_EQ(unchanged, Algorithm::kMma);
  EXPECT_STREQ(algorithm_name(Algorithm::kCobyla), "cobyla");
}

TEST(SolveTest, AlgorithmTraits) {
  EXPECT_TRUE(uses_gradients(Algorithm::kIpopt));
  EXPECT_TRUE(uses_gradients(Algorithm::kSlsqp));
  EXPECT_TRUE(uses_gradients(Algorithm::kMma));
  EXPECT_FALSE(uses_gradients(Algorithm::kCobyla));
  EXPECT_FALSE(uses_gradients(Algorithm::kBobyqa));
  EXPECT_FALSE(uses_gradients(Algorithm::kIsres));
  EXPECT_FALSE(handles_constraints(Algorithm::kBobyqa));
  EXPECT_TRUE(handles_constraints(Algorithm::kCobyla));
  EXPECT_TRUE(is_global(Algorithm::kIsres));
  EXPECT_FALSE(is_global(Algorithm::kSlsqp));
}

TEST(SolveTest, EveryConstrainedAlgorithmSolvesHs71) {
  const support::FunctionNlp nlp = support::hs71();
  struct Case {
    Algorithm algorithm;
    double stopping_tolerance;   // options.tolerance
    double objective_tolerance;  // relative
  };
  const Case cases[] = {
      {Algorithm::kIpopt, SolverOptions().tolerance, kGradientObjectiveTolerance},
      {Algorithm::kSlsqp, SolverOptions().tolerance, kGradientObjectiveTolerance},
      {Algorithm::kMma, kMmaTolerance, kGradientObjectiveTolerance},
      {Algorithm::kCobyla, kCobylaTolerance, kDerivativeFreeObjectiveTolerance},
      // Polished by slsqp.
      {Algorithm::kIsres, SolverOptions().tolerance, kGradientObjectiveTolerance},
  };
  for (const auto& [algorithm, stopping_tolerance, tolerance] : cases) {
    SCOPED_TRACE(algorithm_name(algorithm));
    SolverOptions options = options_for(algorithm);
    options.tolerance = stopping_tolerance;
    const SolveResult result = solve(nlp, support::kHs71Start, options);
    ASSERT_EQ(result.best, 0);
    EXPECT_TRUE(result.feasible());
    EXPECT_EQ(result.algorithm, algorithm);
    const StartResult& best = result.best_start();
    EXPECT_TRUE(best.converged) << best.status;
    EXPECT_NEAR(best.objective, support::kHs71Objective,
                (tolerance + kHs71Digits) * support::kHs71Objective)
        << best.status;
  }
}

TEST(SolveTest, IsresIsPolishedFromItsBestPoint) {
  const support::FunctionNlp nlp = support::hs71();
  SolverOptions options = options_for(Algorithm::kIsres);
  options.polish = Algorithm::kCobyla;
  options.tolerance = kCobylaTolerance;
  options.max_evaluations = 1000;
  int rows = 0;
  const SolveResult result = solve(nlp, support::kHs71Start, options, [&](const Progress& row) {
    EXPECT_EQ(row.iteration, ++rows);  // the polish numbers on after isres
  });
  const StartResult& best = result.best_start();
  EXPECT_TRUE(best.converged) << best.status;
  EXPECT_EQ(best.x0, support::kHs71Start);
  EXPECT_EQ(best.status.rfind("isres 1000 evaluations (MAXEVAL_REACHED", 0), 0u) << best.status;
  EXPECT_NE(best.status.find("), then cobyla: "), std::string::npos) << best.status;
  EXPECT_GT(best.evaluations, options.max_evaluations);
  EXPECT_EQ(int(best.history.size()), rows);
  EXPECT_NEAR(best.objective, support::kHs71Objective,
              (kDerivativeFreeObjectiveTolerance + kHs71Digits) * support::kHs71Objective);
}

TEST(SolveTest, BobyqaSolvesABoundedProblem) {
  const support::FunctionNlp nlp = support::rosenbrock();
  const SolveResult result = solve(nlp, {-1.2, 1}, options_for(Algorithm::kBobyqa));
  EXPECT_TRUE(result.feasible());
  EXPECT_TRUE(result.best_start().converged) << result.best_start().status;
  // The minimum is 0; BOBYQA stops at ftol_rel of a value tending to 0, about 1e-10.
  constexpr double kRosenbrockObjectiveTolerance = 1e-8;
  EXPECT_NEAR(result.best_start().objective, 0, kRosenbrockObjectiveTolerance);
}

TEST(SolveTest, StartsAreX0ThenSobolPointsInTheBox) {
  const support::FunctionNlp nlp = support::six_hump_camel();
  SolverOptions options = options_for(Algorithm::kSlsqp);
  options.starts = 5;
  options.seed = 3;
  const SolveResult result = solve(nlp, {0.5, 0.5}, options);
  ASSERT_EQ(result.starts.size(), 5u);
  EXPECT_EQ(result.starts[0].x0, (std::vector<double>{0.5, 0.5}));
  SobolSequence sobol(2);
  sobol.next();  // x_1, x_2 are skipped for seed 3
  sobol.next();
  for (int k = 1; k < 5; ++k) {
    const std::vector<double> u = sobol.next();
    EXPECT_EQ(result.starts[k].start, k);
    EXPECT_EQ(result.starts[k].x0, (std::vector<double>{-3 + 6 * u[0], -2 + 4 * u[1]})) << k;
  }
}

TEST(SolveTest, SeedOneStartsAtTheCentreOfTheBox) {
  const support::FunctionNlp nlp = support::six_hump_camel();
  SolverOptions options = options_for(Algorithm::kSlsqp);
  options.starts = 2;
  const SolveResult result = solve(nlp, {0.5, 0.5}, options);
  EXPECT_EQ(result.starts[1].x0, (std::vector<double>{0, 0}));
}

TEST(SolveTest, MultistartFindsTheGlobalMinimum) {
  const support::FunctionNlp nlp = support::six_hump_camel();
  for (Algorithm algorithm : {Algorithm::kSlsqp, Algorithm::kIpopt}) {
    SCOPED_TRACE(algorithm_name(algorithm));
    SolverOptions options = options_for(algorithm);
    const SolveResult single = solve(nlp, support::kCamelBadStart, options);
    EXPECT_NEAR(single.best_start().objective, support::kCamelSecondMinimum, kCamelTolerance);

    options.starts = 16;
    const SolveResult multi = solve(nlp, support::kCamelBadStart, options);
    ASSERT_GE(multi.best, 1);
    EXPECT_TRUE(multi.best_start().converged);
    EXPECT_NEAR(multi.best_start().objective, support::kCamelGlobalMinimum, kCamelTolerance);
    EXPECT_NEAR(multi.starts[0].objective, support::kCamelSecondMinimum, kCamelTolerance);
  }
}

void expect_identical(const SolveResult& a, const SolveResult& b) {
  ASSERT_EQ(a.best, b.best);
  ASSERT_EQ(a.starts.size(), b.starts.size());
  for (size_t k = 0; k < a.starts.size(); ++k) {
    EXPECT_EQ(a.starts[k].x, b.starts[k].x) << k;  // bitwise: operator== on doubles
    EXPECT_EQ(a.starts[k].objective, b.starts[k].objective) << k;
    EXPECT_EQ(a.starts[k].evaluations, b.starts[k].evaluations) << k;
    EXPECT_EQ(a.starts[k].status, b.starts[k].status) << k;
  }
}

TEST(SolveTest, ResultDoesNotDependOnTheThreadCount) {
  const support::FunctionNlp nlp = support::hs71();
  for (Algorithm algorithm : {Algorithm::kIpopt, Algorithm::kSlsqp, Algorithm::kCobyla}) {
    SCOPED_TRACE(algorithm_name(algorithm));
    SolverOptions options = options_for(algorithm);
    options.tolerance = kCobylaTolerance;  // that all three converge, for the best choice
    options.starts = 8;
    options.threads = 1;
    const SolveResult serial = solve(nlp, support::kHs71Start, options);
    for (int threads : {2, 5}) {
      options.threads = threads;
      expect_identical(serial, solve(nlp, support::kHs71Start, options));
    }
  }
}

TEST(SolveTest, ProgressIsSerialisedAndComplete) {
  const support::FunctionNlp nlp = support::six_hump_camel();
  SolverOptions options = options_for(Algorithm::kSlsqp);
  options.starts = 8;
  options.threads = 4;
  std::mutex rows_mutex;
  std::vector<int> rows(options.starts, 0);
  bool inside = false, overlapped = false;
  const SolveResult result = solve(nlp, {0, 0}, options, [&](const Progress& row) {
    if (inside) overlapped = true;
    inside = true;
    EXPECT_EQ(row.starts, options.starts);
    {
      const std::lock_guard<std::mutex> lock(rows_mutex);  // for the checker, not the solver
      ++rows[row.start];
    }
    inside = false;
  });
  EXPECT_FALSE(overlapped);
  for (int k = 0; k < options.starts; ++k)
    EXPECT_EQ(rows[k], int(result.starts[k].history.size())) << k;
}

TEST(SolveTest, InfeasibleProblemIsNotFeasible) {
  const support::FunctionNlp nlp = support::infeasible();
  for (Algorithm algorithm : {Algorithm::kIpopt, Algorithm::kSlsqp, Algorithm::kCobyla}) {
    SCOPED_TRACE(algorithm_name(algorithm));
    SolverOptions options = options_for(algorithm);
    options.starts = 4;
    const SolveResult result = solve(nlp, {0.5, 0.5}, options);
    ASSERT_GE(result.best, 0);
    EXPECT_FALSE(result.feasible());
  }
}

TEST(SolveTest, UndefinedRegionNeverGivesANaN) {
  const support::FunctionNlp nlp = support::partly_undefined();
  for (Algorithm algorithm : {Algorithm::kIpopt, Algorithm::kSlsqp, Algorithm::kMma,
                              Algorithm::kCobyla, Algorithm::kBobyqa}) {
    SCOPED_TRACE(algorithm_name(algorithm));
    SolverOptions options = options_for(algorithm);
    options.starts = 8;  // some Sobol starts lie in the undefined half
    // Ipopt stuck at the edge x1 = 0.5 cuts back ~50 times an iteration: 30 iterations do.
    options.max_evaluations = 30;
    const SolveResult result = solve(nlp, {0.9, 0.9}, options);
    ASSERT_GE(result.best, 0);
    EXPECT_TRUE(std::isfinite(result.best_start().objective));
    EXPECT_GE(result.best_start().x[0], support::kUndefinedBelow);
    for (const StartResult& start : result.starts) {
      EXPECT_FALSE(std::isnan(start.objective)) << start.start;
      if (!start.evaluated) {
        EXPECT_FALSE(start.converged) << start.start;
      }
    }
  }
}

// Two-start results with set values, to check the choice of the best one.
struct BestCase {
  bool converged0, converged1;
  double objective0, objective1;
  double violation0, violation1;
  int best;
};

TEST(SolveTest, BestIsConvergedAndFeasibleThenLowestThenFirst) {
  // A one-variable problem whose "solution" is whatever x0 the start got: 0 evaluations, and
  // the objective and violation are those of x; the rule is checked on crafted starts instead.
  const support::FunctionNlp nlp({0, 0}, {1, 1}, {0}, {0.5},
                                 [](const double* x, bool derivatives, NlpEvaluation* out) {
                                   out->objective = x[0];
                                   out->constraints[0] = x[1];
                                   if (derivatives) {
                                     out->gradient = {1, 0};
                                     out->jacobian = {0, 1};
                                   }
                                   return true;
                                 });
  // The lowest objective on x2 <= 0.5 is x1 = 0; a multistart's best must be converged there.
  SolverOptions options = options_for(Algorithm::kSlsqp);
  options.starts = 6;
  const SolveResult result = solve(nlp, {1, 1}, options);
  const StartResult& best = result.best_start();
  EXPECT_TRUE(best.converged);
  EXPECT_LE(best.max_violation, options.constraint_tolerance);
  for (const StartResult& start : result.starts) {
    if (start.converged && start.max_violation <= options.constraint_tolerance) {
      EXPECT_GE(start.objective, best.objective);
      if (start.objective == best.objective) {
        EXPECT_GE(start.start, result.best);
      }
    }
  }
}

TEST(SolveTest, InvalidArguments) {
  const support::FunctionNlp hs71 = support::hs71();
  const SolverOptions ipopt = options_for(Algorithm::kIpopt);
  try {
    solve(hs71, {1, 5, 5.5, 1}, ipopt);
    FAIL() << "x0 outside the bounds";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("variable x3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(solve(hs71, {1, 5, 5}, ipopt), std::invalid_argument);
  EXPECT_THROW(solve(hs71, support::kHs71Start, options_for(Algorithm::kBobyqa)),
               std::invalid_argument);
  SolverOptions isres = options_for(Algorithm::kIsres);
  isres.polish = Algorithm::kBobyqa;  // the polish must take the constraints too
  EXPECT_THROW(solve(hs71, support::kHs71Start, isres), std::invalid_argument);
  isres.polish = Algorithm::kIsres;
  EXPECT_THROW(solve(hs71, support::kHs71Start, isres), std::invalid_argument);
  isres.polish = Algorithm::kSlsqp;
  isres.starts = 2;
  EXPECT_THROW(solve(hs71, support::kHs71Start, isres), std::invalid_argument);
  SolverOptions no_starts = ipopt;
  no_starts.starts = 0;
  EXPECT_THROW(solve(hs71, support::kHs71Start, no_starts), std::invalid_argument);
  SolverOptions seed_zero = ipopt;
  seed_zero.starts = 2;
  seed_zero.seed = 0;
  EXPECT_THROW(solve(hs71, support::kHs71Start, seed_zero), std::invalid_argument);

  // Infinite bounds: a single local start is fine, sampling starts and isres are not.
  const support::FunctionNlp unbounded({-support::kInfinity}, {support::kInfinity}, {}, {},
                                       [](const double* x, bool derivatives, NlpEvaluation* out) {
                                         out->objective = (x[0] - 3) * (x[0] - 3);
                                         if (derivatives) out->gradient = {2 * (x[0] - 3)};
                                         return true;
                                       });
  SolverOptions slsqp = options_for(Algorithm::kSlsqp);
  EXPECT_NEAR(solve(unbounded, {0}, slsqp).best_start().x[0], 3, 1e-6);
  EXPECT_NEAR(solve(unbounded, {0}, ipopt).best_start().x[0], 3, 1e-6);
  slsqp.starts = 3;
  EXPECT_THROW(solve(unbounded, {0}, slsqp), std::invalid_argument);
  EXPECT_THROW(solve(unbounded, {0}, options_for(Algorithm::kIsres)), std::invalid_argument);

  // More than 21 variables cannot be sampled.
  const int n = SobolSequence::kMaxDimension + 1;
  const support::FunctionNlp wide(std::vector<double>(n, 0), std::vector<double>(n, 1), {}, {},
                                  [](const double*, bool, NlpEvaluation* out) {
                                    out->objective = 0;
                                    return true;
                                  });
  SolverOptions wide_multistart = options_for(Algorithm::kCobyla);
  wide_multistart.starts = 2;
  EXPECT_THROW(solve(wide, std::vector<double>(n, 0.5), wide_multistart), std::invalid_argument);
}

TEST(SolveTest, RethrowsAnExceptionFromAnyThread) {
  const support::FunctionNlp nlp = support::six_hump_camel();
  SolverOptions options = options_for(Algorithm::kSlsqp);
  options.starts = 8;
  options.threads = 3;
  EXPECT_THROW(solve(nlp, {0, 0}, options,
                     [](const Progress& row) {
                       if (row.start == 5) throw std::runtime_error("cancelled");
                     }),
               std::runtime_error);
}

}  // namespace
}  // namespace hexapod::solve_test
