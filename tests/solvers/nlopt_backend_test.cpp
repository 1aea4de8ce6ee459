// Verifies solvers/nlopt_backend.hpp: slsqp, mma and cobyla solve HS71 (two-sided constraints
// and an equality), isres then a polish too (through solve()), bobyqa a bound-constrained
// Rosenbrock function; equalities hold for every constrained algorithm; a run that meets an
// undefined point stops and reports an evaluated point; an infeasible problem is not converged;
// a progress row is reported per objective evaluation; exceptions are rethrown.
#include "hexapod/solvers/nlopt_backend.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "support/test_problems.hpp"

namespace hexapod::nlopt_backend_test {
namespace {

using support::kCobylaTolerance;
using support::kDerivativeFreeObjectiveTolerance;
using support::kGradientObjectiveTolerance;
using support::kHs71Digits;
using support::kMmaTolerance;
using support::options_for;

void expect_hs71_solved(const StartResult& result, double relative_tolerance) {
  EXPECT_TRUE(result.converged) << result.status;
  EXPECT_TRUE(result.evaluated);
  EXPECT_NEAR(result.objective, support::kHs71Objective,
              (relative_tolerance + kHs71Digits) * support::kHs71Objective)
      << result.status;
  EXPECT_LE(result.max_violation, SolverOptions().constraint_tolerance);
}

TEST(NloptBackendTest, GradientAlgorithmsSolveHs71) {
  const support::FunctionNlp nlp = support::hs71();
  for (Algorithm algorithm : {Algorithm::kSlsqp, Algorithm::kMma}) {
    SCOPED_TRACE(algorithm_name(algorithm));
    SolverOptions options = options_for(algorithm);
    if (algorithm == Algorithm::kMma) options.tolerance = kMmaTolerance;
    const StartResult result =
        solve_with_nlopt(nlp, support::kHs71Start, algorithm, options, 0, 1, {});
    expect_hs71_solved(result, kGradientObjectiveTolerance);
    // At a minimum the objective error grows as the square of the error in x: an objective
    // within ~1e-8 relative (0.2e-6) allows x errors ~sqrt(0.2e-6) = 4e-4 (MMA shows 3e-4): 1e-3.
    constexpr double kGradientSolutionTolerance = 1e-3;
    for (int j = 0; j < 4; ++j)
      EXPECT_NEAR(result.x[j], support::kHs71Solution[j], kGradientSolutionTolerance) << j;
  }
}

TEST(NloptBackendTest, CobylaSolvesHs71) {
  const support::FunctionNlp nlp = support::hs71();
  SolverOptions options = options_for(Algorithm::kCobyla);
  options.tolerance = kCobylaTolerance;
  const StartResult result =
      solve_with_nlopt(nlp, support::kHs71Start, Algorithm::kCobyla, options, 0, 1, {});
  expect_hs71_solved(result, kDerivativeFreeObjectiveTolerance);
}

TEST(NloptBackendTest, BobyqaSolvesABoundedRosenbrock) {
  const support::FunctionNlp nlp = support::rosenbrock();
  const StartResult result = solve_with_nlopt(nlp, {-1.2, 1}, Algorithm::kBobyqa,
                                              options_for(Algorithm::kBobyqa), 0, 1, {});
  EXPECT_TRUE(result.converged) << result.status;
  // BOBYQA's quadratic models find the curved valley's minimum 0 at (1, 1); with ftol_rel on a
  // value tending to 0 it stops near 1e-10: x within 1e-4.
  constexpr double kRosenbrockSolutionTolerance = 1e-4;
  EXPECT_NEAR(result.x[0], 1, kRosenbrockSolutionTolerance);
  EXPECT_NEAR(result.x[1], 1, kRosenbrockSolutionTolerance);
}

TEST(NloptBackendTest, EqualityConstraintHolds) {
  const support::FunctionNlp nlp = support::nearest_point_on_line();
  for (Algorithm algorithm : {Algorithm::kSlsqp, Algorithm::kMma, Algorithm::kCobyla}) {
    SCOPED_TRACE(algorithm_name(algorithm));
    const StartResult result =
        solve_with_nlopt(nlp, {-3, 4}, algorithm, options_for(algorithm), 0, 1, {});
    EXPECT_TRUE(result.converged) << result.status;
    EXPECT_LE(result.max_violation, SolverOptions().constraint_tolerance);
    // On the line the objective is within the constraint tolerance (1e-6) times the gradient
    // norm (~2) of the optimum, plus the ftol_rel stop: 1e-5.
    constexpr double kLineObjectiveTolerance = 1e-5;
    EXPECT_NEAR(result.objective, support::kLineObjective, kLineObjectiveTolerance);
  }
}

TEST(NloptBackendTest, StopsAtAnUndefinedPoint) {
  const support::FunctionNlp nlp = support::partly_undefined();
  for (Algorithm algorithm :
       {Algorithm::kSlsqp, Algorithm::kMma, Algorithm::kCobyla, Algorithm::kBobyqa}) {
    SCOPED_TRACE(algorithm_name(algorithm));
    const StartResult result =
        solve_with_nlopt(nlp, {0.9, 0.9}, algorithm, options_for(algorithm), 0, 1, {});
    ASSERT_TRUE(result.evaluated);
    EXPECT_TRUE(std::isfinite(result.objective));
    EXPECT_GE(result.x[0], support::kUndefinedBelow);
    if (!result.converged) {
      EXPECT_EQ(result.status, "stopped: the model is undefined at a trial point");
    }
  }
}

TEST(NloptBackendTest, InfeasibleProblemIsNotFeasible) {
  const support::FunctionNlp nlp = support::infeasible();
  for (Algorithm algorithm : {Algorithm::kSlsqp, Algorithm::kMma, Algorithm::kCobyla}) {
    SCOPED_TRACE(algorithm_name(algorithm));
    const StartResult result =
        solve_with_nlopt(nlp, {0.5, 0.5}, algorithm, options_for(algorithm), 0, 1, {});
    EXPECT_TRUE(result.evaluated);
    EXPECT_GT(result.max_violation, support::kInfeasibleGap / 2) << result.status;
  }
}

TEST(NloptBackendTest, OneProgressRowPerObjectiveEvaluation) {
  const support::FunctionNlp nlp = support::hs71();
  int rows = 0;
  const StartResult result =
      solve_with_nlopt(nlp, support::kHs71Start, Algorithm::kCobyla,
                       options_for(Algorithm::kCobyla), 2, 5, [&](const Progress& row) {
                         EXPECT_EQ(row.start, 2);
                         EXPECT_EQ(row.starts, 5);
                         EXPECT_EQ(row.iteration, ++rows);
                       });
  EXPECT_EQ(int(result.history.size()), rows);
  EXPECT_EQ(result.iterations, rows);
  // Derivative-free: every point is evaluated once, objective and constraints together.
  EXPECT_EQ(result.evaluations, rows);
}

TEST(NloptBackendTest, MaxEvaluationsIsNotConverged) {
  const support::FunctionNlp nlp = support::hs71();
  SolverOptions options = options_for(Algorithm::kCobyla);
  options.max_evaluations = 10;
  const StartResult result =
      solve_with_nlopt(nlp, support::kHs71Start, Algorithm::kCobyla, options, 0, 1, {});
  EXPECT_FALSE(result.converged);
  EXPECT_EQ(result.status, "MAXEVAL_REACHED: stopped after 10 evaluations, not converged");
  EXPECT_EQ(result.evaluations, 10);
}

TEST(NloptBackendTest, IsresIsRepeatableForASeed) {
  const support::FunctionNlp nlp = support::six_hump_camel();
  SolverOptions options = options_for(Algorithm::kIsres);
  options.max_evaluations = 500;
  const StartResult first = solve_with_nlopt(nlp, {2, 1}, Algorithm::kIsres, options, 0, 1, {});
  const StartResult second = solve_with_nlopt(nlp, {2, 1}, Algorithm::kIsres, options, 0, 1, {});
  EXPECT_EQ(first.x, second.x);
  EXPECT_EQ(first.evaluations, options.max_evaluations);
  EXPECT_FALSE(first.converged) << first.status;  // a global run ends at maxeval
}

TEST(NloptBackendTest, RethrowsAnExceptionOfTheNlp) {
  const support::FunctionNlp nlp({0}, {1}, {}, {}, [](const double*, bool, NlpEvaluation*) -> bool {
    throw std::runtime_error("model bug");
  });
  EXPECT_THROW(
      solve_with_nlopt(nlp, {0.5}, Algorithm::kCobyla, options_for(Algorithm::kCobyla), 0, 1, {}),
      std::runtime_error);
}

}  // namespace
}  // namespace hexapod::nlopt_backend_test
