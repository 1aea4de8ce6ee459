// Eigenvalues of a symmetric-definite pencil with derivatives
// (src/hexapod/core/pencil_eigenvalues.hpp): the values equal Eigen's generalized solver, the Jet
// derivatives of simple eigenvalues equal central differences, a degenerate pair gets its mean
// derivative, and an indefinite B is refused.
#include "hexapod/core/pencil_eigenvalues.hpp"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <random>

namespace hexapod::pencil_eigenvalues_test {
namespace {

using Jet = ceres::Jet<double, 1>;
// One symmetric eigen-solve of a well-conditioned 6 x 6 pencil: a few hundred ulps.
constexpr double kSolver = 1e-12;
// Central differences with h = 1e-6 on eigenvalues of order 1-10 with gaps >= 0.1: truncation
// h^2 |lambda'''| ~ 1e-10, rounding eps / h ~ 1e-10.
constexpr double kStep = 1e-6;
constexpr double kCentralDifference = 1e-7;

Mat6<double> random_spd(std::mt19937& random, double shift) {
  std::uniform_real_distribution<double> u(-1, 1);
  Mat6<double> m;
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) m(r, c) = u(random);
  return m * m.transpose() + shift * Mat6<double>::Identity();
}

TEST(PencilEigenvaluesTest, ValuesAndDerivativesOfSimpleEigenvalues) {
  std::mt19937 random(3);
  for (int trial = 0; trial < 20; ++trial) {
    const Mat6<double> a = random_spd(random, 0.5), b = random_spd(random, 2.0);
    const Mat6<double> da = random_spd(random, 0.0), db = random_spd(random, 0.0);
    Vec6<double> lambda;
    ASSERT_TRUE(pencil_eigenvalues<double>(a, b, &lambda));
    const Eigen::GeneralizedSelfAdjointEigenSolver<Mat6<double>> reference(a, b);
    for (int k = 0; k < 6; ++k) EXPECT_NEAR(lambda[k], reference.eigenvalues()[k], kSolver);
    // A(s) = a + s da, B(s) = b + s db: d lambda / ds at s = 0 by Jets and by differences.
    Mat6<Jet> a_jet, b_jet;
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c) {
        a_jet(r, c) = Jet(a(r, c));
        a_jet(r, c).v[0] = da(r, c);
        b_jet(r, c) = Jet(b(r, c));
        b_jet(r, c).v[0] = db(r, c);
      }
    Vec6<Jet> lambda_jet;
    ASSERT_TRUE(pencil_eigenvalues<Jet>(a_jet, b_jet, &lambda_jet));
    Vec6<double> up, down;
    ASSERT_TRUE(pencil_eigenvalues<double>(a + kStep * da, b + kStep * db, &up));
    ASSERT_TRUE(pencil_eigenvalues<double>(a - kStep * da, b - kStep * db, &down));
    for (int k = 0; k < 6; ++k) {
      EXPECT_NEAR(lambda_jet[k].a, lambda[k], kSolver);
      EXPECT_NEAR(lambda_jet[k].v[0], (up[k] - down[k]) / (2 * kStep),
                  kCentralDifference * std::max(1.0, std::abs(lambda_jet[k].v[0])))
          << "trial " << trial << " eigenvalue " << k;
    }
  }
}

TEST(PencilEigenvaluesTest, DegeneratePairGetsItsMeanDerivative) {
  // A = diag(1, 1, 2, 3, 4, 5), B = I; dA = diag(1, 3, 0, ...): the pair at 1 splits into 1 + s
  // and 1 + 3 s, whose mean moves at 2; both members get that.
  Mat6<Jet> a = Mat6<Jet>::Zero(), b = Mat6<Jet>::Identity();
  const double diagonal[6] = {1, 1, 2, 3, 4, 5};
  for (int k = 0; k < 6; ++k) a(k, k) = Jet(diagonal[k]);
  a(0, 0).v[0] = 1;
  a(1, 1).v[0] = 3;
  Vec6<Jet> lambda;
  ASSERT_TRUE(pencil_eigenvalues<Jet>(a, b, &lambda));
  EXPECT_NEAR(lambda[0].a, 1, kSolver);
  EXPECT_NEAR(lambda[1].a, 1, kSolver);
  EXPECT_NEAR(lambda[0].v[0], 2, kSolver);
  EXPECT_NEAR(lambda[1].v[0], 2, kSolver);
  EXPECT_NEAR(lambda[2].v[0], 0, kSolver);
}

TEST(PencilEigenvaluesTest, IndefiniteMassIsRefused) {
  Mat6<double> b = Mat6<double>::Identity();
  b(2, 2) = -1;
  Vec6<double> lambda;
  EXPECT_FALSE(pencil_eigenvalues<double>(Mat6<double>::Identity(), b, &lambda));
}

}  // namespace
}  // namespace hexapod::pencil_eigenvalues_test
