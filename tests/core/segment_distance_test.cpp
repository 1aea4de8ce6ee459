// Verifies core/segment_distance.hpp: against a grid search and a nested golden-section search on
// thousands of seeded random segment pairs (general, short, nearly parallel, crossing, touching),
// the closed cases (parallel, collinear overlapping and disjoint, perpendicular skew, crossing,
// point-point, point-segment), continuity from nearly parallel to exactly parallel, symmetry,
// invariance under rigid motions, that the returned s, t reproduce the distance, and ceres::Jet.
#include "hexapod/core/segment_distance.hpp"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "hexapod/core/rotation.hpp"
#include "hexapod/core/types.hpp"
#include "support/test_report.hpp"

namespace hexapod::segment_distance_test {
namespace {

using V = Vec3<double>;

// Distances of O(1 m) computed by a few products and a sqrt: a few ulps of 1 m.
constexpr double kRoundoff = 1e-14;
// A zero distance computed from O(1) coordinates: the gap of two points each rounded to ~1 ulp.
constexpr double kZeroDistance = 1e-15;
// Grid search with n cells per side: D(s, t) is |d1|-Lipschitz in s and |d2|-Lipschitz in t, and
// some node lies within h/2 = 1/(2n) of the minimizer in each parameter, so the grid minimum
// exceeds the true one by at most (|d1| + |d2|) / (2n) (computed per pair in the test).
constexpr int kGridCells = 32;
// Nested golden-section search: D(s, .) is convex in t and g(s) = min_t D(s, t) is convex in s
// (partial minimization of a jointly convex function), so each search keeps the minimizer in its
// bracket, of width 0.618^k after k steps. k = 70 gives 2e-15; the value error is the Lipschitz
// constant (<= 4 m for endpoints in [-1, 1]^3) times that plus rounding of near-flat comparisons,
// ~ 1e-14. 1e-12 leaves margin for the rounding of comparisons within the flat valley.
constexpr int kGoldenSteps = 70;
constexpr double kGoldenTolerance = 1e-12;

V point_on(const V& a, const V& b, double u) { return a + u * (b - a); }

double distance_at(const V& p0, const V& p1, const V& q0, const V& q1, double s, double t) {
  return (point_on(p0, p1, s) - point_on(q0, q1, t)).norm();
}

// Minimizes a convex function of one variable on [0, 1] by golden-section search; returns the
// smallest value seen, which includes both ends.
template <typename F>
double golden_minimum(const F& f) {
  const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
  double lo = 0.0, hi = 1.0;
  double x1 = hi - ratio * (hi - lo), x2 = lo + ratio * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  double best = std::min({f(0.0), f(1.0), f1, f2});
  for (int k = 0; k < kGoldenSteps; ++k) {
    if (f1 <= f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - ratio * (hi - lo);
      f1 = f(x1);
      best = std::min(best, f1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + ratio * (hi - lo);
      f2 = f(x2);
      best = std::min(best, f2);
    }
  }
  return best;
}

double golden_reference(const V& p0, const V& p1, const V& q0, const V& q1) {
  return golden_minimum([&](double s) {
    return golden_minimum([&](double t) { return distance_at(p0, p1, q0, q1, s, t); });
  });
}

double grid_minimum(const V& p0, const V& p1, const V& q0, const V& q1) {
  double best = distance_at(p0, p1, q0, q1, 0.0, 0.0);
  for (int i = 0; i <= kGridCells; ++i) {
    for (int j = 0; j <= kGridCells; ++j) {
      const double s = double(i) / kGridCells, t = double(j) / kGridCells;
      best = std::min(best, distance_at(p0, p1, q0, q1, s, t));
    }
  }
  return best;
}

struct SegmentPair {
  V p0, p1, q0, q1;
};

V random_unit(std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  V v(normal(rng), normal(rng), normal(rng));
  return v.normalized();
}

// Seeded pairs with endpoints in [-1, 1]^3 in five families, so that every branch is exercised:
// general, one or both short, nearly parallel, crossing (distance 0), touching at an endpoint.
std::vector<SegmentPair> random_pairs(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> fraction(0.0, 1.0);
  const auto random_point = [&] { return V(unit(rng), unit(rng), unit(rng)); };
  std::vector<SegmentPair> pairs;
  for (int i = 0; i < count; ++i) {
    SegmentPair pair{random_point(), random_point(), random_point(), random_point()};
    switch (i % 5) {
      case 0:  // general
        break;
      case 1:  // short: P of length ~1e-3, Q sometimes ~1e-6
        pair.p1 = pair.p0 + 1e-3 * random_unit(rng);
        if (i % 2 == 0) pair.q1 = pair.q0 + 1e-6 * random_unit(rng);
        break;
      case 2: {  // nearly parallel: Q's direction is P's turned by 1e-12 to 1e-2 rad, or 0
        const V d1 = pair.p1 - pair.p0;
        const double angle = i % 4 == 0 ? 0.0 : std::pow(10.0, -2.0 - 10.0 * fraction(rng));
        const V tilt = angle * random_unit(rng);
        pair.q1 = pair.q0 + 0.5 * (fraction(rng) + 0.5) * (d1 + d1.norm() * tilt);
        break;
      }
      case 3: {  // crossing: both pass through X at interior parameters
        const V x = 0.5 * random_point();
        const V d1 = random_unit(rng), d2 = random_unit(rng);
        const double s = fraction(rng), t = fraction(rng);
        pair.p0 = x - s * d1;
        pair.p1 = x + (1.0 - s) * d1;
        pair.q0 = x - t * d2;
        pair.q1 = x + (1.0 - t) * d2;
        break;
      }
      case 4:  // touching: Q starts at a point of P
        pair.q0 = point_on(pair.p0, pair.p1, fraction(rng));
        break;
    }
    pairs.push_back(pair);
  }
  return pairs;
}

// The returned parameters are in [0, 1] and their points are at the returned distance, which is
// therefore an upper bound of the true minimum.
void expect_consistent(const SegmentPair& pr, const SegmentClosestPoints<double>& c) {
  EXPECT_GE(c.s, 0.0);
  EXPECT_LE(c.s, 1.0);
  EXPECT_GE(c.t, 0.0);
  EXPECT_LE(c.t, 1.0);
  EXPECT_NEAR(c.distance, distance_at(pr.p0, pr.p1, pr.q0, pr.q1, c.s, c.t), kRoundoff);
}

TEST(SegmentDistance, AtMostTheGridMinimumAndWithinItsResolution) {
  const std::vector<SegmentPair> pairs = random_pairs(2000, 20240611u);
  for (const SegmentPair& pr : pairs) {
    const SegmentClosestPoints<double> c = segment_closest_points(pr.p0, pr.p1, pr.q0, pr.q1);
    expect_consistent(pr, c);
    const double grid = grid_minimum(pr.p0, pr.p1, pr.q0, pr.q1);
    const double resolution =
        ((pr.p1 - pr.p0).norm() + (pr.q1 - pr.q0).norm()) / (2.0 * kGridCells);
    // The grid values are distances of feasible pairs: the minimum cannot exceed any of them.
    EXPECT_LE(c.distance, grid + kRoundoff);
    EXPECT_GE(c.distance, grid - resolution - kRoundoff);
  }
}

TEST(SegmentDistance, MatchesNestedGoldenSectionSearch) {
  const std::vector<SegmentPair> pairs = random_pairs(2000, 7u);
  double worst = 0.0;
  for (const SegmentPair& pr : pairs) {
    const SegmentClosestPoints<double> c = segment_closest_points(pr.p0, pr.p1, pr.q0, pr.q1);
    expect_consistent(pr, c);
    const double reference = golden_reference(pr.p0, pr.p1, pr.q0, pr.q1);
    EXPECT_LE(c.distance, reference + kRoundoff);
    EXPECT_NEAR(c.distance, reference, kGoldenTolerance);
    worst = std::max(worst, std::abs(c.distance - reference));
  }
  support::report_measurement("segment_distance_vs_golden_worst", worst, "m");
}

TEST(SegmentDistance, CrossingFamilyIsZero) {
  const std::vector<SegmentPair> pairs = random_pairs(1000, 99u);
  for (int i = 3; i < int(pairs.size()); i += 5) {
    const SegmentPair& pr = pairs[i];
    EXPECT_NEAR(segment_distance(pr.p0, pr.p1, pr.q0, pr.q1), 0.0, 4.0 * kZeroDistance);
  }
}

TEST(SegmentDistance, ParallelOffset) {
  // Overlapping in x, 1 apart in y: every overlapping pair of points is closest.
  const SegmentClosestPoints<double> c =
      segment_closest_points(V(0, 0, 0), V(2, 0, 0), V(1, 1, 0), V(3, 1, 0));
  EXPECT_NEAR(c.distance, 1.0, kRoundoff);
  EXPECT_NEAR(c.distance, distance_at(V(0, 0, 0), V(2, 0, 0), V(1, 1, 0), V(3, 1, 0), c.s, c.t),
              kRoundoff);
  // Disjoint in x by 2 and offset 1 in y (and antiparallel): sqrt(4 + 1).
  EXPECT_NEAR(segment_distance(V(0, 0, 0), V(1, 0, 0), V(3, 1, 0), V(4, 1, 0)), std::sqrt(5.0),
              kRoundoff);
  EXPECT_NEAR(segment_distance(V(0, 0, 0), V(1, 0, 0), V(4, 1, 0), V(3, 1, 0)), std::sqrt(5.0),
              kRoundoff);
  EXPECT_NEAR(segment_distance(V(1, 0, 0), V(0, 0, 0), V(-3, 0, 2), V(-2, 0, 2)),
              std::sqrt(4.0 + 4.0), kRoundoff);
}

TEST(SegmentDistance, CollinearOverlappingAndDisjoint) {
  EXPECT_NEAR(segment_distance(V(0, 0, 0), V(2, 0, 0), V(1, 0, 0), V(3, 0, 0)), 0.0, kRoundoff);
  EXPECT_NEAR(segment_distance(V(0, 0, 0), V(2, 0, 0), V(3, 0, 0), V(1, 0, 0)), 0.0, kRoundoff);
  // One inside the other.
  EXPECT_NEAR(segment_distance(V(0, 0, 0), V(4, 0, 0), V(1, 0, 0), V(2, 0, 0)), 0.0, kRoundoff);
  // Disjoint: the gap between the nearer ends, in every orientation.
  const V a(0, 0, 0), b(1, 1, 1), c(3, 3, 3), d(5, 5, 5);
  const double gap = 2.0 * std::sqrt(3.0);
  for (const auto& [p0, p1] : {std::pair(a, b), std::pair(b, a)}) {
    for (const auto& [q0, q1] : {std::pair(c, d), std::pair(d, c)}) {
      const SegmentClosestPoints<double> r = segment_closest_points(p0, p1, q0, q1);
      EXPECT_NEAR(r.distance, gap, kRoundoff);
      EXPECT_NEAR((point_on(p0, p1, r.s) - b).norm(), 0.0, kRoundoff);
      EXPECT_NEAR((point_on(q0, q1, r.t) - c).norm(), 0.0, kRoundoff);
    }
  }
  // Touching end to end.
  EXPECT_NEAR(segment_distance(a, b, b, c), 0.0, kRoundoff);
}

TEST(SegmentDistance, PerpendicularSkew) {
  // P along x through the origin, Q along y at x = 0.3, z = h: the common perpendicular is z.
  const double h = 0.7;
  const SegmentClosestPoints<double> c =
      segment_closest_points(V(-1, 0, 0), V(1, 0, 0), V(0.3, -1, h), V(0.3, 3, h));
  EXPECT_NEAR(c.distance, h, kRoundoff);
  EXPECT_NEAR(c.s, 0.65, kRoundoff);
  EXPECT_NEAR(c.t, 0.25, kRoundoff);
  // Moved beyond P's end x = 1 to x = 3: the closest point of P is its end.
  const SegmentClosestPoints<double> e =
      segment_closest_points(V(-1, 0, 0), V(1, 0, 0), V(3, -1, h), V(3, 3, h));
  EXPECT_NEAR(e.distance, std::sqrt(4.0 + h * h), kRoundoff);
  EXPECT_NEAR(e.s, 1.0, kRoundoff);
  EXPECT_NEAR(e.t, 0.25, kRoundoff);
  // And beyond both ends: endpoint to endpoint.
  EXPECT_NEAR(segment_distance(V(-1, 0, 0), V(1, 0, 0), V(3, 2, h), V(3, 5, h)),
              std::sqrt(4.0 + 4.0 + h * h), kRoundoff);
}

TEST(SegmentDistance, Crossing) {
  const SegmentClosestPoints<double> c =
      segment_closest_points(V(0, 0, 0), V(2, 2, 0), V(0, 2, 0), V(2, 0, 0));
  EXPECT_EQ(c.distance, 0.0);
  EXPECT_NEAR(c.s, 0.5, kRoundoff);
  EXPECT_NEAR(c.t, 0.5, kRoundoff);
  // A T: Q ends on the middle of P.
  EXPECT_NEAR(segment_distance(V(0, 0, 0), V(2, 0, 0), V(1, 0, 0), V(1, 0, 5)), 0.0, kRoundoff);
}

TEST(SegmentDistance, PointPointAndPointSegment) {
  const V a(1, 2, 3), b(4, 6, 3);
  const SegmentClosestPoints<double> pp = segment_closest_points(a, a, b, b);
  EXPECT_NEAR(pp.distance, 5.0, kRoundoff);
  EXPECT_EQ(pp.s, 0.0);
  EXPECT_EQ(pp.t, 0.0);
  EXPECT_EQ(segment_distance(a, a, a, a), 0.0);
  // Point over the middle of a segment, and beyond either end; as P and as Q.
  const V q0(0, 0, 0), q1(4, 0, 0);
  const SegmentClosestPoints<double> over = segment_closest_points(V(1, 3, 0), V(1, 3, 0), q0, q1);
  EXPECT_NEAR(over.distance, 3.0, kRoundoff);
  EXPECT_NEAR(over.t, 0.25, kRoundoff);
  const SegmentClosestPoints<double> swapped =
      segment_closest_points(q0, q1, V(1, 3, 0), V(1, 3, 0));
  EXPECT_NEAR(swapped.distance, 3.0, kRoundoff);
  EXPECT_NEAR(swapped.s, 0.25, kRoundoff);
  EXPECT_NEAR(segment_distance(V(-3, 4, 0), V(-3, 4, 0), q0, q1), 5.0, kRoundoff);
  EXPECT_NEAR(segment_distance(q0, q1, V(7, 0, 4), V(7, 0, 4)), 5.0, kRoundoff);
  // A point on the segment.
  EXPECT_NEAR(segment_distance(V(2, 0, 0), V(2, 0, 0), q0, q1), 0.0, kRoundoff);
  // Nearly a point: 1e-20 m long against a 4 m segment.
  EXPECT_NEAR(segment_distance(V(1, 3, 0), V(1, 3, 1e-20), q0, q1), 3.0, kRoundoff);
}

TEST(SegmentDistance, NearParallelOffsetIsContinuousWithParallel) {
  // P along x from 0 to 1; Q at height h in z, turned by theta about z through its midpoint,
  // which lies above x = 0.5: both lie in planes z = const, so the distance is exactly h for all
  // theta, including 0, and s = t = 0.5 once theta > 0.
  const double h = 0.25;
  const V p0(0, 0, 0), p1(1, 0, 0);
  const double parallel = segment_distance(p0, p1, V(0.2, 0, h), V(0.8, 0, h));
  EXPECT_NEAR(parallel, h, kRoundoff);
  for (const double theta : {1e-3, 1e-6, 1e-9, 1e-12, 1e-15, 1e-17, 0.0}) {
    const V half(0.3 * std::cos(theta), 0.3 * std::sin(theta), 0.0);
    const V mid(0.5, 0.0, h);
    EXPECT_NEAR(segment_distance<double>(p0, p1, mid - half, mid + half), h, kRoundoff) << theta;
  }
  // Disjoint along the direction: Q from x = 2 to 3 at height h, turned by theta about its start.
  const double disjoint_parallel = segment_distance(p0, p1, V(2, 0, h), V(3, 0, h));
  EXPECT_NEAR(disjoint_parallel, std::sqrt(1.0 + h * h), kRoundoff);
  for (const double theta : {1e-6, 1e-9, 1e-12, 0.0}) {
    const V q1 = V(2, 0, h) + V(std::cos(theta), std::sin(theta), 0.0);
    EXPECT_NEAR(segment_distance(p0, p1, V(2, 0, h), q1), disjoint_parallel, kRoundoff) << theta;
  }
}

TEST(SegmentDistance, NearParallelCrossingStaysZeroInGeneralPosition) {
  // Two unit segments crossing at angle theta at their midpoints, then moved rigidly into general
  // position (so the coordinates are rounded and no product is exact). The true distance is at
  // most the rounding of the inputs, ~1e-16; a Lagrange-identity solve would err by ~eps / theta.
  const Mat3<double> rot = rotation_from_vector(V(0.3, -1.1, 0.7));
  const V shift(0.4, -0.2, 0.9);
  double worst = 0.0;
  for (const double theta : {1e-2, 1e-4, 1e-6, 1e-8, 1e-9, 1e-10, 1e-12, 1e-14}) {
    const V half_p(0.5, 0.0, 0.0);
    const V half_q(0.5 * std::cos(theta), 0.5 * std::sin(theta), 0.0);
    const V mid(0.1, 0.2, 0.3);
    const SegmentClosestPoints<double> c =
        segment_closest_points<double>(rot * (mid - half_p) + shift, rot * (mid + half_p) + shift,
                                       rot * (mid - half_q) + shift, rot * (mid + half_q) + shift);
    EXPECT_LE(c.distance, 4.0 * kZeroDistance) << theta;
    worst = std::max(worst, c.distance);
  }
  support::report_measurement("near_parallel_crossing_worst", worst, "m");
}

TEST(SegmentDistance, SymmetricInTheSegmentsAndTheirOrientation) {
  const std::vector<SegmentPair> pairs = random_pairs(2000, 1234u);
  for (const SegmentPair& pr : pairs) {
    const SegmentClosestPoints<double> pq = segment_closest_points(pr.p0, pr.p1, pr.q0, pr.q1);
    const SegmentClosestPoints<double> qp = segment_closest_points(pr.q0, pr.q1, pr.p0, pr.p1);
    EXPECT_NEAR(pq.distance, qp.distance, kRoundoff);
    EXPECT_NEAR(segment_distance(pr.p1, pr.p0, pr.q1, pr.q0), pq.distance, kRoundoff);
    EXPECT_NEAR(segment_distance(pr.p1, pr.p0, pr.q0, pr.q1), pq.distance, kRoundoff);
  }
}

TEST(SegmentDistance, InvariantUnderRigidMotion) {
  const std::vector<SegmentPair> pairs = random_pairs(2000, 555u);
  std::mt19937 rng(31u);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (const SegmentPair& pr : pairs) {
    const Mat3<double> rot = rotation_from_vector(V(3 * unit(rng), 3 * unit(rng), 3 * unit(rng)));
    const V shift(5 * unit(rng), 5 * unit(rng), 5 * unit(rng));
    const double moved = segment_distance<double>(rot * pr.p0 + shift, rot * pr.p1 + shift,
                                                  rot * pr.q0 + shift, rot * pr.q1 + shift);
    // Moved coordinates up to ~7 m: a few ulps of that.
    EXPECT_NEAR(moved, segment_distance(pr.p0, pr.p1, pr.q0, pr.q1), 1e-13);
  }
}

TEST(SegmentDistance, JetValuesAndDerivatives) {
  using Jet = ceres::Jet<double, 3>;
  using VJ = Vec3<Jet>;
  // Perpendicular skew with Q's start and end both moved by the Jet's three unit directions: the
  // distance is the z gap, so its gradient with respect to Q's translation is (0, 0, 1).
  const double h = 0.7;
  VJ shift;
  for (int k = 0; k < 3; ++k) shift[k] = Jet(0.0, k);
  const VJ p0 = V(-1, 0, 0).cast<Jet>(), p1 = V(1, 0, 0).cast<Jet>();
  const VJ q0 = VJ(V(0.3, -1, h).cast<Jet>() + shift);
  const VJ q1 = VJ(V(0.3, 3, h).cast<Jet>() + shift);
  const SegmentClosestPoints<Jet> c = segment_closest_points(p0, p1, q0, q1);
  EXPECT_NEAR(c.distance.a, h, kRoundoff);
  EXPECT_NEAR(c.distance.v[0], 0.0, kRoundoff);
  EXPECT_NEAR(c.distance.v[1], 0.0, kRoundoff);
  EXPECT_NEAR(c.distance.v[2], 1.0, kRoundoff);

  // Random pairs: the value part equals the double result, and the derivative with respect to
  // moving Q agrees with central differences. As a function of Q's translation the distance is
  // that to a convex set (the Minkowski difference of the segments), smooth with curvature
  // ~1 / D away from region boundaries; with step 1e-6 and D >= 1e-2 the truncation is
  // ~step^2 / D^2 = 1e-8 and the rounding ~eps / step ~ 1e-10: tolerance 1e-7.
  const std::vector<SegmentPair> pairs = random_pairs(200, 42u);
  for (const SegmentPair& pr : pairs) {
    const double value = segment_distance(pr.p0, pr.p1, pr.q0, pr.q1);
    const Jet jet =
        segment_distance<Jet>(pr.p0.cast<Jet>(), pr.p1.cast<Jet>(), VJ(pr.q0.cast<Jet>() + shift),
                              VJ(pr.q1.cast<Jet>() + shift));
    EXPECT_NEAR(jet.a, value, kRoundoff);
    if (value < 1e-2) continue;  // the crossing and touching families: no derivative
    const double step = 1e-6;
    for (int k = 0; k < 3; ++k) {
      const V e = step * V::Unit(k);
      const double numeric = (segment_distance<double>(pr.p0, pr.p1, pr.q0 + e, pr.q1 + e) -
                              segment_distance<double>(pr.p0, pr.p1, pr.q0 - e, pr.q1 - e)) /
                             (2.0 * step);
      EXPECT_NEAR(jet.v[k], numeric, 1e-7);
    }
  }

  // Crossing: the distance is zero with a finite (zero) derivative, not sqrt(0)'s NaN.
  const Jet zero =
      segment_distance<Jet>(V(0, 0, 0).cast<Jet>(), V(2, 2, 0).cast<Jet>(),
                            VJ(V(0, 2, 0).cast<Jet>() + shift), VJ(V(2, 0, 0).cast<Jet>() + shift));
  EXPECT_EQ(zero.a, 0.0);
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(std::isfinite(zero.v[k]));
}

}  // namespace
}  // namespace hexapod::segment_distance_test
