// Verifies core/statics.hpp (note Section 3 and Appendix B): the gravity direction in the hexapod
// frame, static equilibrium of the leg forces, the note's zenith forces, and the closed-form
// extremes of F/w over orientation ranges (full, restricted and wrapping) against a fine sweep.
#include "hexapod/core/statics.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/ring_geometry.hpp"
#include "hexapod/core/rotation.hpp"
#include "hexapod/core/units.hpp"
#include "support/note_designs.hpp"
#include "support/orientation_sweep.hpp"
#include "support/test_report.hpp"

namespace hexapod::statics_test {
namespace {

using support::note_geometry;

using support::make_range;
using support::Sweep;

using units::kDeg;
using units::kPi;

// Unit vectors and O(1) dot products: a few ulps.
constexpr double kRoundoff = 1e-14;
// Equilibrium residuals relative to the weight (and to weight x 1 m for moments): J_cm is well
// conditioned (cond ~ 10), so the solve loses at most a digit or two of double precision.
constexpr double kEquilibriumRelativeTolerance = 1e-12;
// Force ratios quoted to four digits.
constexpr double kFourDigits = 1e-4;
// Sweep spacing. The grid maximum falls short of the true one by at most |u| delta^2 / 4 (half a
// step off in each angle, curvature at most |u|): 1.9e-7 |u| at 0.05 deg.
constexpr double kSweepStep = 0.05 * kDeg;
constexpr double kSweepRelativeTolerance = 1e-6;
// "Never below the sweep": the closed form may only lose rounding.
constexpr double kNeverBelowSlack = 1e-12;
// Reported angles lie in the range up to rounding.
constexpr double kAngleSlack = 1e-12;

Eigen::Matrix<double, 3, 6> force_vectors(const Geometry<double>& g) {
  return force_per_weight_vectors<double>(
      nominal_jacobian(g, ReferencePoint::kCentreOfMass).inverse());
}

// The closed form is within the sweep tolerance of the sweep and never below it.
void expect_matches_sweep(double closed_form, double sweep, double scale) {
  EXPECT_NEAR(closed_form, sweep, kSweepRelativeTolerance * scale);
  EXPECT_GE(closed_form, sweep - kNeverBelowSlack);
}

std::vector<OrientationRange> restricted_ranges() {
  return {make_range(20, 50, 30, 100), make_range(20, 50, 300, 420), make_range(0, 90, 300, 420),
          make_range(0, 90, 30, 100)};
}

// Random vectors u, plus ones whose best rotation lies outside [30, 100] deg (gamma* = 245 deg,
// so the best s is negative): with p > 0 the best theta is theta_min, with p << 0 it is theta_max.
std::vector<Vec3<double>> test_vectors() {
  std::mt19937 rng(44);
  std::normal_distribution<double> normal;
  std::vector<Vec3<double>> us;
  for (int k = 0; k < 200; ++k) us.emplace_back(normal(rng), normal(rng), normal(rng));
  const double gamma_star = 245 * kDeg;
  for (const auto& [s, p] : {std::pair{1.0, 0.3}, std::pair{0.244, -1.0}})
    us.emplace_back(s * std::cos(gamma_star), -s * std::sin(gamma_star), -p);
  return us;
}

TEST(StaticsTest, GravityAtTheZenithIsStraightDown) {
  for (const double gamma : {0.0, 0.4, 2.0, 4.5, 2 * kPi}) {
    EXPECT_LT((gravity_direction(0.0, gamma) - Vec3<double>(0, 0, -1)).norm(), kRoundoff);
  }
}

TEST(StaticsTest, GravityDirectionIsTheDownVectorInTheRotatedFrame) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> theta(0, kPi / 2), gamma(0, 2 * kPi);
  for (int k = 0; k < 100; ++k) {
    const double t = theta(rng), c = gamma(rng);
    const Vec3<double> expected = euler_zyz(0.0, t, c).transpose() * Vec3<double>(0, 0, -1);
    EXPECT_LT((gravity_direction(t, c) - expected).norm(), kRoundoff);
  }
}

// Net force and net moment about the centre of mass for F = w forces_per_weight(U, g).
void equilibrium_residuals(const Geometry<double>& g, const Vec3<double>& gravity, double weight,
                           Vec3<double>* net_force, Vec3<double>* net_moment) {
  const Vec6<double> forces = weight * forces_per_weight(force_vectors(g), gravity);
  const auto legs = leg_vectors(g, g.base_T_platform_nominal);
  const Vec3<double> r_cm = g.base_T_platform_nominal * g.reference(ReferencePoint::kCentreOfMass);
  *net_force = weight * gravity;
  *net_moment = Vec3<double>::Zero();
  for (int i = 0; i < kLegs; ++i) {
    const Vec3<double> leg_force = forces[i] * legs[i].normalized();
    *net_force += leg_force;
    *net_moment += (g.r0_base(i) - r_cm).cross(leg_force);
  }
}

TEST(StaticsTest, LegForcesBalanceTheWeight) {
  std::mt19937 rng(2);
  std::normal_distribution<double> normal;
  const double weight = 3000 * units::kStandardGravity;  // N, the note's camera
  for (const int which : {1, 2}) {
    const Geometry<double> g = note_geometry(which);
    for (int k = 0; k < 50; ++k) {
      const Vec3<double> gravity = Vec3<double>(normal(rng), normal(rng), normal(rng)).normalized();
      Vec3<double> force, moment;
      equilibrium_residuals(g, gravity, weight, &force, &moment);
      EXPECT_LT(force.norm(), kEquilibriumRelativeTolerance * weight);
    }
  }
}

TEST(StaticsTest, LegForcesHaveNoNetMomentAboutTheCentreOfMass) {
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  const double weight = 3000 * units::kStandardGravity;  // N
  const double lever = 1.0;                              // m, the scale of the moment arms
  for (const int which : {1, 2}) {
    const Geometry<double> g = note_geometry(which);
    for (int k = 0; k < 50; ++k) {
      const Vec3<double> gravity = Vec3<double>(normal(rng), normal(rng), normal(rng)).normalized();
      Vec3<double> force, moment;
      equilibrium_residuals(g, gravity, weight, &force, &moment);
      EXPECT_LT(moment.norm(), kEquilibriumRelativeTolerance * weight * lever);
    }
  }
}

TEST(StaticsTest, Configuration1ZenithForcesAreAll0_2311) {
  // Eq. 44; the note's Eq. 9 prints 0.231 in its z row.
  const Vec6<double> f = forces_per_weight(force_vectors(note_geometry(1)), Vec3<double>(0, 0, -1));
  for (int i = 0; i < kLegs; ++i) EXPECT_NEAR(f[i], 0.2311, kFourDigits) << i;
}

TEST(StaticsTest, Configuration2ZenithForcesAreAll0_2274) {
  const Vec6<double> f = forces_per_weight(force_vectors(note_geometry(2)), Vec3<double>(0, 0, -1));
  for (int i = 0; i < kLegs; ++i) EXPECT_NEAR(f[i], 0.2274, kFourDigits) << i;
}

TEST(StaticsTest, SeparableSweepEqualsBruteForceGrid) {
  // Guards the sweep helper: on a 1 deg grid it is the brute-force double loop, exactly.
  const Sweep sweep(OrientationRange{}, 1 * kDeg);
  const Eigen::Matrix3Xd directions = sweep.directions();
  const Eigen::Matrix<double, 3, 6> u = force_vectors(note_geometry(2));
  for (int i = 0; i < kLegs; ++i) {
    const double brute_force = (u.col(i).transpose() * directions).maxCoeff();
    EXPECT_NEAR(sweep.max_over(u.col(i)), brute_force, kRoundoff);
  }
}

TEST(StaticsTest, MaxOverOrientationsMatchesSweepForEveryLeg) {
  const OrientationRange range;
  const Sweep sweep(range, kSweepStep);
  for (const int which : {1, 2}) {
    const Eigen::Matrix<double, 3, 6> u = force_vectors(note_geometry(which));
    for (int i = 0; i < kLegs; ++i) {
      SCOPED_TRACE(::testing::PrintToString(which) + " leg " + ::testing::PrintToString(i));
      expect_matches_sweep(max_over_orientations<double>(u.col(i), range).value,
                           sweep.max_over(u.col(i)), u.col(i).norm());
    }
  }
}

TEST(StaticsTest, MinOverOrientationsMatchesSweepForEveryLeg) {
  const OrientationRange range;
  const Sweep sweep(range, kSweepStep);
  for (const int which : {1, 2}) {
    const Eigen::Matrix<double, 3, 6> u = force_vectors(note_geometry(which));
    for (int i = 0; i < kLegs; ++i) {
      SCOPED_TRACE(::testing::PrintToString(which) + " leg " + ::testing::PrintToString(i));
      // The minimum is never above the sweep's: compare the negated values.
      expect_matches_sweep(-min_over_orientations<double>(u.col(i), range).value,
                           -sweep.min_over(u.col(i)), u.col(i).norm());
    }
  }
}

TEST(StaticsTest, MaxAbsOverOrientationsMatchesSweepForEveryLeg) {
  const OrientationRange range;
  const Sweep sweep(range, kSweepStep);
  for (const int which : {1, 2}) {
    const Eigen::Matrix<double, 3, 6> u = force_vectors(note_geometry(which));
    for (int i = 0; i < kLegs; ++i) {
      SCOPED_TRACE(::testing::PrintToString(which) + " leg " + ::testing::PrintToString(i));
      const double worst = std::max(sweep.max_over(u.col(i)), -sweep.min_over(u.col(i)));
      expect_matches_sweep(std::abs(max_abs_over_orientations<double>(u.col(i), range).value),
                           worst, u.col(i).norm());
    }
  }
}

double largest_force_per_weight(int which) {
  const Eigen::Matrix<double, 3, 6> u = force_vectors(note_geometry(which));
  double largest = 0;
  for (int i = 0; i < kLegs; ++i)
    largest = std::max(largest, std::abs(max_abs_over_orientations<double>(u.col(i), {}).value));
  return largest;
}

TEST(StaticsTest, Configuration1LargestForceIsAbout60PercentOfTheWeight) {
  const double largest = largest_force_per_weight(1);
  EXPECT_NEAR(largest, 0.6026, kFourDigits);
  EXPECT_LT(largest, 2.0 / 3.0);  // the note's rule of thumb is an upper bound
}

TEST(StaticsTest, Configuration2LargestForceIs58PercentOfTheWeight) {
  const double largest = largest_force_per_weight(2);
  EXPECT_NEAR(largest, 0.5825, kFourDigits);
  EXPECT_LT(largest, 2.0 / 3.0);
}

TEST(StaticsTest, ExtremaMatchSweepOnRestrictedAndWrappingRanges) {
  for (const OrientationRange& range : restricted_ranges()) {
    SCOPED_TRACE(::testing::PrintToString(range.gamma_min / kDeg) + ".." +
                 ::testing::PrintToString(range.gamma_max / kDeg));
    const Sweep sweep(range, kSweepStep);
    for (const Vec3<double>& u : test_vectors()) {
      expect_matches_sweep(max_over_orientations(u, range).value, sweep.max_over(u), u.norm());
      expect_matches_sweep(-min_over_orientations(u, range).value, -sweep.min_over(u), u.norm());
    }
  }
}

TEST(StaticsTest, NegativeBestRotationTermPutsTheMaximumAtAThetaEnd) {
  const OrientationRange range = make_range(20, 50, 30, 100);
  const Sweep sweep(range, kSweepStep);
  const std::vector<Vec3<double>> us = test_vectors();
  const Vec3<double> u_low = us[us.size() - 2], u_high = us[us.size() - 1];
  const OrientationExtremum<double> low = max_over_orientations(u_low, range);
  const OrientationExtremum<double> high = max_over_orientations(u_high, range);
  EXPECT_NEAR(low.theta, range.theta_min, kAngleSlack);
  EXPECT_NEAR(high.theta, range.theta_max, kAngleSlack);
  expect_matches_sweep(low.value, sweep.max_over(u_low), u_low.norm());
  expect_matches_sweep(high.value, sweep.max_over(u_high), u_high.norm());
}

TEST(StaticsTest, ReportedOrientationReproducesTheValue) {
  std::vector<OrientationRange> ranges = restricted_ranges();
  ranges.push_back(OrientationRange{});
  for (const OrientationRange& range : ranges) {
    for (const Vec3<double>& u : test_vectors()) {
      for (const OrientationExtremum<double>& e :
           {max_over_orientations(u, range), min_over_orientations(u, range),
            max_abs_over_orientations(u, range)}) {
        EXPECT_NEAR(u.dot(gravity_direction(e.theta, e.gamma)), e.value, kRoundoff * u.norm());
      }
    }
  }
}

TEST(StaticsTest, ReportedOrientationLiesInARestrictedRange) {
  for (const OrientationRange& range : restricted_ranges()) {
    for (const Vec3<double>& u : test_vectors()) {
      for (const OrientationExtremum<double>& e :
           {max_over_orientations(u, range), min_over_orientations(u, range)}) {
        EXPECT_GE(e.theta, range.theta_min - kAngleSlack);
        EXPECT_LE(e.theta, range.theta_max + kAngleSlack);
        EXPECT_GE(e.gamma, range.gamma_min - kAngleSlack);
        EXPECT_LE(e.gamma, range.gamma_max + kAngleSlack);
      }
    }
  }
}

// The ranges of max_abs_over_full_rotation's tests, every one with a full turn of gamma (theta in
// deg): the note's, a narrower and an inner cap, a sliver, and nearly the whole sphere.
std::vector<OrientationRange> zenith_cap_ranges() {
  std::vector<OrientationRange> ranges;
  for (const auto& [lo, hi] : {std::pair{0.0, 90.0}, std::pair{0.0, 75.0}, std::pair{10.0, 60.0},
                               std::pair{30.0, 30.0001}, std::pair{0.0, 179.0}}) {
    OrientationRange range = make_range(lo, hi, 0, 0);
    range.gamma_max = 2 * kPi;
    ranges.push_back(range);
    range.gamma_min = -kPi;  // another full turn: the same answer
    range.gamma_max = kPi;
    ranges.push_back(range);
  }
  return ranges;
}

// The cap's value and the trigonometric closed form's agree to rounding; returns the difference
// relative to |u|.
double expect_cap_matches_closed_form(const Vec3<double>& u, const OrientationRange& range) {
  EXPECT_TRUE(range.full_rotation());
  const double cap = max_abs_over_full_rotation<double>(u, ZenithCap(range));
  const double closed_form = std::abs(max_abs_over_orientations<double>(u, range).value);
  EXPECT_NEAR(cap, closed_form, kRoundoff * u.norm())
      << "u = " << u.transpose() << ", theta " << range.theta_min / kDeg << ".."
      << range.theta_max / kDeg;
  return u.norm() > 0 ? std::abs(cap - closed_form) / u.norm() : std::abs(cap - closed_form);
}

TEST(StaticsTest, ZenithCapMatchesClosedFormForRandomVectors) {
  std::mt19937 rng(45);
  std::normal_distribution<double> normal;
  std::vector<Vec3<double>> us = test_vectors();
  for (int k = 0; k < 2000; ++k) us.emplace_back(normal(rng), normal(rng), normal(rng));
  double worst = 0;
  for (const OrientationRange& range : zenith_cap_ranges())
    for (const Vec3<double>& u : us)
      worst = std::max(worst, expect_cap_matches_closed_form(u, range));
  support::report_measurement("zenith_cap_vs_closed_form_worst_relative", worst, "");
}

TEST(StaticsTest, ZenithCapMatchesClosedFormForTheLegsOfBothDesigns) {
  for (const int which : {1, 2}) {
    const Eigen::Matrix<double, 3, 6> u = force_vectors(note_geometry(which));
    for (const OrientationRange& range : zenith_cap_ranges())
      for (int i = 0; i < kLegs; ++i) expect_cap_matches_closed_form(u.col(i), range);
  }
}

// The cross-product test's edges: (p, s) on the axis (s = 0) or horizontal (p = 0), where it sits
// on a range end for theta_min = 0 or theta_max = 90 deg.
TEST(StaticsTest, ZenithCapMatchesClosedFormAlongTheAxisAndHorizontally) {
  std::vector<Vec3<double>> us = {{0, 0, 1}, {0, 0, -1}, {0, 0, 2.5}, {0, 0, -0.3}};
  for (int k = 0; k < 24; ++k) {
    const double gamma = k * 15 * kDeg;
    for (const double r : {1.0, 0.2, 3.0})
      us.emplace_back(r * std::cos(gamma), r * std::sin(gamma), 0);
  }
  double worst = 0;
  for (const OrientationRange& range : zenith_cap_ranges())
    for (const Vec3<double>& u : us)
      worst = std::max(worst, expect_cap_matches_closed_form(u, range));
  support::report_measurement("zenith_cap_edges_worst_relative", worst, "");
  // Along the axis with theta_min = 0: |u| at the zenith; horizontal with theta_max >= 90 deg: |u|.
  const ZenithCap note_cap{OrientationRange{}};
  EXPECT_NEAR(max_abs_over_full_rotation<double>(Vec3<double>(0, 0, -2), note_cap), 2, kRoundoff);
  EXPECT_NEAR(max_abs_over_full_rotation<double>(Vec3<double>(0, 0, 2), note_cap), 2, kRoundoff);
  EXPECT_NEAR(max_abs_over_full_rotation<double>(Vec3<double>(0.6, -0.8, 0), note_cap), 1,
              kRoundoff);
}

TEST(StaticsTest, ZenithCapOfZeroIsZero) {
  for (const OrientationRange& range : zenith_cap_ranges()) {
    EXPECT_EQ(max_abs_over_full_rotation<double>(Vec3<double>::Zero(), ZenithCap(range)), 0);
    EXPECT_EQ(std::abs(max_abs_over_orientations<double>(Vec3<double>::Zero(), range).value), 0);
  }
}

}  // namespace
}  // namespace hexapod::statics_test
