// Verifies core/kinematics.hpp: the note's nominal leg lengths, pose_about / displacement_about
// (Eq. 3), the analytic Jacobian against central differences of leg_lengths and against automatic
// differentiation with ceres::Jet, and that the core templates instantiate with Jet and give the
// double results in their value parts.
#include "hexapod/core/kinematics.hpp"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "hexapod/core/compliance.hpp"
#include "hexapod/core/geometry.hpp"
#include "hexapod/core/resolution.hpp"
#include "hexapod/core/ring_geometry.hpp"
#include "hexapod/core/rotation.hpp"
#include "hexapod/core/statics.hpp"
#include "hexapod/core/units.hpp"
#include "support/note_designs.hpp"
#include "support/pose_checks.hpp"
#include "support/random_poses.hpp"
#include "support/test_report.hpp"

namespace hexapod::kinematics_test {
namespace {

using support::kAllReferencePoints;
using support::note_geometry;

using units::kDeg;
using units::kMm;
using Jet6 = ceres::Jet<double, 6>;

// The expected leg lengths are quoted to 0.1 um (four decimals in mm): agree to that last digit.
constexpr double kNoteLengthTolerance = 1e-4 * kMm;
// Positions are O(1 m) and pass through a few products: a few ulps of 1 m.
constexpr double kPositionRoundoff = 1e-14;
// Rotation matrices are O(1): a few ulps.
constexpr double kRotationRoundoff = 1e-14;
// Central differences with h = 1e-6: truncation h^2 L''' / 6 ~ 1e-12 * (lever^3 / L^2 ~ 6) / 6
// ~ 1e-12, rounding ~ (a few ulps of L ~ 1 m) / (2 h) ~ 1e-16 * few / 2e-6 ~ 3e-10, which
// dominates (measured worst 1.2e-10): 1e-9 (dimensionless for translation, m/rad for rotation).
constexpr double kFiniteDifferenceStep = 1e-6;
constexpr double kFiniteDifferenceTolerance = 1e-9;
// Forward-mode derivatives are exact up to the rounding of the same expressions as the analytic
// Jacobian: entries are O(1), so 1e-12 leaves three orders of margin over a few ulps.
constexpr double kJetTolerance = 1e-12;

template <int R, int C>
Eigen::Matrix<double, R, C> values(const Eigen::Matrix<Jet6, R, C>& m) {
  Eigen::Matrix<double, R, C> out;
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < C; ++j) out(i, j) = m(i, j).a;
  return out;
}

TEST(KinematicsTest, Configuration2NominalLegsAreAll682_2185Millimetres) {
  // The note's Eq. 20 rounds this to 0.68 m.
  const Geometry<double> g = note_geometry(2);
  const Vec6<double> lengths = leg_lengths(g, g.base_T_platform_nominal);
  for (int i = 0; i < kLegs; ++i) EXPECT_NEAR(lengths[i], 682.2185 * kMm, kNoteLengthTolerance);
}

TEST(KinematicsTest, Configuration1NominalLegsAreAll966_5675Millimetres) {
  const Geometry<double> g = note_geometry(1);
  const Vec6<double> lengths = leg_lengths(g, g.base_T_platform_nominal);
  for (int i = 0; i < kLegs; ++i) EXPECT_NEAR(lengths[i], 966.5675 * kMm, kNoteLengthTolerance);
}

TEST(KinematicsTest, DisplacementAboutInvertsPoseAbout) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (const int which : {1, 2}) {
    const Geometry<double> g = note_geometry(which);
    for (const ReferencePoint p : kAllReferencePoints) {
      for (int k = 0; k < 20; ++k) {
        const Vec3<double> dt = 5 * kMm * Vec3<double>(unit(rng), unit(rng), unit(rng));
        const Mat3<double> rot = rotation_from_vector<double>(
            (10 * kDeg * Vec3<double>(unit(rng), unit(rng), unit(rng))).eval());
        Vec3<double> dt_back;
        Mat3<double> rot_back;
        displacement_about(g, g.reference(p), pose_about(g, g.reference(p), dt, rot), &dt_back,
                           &rot_back);
        EXPECT_LT((dt_back - dt).norm(), kPositionRoundoff);
        EXPECT_LT((rot_back - rot).cwiseAbs().maxCoeff(), kRotationRoundoff);
      }
    }
  }
}

TEST(KinematicsTest, PoseAboutInvertsDisplacementAbout) {
  std::mt19937 rng(4);
  const Geometry<double> g = note_geometry(2);
  for (const ReferencePoint p : kAllReferencePoints) {
    for (int k = 0; k < 20; ++k) {
      const Pose<double> pose = support::random_pose_about(
          g, g.reference(ReferencePoint::kMotionPlate), 50 * kMm, 5 * kDeg, rng);
      Vec3<double> dt;
      Mat3<double> rot;
      displacement_about(g, g.reference(p), pose, &dt, &rot);
      const Pose<double> back = pose_about(g, g.reference(p), dt, rot);
      EXPECT_LT((back.translation - pose.translation).norm(), kPositionRoundoff);
      EXPECT_LT((back.rotation - pose.rotation).cwiseAbs().maxCoeff(), kRotationRoundoff);
    }
  }
}

TEST(KinematicsTest, PureTranslationAboutAnyPointMovesEveryJointByTheTranslation) {
  const Geometry<double> g = note_geometry(2);
  const Vec3<double> dt(3 * kMm, -4 * kMm, 12 * kMm);
  const Vec3<double> arbitrary(0.25, -0.4, 1.3);
  for (const Vec3<double>& p :
       {g.reference(ReferencePoint::kMotionPlate), g.reference(ReferencePoint::kCentreOfMass),
        g.reference(ReferencePoint::kFocalPlane), arbitrary}) {
    const Pose<double> pose = pose_about(g, p, dt, Mat3<double>(Mat3<double>::Identity()));
    for (int i = 0; i < kLegs; ++i)
      EXPECT_LT((pose * g.b_platform[i] - (g.r0_base(i) + dt)).norm(), kPositionRoundoff);
  }
}

TEST(KinematicsTest, RotationAboutTheFocalPlaneLeavesTheFocalPlanePointFixed) {
  const Geometry<double> g = note_geometry(2);
  const Vec3<double> fp = g.reference(ReferencePoint::kFocalPlane);
  const Pose<double> pose =
      pose_about(g, fp, Vec3<double>::Zero().eval(), tip_tilt_twist(0.02, -0.03, 0.05));
  EXPECT_LT((pose * fp - g.base_T_platform_nominal * fp).norm(), kPositionRoundoff);
  // The joints do move (by tens of mm), so the fixed point is not a triviality.
  EXPECT_GT((pose * g.b_platform[0] - g.r0_base(0)).norm(), 10 * kMm);
}

TEST(KinematicsTest, AnalyticJacobianMatchesCentralDifferences) {
  std::mt19937 rng(8);
  double worst = 0;
  for (const int which : {1, 2}) {
    const Geometry<double> g = note_geometry(which);
    std::vector<Pose<double>> poses = {g.base_T_platform_nominal};
    for (int k = 0; k < 4; ++k)
      poses.push_back(support::random_pose_about(g, g.reference(ReferencePoint::kMotionPlate),
                                                 5 * kMm, 0.5 * kDeg, rng));
    for (const Pose<double>& pose : poses) {
      for (const ReferencePoint p : kAllReferencePoints) {
        const Mat6<double> analytic = length_jacobian(g, pose, g.reference(p));
        const Mat6<double> numeric =
            support::central_difference_jacobian(g, pose, g.reference(p), kFiniteDifferenceStep);
        const double error = (analytic - numeric).cwiseAbs().maxCoeff();
        worst = std::max(worst, error);
        EXPECT_LT(error, kFiniteDifferenceTolerance)
            << "configuration " << which << ", " << reference_point_name(p);
      }
    }
  }
  support::report_measurement("worst_finite_difference_error", worst, "(m/m or m/rad)");
}

TEST(KinematicsTest, JacobianIsNotTheSameAtEveryReferencePoint) {
  // Guards the previous test: the rotation columns depend on the reference point. The focal plane
  // is 0.678 m above the motion plate, so moment arms (and entries) change by a good part of that.
  constexpr double kClearlyDifferent = 0.1;  // m/rad
  const Geometry<double> g = note_geometry(2);
  const Mat6<double> mp = nominal_jacobian(g, ReferencePoint::kMotionPlate);
  const Mat6<double> fp = nominal_jacobian(g, ReferencePoint::kFocalPlane);
  EXPECT_LT((mp.leftCols<3>() - fp.leftCols<3>()).cwiseAbs().maxCoeff(), kPositionRoundoff);
  EXPECT_GT((mp.rightCols<3>() - fp.rightCols<3>()).cwiseAbs().maxCoeff(), kClearlyDifferent);
}

TEST(KinematicsTest, JetDerivativesOfLegLengthsEqualTheAnalyticJacobian) {
  std::mt19937 rng(9);
  for (const int which : {1, 2}) {
    const Geometry<double> g = note_geometry(which);
    std::vector<Pose<double>> poses = {g.base_T_platform_nominal};
    for (int k = 0; k < 3; ++k)
      poses.push_back(support::random_pose_about(g, g.reference(ReferencePoint::kMotionPlate),
                                                 5 * kMm, 0.5 * kDeg, rng));
    for (const Pose<double>& pose : poses) {
      const Geometry<Jet6> gj = (support::with_nominal(g, pose)).cast<Jet6>();
      for (const ReferencePoint p : kAllReferencePoints) {
        // Displacement variables about the reference point, seeded with the six infinitesimals.
        const Vec3<Jet6> dt(Jet6(0.0, 0), Jet6(0.0, 1), Jet6(0.0, 2));
        const Vec3<Jet6> rotation_vector(Jet6(0.0, 3), Jet6(0.0, 4), Jet6(0.0, 5));
        const Pose<Jet6> moved =
            pose_about(gj, gj.reference(p), dt, rotation_from_vector(rotation_vector));
        const Vec6<Jet6> lengths = leg_lengths(gj, moved);
        const Mat6<double> analytic = length_jacobian(g, pose, g.reference(p));
        const Vec6<double> expected_lengths = leg_lengths(g, pose);
        for (int i = 0; i < kLegs; ++i) {
          EXPECT_NEAR(lengths[i].a, expected_lengths[i], kPositionRoundoff);
          EXPECT_LT((lengths[i].v.transpose() - analytic.row(i)).cwiseAbs().maxCoeff(),
                    kJetTolerance)
              << "configuration " << which << ", " << reference_point_name(p) << ", leg " << i;
        }
      }
    }
  }
}

TEST(KinematicsTest, JetDerivativesOfOneLegLengthWithRespectToItsJointsAreTheLegDirection) {
  // leg_length with the joints as the unknowns (calibration): d L / d a = -f, d L / d b = R^T f;
  // with the pose as Jets (no derivatives) and as plain doubles (how calibration calls it) alike.
  std::mt19937 rng(11);
  const Geometry<double> g = note_geometry(2);
  const Pose<double> pose = support::random_pose_about(g, g.reference(ReferencePoint::kMotionPlate),
                                                       5 * kMm, 0.5 * kDeg, rng);
  const Vec6<double> expected_lengths = leg_lengths(g, pose);
  for (int i = 0; i < kLegs; ++i) {
    Vec3<Jet6> a = g.a_base[i].cast<Jet6>(), b = g.b_platform[i].cast<Jet6>();
    for (int c = 0; c < 3; ++c) {
      a[c].v[c] = 1;
      b[c].v[3 + c] = 1;
    }
    const Jet6 length = leg_length(pose.cast<Jet6>(), a, b);
    const Jet6 mixed = leg_length(pose, a, b);
    EXPECT_NEAR(mixed.a, length.a, kPositionRoundoff);
    EXPECT_LT((mixed.v - length.v).cwiseAbs().maxCoeff(), kJetTolerance) << "leg " << i;
    const Vec3<double> f = (pose * g.b_platform[i] - g.a_base[i]).normalized();
    EXPECT_NEAR(length.a, expected_lengths[i], kPositionRoundoff);
    EXPECT_LT((length.v.head<3>() + f).cwiseAbs().maxCoeff(), kJetTolerance) << "leg " << i;
    EXPECT_LT((length.v.tail<3>() - pose.rotation.transpose() * f).cwiseAbs().maxCoeff(),
              kJetTolerance)
        << "leg " << i;
  }
}

TEST(KinematicsTest, LengthJacobianInstantiatesWithJet) {
  std::mt19937 rng(10);
  const Geometry<double> g = note_geometry(2);
  const Pose<double> pose = support::random_pose_about(g, g.reference(ReferencePoint::kMotionPlate),
                                                       5 * kMm, 0.5 * kDeg, rng);
  const Geometry<Jet6> gj = g.cast<Jet6>();
  for (const ReferencePoint p : kAllReferencePoints) {
    const Mat6<Jet6> jet = length_jacobian(gj, pose.cast<Jet6>(), gj.reference(p));
    EXPECT_LT((values(jet) - length_jacobian(g, pose, g.reference(p))).cwiseAbs().maxCoeff(),
              kJetTolerance);
  }
}

TEST(KinematicsTest, RingGeometryInstantiatesWithJet) {
  for (const int which : {1, 2}) {
    const RingParameters<double> params = support::note_configuration(which);
    const Geometry<double> g = ring_geometry(params);
    const Geometry<Jet6> gj = ring_geometry(params.cast<Jet6>());
    for (int i = 0; i < kLegs; ++i) {
      EXPECT_LT((values(gj.a_base[i]) - g.a_base[i]).norm(), kPositionRoundoff);
      EXPECT_LT((values(gj.b_platform[i]) - g.b_platform[i]).norm(), kPositionRoundoff);
    }
    for (int p = 0; p < kReferencePoints; ++p)
      EXPECT_LT((values(gj.reference_platform[p]) - g.reference_platform[p]).norm(),
                kPositionRoundoff);
    EXPECT_LT(
        (values(gj.base_T_platform_nominal.translation) - g.base_T_platform_nominal.translation)
            .norm(),
        kPositionRoundoff);
  }
}

TEST(KinematicsTest, JetDerivativeOfLengthsWithRespectToRingParametersMatchesCentralDifferences) {
  // d L / d(r, R, A, A') through ring_geometry<Jet>: what a design optimizer would use.
  const RingParameters<double> params = support::note_configuration(2);
  RingParameters<Jet6> pj = params.cast<Jet6>();
  pj.motion_radius.v[0] = 1;
  pj.fixed_radius.v[1] = 1;
  pj.plate_separation.v[2] = 1;
  pj.joint_separation.v[3] = 1;
  const Geometry<Jet6> gj = ring_geometry(pj);
  const Vec6<Jet6> lengths = leg_lengths(gj, gj.base_T_platform_nominal);
  const double h = kFiniteDifferenceStep;
  for (int k = 0; k < 4; ++k) {
    RingParameters<double> plus = params, minus = params;
    double* const fields_plus[] = {&plus.motion_radius, &plus.fixed_radius, &plus.plate_separation,
                                   &plus.joint_separation};
    double* const fields_minus[] = {&minus.motion_radius, &minus.fixed_radius,
                                    &minus.plate_separation, &minus.joint_separation};
    *fields_plus[k] += h;
    *fields_minus[k] -= h;
    const Geometry<double> gp = ring_geometry(plus), gm = ring_geometry(minus);
    const Vec6<double> numeric = (leg_lengths(gp, gp.base_T_platform_nominal) -
                                  leg_lengths(gm, gm.base_T_platform_nominal)) /
                                 (2 * h);
    for (int i = 0; i < kLegs; ++i)
      EXPECT_NEAR(lengths[i].v[k], numeric[i], kFiniteDifferenceTolerance) << k << ", " << i;
  }
}

TEST(KinematicsTest, OrientationExtremaInstantiateWithJetAndHaveTheEnvelopeGradient) {
  // Value parts equal the double results; the gradient of the maximum of u . g with respect to u
  // is g at the maximizing orientation (u . g is linear in u and the maximizer is unique).
  const Geometry<double> g = note_geometry(2);
  const Mat6<double> inverse = nominal_jacobian(g, ReferencePoint::kCentreOfMass).inverse();
  const Eigen::Matrix<double, 3, 6> u = force_per_weight_vectors(inverse);
  OrientationRange restricted;
  restricted.theta_min = 20 * kDeg;
  restricted.theta_max = 50 * kDeg;
  restricted.gamma_min = 300 * kDeg;
  restricted.gamma_max = 420 * kDeg;
  for (const OrientationRange& range : {OrientationRange{}, restricted}) {
    for (int i = 0; i < kLegs; ++i) {
      const Vec3<double> ui = u.col(i);
      const Vec3<Jet6> uj(Jet6(ui.x(), 0), Jet6(ui.y(), 1), Jet6(ui.z(), 2));
      const OrientationExtremum<double> hi = max_over_orientations(ui, range);
      const OrientationExtremum<Jet6> hij = max_over_orientations(uj, range);
      EXPECT_NEAR(hij.value.a, hi.value, kJetTolerance);
      EXPECT_NEAR(hij.theta.a, hi.theta, kJetTolerance);
      EXPECT_NEAR(hij.gamma.a, hi.gamma, kJetTolerance);
      const Vec3<double> gravity = gravity_direction(hi.theta, hi.gamma);
      EXPECT_LT((hij.value.v.head<3>() - gravity).norm(), kJetTolerance) << i;
      EXPECT_NEAR(min_over_orientations(uj, range).value.a, min_over_orientations(ui, range).value,
                  kJetTolerance);
      EXPECT_NEAR(max_abs_over_orientations(uj, range).value.a,
                  max_abs_over_orientations(ui, range).value, kJetTolerance);
    }
  }
}

TEST(KinematicsTest, OtherCoreTemplatesInstantiateWithJet) {
  const double phi = 0.2, theta = 0.7, gamma = -1.1;
  EXPECT_LT((values(euler_zyz(Jet6(phi), Jet6(theta), Jet6(gamma))) - euler_zyz(phi, theta, gamma))
                .cwiseAbs()
                .maxCoeff(),
            kJetTolerance);
  EXPECT_LT((values(tip_tilt_twist(Jet6(phi), Jet6(theta), Jet6(gamma))) -
             tip_tilt_twist(phi, theta, gamma))
                .cwiseAbs()
                .maxCoeff(),
            kJetTolerance);
  EXPECT_LT((values(tip_tilt_twist_angles(tip_tilt_twist(Jet6(phi), Jet6(theta), Jet6(gamma)))) -
             Vec3<double>(phi, theta, gamma))
                .norm(),
            kJetTolerance);
  EXPECT_LT((values(gravity_direction(Jet6(theta), Jet6(gamma))) - gravity_direction(theta, gamma))
                .norm(),
            kJetTolerance);

  const Geometry<double> g = note_geometry(1);
  const Mat6<double> jacobian = nominal_jacobian(g, ReferencePoint::kCentreOfMass);
  const Mat6<Jet6> jacobian_jet = nominal_jacobian(g.cast<Jet6>(), ReferencePoint::kCentreOfMass);
  const Eigen::Matrix<Jet6, 3, 6> u_jet = force_per_weight_vectors<Jet6>(jacobian_jet.inverse());
  const Eigen::Matrix<double, 3, 6> u = force_per_weight_vectors<double>(jacobian.inverse());
  EXPECT_LT((values(u_jet) - u).cwiseAbs().maxCoeff(), kJetTolerance);
  const Vec3<double> down(0, 0, -1);
  EXPECT_LT((values(forces_per_weight<Jet6>(u_jet, down.cast<Jet6>())) - forces_per_weight(u, down))
                .norm(),
            kJetTolerance);

  const Mat6<Jet6> note_units = jacobian_in_note_units(jacobian_jet);
  EXPECT_LT((values(note_units) - jacobian_in_note_units(jacobian)).cwiseAbs().maxCoeff(),
            kJetTolerance);
  const Mat6<double> inverse = jacobian_in_note_units(jacobian).inverse();
  EXPECT_LT(
      (values(sigma_per_sigma_L<Jet6>(inverse.cast<Jet6>())) - sigma_per_sigma_L(inverse)).norm(),
      kJetTolerance);
  EXPECT_LT((values(h_per_S_L<Jet6>(inverse.cast<Jet6>())) - h_per_S_L(inverse)).norm(),
            kJetTolerance);
  EXPECT_DOUBLE_EQ(bar_compliance(Jet6(0.68), Jet6(5e-4), Jet6(2e11)).a,
                   bar_compliance(0.68, 5e-4, 2e11));
}

}  // namespace
}  // namespace hexapod::kinematics_test
