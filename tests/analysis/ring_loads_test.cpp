// Verifies analysis/ring_loads.hpp: the pairs found from the geometry are the note's; each pair's
// worst resultant and couple against a brute-force sweep of an independent statics solve at every
// orientation (the six equilibrium equations of the motion ring and payload from the legs' unit
// vectors and moment arms, no Jacobian); the equilibrium identity (the legs' forces on the motion
// ring balance the weight, on the fixed ring they carry it); and what the note's closing comment
// says of configurations 1 (paired insertion points) and 2 (opened pairs): pairs put no moment on
// a ring, opened pairs do, and opened pairs shorten the legs.
#include "hexapod/analysis/ring_loads.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <vector>

#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/units.hpp"
#include "support/note_designs.hpp"
#include "support/orientation_sweep.hpp"
#include "support/test_report.hpp"

namespace hexapod::ring_loads_test {
namespace {

using support::make_range;
using support::note_geometry;
using support::Sweep;
using units::kDeg;

// Equilibrium residuals per unit weight (m for moments): unit vectors, a well-conditioned 6x6
// solve (cond(J_cm) ~ 10): a few digits of double precision at most.
constexpr double kEquilibriumTolerance = 1e-12;
// Sweep spacing 0.25 deg: every direction lies within half a step in each angle of a grid one,
// |W g| is Lipschitz with constant ||W||_2 <= 2 (two unit-weight legs of |u| < 1), so the grid
// falls short by at most 2 * 4.4e-3 / sqrt(2) ~ 6.2e-3 per unit weight; the worst is a smooth
// peak or at theta = 90 deg (a grid edge) with zero slope along it, so in practice the
// quadratic bound ||W|| delta^2 ~ 4e-5 holds.
constexpr double kSweepStep = 0.25 * kDeg;
constexpr double kSweepTolerance = 4e-5;
constexpr double kNeverBelowSlack = 1e-12;
// A couple per unit weight (m) that is zero up to rounding: joints that coincide to 1e-16 m.
constexpr double kZeroCouple = 1e-12;

// F / w at gravity direction g from the motion ring's and payload's equilibrium:
//   sum_i F_i n_i + g = 0,  sum_i (r_i - c) x F_i n_i = 0   (the weight w g at the CM c).
Vec6<double> statics_solve(const Geometry<double>& g, const Vec3<double>& gravity) {
  const Vec3<double> cm = g.base_T_platform_nominal * g.reference(ReferencePoint::kCentreOfMass);
  Mat6<double> a;
  for (int i = 0; i < kLegs; ++i) {
    const Vec3<double> r = g.base_T_platform_nominal * g.b_platform[i];
    const Vec3<double> n = (r - g.a_base[i]).normalized();
    a.col(i) << n, (r - cm).cross(n);
  }
  Vec6<double> rhs;
  rhs << -gravity, Vec3<double>::Zero();
  return a.partialPivLu().solve(rhs);
}

std::array<Vec3<double>, kLegs> joints(const Geometry<double>& g, Ring ring) {
  std::array<Vec3<double>, kLegs> x;
  for (int i = 0; i < kLegs; ++i)
    x[i] = ring == Ring::kFixed ? g.a_base[i] : g.base_T_platform_nominal * g.b_platform[i];
  return x;
}

struct PairAt {
  Vec3<double> force, couple;
};

// A pair's resultant and couple about its midpoint for the leg forces f (per unit weight).
PairAt pair_at(const Geometry<double>& g, Ring ring, std::array<int, 2> legs,
               const Vec6<double>& f) {
  const std::array<Vec3<double>, kLegs> x = joints(g, ring);
  const Vec3<double> m = (x[legs[0]] + x[legs[1]]) / 2;
  PairAt p{Vec3<double>::Zero(), Vec3<double>::Zero()};
  for (const int i : legs) {
    const Vec3<double> r = g.base_T_platform_nominal * g.b_platform[i];
    const Vec3<double> on_ring =
        (ring == Ring::kMotion ? 1.0 : -1.0) * f[i] * (r - g.a_base[i]).normalized();
    p.force += on_ring;
    p.couple += (x[i] - m).cross(on_ring);
  }
  return p;
}

ForceAnalysis forces(const Geometry<double>& g, const OrientationRange& range) {
  return analyze_forces(g, range);
}

std::array<int, 2> one_based(std::array<int, 2> legs) { return {legs[0] + 1, legs[1] + 1}; }

TEST(RingLoads, ThePairsFromTheGeometryAreTheNotes) {
  for (const int which : {1, 2}) {
    const RingLoads loads =
        analyze_ring_loads(note_geometry(which), forces(note_geometry(which), {}));
    // Motion ring (6, 1), (2, 3), (4, 5); fixed ring (1, 2), (3, 4), (5, 6), in any order.
    std::vector<std::array<int, 2>> motion, fixed;
    for (int k = 0; k < 3; ++k) {
      motion.push_back(one_based(loads.motion[k].legs));
      fixed.push_back(one_based(loads.fixed[k].legs));
    }
    std::sort(motion.begin(), motion.end());
    std::sort(fixed.begin(), fixed.end());
    EXPECT_EQ(motion, (std::vector<std::array<int, 2>>{{1, 6}, {2, 3}, {4, 5}})) << which;
    EXPECT_EQ(fixed, (std::vector<std::array<int, 2>>{{1, 2}, {3, 4}, {5, 6}})) << which;
  }
}

TEST(RingLoads, TheWorstMatchesASweepOfThePerPoseStatics) {
  double largest_gap = 0;  // the found worst above the sweep's, per unit weight
  for (const int which : {1, 2})
    for (const OrientationRange& range : {make_range(0, 90, 0, 360), make_range(10, 60, 30, 200)}) {
      const Geometry<double> g = note_geometry(which);
      const RingLoads loads = analyze_ring_loads(g, forces(g, range));
      const Eigen::Matrix3Xd directions = Sweep(range, kSweepStep).directions();
      std::vector<Vec6<double>> solved;  // the per-pose solve at every grid direction
      for (int c = 0; c < directions.cols(); ++c)
        solved.push_back(statics_solve(g, directions.col(c)));
      for (const Ring ring : {Ring::kFixed, Ring::kMotion})
        for (const InsertionPairLoad& p : ring == Ring::kFixed ? loads.fixed : loads.motion) {
          double force = 0, couple = 0;
          for (const Vec6<double>& f : solved) {
            const PairAt at = pair_at(g, ring, p.legs, f);
            force = std::max(force, at.force.norm());
            couple = std::max(couple, at.couple.norm());
          }
          largest_gap = std::max(
              {largest_gap, p.worst_per_weight - force, p.worst_couple_per_weight - couple});
          EXPECT_GE(p.worst_per_weight, force - kNeverBelowSlack);
          EXPECT_NEAR(p.worst_per_weight, force, kSweepTolerance) << which;
          EXPECT_GE(p.worst_couple_per_weight, couple - kNeverBelowSlack);
          EXPECT_NEAR(p.worst_couple_per_weight, couple, kSweepTolerance) << which;
          // At the reported orientation the per-pose solve gives the reported magnitude, and the
          // components are a decomposition of that vector (orthonormal axes).
          const PairAt at =
              pair_at(g, ring, p.legs, statics_solve(g, gravity_direction(p.theta, p.gamma)));
          EXPECT_NEAR(at.force.norm(), p.worst_per_weight, kEquilibriumTolerance);
          EXPECT_NEAR(p.components_per_weight.norm(), p.worst_per_weight, kEquilibriumTolerance);
        }
    }
  support::report_measurement("ring_load_worst_above_sweep", largest_gap, "per unit weight");
}

TEST(RingLoads, TheLegsOnTheMotionRingBalanceTheWeight) {
  for (const int which : {1, 2}) {
    const Geometry<double> g = note_geometry(which);
    const ForceAnalysis f = forces(g, {});
    const Vec3<double> cm = g.base_T_platform_nominal * g.reference(ReferencePoint::kCentreOfMass);
    for (const double theta_deg : {0.0, 30.0, 60.0, 90.0})
      for (const double gamma_deg : {0.0, 45.0, 130.0, 275.0}) {
        const Vec3<double> gravity = gravity_direction(theta_deg * kDeg, gamma_deg * kDeg);
        Vec3<double> on_motion = Vec3<double>::Zero(), on_fixed = Vec3<double>::Zero();
        Vec3<double> moment = Vec3<double>::Zero();
        for (int i = 0; i < kLegs; ++i) {
          const Vec3<double> fm = joint_force_per_weight(g, f, Ring::kMotion, i, gravity);
          on_motion += fm;
          moment += (g.base_T_platform_nominal * g.b_platform[i] - cm).cross(fm);
          on_fixed += joint_force_per_weight(g, f, Ring::kFixed, i, gravity);
        }
        // sum F_i n_i + w g = 0: the legs hold the payload; the fixed ring carries its weight.
        EXPECT_LT((on_motion + gravity).norm(), kEquilibriumTolerance);
        EXPECT_LT(moment.norm(), kEquilibriumTolerance);
        EXPECT_LT((on_fixed - gravity).norm(), kEquilibriumTolerance);
      }
  }
}

// The note (Section 6): "Using long actuators allows to group the insertion points in pairs ...
// This minimizes the moments on the rings ... the insertion points can be opened up which will
// shorten the actuators length". Tested as: in configuration 1 each pair's joints coincide and
// put no couple on the ring; in configuration 2 they are apart and every pair puts one on it; and
// configuration 2's legs are shorter.
TEST(RingLoads, PairedInsertionPointsPutNoMomentOnTheRingsOpenedPairsDo) {
  const Geometry<double> g1 = note_geometry(1), g2 = note_geometry(2);
  const RingLoads paired = analyze_ring_loads(g1, forces(g1, {}));
  const RingLoads opened = analyze_ring_loads(g2, forces(g2, {}));
  for (const Ring ring : {Ring::kFixed, Ring::kMotion})
    for (int k = 0; k < 3; ++k) {
      const InsertionPairLoad& p = (ring == Ring::kFixed ? paired.fixed : paired.motion)[k];
      const InsertionPairLoad& o = (ring == Ring::kFixed ? opened.fixed : opened.motion)[k];
      EXPECT_LT(p.separation, 1e-12);
      EXPECT_LT(p.worst_couple_per_weight, kZeroCouple);
      EXPECT_GT(o.separation, 0.1);  // m: 20 deg of a 612.5 or 715 mm ring, ~0.21-0.25 m
      EXPECT_GT(o.worst_couple_per_weight, 1e3 * kZeroCouple);
    }
  const Vec6<double> l1 = leg_lengths(g1, g1.base_T_platform_nominal);
  const Vec6<double> l2 = leg_lengths(g2, g2.base_T_platform_nominal);
  EXPECT_LT(l2.maxCoeff(), l1.minCoeff());
}

}  // namespace
}  // namespace hexapod::ring_loads_test
