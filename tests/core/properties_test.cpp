// Property tests over seeded random designs: the note's configuration 2 with every ring parameter
// perturbed (radii, plate and joint-plane separations +-20 %, each joint angle +-5 deg, any ring
// rotation), keeping only designs that pass check_geometry. For each design it verifies that
//   1. forward kinematics inverts inverse kinematics for small poses (and never returns a wrong
//      pose with a converged status);
//   2. the analytic length Jacobian equals central differences of leg_lengths at a random pose;
//   3. the leg forces per weight balance the unit weight: J_cm^T F = -[g; 0], i.e. the leg forces
//      F_i f_i and their moments about the centre of mass cancel the weight;
//   4. the closed-form worst |F/w| over an orientation range is never below, and within the
//      grid error of, a fine sweep of orientations (full rotation and random restricted ranges);
//   5. every vibration mode satisfies K v = omega^2 M v;
//   6. turning the design about the base z axis (delta0) leaves the sorted eigenfrequencies, the
//      worst |F/w| over the full-rotation cap and sigma_x^2 + sigma_y^2 unchanged.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "hexapod/analysis/errors.hpp"
#include "hexapod/analysis/geometry_checks.hpp"
#include "hexapod/analysis/note_values.hpp"
#include "hexapod/core/compliance.hpp"
#include "hexapod/core/forward_kinematics.hpp"
#include "hexapod/core/geometry.hpp"
#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/modal.hpp"
#include "hexapod/core/resolution.hpp"
#include "hexapod/core/ring_geometry.hpp"
#include "hexapod/core/rotation.hpp"
#include "hexapod/core/statics.hpp"
#include "hexapod/core/units.hpp"
#include "support/orientation_sweep.hpp"
#include "support/pose_checks.hpp"
#include "support/random_poses.hpp"
#include "support/test_report.hpp"

namespace hexapod::properties_test {
namespace {

using units::kDeg;
using units::kMm;
using units::kPi;

// Design counts: the cheap properties (a few small solves per design) and the expensive ones
// (orientation sweeps, eigen solves).
constexpr int kManyDesigns = 2000;
constexpr int kFewDesigns = 200;
constexpr int kPosesPerDesign = 5;

// The perturbation of configuration 2.
constexpr double kLengthPerturbation = 0.20;       // relative, radii and separations
constexpr double kAnglePerturbation = 5.0 * kDeg;  // each alpha_i and beta_i

// 1. FK stops once every leg residual is below 1e-13 of the longest leg (~7e-14 m). The pose error
// is that residual through J^-1; for these designs |J^-1| is at most a few (translation rows, m/m)
// and a few rad/m (rotation rows), so 1e-12 m and 1e-12 rad leave an order of margin (the measured
// worst is reported).
constexpr double kFkTranslationTolerance = 1e-12;  // m
constexpr double kFkRotationTolerance = 1e-12;     // rad

// 2. Central differences with h = 1e-6: truncation h^2 L''' / 6 ~ 1e-12, rounding ~ (a few ulps of
// L ~ 1 m) / (2 h) ~ 3e-10 dominates; entries are O(1) (m/m) and O(1 m) (m/rad, lever arms up to
// ~1.5 m at the focal plane), so 1e-9 relative to the largest entry of J (as kinematics_test).
constexpr double kFiniteDifferenceStep = 1e-6;
constexpr double kFiniteDifferenceRelative = 1e-9;

// 3. Equilibrium residual per unit weight (and per unit weight x 1 m for moments): a 6x6 inverse
// with cond(J_cm) ~ 10-100 loses two or three digits of double precision.
constexpr double kEquilibriumTolerance = 1e-12;

// 4. Sweep spacing 0.05 deg: the grid maximum falls short of the true one by at most
// |u| delta^2 / 4 = 1.9e-7 |u| (half a step off in each angle, curvature at most |u|).
constexpr double kSweepStep = 0.05 * kDeg;
constexpr double kSweepRelativeTolerance = 1e-6;
// "Never below the sweep": the closed form may only lose rounding of O(|u|) numbers.
constexpr double kNeverBelowRelativeSlack = 1e-12;

// 5. The eigen-equation residual relative to |K v|: the solver is backward stable (~1e-15) and the
// generalized problem is well conditioned (cond(M) ~ 1e3), as modal_test.
constexpr double kEigenEquationRelative = 1e-9;

// 6. Invariants of a turned design: the same numbers through rotated rounding, amplified by the
// conditioning of J (~1e2) and of the eigenproblem: 1e-10 relative leaves margin over the
// measured worst (reported).
constexpr double kInvarianceRelative = 1e-10;

// The test payload, as in configs/decam-configuration-2.yaml: a 3000 kg solid cylinder 1.2 m in
// diameter and 1.5 m long about its centre of mass (B = 100 mm above the motion plate, the note's
// value, kept unperturbed); legs of one-inch steel bar, k_i = E A / L_i.
constexpr double kCameraMass = 3000;     // kg
constexpr double kCylinderRadius = 0.6;  // m
constexpr double kCylinderHeight = 1.5;  // m

struct RandomDesign {
  RingParameters<double> parameters;
  Geometry<double> geometry;
};

RingParameters<double> perturbed_configuration(std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> turn(0.0, 2 * kPi);
  const auto scaled = [&](double v) { return v * (1 + kLengthPerturbation * unit(rng)); };
  RingParameters<double> p = note::configuration(2);
  p.motion_radius = scaled(p.motion_radius);
  p.fixed_radius = scaled(p.fixed_radius);
  p.plate_separation = scaled(p.plate_separation);
  p.joint_separation = scaled(p.joint_separation);
  for (int i = 0; i < kLegs; ++i) {
    p.alpha[i] += kAnglePerturbation * unit(rng);
    p.beta[i] += kAnglePerturbation * unit(rng);
  }
  p.delta0 = turn(rng);
  return p;
}

// `count` random designs that pass check_geometry; the degenerate ones drawn on the way are
// skipped and counted in *skipped.
std::vector<RandomDesign> random_designs(int count, unsigned seed, int* skipped) {
  std::mt19937 rng(seed);
  std::vector<RandomDesign> designs;
  *skipped = 0;
  while (static_cast<int>(designs.size()) < count) {
    const RingParameters<double> p = perturbed_configuration(rng);
    const Geometry<double> g = ring_geometry(p);
    try {
      check_geometry(g);
    } catch (const DesignError&) {
      ++*skipped;
      continue;
    }
    designs.push_back({p, g});
  }
  return designs;
}

std::vector<RandomDesign> designs_for(const char* test, int count, unsigned seed) {
  int skipped = 0;
  std::vector<RandomDesign> designs = random_designs(count, seed, &skipped);
  support::report_measurement(std::string(test) + "_degenerate_designs_skipped", skipped,
                              "designs");
  double worst_rcond = 1;
  for (const RandomDesign& d : designs)
    worst_rcond = std::min(worst_rcond, jacobian_rcond(d.geometry));
  support::report_measurement(std::string(test) + "_worst_jacobian_rcond", worst_rcond, "");
  return designs;
}

Vec3<double> random_unit_vector(std::mt19937& rng) {
  std::normal_distribution<double> normal;
  return Vec3<double>(normal(rng), normal(rng), normal(rng)).normalized();
}

Eigen::Matrix<double, 3, 6> force_vectors(const Geometry<double>& g) {
  return force_per_weight_vectors<double>(
      nominal_jacobian(g, ReferencePoint::kCentreOfMass).inverse());
}

Vec6<double> steel_bar_stiffnesses(const Geometry<double>& g) {
  std::array<LegCompliance<double>, kLegs> legs;
  legs.fill({note::kLegModulus, kPi * std::pow(note::kLegDiameter / 2, 2), 0.0, 0.0, 0.0});
  return leg_compliances(legs, leg_lengths(g, g.base_T_platform_nominal)).cwiseInverse();
}

struct Model {
  Mat6<double> stiffness;
  Mat6<double> mass;
};

// K and M about the motion plate.
Model model_of(const Geometry<double>& g) {
  const Vec3<double> r_cm = g.base_T_platform_nominal * g.reference(ReferencePoint::kCentreOfMass);
  const Vec3<double> r_p = g.base_T_platform_nominal * g.reference(ReferencePoint::kMotionPlate);
  const Mat3<double> inertia = solid_cylinder_inertia(kCameraMass, kCylinderRadius, kCylinderHeight,
                                                      g.base_T_platform_nominal.rotation);
  return {
      stiffness_matrix(nominal_jacobian(g, ReferencePoint::kMotionPlate), steel_bar_stiffnesses(g)),
      mass_matrix_at(kCameraMass, inertia, r_cm, r_p)};
}

double relative_difference(double a, double b) {
  return std::abs(a - b) / std::max(std::abs(a), std::abs(b));
}

TEST(Properties, ForwardKinematicsInvertsInverseKinematics) {
  const std::vector<RandomDesign> designs = designs_for("fk", kManyDesigns, 101);
  std::mt19937 rng(102);
  double worst_translation = 0, worst_rotation = 0;
  int not_converged = 0;
  for (const RandomDesign& d : designs) {
    const Geometry<double>& g = d.geometry;
    for (int k = 0; k < kPosesPerDesign; ++k) {
      const Pose<double> pose = support::random_pose_about(
          g, g.reference(ReferencePoint::kMotionPlate), 5 * kMm, 0.5 * kDeg, rng);
      const FkResult<double> result =
          forward_kinematics(g, leg_lengths(g, pose), g.base_T_platform_nominal);
      if (result.status != FkStatus::kConverged) {
        ++not_converged;
        ADD_FAILURE() << "FK did not converge: " << fk_status_message(result.status);
        continue;
      }
      // Converged means right: the pose is the one the lengths came from.
      const double dt = support::translation_error(result.pose, pose);
      const double dr = support::rotation_error(result.pose, pose);
      EXPECT_LT(dt, kFkTranslationTolerance);
      EXPECT_LT(dr, kFkRotationTolerance);
      worst_translation = std::max(worst_translation, dt);
      worst_rotation = std::max(worst_rotation, dr);
    }
  }
  support::report_measurement("worst_fk_translation_error", worst_translation, "m");
  support::report_measurement("worst_fk_rotation_error", worst_rotation, "rad");
  EXPECT_EQ(not_converged, 0);
}

TEST(Properties, AnalyticJacobianMatchesCentralDifferences) {
  const std::vector<RandomDesign> designs = designs_for("jacobian", kManyDesigns, 201);
  std::mt19937 rng(202);
  double worst = 0;
  for (const RandomDesign& d : designs) {
    const Geometry<double>& g = d.geometry;
    const Pose<double> pose = support::random_pose_about(
        g, g.reference(ReferencePoint::kMotionPlate), 5 * kMm, 0.5 * kDeg, rng);
    for (int p = 0; p < kReferencePoints; ++p) {
      const Vec3<double>& point = g.reference_platform[p];
      const Mat6<double> analytic = length_jacobian(g, pose, point);
      const Mat6<double> numeric =
          support::central_difference_jacobian(g, pose, point, kFiniteDifferenceStep);
      const double error =
          (analytic - numeric).cwiseAbs().maxCoeff() / analytic.cwiseAbs().maxCoeff();
      EXPECT_LT(error, kFiniteDifferenceRelative) << "reference point " << p;
      worst = std::max(worst, error);
    }
  }
  support::report_measurement("worst_jacobian_relative_error", worst, "");
}

TEST(Properties, LegForcesBalanceTheUnitWeight) {
  // statics.hpp: F / w = U^T g with U = -(J_cm^-1) top rows, positive F = compression, i.e.
  // J_cm^T F = -[g; 0]. Checked here independently of J: a compressed leg pushes the platform
  // along its unit vector f_i (fixed to motion joint), so sum F_i f_i + g = 0 and
  // sum (r_i - r_cm) x F_i f_i = 0 (the weight has no moment about the centre of mass).
  const std::vector<RandomDesign> designs = designs_for("statics", kManyDesigns, 301);
  std::mt19937 rng(302);
  double worst_force = 0, worst_moment = 0;
  for (const RandomDesign& d : designs) {
    const Geometry<double>& g = d.geometry;
    const Vec3<double> gravity = random_unit_vector(rng);
    const Vec6<double> forces = forces_per_weight(force_vectors(g), gravity);
    const auto legs = leg_vectors(g, g.base_T_platform_nominal);
    const Vec3<double> r_cm =
        g.base_T_platform_nominal * g.reference(ReferencePoint::kCentreOfMass);
    Vec3<double> net_force = gravity, net_moment = Vec3<double>::Zero();
    for (int i = 0; i < kLegs; ++i) {
      const Vec3<double> leg_force = forces[i] * legs[i].normalized();
      net_force += leg_force;
      net_moment += (g.r0_base(i) - r_cm).cross(leg_force);
    }
    const double lever = 1.0;  // m, the scale of the moment arms
    EXPECT_LT(net_force.norm(), kEquilibriumTolerance);
    EXPECT_LT(net_moment.norm(), kEquilibriumTolerance * lever);
    worst_force = std::max(worst_force, net_force.norm());
    worst_moment = std::max(worst_moment, net_moment.norm());
  }
  support::report_measurement("worst_net_force_per_weight", worst_force, "");
  support::report_measurement("worst_net_moment_per_weight", worst_moment, "m");
}

TEST(Properties, ClosedFormExtremeIsNeverBelowASweep) {
  const std::vector<RandomDesign> designs = designs_for("extreme", kFewDesigns, 401);
  std::mt19937 rng(402);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const OrientationRange full;  // zenith to horizon, every rotation
  const ZenithCap cap(full);
  const support::Sweep full_sweep(full, kSweepStep);
  double worst_shortfall = 0;  // sweep - closed form, relative (positive would be a defect)
  double worst_gap = 0;        // |closed form - sweep|, relative
  for (const RandomDesign& d : designs) {
    // A random restricted range too: theta in [0, 40] .. [theta_min + 10, 90] deg, gamma from
    // anywhere over 10 to 350 deg (often wrapping past 360 deg).
    OrientationRange restricted;
    restricted.theta_min = 40 * kDeg * unit(rng);
    restricted.theta_max =
        restricted.theta_min + 10 * kDeg + (80 * kDeg - restricted.theta_min) * unit(rng);
    restricted.gamma_min = 2 * kPi * unit(rng);
    restricted.gamma_max = restricted.gamma_min + (10 + 340 * unit(rng)) * kDeg;
    const support::Sweep restricted_sweep(restricted, kSweepStep);
    const Eigen::Matrix<double, 3, 6> u = force_vectors(d.geometry);
    for (int i = 0; i < kLegs; ++i) {
      const Vec3<double> ui = u.col(i);
      const double scale = ui.norm();
      const double full_swept = std::max(full_sweep.max_over(ui), full_sweep.max_over(-ui));
      const double restricted_swept =
          std::max(restricted_sweep.max_over(ui), restricted_sweep.max_over(-ui));
      const double closed_forms[3] = {std::abs(max_abs_over_orientations(ui, full).value),
                                      max_abs_over_full_rotation(ui, cap),
                                      std::abs(max_abs_over_orientations(ui, restricted).value)};
      const double swept[3] = {full_swept, full_swept, restricted_swept};
      for (int c = 0; c < 3; ++c) {
        EXPECT_GE(closed_forms[c], swept[c] - kNeverBelowRelativeSlack * scale)
            << "leg " << i << " form " << c;
        EXPECT_NEAR(closed_forms[c], swept[c], kSweepRelativeTolerance * scale)
            << "leg " << i << " form " << c;
        worst_shortfall = std::max(worst_shortfall, (swept[c] - closed_forms[c]) / scale);
        worst_gap = std::max(worst_gap, std::abs(closed_forms[c] - swept[c]) / scale);
      }
    }
  }
  support::report_measurement("worst_sweep_above_closed_form", worst_shortfall, "of |u|");
  support::report_measurement("worst_closed_form_sweep_gap", worst_gap, "of |u|");
}

TEST(Properties, ModesSolveTheEigenEquation) {
  const std::vector<RandomDesign> designs = designs_for("modal", kFewDesigns, 501);
  double worst = 0;
  for (const RandomDesign& d : designs) {
    const Model model = model_of(d.geometry);
    const Modes modes = vibration_modes(model.stiffness, model.mass);
    ASSERT_EQ(modes.status, ModalStatus::kOk) << modal_status_message(modes.status);
    for (int j = 0; j < kLegs; ++j) {
      const Vec6<double> v = modes.shapes_p.col(j);
      const double omega = 2 * kPi * modes.frequencies_hz[j];
      const Vec6<double> kv = model.stiffness * v;
      const double residual = (kv - omega * omega * model.mass * v).norm() / kv.norm();
      EXPECT_LT(residual, kEigenEquationRelative) << "mode " << j;
      worst = std::max(worst, residual);
    }
  }
  support::report_measurement("worst_eigen_equation_residual", worst, "");
}

TEST(Properties, TurningTheDesignAboutZChangesNothing) {
  // The turn maps J to J blkdiag(R^T, R^T) at any point on the z axis, so J^-1 gains
  // blkdiag(R, R) on the left: U turns (|u_xy| and u_z of each leg stay), sigma_x^2 + sigma_y^2
  // (rows x and y of D mixed by R) stays, and (K, M) are congruent by blkdiag(R, R) (the cylinder
  // inertia is symmetric about z and the centre of mass is on the axis): the frequencies stay.
  const std::vector<RandomDesign> designs = designs_for("rotation", kFewDesigns, 601);
  std::mt19937 rng(602);
  std::uniform_real_distribution<double> turn(0.0, 2 * kPi);
  const ZenithCap cap{OrientationRange{}};
  double worst_frequency = 0, worst_force = 0, worst_sigma = 0;
  for (const RandomDesign& d : designs) {
    RingParameters<double> turned_parameters = d.parameters;
    turned_parameters.delta0 += turn(rng);
    const Geometry<double>& g = d.geometry;
    const Geometry<double> turned = ring_geometry(turned_parameters);

    const Model model = model_of(g), turned_model = model_of(turned);
    const Modes modes = vibration_modes(model.stiffness, model.mass);
    const Modes turned_modes = vibration_modes(turned_model.stiffness, turned_model.mass);
    ASSERT_EQ(modes.status, ModalStatus::kOk);
    ASSERT_EQ(turned_modes.status, ModalStatus::kOk);
    for (int j = 0; j < kLegs; ++j) {
      const double e = relative_difference(modes.frequencies_hz[j], turned_modes.frequencies_hz[j]);
      EXPECT_LT(e, kInvarianceRelative) << "mode " << j;
      worst_frequency = std::max(worst_frequency, e);
    }

    // The worst |F/w| over the full-rotation cap, leg by leg (so also its maximum over legs).
    const Eigen::Matrix<double, 3, 6> u = force_vectors(g), turned_u = force_vectors(turned);
    double max_force = 0, turned_max_force = 0;
    for (int i = 0; i < kLegs; ++i) {
      const double f = max_abs_over_full_rotation<double>(u.col(i), cap);
      const double turned_f = max_abs_over_full_rotation<double>(turned_u.col(i), cap);
      const double e = relative_difference(f, turned_f);
      EXPECT_LT(e, kInvarianceRelative) << "leg " << i;
      worst_force = std::max(worst_force, e);
      max_force = std::max(max_force, f);
      turned_max_force = std::max(turned_max_force, turned_f);
    }
    EXPECT_LT(relative_difference(max_force, turned_max_force), kInvarianceRelative);

    // sigma_x^2 + sigma_y^2 at every reference point (all on the z axis).
    for (const ReferencePoint p : {ReferencePoint::kMotionPlate, ReferencePoint::kCentreOfMass,
                                   ReferencePoint::kFocalPlane}) {
      const Vec6<double> sigma =
          sigma_per_sigma_L<double>(jacobian_in_note_units(nominal_jacobian(g, p)).inverse());
      const Vec6<double> turned_sigma =
          sigma_per_sigma_L<double>(jacobian_in_note_units(nominal_jacobian(turned, p)).inverse());
      const double e =
          relative_difference(sigma.head<2>().squaredNorm(), turned_sigma.head<2>().squaredNorm());
      EXPECT_LT(e, kInvarianceRelative) << "reference point " << static_cast<int>(p);
      worst_sigma = std::max(worst_sigma, e);
    }
  }
  support::report_measurement("worst_turned_frequency_change", worst_frequency, "relative");
  support::report_measurement("worst_turned_force_change", worst_force, "relative");
  support::report_measurement("worst_turned_sigma_xy_change", worst_sigma, "relative");
}

}  // namespace
}  // namespace hexapod::properties_test
