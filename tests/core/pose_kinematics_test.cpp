// Verifies core/pose_kinematics.hpp, the per-pose kernel, against derivations that do not use it:
// the legs against the joint positions, both Jacobians against central differences of
// leg_lengths, J_p^-1 J_p = I, the forces against the equilibrium of the leg forces with the
// weight (a sum of forces and moments, not J_cm), the Jet instantiation against central
// differences of the double kernel, and the report of unreachable poses.
#include "hexapod/core/pose_kinematics.hpp"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "hexapod/core/geometry.hpp"
#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/rotation.hpp"
#include "hexapod/core/statics.hpp"
#include "hexapod/core/units.hpp"
#include "support/note_designs.hpp"
#include "support/pose_checks.hpp"
#include "support/random_poses.hpp"
#include "support/test_report.hpp"

namespace hexapod::pose_kinematics_test {
namespace {

using support::kAllReferencePoints;
using support::note_geometry;

using units::kDeg;
using units::kMm;
using Jet6 = ceres::Jet<double, 6>;

// Positions and unit vectors are O(1 m) and O(1) through a few products: a few ulps.
constexpr double kRoundoff = 1e-14;
// Central differences of leg_lengths, as kinematics_test.cpp: rounding ~ (a few ulps of L ~ 1 m)
// / (2 h) ~ 3e-10 dominates the h^2 truncation: 1e-9 (m/m or m/rad).
constexpr double kFiniteDifferenceStep = 1e-6;
constexpr double kFiniteDifferenceTolerance = 1e-9;
// J_p^-1 J_p - I: entries of J are O(1) and of J^-1 O(1 to 10) (cond(J) ~ 10 for the note's
// designs), so a product of six terms carries ~ 6 x 10 ulps ~ 1e-14: 1e-12 leaves a margin.
constexpr double kInverseTolerance = 1e-12;
// The sum of leg forces and weight, relative to the weight (and weight x 1 m for moments): the
// forces come from an LU of a matrix with cond ~ 10, a digit or two of double precision lost.
constexpr double kEquilibriumTolerance = 1e-12;
// Jet derivatives are the analytic derivatives rounded: the same 1e-12 as kinematics_test.cpp.
constexpr double kJetTolerance = 1e-12;
// d(F/w)/d(displacement) by central differences: F / w is O(1) and passes through J_cm^-1
// (cond ~ 10), so rounding ~ 10 x a few ulps / (2 h) ~ 1e-9 with h = 1e-6, and the h^2
// truncation (third derivatives O(10 to 100) per m^3 or rad^3) ~ 1e-11: 1e-8.
constexpr double kForceDifferenceTolerance = 1e-8;

// The nominal pose and a few random poses about the motion plate (5 mm, 0.5 deg) of both designs.
std::vector<std::pair<Geometry<double>, Pose<double>>> cases(unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<std::pair<Geometry<double>, Pose<double>>> out;
  for (const int which : {1, 2}) {
    const Geometry<double> g = note_geometry(which);
    out.emplace_back(g, g.base_T_platform_nominal);
    for (int k = 0; k < 3; ++k)
      out.emplace_back(g, support::random_pose_about(g, g.reference(ReferencePoint::kMotionPlate),
                                                     5 * kMm, 0.5 * kDeg, rng));
  }
  return out;
}

PoseKinematics<double> inverted(const Geometry<double>& g, const Pose<double>& pose,
                                const Vec3<double>& p_platform) {
  PoseKinematics<double> k = pose_kinematics(g, pose, p_platform);
  EXPECT_TRUE(invert_jacobians(&k));
  return k;
}

TEST(PoseKinematicsTest, LegsJoinTheJointsAndTheirUnitVectorsPointAlongThem) {
  for (const auto& [g, pose] : cases(1)) {
    const PoseLegs<double> legs = pose_legs(g, pose);
    EXPECT_TRUE(legs.all_legs_have_length);
    const Vec6<double> lengths = leg_lengths(g, pose);
    for (int i = 0; i < kLegs; ++i) {
      EXPECT_LT((legs.joint_base[i] - pose * g.b_platform[i]).norm(), kRoundoff);
      EXPECT_LT((legs.leg_base[i] - (legs.joint_base[i] - g.a_base[i])).norm(), kRoundoff);
      EXPECT_NEAR(legs.lengths[i], lengths[i], kRoundoff);
      EXPECT_NEAR(legs.unit_base[i].norm(), 1.0, kRoundoff);
      EXPECT_LT((legs.unit_base[i] * legs.lengths[i] - legs.leg_base[i]).norm(), kRoundoff);
    }
  }
}

TEST(PoseKinematicsTest, JacobiansAtThePointAndTheCentreOfMassMatchCentralDifferences) {
  double worst = 0;
  for (const auto& [g, pose] : cases(2)) {
    for (const ReferencePoint p : kAllReferencePoints) {
      const PoseKinematics<double> k = pose_kinematics(g, pose, g.reference(p));
      EXPECT_TRUE(k.reachable());
      const Mat6<double> numeric_p =
          support::central_difference_jacobian(g, pose, g.reference(p), kFiniteDifferenceStep);
      const Mat6<double> numeric_cm = support::central_difference_jacobian(
          g, pose, g.reference(ReferencePoint::kCentreOfMass), kFiniteDifferenceStep);
      const double error = std::max((k.jacobian_p - numeric_p).cwiseAbs().maxCoeff(),
                                    (k.jacobian_cm - numeric_cm).cwiseAbs().maxCoeff());
      worst = std::max(worst, error);
      EXPECT_LT(error, kFiniteDifferenceTolerance) << reference_point_name(p);
      // length_jacobian is the kernel's row: the same numbers, not just close ones.
      EXPECT_EQ(k.jacobian_p, length_jacobian(g, pose, g.reference(p)));
    }
  }
  support::report_measurement("worst_finite_difference_error", worst, "(m/m or m/rad)");
}

TEST(PoseKinematicsTest, InverseAtThePointTimesTheJacobianThereIsTheIdentity) {
  double worst = 0;
  for (const auto& [g, pose] : cases(3)) {
    for (const ReferencePoint p : kAllReferencePoints) {
      const PoseKinematics<double> k = inverted(g, pose, g.reference(p));
      const double error =
          std::max((k.inverse_p * k.jacobian_p - Mat6<double>::Identity()).cwiseAbs().maxCoeff(),
                   (k.inverse_cm * k.jacobian_cm - Mat6<double>::Identity()).cwiseAbs().maxCoeff());
      worst = std::max(worst, error);
      EXPECT_LT(error, kInverseTolerance) << reference_point_name(p);
    }
  }
  support::report_measurement("worst_inverse_identity_error", worst, "");
}

TEST(PoseKinematicsTest, LegForcesBalanceTheWeightInForceAndMomentAndSatisfyJcmTransposed) {
  std::mt19937 rng(4);
  std::normal_distribution<double> normal;
  double worst = 0;
  for (const auto& [g, pose] : cases(5)) {
    const PoseKinematics<double> k = inverted(g, pose, g.reference(ReferencePoint::kFocalPlane));
    for (int n = 0; n < 5; ++n) {
      Vec3<double> gravity;
      for (int c = 0; c < 3; ++c) gravity[c] = normal(rng);
      gravity.normalize();
      const Vec6<double> forces = k.forces_per_weight(gravity);  // F / w, compression > 0
      // On the platform: leg i pushes along f_i (base to platform) with F_i, at r_i; the weight w
      // pulls along g at the centre of mass.
      Vec3<double> force = gravity, moment = Vec3<double>::Zero();
      for (int i = 0; i < kLegs; ++i) {
        force += forces[i] * k.legs.unit_base[i];
        moment += (k.legs.joint_base[i] - k.cm_base).cross(forces[i] * k.legs.unit_base[i]);
      }
      Vec6<double> weight_wrench;
      weight_wrench << gravity, Vec3<double>::Zero();
      const double error =
          std::max({force.norm(), moment.norm(),
                    (k.jacobian_cm.transpose() * forces + weight_wrench).cwiseAbs().maxCoeff()});
      worst = std::max(worst, error);
      EXPECT_LT(error, kEquilibriumTolerance);
    }
  }
  support::report_measurement("worst_equilibrium_residual", worst, "(of the weight)");
}

// F / w at the pose moved by dt and the rotation vector about the focal plane, double kernel.
Vec6<double> forces_at(const Geometry<double>& at, const Vec3<double>& dt,
                       const Vec3<double>& rotation_vector, const Vec3<double>& gravity) {
  const Vec3<double>& fp = at.reference(ReferencePoint::kFocalPlane);
  return inverted(at, pose_about(at, fp, dt, rotation_from_vector(rotation_vector)), fp)
      .forces_per_weight(gravity);
}

TEST(PoseKinematicsTest, JetDerivativesMatchTheJacobianAndCentralDifferencesOfTheForces) {
  const Vec3<double> gravity = gravity_direction(30 * kDeg, 40 * kDeg);
  double worst_lengths = 0, worst_forces = 0;
  for (const auto& [g, pose] : cases(6)) {
    const Geometry<double> at = support::with_nominal(g, pose);
    const Geometry<Jet6> at_jet = at.cast<Jet6>();
    const Vec3<Jet6>& fp = at_jet.reference(ReferencePoint::kFocalPlane);
    // The displacement about the focal plane, seeded with the six infinitesimals.
    const Vec3<Jet6> dt(Jet6(0.0, 0), Jet6(0.0, 1), Jet6(0.0, 2));
    const Vec3<Jet6> rotation_vector(Jet6(0.0, 3), Jet6(0.0, 4), Jet6(0.0, 5));
    PoseKinematics<Jet6> k = pose_kinematics(
        at_jet, pose_about(at_jet, fp, dt, rotation_from_vector(rotation_vector)), Vec3<Jet6>(fp));
    ASSERT_TRUE(invert_jacobians(&k));
    const Vec6<Jet6> forces = k.forces_per_weight(gravity.cast<Jet6>());

    const PoseKinematics<double> plain =
        inverted(g, pose, g.reference(ReferencePoint::kFocalPlane));
    const Vec6<double> plain_forces = plain.forces_per_weight(gravity);
    Mat6<double> force_derivative;  // column j: d(F / w) / d displacement_j
    for (int j = 0; j < 6; ++j) {
      Vec3<double> step_t = Vec3<double>::Zero(), step_r = Vec3<double>::Zero();
      (j < 3 ? step_t : step_r)[j % 3] = kFiniteDifferenceStep;
      force_derivative.col(j) = (forces_at(at, step_t, step_r, gravity) -
                                 forces_at(at, (-step_t).eval(), (-step_r).eval(), gravity)) /
                                (2 * kFiniteDifferenceStep);
    }
    for (int i = 0; i < kLegs; ++i) {
      EXPECT_NEAR(k.legs.lengths[i].a, plain.legs.lengths[i], kRoundoff);
      EXPECT_NEAR(forces[i].a, plain_forces[i], kRoundoff);
      const double length_error =
          (k.legs.lengths[i].v.transpose() - plain.jacobian_p.row(i)).cwiseAbs().maxCoeff();
      const double force_error =
          (forces[i].v.transpose() - force_derivative.row(i)).cwiseAbs().maxCoeff();
      worst_lengths = std::max(worst_lengths, length_error);
      worst_forces = std::max(worst_forces, force_error);
      EXPECT_LT(length_error, kJetTolerance) << "leg " << i;
      EXPECT_LT(force_error, kForceDifferenceTolerance) << "leg " << i;
    }
  }
  support::report_measurement("worst_jet_length_error", worst_lengths, "(m/m or m/rad)");
  support::report_measurement("worst_jet_force_error", worst_forces, "(per m or per rad)");
}

TEST(PoseKinematicsTest, AZeroLengthLegIsReportedWithoutNaN) {
  Geometry<double> g = note_geometry(2);
  g.a_base[3] = g.r0_base(3);  // leg 4 has no length at the nominal pose
  PoseKinematics<double> k =
      pose_kinematics(g, g.base_T_platform_nominal, g.reference(ReferencePoint::kFocalPlane));
  EXPECT_EQ(k.status, PoseStatus::kDegenerateLeg);
  EXPECT_FALSE(k.legs.all_legs_have_length);
  EXPECT_EQ(k.legs.lengths[3], 0.0);
  EXPECT_TRUE(k.legs.unit_base[3].isZero());
  EXPECT_FALSE(k.jacobian_p.hasNaN());
  EXPECT_FALSE(k.jacobian_cm.hasNaN());
  EXPECT_FALSE(invert_jacobians(&k));
  EXPECT_EQ(k.status, PoseStatus::kDegenerateLeg);
  // What is undefined says so.
  EXPECT_TRUE(k.inverse_cm.array().isNaN().all());
  EXPECT_TRUE(k.inverse_p.array().isNaN().all());
}

TEST(PoseKinematicsTest, ASingularJacobianIsReportedByTheInversion) {
  // Every leg vertical: no leg resists a lateral motion, J_cm has two zero columns.
  Geometry<double> g = note_geometry(2);
  for (int i = 0; i < kLegs; ++i) {
    const Vec3<double> r0 = g.r0_base(i);
    g.a_base[i] = Vec3<double>(r0.x(), r0.y(), g.a_base[i].z());
  }
  PoseKinematics<double> k =
      pose_kinematics(g, g.base_T_platform_nominal, g.reference(ReferencePoint::kFocalPlane));
  EXPECT_TRUE(k.reachable());  // every leg has a length
  EXPECT_FALSE(invert_jacobians(&k));
  EXPECT_EQ(k.status, PoseStatus::kSingularJacobian);
  EXPECT_FALSE(k.reachable());
  EXPECT_TRUE(k.inverse_cm.array().isNaN().all());
  EXPECT_TRUE(k.inverse_p.array().isNaN().all());
}

}  // namespace
}  // namespace hexapod::pose_kinematics_test
