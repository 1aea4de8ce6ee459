// Verifies core/joint_angles.hpp: the two axis conventions (every nominal-leg angle is zero at the
// nominal pose; the plate-normal angles are acos of the z components), that a pure translation
// swings the base and platform joints of a leg by the same angle, a hand-made leg with a known
// answer, the accuracy of angle_between near 0 and pi, and the ceres::Jet instantiation against
// central differences.
#include "hexapod/core/joint_angles.hpp"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "hexapod/core/geometry.hpp"
#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/rotation.hpp"
#include "hexapod/core/units.hpp"
#include "support/note_designs.hpp"
#include "support/random_poses.hpp"
#include "support/test_report.hpp"

namespace hexapod::joint_angles_test {
namespace {

using support::note_geometry;
using units::kDeg;
using units::kMm;
using Jet6 = ceres::Jet<double, 6>;

// At the nominal pose the leg and its nominal axis differ only by the rounding of normalized():
// |u x v| ~ a few ulps of |u|, so the angle is a few 1e-16 rad.
constexpr double kZeroAngleRoundoff = 1e-15;
// acos(z) amplifies the ~1e-16 rounding of the z component by 1 / sin(angle), large where an angle
// is near 0 or pi (the turned-frame design's platform z axis is far from the ring's); the atan2
// form has a few ulps of its own. Measured worst 3.3e-15 rad (configurations 1 and 2 alone: below
// 1e-15): 1e-14 rad.
constexpr double kAcosTolerance = 1e-14;
// Base and platform angles under a translation differ only by rotating both vectors by R0^T
// (O(1) entries, a few ulps each): 1e-15 rad.
constexpr double kTranslationSymmetryRoundoff = 1e-15;
// The hand-made leg's coordinates are O(1 m): the leg vector carries ~1e-16 m of rounding, which
// moves the angle by ~1e-16 / L = 2e-16 rad: 1e-15 rad.
constexpr double kKnownAngleTolerance = 1e-15;
// angle_between on exactly representable vectors whose cross and dot products are exact (see the
// test): only atan2's own rounding, <= 1 ulp of the answer. 2 ulps of 1e-9 rad and of pi.
constexpr double kNearZeroTolerance = 4e-25;
constexpr double kNearPiTolerance = 1e-15;
// Central differences with h = 1e-6 m or rad: truncation h^2 theta''' / 6, where near a cone's
// apex theta ~ sqrt(theta_0^2 + (x / L)^2) has theta''' up to ~ 1 / (L^3 theta_0^2) ~ 3e4 for
// theta_0 ~ 1e-2 rad and L ~ 0.7 m (lever arms ~ 1 m for the rotations): up to ~5e-9; rounding
// ~ (6e-16 rad of angle error) / (2 h) ~ 3e-10. Measured 1.9e-9: 1e-8 (rad/m or rad/rad).
constexpr double kFiniteDifferenceStep = 1e-6;
constexpr double kFiniteDifferenceTolerance = 1e-8;
// Jet value parts repeat the double arithmetic exactly up to a few ulps of angles ~1e-2 rad.
constexpr double kJetValueRoundoff = 1e-15;

// The same design with its platform frame turned by q (b' = q^T b, R0' = R0 q): every joint sits
// where it did, but the nominal rotation is no longer the identity.
Geometry<double> with_turned_platform_frame(const Geometry<double>& g, const Mat3<double>& q) {
  Geometry<double> out = g;
  for (int i = 0; i < kLegs; ++i) out.b_platform[i] = q.transpose() * g.b_platform[i];
  for (int p = 0; p < kReferencePoints; ++p)
    out.reference_platform[p] = q.transpose() * g.reference_platform[p];
  out.base_T_platform_nominal.rotation = g.base_T_platform_nominal.rotation * q;
  return out;
}

std::vector<Geometry<double>> test_geometries() {
  return {note_geometry(1), note_geometry(2),
          with_turned_platform_frame(note_geometry(2), tip_tilt_twist(0.3, -0.7, 1.1))};
}

// One leg vertical, of length kLegLength, from a = (0.3, -0.2, 0.1) m to the platform joint at the
// platform origin; the other five are the note's configuration 2 (their angles are not checked).
constexpr double kLegLength = 0.5;
Geometry<double> vertical_leg_geometry() {
  Geometry<double> g = note_geometry(2);
  g.a_base[0] = Vec3<double>(0.3, -0.2, 0.1);
  g.b_platform[0] = Vec3<double>::Zero();
  g.base_T_platform_nominal.rotation = Mat3<double>::Identity();
  g.base_T_platform_nominal.translation = g.a_base[0] + Vec3<double>(0, 0, kLegLength);
  return g;
}

TEST(JointAngles, NominalLegAnglesAreZeroAtTheNominalPose) {
  double worst = 0;
  for (const Geometry<double>& g : test_geometries()) {
    const JointAxisSet<double> axes = joint_axes(g, JointAxes::kNominalLeg);
    const JointAngles<double> a = joint_angles(g, axes, g.base_T_platform_nominal);
    for (int i = 0; i < kLegs; ++i) {
      EXPECT_NEAR(axes.base[i].norm(), 1, kZeroAngleRoundoff);
      EXPECT_NEAR(axes.platform[i].norm(), 1, kZeroAngleRoundoff);
      EXPECT_LT(a.base[i], kZeroAngleRoundoff) << "leg " << i;
      EXPECT_LT(a.platform[i], kZeroAngleRoundoff) << "leg " << i;
      worst = std::max({worst, a.base[i], a.platform[i]});
    }
  }
  support::report_measurement("worst_nominal_angle", worst, "rad");
}

TEST(JointAngles, PlateNormalAnglesAreAcosOfTheZComponents) {
  std::mt19937 rng(21);
  double worst = 0;
  for (const Geometry<double>& g : test_geometries()) {
    const JointAxisSet<double> axes = joint_axes(g, JointAxes::kPlateNormal);
    std::vector<Pose<double>> poses = {g.base_T_platform_nominal};
    for (int k = 0; k < 10; ++k)
      poses.push_back(support::random_pose_about(g, g.reference(ReferencePoint::kFocalPlane),
                                                 20 * kMm, 2 * kDeg, rng));
    for (const Pose<double>& pose : poses) {
      const JointAngles<double> a = joint_angles(g, axes, pose);
      for (int i = 0; i < kLegs; ++i) {
        const Vec3<double> f = (pose * g.b_platform[i] - g.a_base[i]).normalized();
        const Vec3<double> f_platform = pose.rotation.transpose() * f;
        const double base = std::acos(f.z()), platform = std::acos(f_platform.z());
        EXPECT_NEAR(a.base[i], base, kAcosTolerance) << "leg " << i;
        EXPECT_NEAR(a.platform[i], platform, kAcosTolerance) << "leg " << i;
        worst = std::max({worst, std::abs(a.base[i] - base), std::abs(a.platform[i] - platform)});
      }
    }
  }
  support::report_measurement("worst_plate_normal_error", worst, "rad");
}

TEST(JointAngles, PureTranslationSwingsBothJointsOfALegEqually) {
  // With R = R0 the platform angle is angle(R0^T f, R0^T f0) = angle(f, f0), the base angle: both
  // joints see the same change of leg direction. With plate normals the same holds when R0 = I
  // (the ring designs): both are angle(f, z).
  std::mt19937 rng(22);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  double worst = 0, largest = 0;
  const std::vector<Geometry<double>> geometries = test_geometries();
  for (std::size_t n = 0; n < geometries.size(); ++n) {
    const Geometry<double>& g = geometries[n];
    const bool identity_nominal = g.base_T_platform_nominal.rotation.isIdentity(0);
    std::vector<JointAxes> conventions = {JointAxes::kNominalLeg};
    if (identity_nominal) conventions.push_back(JointAxes::kPlateNormal);
    for (const JointAxes convention : conventions) {
      const JointAxisSet<double> axes = joint_axes(g, convention);
      for (int k = 0; k < 10; ++k) {
        const Vec3<double> dt = 20 * kMm * Vec3<double>(unit(rng), unit(rng), unit(rng));
        const Pose<double> pose = pose_about(g, g.reference(ReferencePoint::kFocalPlane), dt,
                                             Mat3<double>(Mat3<double>::Identity()));
        const JointAngles<double> a = joint_angles(g, axes, pose);
        for (int i = 0; i < kLegs; ++i) {
          EXPECT_NEAR(a.platform[i], a.base[i], kTranslationSymmetryRoundoff)
              << "geometry " << n << ", leg " << i;
          worst = std::max(worst, std::abs(a.platform[i] - a.base[i]));
          largest = std::max(largest, a.base[i]);
        }
      }
    }
  }
  // Not a triviality: 20 mm on ~0.7 m legs swings the joints by up to ~2 deg.
  EXPECT_GT(largest, 0.5 * kDeg);
  support::report_measurement("worst_translation_asymmetry", worst, "rad");
}

TEST(JointAngles, SidewaysMoveOfAVerticalLegGivesAtanOfDOverL) {
  const Geometry<double> g = vertical_leg_geometry();
  const Vec3<double> joint = g.b_platform[0];
  double worst = 0;
  for (const JointAxes convention : {JointAxes::kNominalLeg, JointAxes::kPlateNormal}) {
    const JointAxisSet<double> axes = joint_axes(g, convention);
    for (const double d : {1e-6, 1 * kMm, 10 * kMm, 0.3}) {
      for (const double direction : {0.0, 0.7, 2.0, 4.4}) {
        const Vec3<double> dt(d * std::cos(direction), d * std::sin(direction), 0);
        const Pose<double> pose = pose_about(g, joint, dt, Mat3<double>(Mat3<double>::Identity()));
        const JointAngles<double> a = joint_angles(g, axes, pose);
        const double expected = std::atan(d / kLegLength);
        EXPECT_NEAR(a.base[0], expected, kKnownAngleTolerance) << d;
        EXPECT_NEAR(a.platform[0], expected, kKnownAngleTolerance) << d;
        worst =
            std::max({worst, std::abs(a.base[0] - expected), std::abs(a.platform[0] - expected)});
      }
    }
  }
  support::report_measurement("worst_atan_d_over_L_error", worst, "rad");
}

TEST(JointAngles, TurningThePlatformAboutItsJointSwingsOnlyThePlatformJoint) {
  // The leg stays vertical, so the base joint does not move; the platform's z axis tips by phi
  // away from the leg. A twist about the leg's own axis swings neither joint.
  const Geometry<double> g = vertical_leg_geometry();
  const Vec3<double> joint = g.b_platform[0];
  const Vec3<double> zero = Vec3<double>::Zero();
  for (const JointAxes convention : {JointAxes::kNominalLeg, JointAxes::kPlateNormal}) {
    const JointAxisSet<double> axes = joint_axes(g, convention);
    for (const double phi : {1e-6, 0.01, 0.5}) {
      for (const Mat3<double>& rot : {rot_x(phi), rot_y(-phi)}) {
        const JointAngles<double> a = joint_angles(g, axes, pose_about(g, joint, zero, rot));
        EXPECT_LT(a.base[0], kKnownAngleTolerance) << phi;
        EXPECT_NEAR(a.platform[0], phi, kKnownAngleTolerance) << phi;
      }
      const JointAngles<double> twisted =
          joint_angles(g, axes, pose_about(g, joint, zero, rot_z(phi)));
      EXPECT_LT(twisted.base[0], kKnownAngleTolerance) << phi;
      EXPECT_LT(twisted.platform[0], kKnownAngleTolerance) << phi;
    }
  }
}

TEST(JointAngles, AngleBetweenIsAccurateNearZeroAndNearPi) {
  // u = (1, 2, 2), w = (2, -2, 1) (|u| = |w| = 3, u . w = 0) and h = 2^-30 ~ 9.3e-10: v = u + h w
  // and v = -u + h w are exact doubles, and so are their cross products with u (h (u x w)) and dot
  // products (9 and -9). The angles are atan(h) and pi - atan(h).
  const double h = std::ldexp(1.0, -30);
  const Vec3<double> u(1, 2, 2), w(2, -2, 1);
  const Vec3<double> near(1 + 2 * h, 2 - 2 * h, 2 + h), opposite(-1 + 2 * h, -2 - 2 * h, -2 + h);
  ASSERT_EQ(near, (u + h * w).eval());
  ASSERT_EQ(opposite, (-u + h * w).eval());
  const double small = angle_between<double>(u, near);
  const double large = angle_between<double>(u, opposite);
  EXPECT_NEAR(small, std::atan(h), kNearZeroTolerance);
  EXPECT_NEAR(angle_between<double>(near, u), std::atan(h), kNearZeroTolerance);
  EXPECT_NEAR(large, units::kPi - std::atan(h), kNearPiTolerance);
  // The acos form loses it completely: cos(h) rounds to 1.
  EXPECT_EQ(std::acos(u.dot(near) / (u.norm() * near.norm())), 0.0);
  // Orthogonal and parallel vectors of different lengths.
  EXPECT_NEAR(angle_between<double>(u, (5 * w).eval()), units::kPi / 2, kNearPiTolerance);
  EXPECT_EQ(angle_between<double>(u, (7 * u).eval()), 0.0);
  support::report_measurement("angle_between_error_near_0", std::abs(small - std::atan(h)), "rad");
  support::report_measurement("angle_between_error_near_pi",
                              std::abs(large - (units::kPi - std::atan(h))), "rad");
}

// The joint angles after the displacement d (dx, dy, dz, tip, tilt, twist) about the focal plane.
JointAngles<double> angles_at(const Geometry<double>& g, const JointAxisSet<double>& axes,
                              const Vec6<double>& d) {
  const Pose<double> pose = pose_about(g, g.reference(ReferencePoint::kFocalPlane),
                                       Vec3<double>(d.head<3>()), tip_tilt_twist(d[3], d[4], d[5]));
  return joint_angles(g, axes, pose);
}

TEST(JointAngles, JetDerivativesMatchCentralDifferences) {
  // Away from zero angle (where the angle, a cone apex, is not differentiable): 10 mm and 0.01 rad.
  const Vec6<double> d0(10 * kMm, -6 * kMm, 4 * kMm, 0.01, -0.008, 0.012);
  double worst_derivative = 0, worst_value = 0;
  for (const Geometry<double>& g : test_geometries()) {
    const Geometry<Jet6> gj = g.cast<Jet6>();
    for (const JointAxes convention : {JointAxes::kNominalLeg, JointAxes::kPlateNormal}) {
      const JointAxisSet<double> axes = joint_axes(g, convention);
      const JointAxisSet<Jet6> axes_jet = joint_axes(gj, convention);
      Vec6<Jet6> dj;
      for (int k = 0; k < 6; ++k) dj[k] = Jet6(d0[k], k);
      const Pose<Jet6> pose =
          pose_about(gj, gj.reference(ReferencePoint::kFocalPlane), Vec3<Jet6>(dj.head<3>()),
                     tip_tilt_twist(dj[3], dj[4], dj[5]));
      const JointAngles<Jet6> aj = joint_angles(gj, axes_jet, pose);
      const JointAngles<double> a = angles_at(g, axes, d0);
      for (int k = 0; k < 6; ++k) {
        Vec6<double> plus = d0, minus = d0;
        plus[k] += kFiniteDifferenceStep;
        minus[k] -= kFiniteDifferenceStep;
        const JointAngles<double> ap = angles_at(g, axes, plus), am = angles_at(g, axes, minus);
        for (int i = 0; i < kLegs; ++i) {
          const double base = (ap.base[i] - am.base[i]) / (2 * kFiniteDifferenceStep);
          const double platform = (ap.platform[i] - am.platform[i]) / (2 * kFiniteDifferenceStep);
          EXPECT_NEAR(aj.base[i].v[k], base, kFiniteDifferenceTolerance) << k << ", leg " << i;
          EXPECT_NEAR(aj.platform[i].v[k], platform, kFiniteDifferenceTolerance)
              << k << ", leg " << i;
          worst_derivative = std::max({worst_derivative, std::abs(aj.base[i].v[k] - base),
                                       std::abs(aj.platform[i].v[k] - platform)});
        }
      }
      for (int i = 0; i < kLegs; ++i) {
        EXPECT_NEAR(aj.base[i].a, a.base[i], kJetValueRoundoff);
        EXPECT_NEAR(aj.platform[i].a, a.platform[i], kJetValueRoundoff);
        worst_value = std::max({worst_value, std::abs(aj.base[i].a - a.base[i]),
                                std::abs(aj.platform[i].a - a.platform[i])});
        // The derivatives are not all zero: the test has something to compare.
        EXPECT_GT(aj.base[i].v.cwiseAbs().maxCoeff(), 0.1);
      }
    }
  }
  support::report_measurement("worst_jet_vs_central_difference", worst_derivative,
                              "rad/(m or rad)");
  support::report_measurement("worst_jet_value_error", worst_value, "rad");
}

}  // namespace
}  // namespace hexapod::joint_angles_test
