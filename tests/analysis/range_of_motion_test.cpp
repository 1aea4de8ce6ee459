// Verifies analysis/range_of_motion: the displacements a box is checked at (range_points), every
// quantity MotionEvaluator::evaluate reports against an independent computation, the limits
// motion_limits resolves, largest_scale against independent bisections along single rays, and
// analyze_range_of_motion, in particular a box whose every axis fits alone while the box does not.
#include "hexapod/analysis/range_of_motion.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "hexapod/analysis/errors.hpp"
#include "hexapod/analysis/note_values.hpp"
#include "hexapod/analysis/requirements.hpp"
#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/rotation.hpp"
#include "hexapod/core/statics.hpp"
#include "hexapod/core/units.hpp"
#include "support/note_designs.hpp"
#include "support/requirement_fixtures.hpp"
#include "support/test_report.hpp"

namespace hexapod::range_of_motion_test {
namespace {

using support::assumed;
using support::decam_box;

using support::kAllReferencePoints;
using support::note_geometry;

constexpr double kMm = units::kMm;
constexpr double kArcsec = units::kArcsec;
constexpr double kDeg = units::kDeg;
constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kPayloadMass = note::kCameraMass;  // kg

// Tolerances, each with the worst error measured when it was set.
//
// Leg lengths are ~0.7-1 m, formed by the same few products as leg_lengths: a few ulps of 1 m
// (measured 0: the same arithmetic).
constexpr double kLengthRoundoff = 1e-15;
// The condition number against the SVD's: evaluate certifies it from above (core/condition.hpp),
// within a relative band of at most kConditionBand = 1e-7 (the widest its certification has used:
// measured 5.7e-8 above the SVD's with a power iteration, 2.8e-14 with the Jacobi enclosure);
// below, only rounding: the SVD's relative error ~ eps kappa (kappa ~ 4-50 here) ~ 1e-14, so
// kConditionRoundoff = 1e-12 either side of the band.
constexpr double kConditionBand = 1e-7;
constexpr double kConditionRoundoff = 1e-12;
// J_p^-1 through the twist transform against a direct inverse: entries O(1-10), each with a
// relative error ~ eps kappa ~ 1e-14: relative to the largest row sum, 1e-12 (measured 4.9e-16).
constexpr double kResolutionRelativeTolerance = 1e-12;
// The closed-form maximum over orientations against a grid of step D = 0.5 deg in theta and gamma
// (both range ends on the grid): at an interior maximum the grid misses at most rho (D/2)^2
// (1/2 + 1 + 1/2) = rho D^2 / 2 = 3.8e-5 rho (second derivatives of rho cos(theta - beta) are at
// most rho): relative 5e-5 (measured 1.7e-5). The grid never exceeds the closed form beyond
// rounding, 1e-12 (measured: always below it); the closed form on an independently formed U agrees
// to rounding, 1e-12 (measured 7.6e-16).
constexpr double kSweepStep = 0.5 * kDeg;
constexpr double kSweepRelativeTolerance = 5e-5;
constexpr double kClosedFormRelativeRoundoff = 1e-12;
// The brute-force segment distance: four levels of 256 samples of one segment, each level a window
// of two steps about the previous best (exact for a convex function of s), with the exact distance
// to the other segment; the last step, 8 / 256^4 = 1.9e-9, times a leg of <= 1 m, halved, bounds
// the excess of the sampled minimum: 1e-9 m (measured 1.1e-16: near the minimum the distance is
// flat, or the minimum is at a joint, a sample).
constexpr int kGapSamples = 256;
constexpr int kGapLevels = 4;
constexpr double kGapTolerance = 1e-9;
// Joint angles from 2 asin(|f - n| / 2) against atan2(|f x n|, f . n): both within a few ulps of
// the angle: 1e-14 rad (measured 1.0e-16).
constexpr double kAngleTolerance = 1e-14;
// The reference bisections of largest_scale's tests stop at this width in the scale; largest_scale
// itself is then within its options' scale_tolerance, 1e-4, below (measured 4.1e-5).
constexpr double kIndependentBisection = 1e-13;
// Two legs tie when their values differ by less than kTie for values O(0.1-1) (forces per weight)
// and kTie * kMm for values O(1e-3) (length changes and margins in m, joint angles in rad): far
// above the ~1e-16 relative by which the code's and the independent values differ, far below the
// differences where no symmetry ties them. Gap pairs tie within 10 kGapTolerance.
constexpr double kTie = 1e-9;
// largest_scale's displacement is t_bad u: on the ray to rounding, relative 1e-15.
constexpr double kRayRoundoff = 1e-15;
// First-order estimates (from the nominal Jacobian) of scales and margins over boxes of ~1 mm:
// the second-order terms are ~ d / L ~ 2e-3 of the first: 1%.
constexpr double kFirstOrder = 0.01;

std::array<double, kLegs> all(double x) {
  std::array<double, kLegs> a;
  a.fill(x);
  return a;
}

// configs/requirements/decam-rfi.yaml's limits: +-15 mm relative stroke, 3 deg nominal-leg joint
// cones, 100 mm legs with a 10 mm gap, condition <= 50, a 25 kN rating.
Requirements decam_requirements(ReferencePoint plane) {
  Requirements r;
  r.plane = plane;
  r.actuator = ActuatorRequirement{assumed(), 3 * units::kUm, 25e3};
  r.stroke = StrokeRequirement{assumed(), true, all(-15 * kMm), all(15 * kMm)};
  r.joint_cone = JointConeRequirement{assumed(), 3 * kDeg, JointAxes::kNominalLeg};
  r.clearance = ClearanceRequirement{assumed(), all(100 * kMm), 10 * kMm};
  r.conditioning = ConditioningRequirement{assumed(), 50, std::nullopt};
  return r;
}

Requirements stroke_only(ReferencePoint plane, double half_stroke) {
  Requirements r;
  r.plane = plane;
  r.stroke = StrokeRequirement{assumed(), true, all(-half_stroke), all(half_stroke)};
  return r;
}

Pose<double> displaced(const Geometry<double>& g, ReferencePoint plane, const Vec6<double>& d) {
  return pose_about(g, g.reference(plane), Vec3<double>(d.head<3>()),
                    tip_tilt_twist(d[3], d[4], d[5]));
}

Vec6<double> axis_vector(int k, double value) {
  Vec6<double> d = Vec6<double>::Zero();
  d[k] = value;
  return d;
}

// ---------------------------------------------------------------------------------------------
// Independent computations.

double point_segment_distance(const Vec3<double>& x, const Vec3<double>& q0,
                              const Vec3<double>& q1) {
  const Vec3<double> d = q1 - q0;
  const double t = std::clamp((x - q0).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (q0 + t * d - x).norm();
}

// min over s of dist(p0 + s (p1 - p0), segment q): convex in s (the distance to a convex set along
// a line), so its minimizer lies within one step of the best sample of each level.
double sampled_distance(const Vec3<double>& p0, const Vec3<double>& p1, const Vec3<double>& q0,
                        const Vec3<double>& q1) {
  double lo = 0, hi = 1, best = kInfinity;
  for (int level = 0; level < kGapLevels; ++level) {
    const double step = (hi - lo) / kGapSamples;
    double level_best = kInfinity, level_s = lo;
    for (int k = 0; k <= kGapSamples; ++k) {
      const double s = std::min(1.0, lo + k * step);
      const double d = point_segment_distance(p0 + s * (p1 - p0), q0, q1);
      if (d < level_best) {
        level_best = d;
        level_s = s;
      }
    }
    best = std::min(best, level_best);
    lo = std::max(0.0, level_s - step);
    hi = std::min(1.0, level_s + step);
  }
  return best;
}

// Both segments sampled: the smaller of the two one-sided minima.
double brute_segment_distance(const Vec3<double>& p0, const Vec3<double>& p1,
                              const Vec3<double>& q0, const Vec3<double>& q1) {
  return std::min(sampled_distance(p0, p1, q0, q1), sampled_distance(q0, q1, p0, p1));
}

// The angle between unit vectors, by a formula other than the code's: 2 asin(|f - n| / 2).
double unit_angle(const Vec3<double>& f, const Vec3<double>& n) {
  return 2 * std::asin(std::min(1.0, (f.normalized() - n.normalized()).norm() / 2));
}

// The grid of gravity directions over an orientation range, step <= kSweepStep, ends included.
std::vector<Vec3<double>> gravity_grid(const OrientationRange& range) {
  const int n_theta = static_cast<int>(std::ceil((range.theta_max - range.theta_min) / kSweepStep));
  const int n_gamma = static_cast<int>(std::ceil((range.gamma_max - range.gamma_min) / kSweepStep));
  std::vector<Vec3<double>> grid;
  grid.reserve((n_theta + 1) * (n_gamma + 1));
  for (int a = 0; a <= n_theta; ++a) {
    const double theta = range.theta_min + (range.theta_max - range.theta_min) * a / n_theta;
    for (int b = 0; b <= n_gamma; ++b) {
      const double gamma = range.gamma_min + (range.gamma_max - range.gamma_min) * b / n_gamma;
      grid.push_back(gravity_direction(theta, gamma));
    }
  }
  return grid;
}

// Per leg, the larger of the base and platform joint angles about the nominal legs.
Vec6<double> leg_joint_angles(const Geometry<double>& g, const Pose<double>& pose) {
  const Pose<double>& nominal = g.base_T_platform_nominal;
  Vec6<double> angles;
  for (int i = 0; i < kLegs; ++i) {
    const Vec3<double> f0 = nominal * g.b_platform[i] - g.a_base[i];
    const Vec3<double> f = pose * g.b_platform[i] - g.a_base[i];
    const double base = unit_angle(f, f0);
    const double platform = unit_angle((pose.rotation.transpose() * f).eval(),
                                       (nominal.rotation.transpose() * f0).eval());
    angles[i] = std::max(base, platform);
  }
  return angles;
}

// What the independent computations give for one displacement.
struct Reference {
  Vec6<double> lengths;
  double condition;
  Vec6<double> h_per_S_L;
  Vec6<double> swept_force;   // per leg, the grid's max |F_i / w|
  Vec6<double> closed_force;  // per leg, max_abs_over_orientations on U from a direct inverse
  Vec6<double> leg_angle;     // per leg, the larger of its two joint angles (nominal-leg axes)
  double max_angle;           // over both joints of every leg
  int max_angle_leg;
  std::vector<double> pair_gap;  // 15 centre distances minus the half diameters, in (i, k) order
};

Reference reference(const Geometry<double>& g, ReferencePoint plane, const MotionLimits& limits,
                    const std::vector<Vec3<double>>& grid, const Vec6<double>& d) {
  Reference r;
  const Pose<double> pose = displaced(g, plane, d);
  r.lengths = leg_lengths(g, pose);

  Mat6<double> j = length_jacobian(g, pose, g.reference(plane));
  const Mat6<double> inverse = j.fullPivLu().inverse();
  r.h_per_S_L = inverse.cwiseAbs().rowwise().sum();
  j.rightCols<3>() /= limits.length_scale;
  const Eigen::JacobiSVD<Mat6<double>> svd(j);
  r.condition = svd.singularValues()[0] / svd.singularValues()[5];

  const Mat6<double> j_cm = length_jacobian(g, pose, g.reference(ReferencePoint::kCentreOfMass));
  const Eigen::Matrix<double, 3, 6> u = -j_cm.fullPivLu().inverse().topRows<3>();
  r.swept_force.setZero();
  for (const Vec3<double>& gravity : grid) {
    const Vec6<double> f = u.transpose() * gravity;
    r.swept_force = r.swept_force.cwiseMax(f.cwiseAbs());
  }
  for (int i = 0; i < kLegs; ++i)
    r.closed_force[i] =
        std::abs(max_abs_over_orientations<double>(u.col(i), limits.orientations).value);

  r.leg_angle = leg_joint_angles(g, pose);
  r.max_angle = r.leg_angle.maxCoeff(&r.max_angle_leg);

  for (int i = 0; i < kLegs; ++i) {
    for (int k = i + 1; k < kLegs; ++k) {
      double gap = brute_segment_distance(g.a_base[i], pose * g.b_platform[i], g.a_base[k],
                                          pose * g.b_platform[k]);
      if (limits.leg_diameter) gap -= ((*limits.leg_diameter)[i] + (*limits.leg_diameter)[k]) / 2;
      r.pair_gap.push_back(gap);
    }
  }
  return r;
}

// The index of the largest (or smallest) entry, and whether it beats the runner-up by `gap`.
template <typename Range>
int unique_arg(const Range& values, bool largest, double gap, bool* unique) {
  std::vector<double> v(values.begin(), values.end());
  if (!largest)
    for (double& x : v) x = -x;
  const int best = static_cast<int>(std::max_element(v.begin(), v.end()) - v.begin());
  double runner_up = -kInfinity;
  for (int k = 0; k < static_cast<int>(v.size()); ++k)
    if (k != best) runner_up = std::max(runner_up, v[k]);
  *unique = v[best] - runner_up > gap;
  return best;
}

// The first root of margin(t) along t > 0, by a scan in steps of 1/256 and bisection to
// kIndependentBisection; +infinity when there is none up to `cap`.
double first_violation(const std::function<double(double)>& margin, double cap) {
  constexpr double kStep = 1.0 / 256;
  double ok = 0;
  for (double t = kStep; t <= cap + kStep / 2; t += kStep) {
    if (margin(t) > 0) {
      ok = t;
      continue;
    }
    double bad = t;
    while (bad - ok > kIndependentBisection) {
      const double mid = (ok + bad) / 2;
      (margin(mid) > 0 ? ok : bad) = mid;
    }
    return (ok + bad) / 2;
  }
  return kInfinity;
}

// ---------------------------------------------------------------------------------------------
// range_points

RangeOfMotionRequirement box_of(const std::vector<int>& axes) {
  RangeOfMotionRequirement box{assumed(), {}};
  const RangeOfMotionRequirement decam = decam_box();
  for (const int k : axes)
    box.axes[k] = k < 5 ? *decam.axes[k] : AxisRange{-300 * kArcsec, 200 * kArcsec};
  return box;
}

TEST(RangeOfMotion, RangePointsAreTheCornersTheAxisEndsAndTheSamples) {
  constexpr int kSamples = 37;
  for (const std::vector<int>& active : std::vector<std::vector<int>>{
           {2}, {0, 4}, {0, 1, 2, 3, 4}, {0, 1, 2, 3, 4, 5}, {5}, {1, 3}}) {
    const RangeOfMotionRequirement box = box_of(active);
    const int k = static_cast<int>(active.size());
    int corners = -1, axis_ends = -1;
    const std::vector<Vec6<double>> points = range_points(box, kSamples, &corners, &axis_ends);
    ASSERT_EQ(corners, 1 << k);
    ASSERT_EQ(axis_ends, 2 * k);
    ASSERT_EQ(static_cast<int>(points.size()), corners + axis_ends + kSamples);
    // The corners: every combination of the two ends, each once.
    std::set<std::vector<double>> distinct;
    for (int n = 0; n < corners; ++n) {
      for (int a = 0; a < 6; ++a) {
        if (box.axes[a])
          EXPECT_TRUE(points[n][a] == box.axes[a]->min || points[n][a] == box.axes[a]->max);
        else
          EXPECT_EQ(points[n][a], 0);
      }
      distinct.insert(std::vector<double>(points[n].data(), points[n].data() + 6));
    }
    EXPECT_EQ(static_cast<int>(distinct.size()), corners);
    // The axis ends: one nonzero coordinate, at an end; both ends of every axis.
    std::set<std::pair<int, double>> ends;
    for (int n = corners; n < corners + axis_ends; ++n) {
      int nonzero = 0;
      for (int a = 0; a < 6; ++a) {
        if (points[n][a] == 0) continue;
        ++nonzero;
        ASSERT_TRUE(box.axes[a].has_value());
        EXPECT_TRUE(points[n][a] == box.axes[a]->min || points[n][a] == box.axes[a]->max);
        ends.insert({a, points[n][a]});
      }
      EXPECT_EQ(nonzero, 1);
    }
    EXPECT_EQ(static_cast<int>(ends.size()), 2 * k);
    // The samples: inside the box, off the inactive axes, and spread (not all equal).
    std::set<std::vector<double>> samples;
    for (int n = corners + axis_ends; n < static_cast<int>(points.size()); ++n) {
      for (int a = 0; a < 6; ++a) {
        if (box.axes[a]) {
          EXPECT_GE(points[n][a], box.axes[a]->min);
          EXPECT_LE(points[n][a], box.axes[a]->max);
        } else {
          EXPECT_EQ(points[n][a], 0);
        }
      }
      samples.insert(std::vector<double>(points[n].data(), points[n].data() + 6));
    }
    EXPECT_EQ(static_cast<int>(samples.size()), kSamples);
  }
}

TEST(RangeOfMotion, AnAxisWithAZeroEndHasOneAxisEnd) {
  RangeOfMotionRequirement box{assumed(), {}};
  box.axes[2] = AxisRange{0, 8 * kMm};
  box.axes[0] = AxisRange{-5 * kMm, 5 * kMm};
  int corners = -1, axis_ends = -1;
  const std::vector<Vec6<double>> points = range_points(box, 10, &corners, &axis_ends);
  EXPECT_EQ(corners, 4);
  EXPECT_EQ(axis_ends, 3);
  EXPECT_EQ(points.size(), 17u);
  for (int n = corners; n < corners + axis_ends; ++n) EXPECT_FALSE(points[n].isZero());
  // An axis [0, 0] has no range and does not count.
  box.axes[1] = AxisRange{0, 0};
  range_points(box, 0, &corners, &axis_ends);
  EXPECT_EQ(corners, 4);
  EXPECT_EQ(axis_ends, 3);
}

TEST(RangeOfMotion, RangePointsThrowWithoutAnActiveAxis) {
  RangeOfMotionRequirement box{assumed(), {}};
  int corners = 0, axis_ends = 0;
  EXPECT_THROW(range_points(box, 10, &corners, &axis_ends), DesignError);
  box.axes[3] = AxisRange{0, 0};
  EXPECT_THROW(range_points(box, 10, &corners, &axis_ends), DesignError);
}

// ---------------------------------------------------------------------------------------------
// MotionEvaluator::evaluate

// Looser limits (all margins > 0 about the nominal pose) and tighter ones (some margins < 0), so
// that both signs of every margin are checked.
std::vector<MotionLimits> limit_sets(const Geometry<double>& g, ReferencePoint plane,
                                     const OrientationRange& orientations) {
  Requirements loose = decam_requirements(plane);
  loose.orientations.range = orientations;
  const MotionLimits loose_limits = motion_limits(g, loose, kPayloadMass);
  const PoseEvaluation nominal =
      MotionEvaluator(g, plane, loose_limits).evaluate(Vec6<double>::Zero());
  Requirements tight = loose;
  tight.stroke = StrokeRequirement{assumed(), true, all(-3 * kMm), all(3 * kMm)};
  tight.joint_cone = JointConeRequirement{assumed(), 0.5 * kDeg, JointAxes::kNominalLeg};
  tight.clearance = ClearanceRequirement{assumed(), all(100 * kMm), nominal.min_gap};
  tight.conditioning = ConditioningRequirement{assumed(), nominal.condition, std::nullopt};
  tight.actuator = ActuatorRequirement{assumed(), std::nullopt,
                                       nominal.max_force_per_weight * loose_limits.weight};
  return {loose_limits, motion_limits(g, tight, kPayloadMass)};
}

// Configuration 2 with the base joints of legs 1 and 2 swapped, leg 1's raised by 120 mm: the two
// legs cross in plan and pass 55 mm apart.
Geometry<double> crossed_legs_geometry() {
  Geometry<double> g = note_geometry(2);
  std::swap(g.a_base[0], g.a_base[1]);
  g.a_base[0].z() += 0.12;
  return g;
}

TEST(RangeOfMotion, EvaluateAgreesWithIndependentComputations) {
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  OrientationRange restricted;
  restricted.theta_min = 10 * kDeg;
  restricted.theta_max = 70 * kDeg;
  restricted.gamma_min = 30 * kDeg;
  restricted.gamma_max = 250 * kDeg;
  double worst_length = 0, worst_condition = 0, worst_h = 0, worst_sweep_gap = 0;
  double worst_sweep_excess = -kInfinity, worst_closed = 0, worst_gap = 0, worst_angle = 0;
  std::array<int, kMotionConstraints> positive{}, negative{};
  // Every rotation with the full zenith range and with a band of it (evaluate's closed form for a
  // full rotation), and a restricted rotation (the general closed form).
  OrientationRange band;
  band.theta_min = 20 * kDeg;
  band.theta_max = 60 * kDeg;
  // Configuration 1's legs meet in pairs at the platform joints; configuration 2's closest legs
  // are closest at their platform joints; the crossed design's legs 1 and 2 pass each other
  // mid-span (s = 0.14, t = 0.28), so the interior case of the segment distance is covered too.
  struct Case {
    const char* name;
    Geometry<double> g;
    OrientationRange orientations;
  };
  const std::vector<Case> cases = {{"configuration 1", note_geometry(1), OrientationRange{}},
                                   {"configuration 2", note_geometry(2), restricted},
                                   {"configuration 2", note_geometry(2), band},
                                   {"crossed", crossed_legs_geometry(), OrientationRange{}}};
  for (const auto& [name, g, orientations] : cases) {
    const std::vector<Vec3<double>> grid = gravity_grid(orientations);
    for (const ReferencePoint plane : kAllReferencePoints) {
      std::vector<Vec6<double>> displacements = {Vec6<double>::Zero()};
      for (int n = 0; n < 6; ++n) {
        Vec6<double> d;
        d << 5 * kMm * unit(rng), 5 * kMm * unit(rng), 10 * kMm * unit(rng),
            400 * kArcsec * unit(rng), 400 * kArcsec * unit(rng), 400 * kArcsec * unit(rng);
        displacements.push_back(d);
      }
      const std::vector<MotionLimits> limit_set = limit_sets(g, plane, orientations);
      // The independent values depend on the limits only through the diameters, the length scale
      // and the orientations, which both sets share.
      std::vector<Reference> references;
      for (const Vec6<double>& d : displacements)
        references.push_back(reference(g, plane, limit_set[0], grid, d));
      for (const MotionLimits& limits : limit_set) {
        const MotionEvaluator evaluator(g, plane, limits);
        for (std::size_t n = 0; n < displacements.size(); ++n) {
          const Vec6<double>& d = displacements[n];
          const PoseEvaluation e = evaluator.evaluate(d);
          const Reference& r = references[n];
          SCOPED_TRACE(::testing::Message()
                       << name << ", " << reference_point_name(plane) << ", d = " << d.transpose());
          ASSERT_TRUE(e.reachable);
          EXPECT_EQ(e.displacement, d);
          // Leg lengths.
          const double length_error = (e.leg_lengths - r.lengths).cwiseAbs().maxCoeff();
          EXPECT_LT(length_error, kLengthRoundoff);
          worst_length = std::max(worst_length, length_error);
          // Conditioning.
          const double condition_error = e.condition / r.condition - 1;
          EXPECT_GT(condition_error, -kConditionRoundoff);
          EXPECT_LT(condition_error, kConditionBand + kConditionRoundoff);
          worst_condition = std::max(worst_condition, std::abs(condition_error));
          // Resolution at p: the twist transform from the centre of mass.
          const double h_error =
              (e.h_per_S_L - r.h_per_S_L).cwiseAbs().maxCoeff() / r.h_per_S_L.maxCoeff();
          EXPECT_LT(h_error, kResolutionRelativeTolerance);
          worst_h = std::max(worst_h, h_error);
          // Force over orientations: the closed form on an independently formed U, and the grid.
          const double swept = r.swept_force.maxCoeff(), closed = r.closed_force.maxCoeff();
          EXPECT_LE(swept, e.max_force_per_weight * (1 + kClosedFormRelativeRoundoff));
          EXPECT_GT(swept, e.max_force_per_weight * (1 - kSweepRelativeTolerance));
          EXPECT_NEAR(e.max_force_per_weight, closed, kClosedFormRelativeRoundoff * closed);
          worst_sweep_gap = std::max(worst_sweep_gap, 1 - swept / e.max_force_per_weight);
          worst_sweep_excess = std::max(worst_sweep_excess, swept / e.max_force_per_weight - 1);
          worst_closed = std::max(worst_closed, std::abs(e.max_force_per_weight - closed) / closed);
          bool unique = false;
          const int force_leg = unique_arg(r.closed_force, true, kTie, &unique);
          if (unique) {
            EXPECT_EQ(e.force_leg, force_leg);
          }
          // Clearance: 15 pairs, brute force.
          const double brute_gap = *std::min_element(r.pair_gap.begin(), r.pair_gap.end());
          EXPECT_LE(e.min_gap, brute_gap + kLengthRoundoff);
          EXPECT_GT(e.min_gap, brute_gap - kGapTolerance);
          worst_gap = std::max(worst_gap, std::abs(e.min_gap - brute_gap));
          const int pair = unique_arg(r.pair_gap, false, 10 * kGapTolerance, &unique);
          if (unique) {
            int n = 0;
            for (int i = 0; i < kLegs; ++i)
              for (int k = i + 1; k < kLegs; ++k, ++n)
                if (n == pair) {
                  EXPECT_EQ(e.gap_legs, (std::array<int, 2>{i, k}));
                }
          }
          // Joint angles (the nominal-leg convention of both limit sets).
          const double largest_angle =
              std::max(e.base_joint_angles.maxCoeff(), e.platform_joint_angles.maxCoeff());
          EXPECT_NEAR(largest_angle, r.max_angle, kAngleTolerance);
          worst_angle = std::max(worst_angle, std::abs(largest_angle - r.max_angle));

          // Margins: each the limit's distance from the independent value, with its leg.
          std::array<double, kMotionConstraints> expected{};
          std::array<double, kMotionConstraints> tolerance{};
          double stroke = kInfinity;
          int stroke_leg = -1;
          for (int i = 0; i < kLegs; ++i) {
            const double m = std::min(r.lengths[i] - (*limits.length_min)[i],
                                      (*limits.length_max)[i] - r.lengths[i]);
            if (m < stroke) {
              stroke = m;
              stroke_leg = i;
            }
          }
          expected[0] = stroke;
          tolerance[0] = kLengthRoundoff;
          expected[1] = *limits.cone_half_angle - r.max_angle;
          tolerance[1] = kAngleTolerance;
          expected[2] = brute_gap - limits.min_gap;
          tolerance[2] = kGapTolerance;
          expected[3] = *limits.max_condition - r.condition;
          tolerance[3] = (kConditionBand + kConditionRoundoff) * r.condition;
          expected[4] = *limits.load_rating - limits.weight * closed;
          tolerance[4] = kClosedFormRelativeRoundoff * limits.weight * closed;
          for (int c = 0; c < kMotionConstraints; ++c) {
            ASSERT_TRUE(e.margin[c].has_value()) << c;
            EXPECT_NEAR(*e.margin[c], expected[c], tolerance[c])
                << motion_constraint_name(static_cast<MotionConstraint>(c));
            if (std::abs(expected[c]) > tolerance[c]) {
              EXPECT_EQ(*e.margin[c] > 0, expected[c] > 0);
              ++(expected[c] > 0 ? positive : negative)[c];
            }
          }
          // The legs, where the independent values single one out (the designs' symmetry makes
          // ties, e.g. every leg at the nominal pose).
          Vec6<double> leg_margin;
          for (int i = 0; i < kLegs; ++i)
            leg_margin[i] = std::min(r.lengths[i] - (*limits.length_min)[i],
                                     (*limits.length_max)[i] - r.lengths[i]);
          if (unique_arg(leg_margin, false, kTie * kMm, &unique) >= 0 && unique) {
            EXPECT_EQ(e.margin_leg[0], stroke_leg);
          }
          if (unique_arg(r.leg_angle, true, kTie * kMm, &unique) >= 0 && unique) {
            EXPECT_EQ(e.margin_leg[1], r.max_angle_leg);
          }
          EXPECT_EQ(e.margin_leg[2], e.gap_legs[0]);
          EXPECT_EQ(e.margin_leg[3], -1);
          EXPECT_EQ(e.margin_leg[4], e.force_leg);
        }
      }
    }
  }
  // Both signs of every margin were checked.
  for (int c = 0; c < kMotionConstraints; ++c) {
    EXPECT_GT(positive[c], 0) << motion_constraint_name(static_cast<MotionConstraint>(c));
    EXPECT_GT(negative[c], 0) << motion_constraint_name(static_cast<MotionConstraint>(c));
  }
  support::report_measurement("worst_length_error", worst_length, "m");
  support::report_measurement("worst_condition_relative_error", worst_condition, "");
  support::report_measurement("worst_h_per_S_L_relative_error", worst_h, "");
  support::report_measurement("worst_sweep_shortfall_relative", worst_sweep_gap, "");
  support::report_measurement("worst_sweep_excess_relative", worst_sweep_excess, "");
  support::report_measurement("worst_closed_form_relative_error", worst_closed, "");
  support::report_measurement("worst_gap_error", worst_gap, "m");
  support::report_measurement("worst_joint_angle_error", worst_angle, "rad");
}

TEST(RangeOfMotion, MarginsAreOnlyThoseOfTheLimitsGiven) {
  const Geometry<double> g = note_geometry(2);
  const MotionLimits limits =
      motion_limits(g, stroke_only(ReferencePoint::kFocalPlane, 15 * kMm), std::nullopt);
  const PoseEvaluation e =
      MotionEvaluator(g, ReferencePoint::kFocalPlane, limits).evaluate(axis_vector(1, 3 * kMm));
  EXPECT_TRUE(e.margin[0].has_value());
  for (int c = 1; c < kMotionConstraints; ++c) EXPECT_FALSE(e.margin[c].has_value()) << c;
  for (int c = 1; c < kMotionConstraints; ++c) EXPECT_EQ(e.margin_leg[c], -1) << c;
  // Without diameters the gap is the centre-line distance itself.
  EXPECT_GT(e.min_gap, 0.1);
}

// ---------------------------------------------------------------------------------------------
// motion_limits

TEST(RangeOfMotion, MotionLimitsResolveTheStrokeTheLengthScaleAndTheWeight) {
  const Geometry<double> g = note_geometry(2);
  const Vec6<double> nominal = leg_lengths(g, g.base_T_platform_nominal);
  for (const ReferencePoint plane : kAllReferencePoints) {
    Requirements r = decam_requirements(plane);
    const MotionLimits relative = motion_limits(g, r, kPayloadMass);
    r.stroke->relative_to_nominal = false;
    r.stroke->min = all(0.66);
    r.stroke->max = all(0.70);
    const MotionLimits absolute = motion_limits(g, r, kPayloadMass);
    double mean_distance = 0;
    for (int i = 0; i < kLegs; ++i) {
      EXPECT_NEAR((*relative.length_min)[i], nominal[i] - 15 * kMm, kLengthRoundoff);
      EXPECT_NEAR((*relative.length_max)[i], nominal[i] + 15 * kMm, kLengthRoundoff);
      EXPECT_EQ((*absolute.length_min)[i], 0.66);
      EXPECT_EQ((*absolute.length_max)[i], 0.70);
      mean_distance += (g.b_platform[i] - g.reference(plane)).norm() / kLegs;
    }
    // The default length scale: the mean distance of the platform joints from the point.
    EXPECT_NEAR(relative.length_scale, mean_distance, kLengthRoundoff)
        << reference_point_name(plane);
    r.conditioning->length_scale = 0.25;
    EXPECT_EQ(motion_limits(g, r, kPayloadMass).length_scale, 0.25);
    EXPECT_DOUBLE_EQ(relative.weight, kPayloadMass * units::kStandardGravity);
    EXPECT_EQ(*relative.load_rating, 25e3);
    EXPECT_EQ(*relative.cone_half_angle, 3 * kDeg);
    EXPECT_EQ(relative.min_gap, 10 * kMm);
    EXPECT_EQ(*relative.max_condition, 50);
  }
  // The focal plane is 0.776 m above the platform joints, the motion plate 0.0985 m below: the
  // lever arms differ, so the scale is not a constant.
  EXPECT_GT(
      motion_limits(g, decam_requirements(ReferencePoint::kFocalPlane), kPayloadMass).length_scale -
          motion_limits(g, decam_requirements(ReferencePoint::kMotionPlate), kPayloadMass)
              .length_scale,
      0.3);
  // No stroke, no cone: no limits, and the joint axes are the nominal legs.
  const MotionLimits none = motion_limits(g, Requirements{}, std::nullopt);
  EXPECT_FALSE(none.length_min || none.length_max || none.cone_half_angle || none.leg_diameter ||
               none.max_condition || none.load_rating);
  EXPECT_EQ(none.weight, 0);
  const JointAxisSet<double> nominal_axes = joint_axes(g, JointAxes::kNominalLeg);
  for (int i = 0; i < kLegs; ++i) EXPECT_EQ(none.axes.base[i], nominal_axes.base[i]);
}

TEST(RangeOfMotion, LoadRatingWithoutPayloadMassThrows) {
  const Geometry<double> g = note_geometry(2);
  EXPECT_THROW(motion_limits(g, decam_requirements(ReferencePoint::kFocalPlane), std::nullopt),
               DesignError);
  Requirements r = decam_requirements(ReferencePoint::kFocalPlane);
  r.actuator->load_rating.reset();  // the step alone needs no mass
  EXPECT_NO_THROW(motion_limits(g, r, std::nullopt));
}

// ---------------------------------------------------------------------------------------------
// largest_scale

TEST(RangeOfMotion, StrokeScaleAlongOneRayIsTheBisectionOfTheLegLengths) {
  const Geometry<double> g = note_geometry(2);
  const ReferencePoint plane = ReferencePoint::kFocalPlane;
  constexpr double kHalfStroke = 2 * kMm;
  const MotionEvaluator evaluator(g, plane, motion_limits(g, stroke_only(plane, kHalfStroke), {}));
  const Vec6<double> nominal = leg_lengths(g, g.base_T_platform_nominal);
  const RangeOptions options;
  double worst = 0;
  int single = 0, tied = 0;
  for (const Vec6<double>& u : {axis_vector(1, 5 * kMm), axis_vector(2, -10 * kMm),
                                axis_vector(0, -4 * kMm), axis_vector(4, 1000 * kArcsec),
                                axis_vector(3, -700 * kArcsec), axis_vector(5, -2000 * kArcsec)}) {
    const auto stroke_margin = [&](double t, int* leg) {
      const Vec6<double> change = leg_lengths(g, displaced(g, plane, (t * u).eval())) - nominal;
      int i = 0;
      const double m = kHalfStroke - change.cwiseAbs().maxCoeff(&i);
      if (leg) *leg = i;
      return m;
    };
    const double t_star =
        first_violation([&](double t) { return stroke_margin(t, nullptr); }, options.scale_cap);
    ASSERT_LT(t_star, options.scale_cap) << u.transpose();  // the ray does bind
    int leg = -1;
    stroke_margin(t_star, &leg);
    // Whether one leg binds alone: the design's mirror symmetry about the x-z plane keeps the x,
    // z and theta_y rays, and its 3-fold symmetry the z and theta_z rays, so legs bind in pairs,
    // threes or all six there.
    const Vec6<double> change =
        (leg_lengths(g, displaced(g, plane, (t_star * u).eval())) - nominal).cwiseAbs();
    bool unique = false;
    unique_arg(change, true, kTie * kMm, &unique);
    const ScaleResult s = largest_scale(evaluator, {u}, options);
    EXPECT_FALSE(s.capped);
    EXPECT_EQ(s.binding, MotionConstraint::kStroke);
    // t_ok is feasible, t_bad within the tolerance beyond it.
    EXPECT_LE(s.scale, t_star + kIndependentBisection) << u.transpose();
    EXPECT_GE(s.scale, t_star - options.scale_tolerance) << u.transpose();
    if (unique) {
      EXPECT_EQ(s.leg, leg) << u.transpose();
    }
    ++(unique ? single : tied);
    // The displacement reported is on the ray, within the tolerance beyond the scale.
    const double along = s.displacement.dot(u) / u.squaredNorm();
    EXPECT_LT((s.displacement - along * u).norm(), kRayRoundoff * u.norm());
    EXPECT_GE(along, s.scale);
    EXPECT_LE(along, s.scale + options.scale_tolerance);
    worst = std::max(worst, std::abs(s.scale - t_star));
  }
  EXPECT_EQ(single, 2);  // y, theta_x
  EXPECT_EQ(tied, 4);
  support::report_measurement("worst_stroke_scale_error", worst, "");
}

TEST(RangeOfMotion, ScaleIsZeroWhenTheNominalPoseViolatesALimit) {
  const Geometry<double> g = note_geometry(2);
  const ReferencePoint plane = ReferencePoint::kFocalPlane;
  const std::vector<Vec6<double>> rays = {axis_vector(1, 5 * kMm)};
  // A load rating at half the nominal load.
  Requirements r = stroke_only(plane, 15 * kMm);
  const double nominal_load = MotionEvaluator(g, plane, motion_limits(g, r, kPayloadMass))
                                  .evaluate(Vec6<double>::Zero())
                                  .max_force_per_weight *
                              kPayloadMass * units::kStandardGravity;
  r.actuator = ActuatorRequirement{assumed(), std::nullopt, 0.5 * nominal_load};
  const ScaleResult load =
      largest_scale(MotionEvaluator(g, plane, motion_limits(g, r, kPayloadMass)), rays, {});
  EXPECT_EQ(load.scale, 0);
  EXPECT_FALSE(load.capped);
  EXPECT_EQ(load.binding, MotionConstraint::kLoad);
  EXPECT_TRUE(load.displacement.isZero());
  // Absolute stroke limits that leave out the nominal length (0.682 m).
  Requirements s = stroke_only(plane, 0);
  s.stroke->relative_to_nominal = false;
  s.stroke->min = all(0.70);
  s.stroke->max = all(0.80);
  const ScaleResult stroke =
      largest_scale(MotionEvaluator(g, plane, motion_limits(g, s, std::nullopt)), rays, {});
  EXPECT_EQ(stroke.scale, 0);
  EXPECT_EQ(stroke.binding, MotionConstraint::kStroke);
}

TEST(RangeOfMotion, ScaleIsCappedWhenNothingBinds) {
  const Geometry<double> g = note_geometry(2);
  const ReferencePoint plane = ReferencePoint::kFocalPlane;
  const MotionEvaluator evaluator(g, plane, motion_limits(g, stroke_only(plane, 0.2), {}));
  int corners = 0, axis_ends = 0;
  const std::vector<Vec6<double>> points = range_points(decam_box(), 8, &corners, &axis_ends);
  for (const double cap : {2.0, 1.25}) {
    RangeOptions options;
    options.scale_cap = cap;
    const ScaleResult s = largest_scale(evaluator, points, options);
    EXPECT_EQ(s.scale, cap);
    EXPECT_TRUE(s.capped);
    EXPECT_EQ(s.leg, -1);
  }
}

TEST(RangeOfMotion, ATinyJointConeBindsBeforeAGenerousStroke) {
  const Geometry<double> g = note_geometry(2);
  const ReferencePoint plane = ReferencePoint::kFocalPlane;
  constexpr double kCone = 0.05 * kDeg;
  Requirements r = stroke_only(plane, 20 * kMm);
  r.joint_cone = JointConeRequirement{assumed(), kCone, JointAxes::kNominalLeg};
  const MotionLimits limits = motion_limits(g, r, {});
  const MotionEvaluator evaluator(g, plane, limits);
  const RangeOptions options;
  for (const Vec6<double>& u : {axis_vector(1, 5 * kMm), axis_vector(3, 400 * kArcsec)}) {
    const double t_star = first_violation(
        [&](double t) {
          return kCone - leg_joint_angles(g, displaced(g, plane, (t * u).eval())).maxCoeff();
        },
        options.scale_cap);
    const ScaleResult s = largest_scale(evaluator, {u}, options);
    EXPECT_FALSE(s.capped);
    EXPECT_EQ(s.binding, MotionConstraint::kJointAngle) << u.transpose();
    EXPECT_LE(s.scale, t_star + kIndependentBisection);
    EXPECT_GE(s.scale, t_star - options.scale_tolerance);
    int leg = -1;
    leg_joint_angles(g, displaced(g, plane, s.displacement)).maxCoeff(&leg);
    EXPECT_EQ(s.leg, leg);
    // The stroke alone would allow more than the cap.
    const double stroke_used =
        (leg_lengths(g, displaced(g, plane, (options.scale_cap * u).eval())) -
         leg_lengths(g, g.base_T_platform_nominal))
            .cwiseAbs()
            .maxCoeff();
    EXPECT_LT(stroke_used, 20 * kMm);
  }
}

// ---------------------------------------------------------------------------------------------
// analyze_range_of_motion

// Each of x, y, z, theta_x, theta_y alone takes kFraction of the stroke (to first order: its
// range is kFraction * stroke / max_i |J_ik|), but the corners add them up.
TEST(RangeOfMotion, EveryAxisFitsAloneButTheBoxDoesNot) {
  constexpr double kHalfStroke = 1 * kMm;
  constexpr double kFraction = 0.6;
  const Geometry<double> g = note_geometry(2);
  const ReferencePoint plane = ReferencePoint::kFocalPlane;
  const Mat6<double> j = nominal_jacobian(g, plane);
  RangeOfMotionRequirement box{assumed(), {}};
  for (int k = 0; k < 5; ++k) {
    const double reach = kFraction * kHalfStroke / j.col(k).cwiseAbs().maxCoeff();
    box.axes[k] = AxisRange{-reach, reach};
  }
  // To first order the worst corner uses sum_k |J_ik| range_k of leg i's stroke.
  double linear_use = 0;
  for (int i = 0; i < kLegs; ++i) {
    double use = 0;
    for (int k = 0; k < 5; ++k) use += std::abs(j(i, k)) * box.axes[k]->max;
    linear_use = std::max(linear_use, use / kHalfStroke);
  }
  const MotionEvaluator evaluator(g, plane, motion_limits(g, stroke_only(plane, kHalfStroke), {}));
  RangeOptions options;
  options.samples = 64;
  const RangeOfMotionAnalysis a = analyze_range_of_motion(evaluator, box, plane, options);

  for (int k = 0; k < 5; ++k) {
    ASSERT_TRUE(a.axis_scale[k].has_value()) << k;
    EXPECT_GE(a.axis_scale[k]->scale, 1) << k;
    // About 1 / kFraction, the first-order estimate.
    EXPECT_NEAR(a.axis_scale[k]->scale, 1 / kFraction, kFirstOrder / kFraction) << k;
    EXPECT_EQ(a.axis_scale[k]->binding, MotionConstraint::kStroke);
  }
  EXPECT_FALSE(a.axis_scale[5].has_value());
  // The box does not fit: its scale is below 1, about 1 / linear_use.
  ASSERT_GT(linear_use, 1.2);
  EXPECT_LT(a.box_scale.scale, 1);
  EXPECT_FALSE(a.box_scale.capped);
  EXPECT_EQ(a.box_scale.binding, MotionConstraint::kStroke);
  EXPECT_NEAR(a.box_scale.scale, 1 / linear_use, kFirstOrder / linear_use);
  // At scale 1 the stroke margin is negative, worst at a corner.
  const MotionExtreme& worst = a.worst_margin[static_cast<int>(MotionConstraint::kStroke)];
  EXPECT_LT(worst.value, 0);
  for (int k = 0; k < 6; ++k) {
    if (box.axes[k])
      EXPECT_EQ(std::abs(worst.displacement[k]), box.axes[k]->max) << k;
    else
      EXPECT_EQ(worst.displacement[k], 0) << k;
  }
  EXPECT_NEAR(worst.value, (1 - linear_use) * kHalfStroke, kFirstOrder * kHalfStroke);
  // Every axis end alone keeps a positive margin.
  for (int n = a.corners; n < a.corners + a.axis_ends; ++n)
    EXPECT_GT(*a.poses[n].margin[0], 0) << n;
  // The box at its scale fits at every corner; a little beyond it, one corner does not.
  double least_inside = kInfinity, least_beyond = kInfinity;
  for (int n = 0; n < a.corners; ++n) {
    const Vec6<double>& corner = a.poses[n].displacement;
    least_inside =
        std::min(least_inside, *evaluator.evaluate((a.box_scale.scale * corner).eval()).margin[0]);
    least_beyond = std::min(
        least_beyond,
        *evaluator.evaluate(((a.box_scale.scale + 2 * options.scale_tolerance) * corner).eval())
             .margin[0]);
  }
  EXPECT_GT(least_inside, 0);
  EXPECT_LE(least_beyond, 0);
  double least_axis = kInfinity;
  for (int k = 0; k < 5; ++k) least_axis = std::min(least_axis, a.axis_scale[k]->scale);
  support::report_measurement("least_axis_scale", least_axis, "");
  support::report_measurement("box_scale", a.box_scale.scale, "");
  support::report_measurement("first_order_box_scale", 1 / linear_use, "");
  support::report_measurement("worst_stroke_margin_at_scale_1", worst.value, "m");
}

TEST(RangeOfMotion, AnalysisExtremesAreThoseOfThePosesEvaluated) {
  const Geometry<double> g = note_geometry(2);
  const ReferencePoint plane = ReferencePoint::kFocalPlane;
  const MotionEvaluator evaluator(g, plane,
                                  motion_limits(g, decam_requirements(plane), kPayloadMass));
  RangeOptions options;
  options.samples = 50;
  const RangeOfMotionRequirement box = decam_box();
  const RangeOfMotionAnalysis a = analyze_range_of_motion(evaluator, box, plane, options);
  EXPECT_EQ(a.corners, 32);
  EXPECT_EQ(a.axis_ends, 10);
  EXPECT_EQ(a.samples, 50);
  ASSERT_EQ(static_cast<int>(a.poses.size()), a.corners + a.axis_ends + a.samples);
  int corners = 0, axis_ends = 0;
  const std::vector<Vec6<double>> points = range_points(box, 50, &corners, &axis_ends);
  ASSERT_EQ(points.size(), a.poses.size());
  const Vec6<double> nominal = leg_lengths(g, g.base_T_platform_nominal);
  for (int i = 0; i < kLegs; ++i) EXPECT_NEAR(a.nominal_lengths[i], nominal[i], kLengthRoundoff);

  double joint_angle = -kInfinity, gap = kInfinity, condition = -kInfinity, force = -kInfinity;
  std::array<double, kMotionConstraints> margin;
  margin.fill(kInfinity);
  for (std::size_t n = 0; n < points.size(); ++n) {
    ASSERT_EQ(a.poses[n].displacement, points[n]);
    const PoseEvaluation e = evaluator.evaluate(points[n]);
    EXPECT_EQ(a.poses[n].leg_lengths, e.leg_lengths);
    joint_angle =
        std::max({joint_angle, e.base_joint_angles.maxCoeff(), e.platform_joint_angles.maxCoeff()});
    gap = std::min(gap, e.min_gap);
    condition = std::max(condition, e.condition);
    force = std::max(force, e.max_force_per_weight);
    for (int c = 0; c < kMotionConstraints; ++c) margin[c] = std::min(margin[c], *e.margin[c]);
  }
  for (int i = 0; i < kLegs; ++i) {
    double lo = kInfinity, hi = -kInfinity;
    for (const PoseEvaluation& e : a.poses) {
      lo = std::min(lo, e.leg_lengths[i]);
      hi = std::max(hi, e.leg_lengths[i]);
    }
    EXPECT_EQ(a.length_min[i].value, lo) << i;
    EXPECT_EQ(a.length_max[i].value, hi) << i;
    EXPECT_EQ(a.length_min[i].index, i);
    // The displacement stored reproduces the value.
    EXPECT_EQ(evaluator.evaluate(a.length_min[i].displacement).leg_lengths[i], lo) << i;
    EXPECT_EQ(evaluator.evaluate(a.length_max[i].displacement).leg_lengths[i], hi) << i;
    EXPECT_NEAR(a.length_change_min[i].value, lo - nominal[i], kLengthRoundoff);
    EXPECT_NEAR(a.length_change_max[i].value, hi - nominal[i], kLengthRoundoff);
    // The extremes of a DECam box are at corners: lengths are nearly linear in the displacement.
    for (const MotionExtreme* x : {&a.length_min[i], &a.length_max[i]})
      for (int k = 0; k < 5; ++k) EXPECT_EQ(std::abs(x->displacement[k]), box.axes[k]->max);
  }
  EXPECT_EQ(a.joint_angle.value, joint_angle);
  EXPECT_EQ(a.gap.value, gap);
  EXPECT_EQ(a.condition.value, condition);
  EXPECT_EQ(a.force_per_weight.value, force);
  for (int c = 0; c < kMotionConstraints; ++c) EXPECT_EQ(a.worst_margin[c].value, margin[c]) << c;
  EXPECT_TRUE(a.all_reachable);
  // The DECam limits hold over the DECam box.
  for (int c = 0; c < kMotionConstraints; ++c) EXPECT_GT(margin[c], 0) << c;
  EXPECT_GE(a.box_scale.scale, 1);
}

TEST(RangeOfMotion, AnalysisThrowsWithoutAnActiveAxis) {
  const Geometry<double> g = note_geometry(2);
  const ReferencePoint plane = ReferencePoint::kFocalPlane;
  const MotionEvaluator evaluator(g, plane, motion_limits(g, stroke_only(plane, 15 * kMm), {}));
  EXPECT_THROW(analyze_range_of_motion(evaluator, RangeOfMotionRequirement{}, plane), DesignError);
}

}  // namespace
}  // namespace hexapod::range_of_motion_test
