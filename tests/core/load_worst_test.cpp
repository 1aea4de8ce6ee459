// Verifies core/load_worst.hpp: the worst |W g| over an orientation range against a brute-force
// sweep of the range's directions (full, restricted and wrapping ranges; full-rank, rank-two and
// rank-one maps), and the identity that over the full hemisphere it is W's largest singular value.
#include "hexapod/core/load_worst.hpp"

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <algorithm>
#include <random>
#include <vector>

#include "hexapod/core/units.hpp"
#include "support/orientation_sweep.hpp"
#include "support/test_report.hpp"

namespace hexapod::load_worst_test {
namespace {

using support::make_range;
using support::Sweep;
using units::kDeg;

// Sweep spacing. |W g| is Lipschitz in g with constant ||W||_2, and every direction of the range
// lies within half a step in each angle of a grid direction, so the grid maximum falls short of
// the true one by at most ||W||_2 delta / sqrt(2): 4.4e-3 ||W|| at 0.25 deg (the bound of a
// maximum with zero slope is smaller, ||W|| delta^2 / 4, but a maximum on the range's edge may
// have a slope).
constexpr double kSweepStep = 0.25 * kDeg;
constexpr double kSweepRelativeTolerance = 4.4e-3;
// At a smooth interior or edge peak the grid falls short by the quadratic bound only:
// ||W|| delta^2 ~ 2e-5 ||W||; most cases are that close.
constexpr double kQuadraticRelativeTolerance = 2e-5;
// "Never below the sweep": the search may only lose rounding and the golden section's 1e-13.
constexpr double kNeverBelowSlack = 1e-12;
constexpr double kAngleSlack = 1e-12;

std::vector<Mat3<double>> test_maps() {
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  std::vector<Mat3<double>> maps;
  for (int k = 0; k < 12; ++k) {
    Mat3<double> w;
    for (int i = 0; i < 9; ++i) w.data()[i] = normal(rng);
    maps.push_back(w);
    const Vec3<double> a(normal(rng), normal(rng), normal(rng)), b(normal(rng), normal(rng), 0);
    const Vec3<double> u(normal(rng), normal(rng), normal(rng)), v(normal(rng), 0, normal(rng));
    maps.push_back(a * u.transpose());                      // one leg's force: rank one
    maps.push_back(a * u.transpose() + b * v.transpose());  // a pair: rank two
  }
  return maps;
}

double sweep_max(const Mat3<double>& w, const Eigen::Matrix3Xd& directions) {
  return (w * directions).colwise().norm().maxCoeff();
}

TEST(LoadWorst, MatchesABruteForceSweepOverEveryRange) {
  const std::vector<OrientationRange> ranges = {
      make_range(0, 90, 0, 360), make_range(0, 60, 0, 360), make_range(20, 50, 30, 100),
      make_range(20, 50, 300, 420), make_range(0, 90, 30, 100)};
  int quadratic = 0, cases = 0;
  double largest_gap = 0;  // (found - swept) / ||W||
  for (const OrientationRange& range : ranges) {
    const Eigen::Matrix3Xd directions = Sweep(range, kSweepStep).directions();
    for (const Mat3<double>& w : test_maps()) {
      const LoadWorst worst = max_norm_over_orientations(w, range);
      const double swept = sweep_max(w, directions), scale = w.norm();
      EXPECT_GE(worst.magnitude, swept - kNeverBelowSlack * scale);
      EXPECT_NEAR(worst.magnitude, swept, kSweepRelativeTolerance * scale);
      quadratic += worst.magnitude - swept <= kQuadraticRelativeTolerance * scale;
      largest_gap = std::max(largest_gap, (worst.magnitude - swept) / scale);
      ++cases;
      // Where it is reached: inside the range, and the value there.
      EXPECT_GE(worst.theta, range.theta_min - kAngleSlack);
      EXPECT_LE(worst.theta, range.theta_max + kAngleSlack);
      EXPECT_GE(worst.gamma, range.gamma_min - kAngleSlack);
      EXPECT_LE(worst.gamma, range.gamma_min + 2 * units::kPi + kAngleSlack);
      if (!range.full_rotation()) {
        EXPECT_LE(worst.gamma, range.gamma_max + kAngleSlack);
      }
      EXPECT_NEAR((w * gravity_direction(worst.theta, worst.gamma)).norm(), worst.magnitude,
                  kNeverBelowSlack * scale);
    }
  }
  // Almost every case is a smooth peak the sweep finds to its quadratic bound.
  EXPECT_GE(quadratic, cases * 9 / 10);
  support::report_measurement("load_worst_above_sweep", largest_gap, "of ||W||");
  support::report_measurement("load_worst_within_quadratic_bound",
                              static_cast<double>(quadratic) / cases, "of the cases");
}

TEST(LoadWorst, OverTheHemisphereItIsTheLargestSingularValue) {
  // g or -g lies in the hemisphere theta <= 90 deg, and |W g| = |W (-g)|.
  const OrientationRange hemisphere = make_range(0, 90, 0, 360);
  for (const Mat3<double>& w : test_maps()) {
    const double sigma = Eigen::JacobiSVD<Mat3<double>>(w).singularValues()[0];
    EXPECT_NEAR(max_norm_over_orientations(w, hemisphere).magnitude, sigma,
                kNeverBelowSlack * w.norm());
  }
}

TEST(LoadWorst, AZeroMapIsZeroAtTheRangeStart) {
  const OrientationRange range = make_range(10, 60, 20, 200);
  const LoadWorst worst = max_norm_over_orientations(Mat3<double>::Zero(), range);
  EXPECT_EQ(worst.magnitude, 0);
  EXPECT_EQ(worst.theta, range.theta_min);
  EXPECT_EQ(worst.gamma, range.gamma_min);
}

}  // namespace
}  // namespace hexapod::load_worst_test
