// Verifies core/deflection_worst.hpp: the worst of c . (g - g_ref) is the closed form of
// statics.hpp less c . g_ref, and its smoothed full-rotation form differs from it by at most the
// smoothing; the worst length of a pair of rows over an orientation range, from a reference or
// absolute, equals a brute-force (theta, gamma) grid from above within the grid's error, for the
// full cap, a restricted one and a gamma sector, and for a pair that is isotropic in phi
// (three-fold symmetry); Jet instantiation.
#include "hexapod/core/deflection_worst.hpp"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "support/orientation_sweep.hpp"

namespace hexapod::deflection_worst_test {
namespace {

// max over a (theta, gamma) grid of |(a . (g - g_ref), b . (g - g_ref))|, and the grid's error
// bound: the length moves by at most (|a| + |b|) |dg| with |dg| <= the half diagonal of a cell.
struct GridWorst {
  double value, error;
};

GridWorst grid_worst(const Vec3<double>& a, const Vec3<double>& b, const OrientationRange& range,
                     const Vec3<double>& g_ref) {
  const int n_theta = 400, n_gamma = 800;
  const double d_theta = (range.theta_max - range.theta_min) / n_theta;
  const double d_gamma = (range.gamma_max - range.gamma_min) / n_gamma;
  double worst = 0;
  for (int i = 0; i <= n_theta; ++i)
    for (int j = 0; j <= n_gamma; ++j) {
      const Vec3<double> d =
          gravity_direction(range.theta_min + i * d_theta, range.gamma_min + j * d_gamma) - g_ref;
      worst = std::max(worst, std::hypot(a.dot(d), b.dot(d)));
    }
  return {worst, (a.norm() + b.norm()) * std::hypot(d_theta, d_gamma) / 2};
}

TEST(DeflectionWorst, AlongADirectionIsTheClosedFormLessTheReference) {
  std::mt19937 random(3);
  std::normal_distribution<double> normal(0, 1e-4);
  const OrientationRange full = support::make_range(0, 90, 0, 360);
  const Vec3<double> g_ref = gravity_direction(0.3, 1.1);
  for (int k = 0; k < 20; ++k) {
    const Vec3<double> c(normal(random), normal(random), normal(random));
    const double exact = worst_along_from<double>(c, full, g_ref, false);
    EXPECT_DOUBLE_EQ(exact, max_over_orientations<double>(c, full).value - c.dot(g_ref));
    EXPECT_NEAR(worst_along_from<double>(c, full, g_ref, true), exact, kDeflectionSmoothing);
  }
  // A vertical direction: the smoothed form's gradient stays finite.
  using Jet = ceres::Jet<double, 1>;
  const Vec3<Jet> vertical(Jet(0.0, 0), Jet(0.0), Jet(-2e-4));
  const Jet w = worst_along<Jet>(vertical, full, true);
  EXPECT_NEAR(w.a, 2e-4, 1e-15);
  EXPECT_TRUE(std::isfinite(w.v[0]));
}

TEST(DeflectionWorst, PairEqualsABruteForceGrid) {
  std::mt19937 random(5);
  std::normal_distribution<double> normal(0, 1e-4);
  for (const OrientationRange& range :
       {support::make_range(0, 90, 0, 360), support::make_range(10, 60, 0, 360),
        support::make_range(0, 90, 30, 200)}) {
    for (const bool absolute : {true, false}) {
      const Vec3<double> g_ref = absolute ? Vec3<double>::Zero() : gravity_direction(0.5, 0.7);
      for (int k = 0; k < 5; ++k) {
        const Vec3<double> a(normal(random), normal(random), normal(random));
        const Vec3<double> b(normal(random), normal(random), normal(random));
        const PairWorst worst = worst_of_pair(a, b, range, g_ref);
        const GridWorst grid = grid_worst(a, b, range, g_ref);
        EXPECT_GE(worst.value, grid.value * (1 - 1e-12));
        EXPECT_LE(worst.value, grid.value + grid.error);
        // phi is where the direction reaches it.
        EXPECT_DOUBLE_EQ(
            worst.value,
            worst_along_from<double>(pair_direction<double>(a, b, worst.phi), range, g_ref, false));
      }
    }
  }
}

TEST(DeflectionWorst, IsotropicPairIsItsLengthAtTheHorizon) {
  // a = (s, 0, 0), b = (0, s, 0): |(a . g, b . g)| = s sin(theta), flat in phi.
  const double s = 1.5e-4;
  const PairWorst worst = worst_of_pair(Vec3<double>(s, 0, 0), Vec3<double>(0, s, 0),
                                        support::make_range(0, 90, 0, 360), Vec3<double>::Zero());
  EXPECT_NEAR(worst.value, s, 1e-18);
}

}  // namespace
}  // namespace hexapod::deflection_worst_test
