// The analysis layer's own behaviour: force extremes and where they occur, steps per tolerance,
// the series of Figures 3-7, the delta0 rotation, and the geometry checks.
#include "hexapod/analysis/analysis.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <string>

#include "hexapod/analysis/errors.hpp"
#include "hexapod/analysis/geometry_checks.hpp"
#include "hexapod/analysis/note_values.hpp"
#include "hexapod/analysis/series.hpp"
#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/units.hpp"

namespace hexapod::analysis_test {
namespace {

Geometry<double> configuration(int which) { return ring_geometry(note::configuration(which)); }

TEST(Analysis, WorstForceLocationReproducesTheValue) {
  const Analysis a = analyze(configuration(2));
  for (int i = 0; i < kLegs; ++i) {
    const LegForceExtremum& e = a.forces.by_leg[i];
    const Vec6<double> f =
        forces_per_weight<double>(a.forces.vectors, gravity_direction(e.theta, e.gamma));
    EXPECT_NEAR(std::abs(f[i]), e.max_abs_per_weight, 1e-12) << "leg " << i + 1;
    EXPECT_EQ(f[i] > 0, e.compression);
  }
  EXPECT_EQ(a.forces.worst_leg, 0);  // all six tie; the lowest-numbered is named
}

TEST(Analysis, NarrowerOrientationRangeLowersTheMaximum) {
  AnalysisOptions options;
  options.orientations.theta_max = 30 * units::kDeg;
  const Analysis narrow = analyze(configuration(2), options);
  const Analysis full = analyze(configuration(2));
  EXPECT_LT(narrow.forces.max_abs_per_weight, full.forces.max_abs_per_weight - 0.05);
  EXPECT_GE(narrow.forces.max_abs_per_weight, narrow.forces.zenith_per_weight.maxCoeff());
}

TEST(Analysis, StepsFollowTheTolerances) {
  AnalysisOptions options;
  options.tolerances = {};
  options.tolerances.plane = ReferencePoint::kMotionPlate;
  options.tolerances.half_width[kZ] = 10 * units::kUm;
  const Analysis a = analyze(configuration(2), options);
  ASSERT_TRUE(a.steps.allowed_step[kZ].has_value());
  EXPECT_FALSE(a.steps.allowed_step[kX].has_value());
  EXPECT_NEAR(a.steps.required_step, 20 * units::kUm / a.motion_plate.h_per_S_L[kZ], 1e-15);
  EXPECT_EQ(a.steps.limiting_axis, kZ);
}

TEST(Analysis, JacobianInverseIsTheInverse) {
  const Analysis a = analyze(configuration(2));
  for (const PlaneAnalysis* p : {&a.motion_plate, &a.focal_plane})
    EXPECT_LT((p->jacobian * p->inverse - Mat6<double>::Identity()).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Series, ForceSeriesCoversTheNotesAngles) {
  const Analysis a = analyze(configuration(1));
  const std::vector<ForceSeriesPoint> s =
      force_series(a.forces, note_series_thetas(), 1 * units::kDeg);
  ASSERT_EQ(s.size(), 5u * 361u);
  EXPECT_NEAR(s.front().gamma, 0, 1e-15);
  EXPECT_NEAR(s[360].gamma, 2 * units::kPi, 1e-12);
  double sweep_max = 0;
  for (const ForceSeriesPoint& p : s)
    sweep_max = std::max(sweep_max, p.per_weight.cwiseAbs().maxCoeff());
  // The plotted curves never exceed the exact maximum, and come within 1% of it (the note reads
  // "about 0.6" off them).
  EXPECT_LE(sweep_max, a.forces.max_abs_per_weight + 1e-12);
  EXPECT_GT(sweep_max, 0.99 * a.forces.max_abs_per_weight);
  // At the zenith every leg carries the same load, whatever gamma.
  for (int k = 0; k <= 360; ++k)
    EXPECT_NEAR(s[k].per_weight[0], a.forces.zenith_per_weight[0], 1e-12);
}

TEST(Series, Figure3AsTheNoteDescribesIt) {
  // Section 3, configuration 1 horizontal (theta = 90 deg): at gamma = 0 legs 1 and 6 push with a
  // small force, 2 and 5 push, 3 and 4 pull slightly harder; at gamma = 60 deg legs 2 and 3 are
  // almost horizontal and pulling.
  const Analysis a = analyze(configuration(1));
  const Vec6<double> f0 =
      forces_per_weight<double>(a.forces.vectors, gravity_direction(units::kPi / 2, 0.0));
  EXPECT_GT(f0[0], 0);
  EXPECT_LT(f0[0], 0.1);
  EXPECT_NEAR(f0[0], f0[5], 1e-12);
  EXPECT_GT(f0[1], 0.3);
  EXPECT_NEAR(f0[1], f0[4], 1e-12);
  EXPECT_LT(f0[2], -f0[1]);
  EXPECT_NEAR(f0[2], f0[3], 1e-12);
  const Vec6<double> f60 = forces_per_weight<double>(
      a.forces.vectors, gravity_direction(units::kPi / 2, 60 * units::kDeg));
  EXPECT_LT(f60[1], 0);
  EXPECT_GT(f60[1], -0.1);
  EXPECT_NEAR(f60[1], f60[2], 1e-12);
}

TEST(Series, RotatedDesignEqualsAChangeOfDelta0) {
  RingParameters<double> p = note::configuration(2);
  const Geometry<double> turned = rotated_about_base_z(ring_geometry(p), 17 * units::kDeg);
  p.delta0 = 17 * units::kDeg;
  const Geometry<double> direct = ring_geometry(p);
  for (int i = 0; i < kLegs; ++i) {
    EXPECT_LT((turned.a_base[i] - direct.a_base[i]).norm(), 1e-15);
    EXPECT_LT((turned.r0_base(i) - direct.r0_base(i)).norm(), 1e-15);
  }
}

TEST(Series, Figure7SigmaDoesNotDependOnDelta0) {
  // The note: "All six rms's sigma_i are completely independent of delta0, and the values of h_i
  // only change slightly." sigma_x = sigma_y holds for the three-fold design, so each is constant.
  const std::vector<ResolutionSeriesPoint> s =
      resolution_series(configuration(2), ReferencePoint::kFocalPlane, 5 * units::kDeg);
  ASSERT_EQ(s.size(), 72u);
  double h_min = 1e9, h_max = 0;
  for (const ResolutionSeriesPoint& p : s) {
    EXPECT_NEAR(p.sigma_per_sigma_L[0], s[0].sigma_per_sigma_L[0], 1e-9);
    EXPECT_NEAR(p.sigma_per_sigma_L[5], s[0].sigma_per_sigma_L[5], 1e-9);
    h_min = std::min(h_min, p.h_per_S_L[0]);
    h_max = std::max(h_max, p.h_per_S_L[0]);
  }
  EXPECT_GT(h_max - h_min, 0.01);  // h does change ...
  EXPECT_LT(h_max - h_min, 0.5);   // ... only slightly
}

TEST(GeometryChecks, NoteDesignsPass) {
  EXPECT_NO_THROW(check_geometry(configuration(1)));
  EXPECT_NO_THROW(check_geometry(configuration(2)));
  EXPECT_GT(jacobian_rcond(configuration(2)), 1e-2);
}

std::string message_of(const Geometry<double>& g) {
  try {
    check_geometry(g);
  } catch (const DesignError& e) {
    return e.what();
  }
  return "";
}

TEST(GeometryChecks, DuplicateLegIsNamed) {
  RingParameters<double> p = note::configuration(2);
  p.alpha[1] = p.alpha[0];
  p.beta[1] = p.beta[0];
  EXPECT_NE(message_of(ring_geometry(p)).find("legs 1 and 2 join the same two joints"),
            std::string::npos);
}

TEST(GeometryChecks, ZeroLengthLegIsNamed) {
  Geometry<double> g = configuration(2);
  g.a_base[3] = g.r0_base(3);
  EXPECT_NE(message_of(g).find("leg 4 has zero length"), std::string::npos);
}

TEST(GeometryChecks, SingularJacobianNamesTheFreeMotion) {
  // r = R, alpha = beta: six vertical legs cannot resist a horizontal motion or a twist.
  RingParameters<double> p = note::configuration(2);
  p.fixed_radius = p.motion_radius;
  p.beta = p.alpha;
  const std::string m = message_of(ring_geometry(p));
  EXPECT_NE(m.find("singular"), std::string::npos) << m;
  EXPECT_NE(m.find("do not resist the motion"), std::string::npos) << m;
}

TEST(GeometryChecks, NonFiniteJointIsRejected) {
  Geometry<double> g = configuration(2);
  g.b_platform[5].x() = NAN;
  EXPECT_NE(message_of(g).find("leg 6"), std::string::npos);
}

TEST(GeometryChecks, AGeometryTooLargeForDoublesIsRejectedWithoutANaNInTheMessage) {
  // Found by the bad-input corpus (tests/bad_inputs/design/huge.yaml): a ring radius of 1e305 m
  // is finite, but the Jacobian's lengths overflow, and the message printed "-nan".
  RingParameters<double> p = note::configuration(2);
  p.motion_radius = 1e305;
  const std::string m = message_of(ring_geometry(p));
  EXPECT_NE(m.find("too large to compute with"), std::string::npos) << m;
  EXPECT_EQ(m.find("nan"), std::string::npos) << m;
}

TEST(GeometryChecks, OneSharedJointIsAllowed) {
  // Legs 1 and 2 meet at one platform joint (a 6-3 pairing) but not at the base: not degenerate.
  RingParameters<double> p = note::configuration(2);
  p.alpha[1] = p.alpha[0];
  EXPECT_NO_THROW(check_geometry(ring_geometry(p)));
}

TEST(GeometryChecks, AnalyzeRefusesASingularDesign) {
  RingParameters<double> p = note::configuration(2);
  p.fixed_radius = p.motion_radius;
  p.beta = p.alpha;
  EXPECT_THROW(analyze(ring_geometry(p)), DesignError);
}

}  // namespace
}  // namespace hexapod::analysis_test
