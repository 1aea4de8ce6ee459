// Verifies solvers/ipopt_backend.hpp: Ipopt solves HS71 and an equality-constrained problem with
// exact first derivatives, reports a progress row per iteration, steps back from points where
// the Nlp is undefined, detects an infeasible problem, reports the final point's values as the
// Nlp computes them, and rethrows an exception of the progress callback.
#include "hexapod/solvers/ipopt_backend.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "support/test_problems.hpp"

namespace hexapod::ipopt_backend_test {
namespace {

using support::kHs71Digits;

// Ipopt's tol is 1e-8 on the scaled KKT error; on HS71 that gives the objective to a few 1e-9,
// so the published 9 digits (kHs71Digits) plus that: 1e-7 relative.
constexpr double kIpoptObjectiveTolerance = 1e-7;
// The published solution has 8 significant digits (~1e-7 on these O(1) values), and Ipopt's x
// at tol 1e-8 is within ~1e-8 of the exact one (HS71's active constraints pin it): 1e-6.
constexpr double kIpoptSolutionTolerance = 1e-6;

SolverOptions ipopt_options() {
  SolverOptions options;
  options.algorithm = Algorithm::kIpopt;
  return options;
}

TEST(IpoptBackendTest, SolvesHs71) {
  const support::FunctionNlp nlp = support::hs71();
  int rows = 0;
  const StartResult result =
      solve_with_ipopt(nlp, support::kHs71Start, ipopt_options(), 3, 7, [&](const Progress& row) {
        EXPECT_EQ(row.start, 3);
        EXPECT_EQ(row.starts, 7);
        EXPECT_EQ(row.iteration, rows);
        ++rows;
      });
  EXPECT_TRUE(result.converged) << result.status;
  EXPECT_EQ(result.status, "Optimal Solution Found");
  EXPECT_TRUE(result.evaluated);
  EXPECT_EQ(result.start, 3);
  EXPECT_EQ(result.x0, support::kHs71Start);
  EXPECT_NEAR(result.objective, support::kHs71Objective,
              (kIpoptObjectiveTolerance + kHs71Digits) * support::kHs71Objective);
  for (int j = 0; j < 4; ++j)
    EXPECT_NEAR(result.x[j], support::kHs71Solution[j], kIpoptSolutionTolerance) << j;
  EXPECT_LE(result.max_violation, ipopt_options().constraint_tolerance);
  // Row 0 is the starting point, then one row per iteration.
  EXPECT_EQ(int(result.history.size()), rows);
  EXPECT_EQ(result.iterations + 1, rows);
  EXPECT_GT(result.evaluations, result.iterations);
}

TEST(IpoptBackendTest, ReportsTheNlpsValuesAtTheFinalPoint) {
  const support::FunctionNlp nlp = support::hs71();
  const StartResult result = solve_with_ipopt(nlp, support::kHs71Start, ipopt_options(), 0, 1, {});
  NlpEvaluation at_x;
  ASSERT_TRUE(nlp.evaluate(result.x.data(), false, &at_x));
  EXPECT_EQ(result.objective, at_x.objective);
  EXPECT_EQ(result.max_violation, max_violation(nlp, at_x.constraints));
}

TEST(IpoptBackendTest, SolvesAnEqualityConstraint) {
  const support::FunctionNlp nlp = support::nearest_point_on_line();
  const StartResult result = solve_with_ipopt(nlp, {-3, 4}, ipopt_options(), 0, 1, {});
  EXPECT_TRUE(result.converged) << result.status;
  // A convex quadratic with a linear constraint: Ipopt ends at roundoff of the tolerance.
  constexpr double kQuadraticTolerance = 1e-7;
  EXPECT_NEAR(result.objective, support::kLineObjective, kQuadraticTolerance);
  EXPECT_NEAR(result.x[0], support::kLineSolution[0], kQuadraticTolerance);
  EXPECT_NEAR(result.x[1], support::kLineSolution[1], kQuadraticTolerance);
}

TEST(IpoptBackendTest, StepsBackFromAnUndefinedRegion) {
  const support::FunctionNlp nlp = support::partly_undefined();
  // From (0.9, 0.9) Ipopt reaches the edge x1 = 0.5 and then cuts back every step that would
  // cross it (~50 evaluations an iteration) without reaching x2 = 0.2: 50 iterations show that.
  SolverOptions options = ipopt_options();
  options.max_evaluations = 50;
  const StartResult result = solve_with_ipopt(nlp, {0.9, 0.9}, options, 0, 1, {});
  ASSERT_TRUE(result.evaluated);
  EXPECT_TRUE(std::isfinite(result.objective));
  EXPECT_GE(result.x[0], support::kUndefinedBelow);
  // The constrained minimum is on the edge of the defined part, x1 = 0.5, x2 = 0.2: Ipopt gets
  // there or stops short, never into the undefined part.
  if (result.converged) {
    constexpr double kEdgeTolerance = 1e-6;
    EXPECT_NEAR(result.x[1], 0.2, kEdgeTolerance);
  }
}

TEST(IpoptBackendTest, UndefinedStartIsNotEvaluated) {
  const support::FunctionNlp nlp = support::partly_undefined();
  const StartResult result = solve_with_ipopt(nlp, {0.1, 0.9}, ipopt_options(), 0, 1, {});
  EXPECT_FALSE(result.converged);
  EXPECT_FALSE(result.evaluated);
  EXPECT_EQ(result.objective, support::kInfinity);
}

TEST(IpoptBackendTest, DetectsAnInfeasibleProblem) {
  const support::FunctionNlp nlp = support::infeasible();
  const StartResult result = solve_with_ipopt(nlp, {0.5, 0.5}, ipopt_options(), 0, 1, {});
  EXPECT_FALSE(result.converged) << result.status;
  EXPECT_TRUE(result.evaluated);
  EXPECT_GT(result.max_violation, support::kInfeasibleGap / 2);
}

TEST(IpoptBackendTest, RethrowsAnExceptionOfTheProgressCallback) {
  const support::FunctionNlp nlp = support::hs71();
  EXPECT_THROW(solve_with_ipopt(nlp, support::kHs71Start, ipopt_options(), 0, 1,
                                [](const Progress& row) {
                                  if (row.iteration == 2) throw std::runtime_error("cancelled");
                                }),
               std::runtime_error);
}

TEST(IpoptBackendTest, StopsAtMaxIterations) {
  const support::FunctionNlp nlp = support::hs71();
  SolverOptions options = ipopt_options();
  options.max_evaluations = 2;
  const StartResult result = solve_with_ipopt(nlp, support::kHs71Start, options, 0, 1, {});
  EXPECT_FALSE(result.converged);
  EXPECT_EQ(result.status, "Maximum Number of Iterations Exceeded");
  EXPECT_EQ(result.iterations, 2);
  EXPECT_TRUE(result.evaluated);
}

}  // namespace
}  // namespace hexapod::ipopt_backend_test
