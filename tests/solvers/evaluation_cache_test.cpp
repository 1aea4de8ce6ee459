// The back ends' evaluation cache (src/hexapod/solvers/evaluation_cache.hpp): the same point is
// evaluated once, derivatives asked after values evaluate again, a new point evaluates again, and
// an undefined point gives null.
#include "hexapod/solvers/evaluation_cache.hpp"

#include <gtest/gtest.h>

#include "support/test_problems.hpp"

namespace hexapod::evaluation_cache_test {
namespace {

TEST(EvaluationCache, EvaluatesOncePerPointAndDerivativeNeed) {
  const support::FunctionNlp nlp = support::hs71();
  int evaluations = 0;
  EvaluationCache cache(nlp, &evaluations);
  const std::vector<double> x = support::kHs71Start;
  const NlpEvaluation* e = cache.at(x.data(), false);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->objective, 1 * 1 * (1 + 5 + 5) + 5);  // x1 x4 (x1 + x2 + x3) + x3
  EXPECT_EQ(evaluations, 1);
  cache.at(x.data(), false);
  EXPECT_EQ(evaluations, 1);  // the same point
  EXPECT_EQ(cache.at(x.data(), true)->gradient.size(), 4u);
  EXPECT_EQ(evaluations, 2);  // derivatives were not there
  cache.at(x.data(), false);
  EXPECT_EQ(evaluations, 2);  // the cached one has them
  const std::vector<double> y = {1, 4, 4, 1};
  cache.at(y.data(), false);
  EXPECT_EQ(evaluations, 3);
}

TEST(EvaluationCache, UndefinedPointIsNull) {
  const support::FunctionNlp nlp = support::partly_undefined();
  int evaluations = 0;
  EvaluationCache cache(nlp, &evaluations);
  const std::vector<double> undefined = {0.3, 0.5};  // x1 < 0.5
  EXPECT_EQ(cache.at(undefined.data(), false), nullptr);
  EXPECT_EQ(evaluations, 1);
}

}  // namespace
}  // namespace hexapod::evaluation_cache_test
