// Verifies core/modal.hpp (note Appendix C, Eqs. 45-51): K = J^T diag(k) J is symmetric positive
// definite for the note's designs; the modes solve K v = omega^2 M v and are M-orthonormal; the
// vertical mode of the three-fold symmetric designs decouples with the closed-form frequency; the
// frequencies and mode names do not depend on the reference point; equal legs reproduce the
// note's Eq. 51 (with the moment sign Delta_i x f_i; the note's f_i x Delta_i gives negative
// eigenvalues); the mass matrix obeys the parallel-axis theorem; the cylinder estimate; mode
// naming; singular designs and masses give a status; and the builders instantiate with Jet.
#include "hexapod/core/modal.hpp"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <set>
#include <string>
#include <vector>

#include "hexapod/core/compliance.hpp"
#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/ring_geometry.hpp"
#include "hexapod/core/units.hpp"
#include "support/note_designs.hpp"
#include "support/test_report.hpp"

namespace hexapod::modal_test {
namespace {

using support::kAllReferencePoints;
using support::note_geometry;

using Jet6 = ceres::Jet<double, 6>;

// The test's payload (assumptions, not the note's numbers): the note's 3000 kg camera as a solid
// cylinder of radius 0.6 m and height 1.5 m about the centre of mass.
constexpr double kCameraMass = 3000;     // kg
constexpr double kCylinderRadius = 0.6;  // m
constexpr double kCylinderHeight = 1.5;  // m

// Matrix entries: K ~ 1e8-1e9 N/m built from O(1) Jacobian entries, a few ulps relative.
constexpr double kSymmetryRelative = 1e-15;
// The eigen-equation residual relative to |K v|: the solver is backward stable (~1e-15) and the
// generalized problem is well conditioned (cond(M) ~ 1e3).
constexpr double kEigenEquationRelative = 1e-9;
// v^T M v = I from the solver's Cholesky-based reduction: ~1e-15 times cond(M) ~ 1e3.
constexpr double kOrthonormalityTolerance = 1e-11;
// Frequencies from congruent (K, M) pairs or equivalent eigenproblems agree to rounding amplified
// by the conditioning of T and J (~1e2).
constexpr double kFrequencyRelative = 1e-9;
// The vertical mode's energy share is 1 up to the rounding of the symmetric design's zero
// couplings.
constexpr double kDecoupledShareTolerance = 1e-12;
// Inertias and masses: a few ulps of O(1e3).
constexpr double kInertiaRoundoff = 1e-10;
// The degenerate pair is turned so the first vector's y translation vanishes: rounding of the
// M-normalized components (~1e-2 m).
constexpr double kZeroComponentTolerance = 1e-15;
// Jet value parts against double: the same arithmetic, a few ulps of the ~1e9 stiffness entries.
constexpr double kJetRelative = 1e-14;

// The note's legs: one-inch steel bars of their nominal length (Section 5), k_i = E A / L_i.
Vec6<double> note_leg_stiffnesses(const Geometry<double>& g) {
  std::array<LegCompliance<double>, kLegs> legs;
  legs.fill({200e9, units::kPi * std::pow(units::kInch / 2, 2), 0.0, 0.0, 0.0});
  return leg_compliances(legs, leg_lengths(g, g.base_T_platform_nominal)).cwiseInverse();
}

Vec3<double> base_point(const Geometry<double>& g, ReferencePoint p) {
  return g.base_T_platform_nominal * g.reference(p);
}

Mat3<double> cylinder_inertia(const Geometry<double>& g) {
  return solid_cylinder_inertia(kCameraMass, kCylinderRadius, kCylinderHeight,
                                g.base_T_platform_nominal.rotation);
}

// K and M about the reference point p.
struct Model {
  Mat6<double> stiffness;
  Mat6<double> mass;
};

Model model_at(const Geometry<double>& g, ReferencePoint p) {
  return {stiffness_matrix(nominal_jacobian(g, p), note_leg_stiffnesses(g)),
          mass_matrix_at(kCameraMass, cylinder_inertia(g),
                         base_point(g, ReferencePoint::kCentreOfMass), base_point(g, p))};
}

Modes modes_at(const Geometry<double>& g, ReferencePoint p) {
  const Model model = model_at(g, p);
  return vibration_modes(model.stiffness, model.mass);
}

std::vector<std::string> mode_names(const Geometry<double>& g, ReferencePoint p) {
  const Modes modes = modes_at(g, p);
  std::vector<std::string> names;
  for (int j = 0; j < kLegs; ++j) {
    names.push_back(describe_mode(modes.shapes_p.col(j), kCameraMass, cylinder_inertia(g),
                                  base_point(g, ReferencePoint::kCentreOfMass), base_point(g, p))
                        .name);
  }
  return names;
}

double max_relative_difference(const Vec6<double>& a, const Vec6<double>& b) {
  return ((a - b).array() / b.array()).abs().maxCoeff();
}

TEST(ModalTest, StiffnessIsSymmetricPositiveDefinite) {
  for (const int which : {1, 2}) {
    for (const ReferencePoint p : kAllReferencePoints) {
      const Mat6<double> k = model_at(note_geometry(which), p).stiffness;
      EXPECT_LT((k - k.transpose()).cwiseAbs().maxCoeff(),
                kSymmetryRelative * k.cwiseAbs().maxCoeff());
      EXPECT_EQ(Eigen::LLT<Mat6<double>>(k).info(), Eigen::Success);
      EXPECT_GT(Eigen::SelfAdjointEigenSolver<Mat6<double>>(k).eigenvalues().minCoeff(), 0.0);
    }
  }
}

TEST(ModalTest, ModesSolveTheGeneralizedEigenproblem) {
  for (const int which : {1, 2}) {
    for (const ReferencePoint p : kAllReferencePoints) {
      const Model model = model_at(note_geometry(which), p);
      const Modes modes = vibration_modes(model.stiffness, model.mass);
      ASSERT_EQ(modes.status, ModalStatus::kOk);
      for (int j = 0; j < kLegs; ++j) {
        const double omega = 2 * units::kPi * modes.frequencies_hz[j];
        const Vec6<double> v = modes.shapes_p.col(j);
        const Vec6<double> kv = model.stiffness * v;
        EXPECT_LT((kv - omega * omega * model.mass * v).norm(), kEigenEquationRelative * kv.norm())
            << which << " " << reference_point_name(p) << " mode " << j;
      }
    }
  }
}

TEST(ModalTest, ShapesAreMassOrthonormal) {
  for (const int which : {1, 2}) {
    const Model model = model_at(note_geometry(which), ReferencePoint::kFocalPlane);
    const Mat6<double> shapes = vibration_modes(model.stiffness, model.mass).shapes_p;
    EXPECT_LT(
        (shapes.transpose() * model.mass * shapes - Mat6<double>::Identity()).cwiseAbs().maxCoeff(),
        kOrthonormalityTolerance);
  }
}

TEST(ModalTest, FrequenciesAreAscending) {
  const Vec6<double> f = modes_at(note_geometry(2), ReferencePoint::kCentreOfMass).frequencies_hz;
  for (int j = 0; j + 1 < kLegs; ++j) EXPECT_LE(f[j], f[j + 1]);
  EXPECT_GT(f[0], 0.0);
}

TEST(ModalTest, VerticalModeDecouplesWithTheClosedFormFrequency) {
  // Three-fold symmetry about z (both designs) decouples the z translation: shown by the shape,
  // whose whole kinetic energy is in z; then omega^2 = K_zz / m = sum_i k_i f_iz^2 / m.
  for (const int which : {1, 2}) {
    const Geometry<double> g = note_geometry(which);
    const Vec3<double> r_cm = base_point(g, ReferencePoint::kCentreOfMass);
    const Modes modes = modes_at(g, ReferencePoint::kCentreOfMass);
    int vertical = -1;
    for (int j = 0; j < kLegs; ++j) {
      const ModeDescription d =
          describe_mode(modes.shapes_p.col(j), kCameraMass, cylinder_inertia(g), r_cm, r_cm);
      if (d.energy_share[2] > 0.5) {
        EXPECT_NEAR(d.energy_share[2], 1.0, kDecoupledShareTolerance);
        vertical = j;
      }
    }
    ASSERT_GE(vertical, 0);
    const Vec6<double> f_z = nominal_jacobian(g, ReferencePoint::kCentreOfMass).col(2);
    const double expected =
        std::sqrt(note_leg_stiffnesses(g).dot(f_z.cwiseAbs2()) / kCameraMass) / (2 * units::kPi);
    EXPECT_NEAR(modes.frequencies_hz[vertical], expected, kFrequencyRelative * expected);
  }
}

TEST(ModalTest, FrequenciesDoNotDependOnTheReferencePoint) {
  for (const int which : {1, 2}) {
    const Geometry<double> g = note_geometry(which);
    const Vec6<double> at_cm = modes_at(g, ReferencePoint::kCentreOfMass).frequencies_hz;
    for (const ReferencePoint p : {ReferencePoint::kMotionPlate, ReferencePoint::kFocalPlane}) {
      EXPECT_LT(max_relative_difference(modes_at(g, p).frequencies_hz, at_cm), kFrequencyRelative)
          << which << " " << reference_point_name(p);
    }
  }
}

TEST(ModalTest, ModeNamesDoNotDependOnTheReferencePoint) {
  const Geometry<double> g = note_geometry(2);
  const std::vector<std::string> at_cm = mode_names(g, ReferencePoint::kCentreOfMass);
  EXPECT_EQ(mode_names(g, ReferencePoint::kMotionPlate), at_cm);
  EXPECT_EQ(mode_names(g, ReferencePoint::kFocalPlane), at_cm);
}

// (diag(I_vec) D)^-1 M_note for the note's Eqs. 47-51 with D = J_cm^-1 and the moment rows given
// by `moment_sign` (Delta_i x f_i for +1, the note's printed f_i x Delta_i for -1).
Eigen::Matrix<std::complex<double>, 6, 1> note_eq51_eigenvalues(const Geometry<double>& g,
                                                                double moment_sign) {
  const Mat6<double> jacobian_cm = nominal_jacobian(g, ReferencePoint::kCentreOfMass);
  Mat6<double> m_note = jacobian_cm.transpose();  // columns [f_i; Delta_i x f_i]
  m_note.bottomRows<3>() *= moment_sign;
  const Mat3<double> inertia = cylinder_inertia(g);
  Vec6<double> i_vec;
  i_vec << 1, 1, 1, inertia.diagonal() / kCameraMass;
  const Mat6<double> lhs = i_vec.asDiagonal() * jacobian_cm.inverse();
  return Eigen::EigenSolver<Mat6<double>>(lhs.inverse() * m_note).eigenvalues();
}

TEST(ModalTest, EqualLegsReproduceTheNoteEq51) {
  // All legs of a ring design have the same nominal length, hence the same k. The note's Eq. 41
  // defines n_i = f_i x Delta_i; Eq. 46 needs the moment Delta_i x F_i, so the columns here are
  // [f_i; Delta_i x f_i] (the rows of J_cm). The next test shows the printed sign fails.
  for (const int which : {1, 2}) {
    const Geometry<double> g = note_geometry(which);
    const double k = note_leg_stiffnesses(g)[0];
    const Eigen::Matrix<std::complex<double>, 6, 1> lambda = note_eq51_eigenvalues(g, 1.0);
    std::vector<double> frequencies;
    for (int j = 0; j < kLegs; ++j) {
      constexpr double kRealEigenvalue = 1e-9;  // relative imaginary part: rounding only
      EXPECT_LT(std::abs(lambda[j].imag()), kRealEigenvalue * std::abs(lambda[j].real()));
      frequencies.push_back(std::sqrt(lambda[j].real() * k / kCameraMass) / (2 * units::kPi));
    }
    std::sort(frequencies.begin(), frequencies.end());
    const Vec6<double> ours = modes_at(g, ReferencePoint::kCentreOfMass).frequencies_hz;
    EXPECT_LT(max_relative_difference(Eigen::Map<const Vec6<double>>(frequencies.data()), ours),
              kFrequencyRelative)
        << which;
  }
}

TEST(ModalTest, NoteMomentSignGivesNegativeEigenvalues) {
  // With n_i = f_i x Delta_i (Eq. 41 as printed) the rotational stiffness changes sign: the matrix
  // of Eq. 51 is congruent to diag(1, 1, 1, -1, -1, -1) / I_vec and has three negative
  // eigenvalues, which are no vibration at all.
  const Eigen::Matrix<std::complex<double>, 6, 1> lambda =
      note_eq51_eigenvalues(note_geometry(2), -1.0);
  int negative = 0;
  for (int j = 0; j < kLegs; ++j) negative += lambda[j].real() < 0;
  EXPECT_EQ(negative, 3);
}

TEST(ModalTest, MassMatrixObeysTheParallelAxisTheorem) {
  // About p, with d = r_cm - r_p: M_p = [[m I, -m skew(d)], [m skew(d), I_cm - m skew(d)^2]],
  // whose rotational block is the parallel-axis inertia I_cm + m (|d|^2 I - d d^T).
  const double mass = 1200;
  Mat3<double> inertia;
  inertia << 400, 12, -7, 12, 350, 20, -7, 20, 500;
  const Vec3<double> r_cm(0.1, -0.2, 0.9), r_p(-0.05, 0.3, 0.2);
  const Vec3<double> d = r_cm - r_p;
  const Mat6<double> m_p = mass_matrix_at(mass, inertia, r_cm, r_p);
  const Mat3<double> parallel_axis =
      inertia + mass * (d.squaredNorm() * Mat3<double>::Identity() - d * d.transpose());
  EXPECT_LT((m_p.topLeftCorner<3, 3>() - mass * Mat3<double>::Identity()).cwiseAbs().maxCoeff(),
            kInertiaRoundoff);
  EXPECT_LT((m_p.topRightCorner<3, 3>() + mass * skew(d)).cwiseAbs().maxCoeff(), kInertiaRoundoff);
  EXPECT_LT((m_p.bottomRightCorner<3, 3>() - parallel_axis).cwiseAbs().maxCoeff(),
            kInertiaRoundoff);
}

TEST(ModalTest, SolidCylinderInertiaInThePlatformAndTurnedFrames) {
  const Mat3<double> upright = solid_cylinder_inertia(kCameraMass, kCylinderRadius, kCylinderHeight,
                                                      Mat3<double>(Mat3<double>::Identity()));
  const double transverse =
      kCameraMass * (3 * kCylinderRadius * kCylinderRadius + kCylinderHeight * kCylinderHeight) /
      12;
  const double axial = kCameraMass * kCylinderRadius * kCylinderRadius / 2;
  EXPECT_LT((upright - Vec3<double>(transverse, transverse, axial).asDiagonal().toDenseMatrix())
                .cwiseAbs()
                .maxCoeff(),
            kInertiaRoundoff);
  // Turned 90 degrees about x, the cylinder's axis lies along the base y.
  const Mat3<double> turned =
      solid_cylinder_inertia(kCameraMass, kCylinderRadius, kCylinderHeight, rot_x(units::kPi / 2));
  EXPECT_LT((turned - Vec3<double>(transverse, axial, transverse).asDiagonal().toDenseMatrix())
                .cwiseAbs()
                .maxCoeff(),
            kInertiaRoundoff);
}

TEST(ModalTest, DescribeModeListsSharesOfAtLeastFivePercentLargestFirst) {
  // Unit mass and inertia about the CM: the shares are the squared components.
  const Mat3<double> unit_inertia = Mat3<double>::Identity();
  const Vec3<double> origin = Vec3<double>::Zero();
  Vec6<double> shape;
  shape << std::sqrt(0.71), 0, 0, 0, std::sqrt(0.29), 0;
  EXPECT_EQ(describe_mode(shape, 1.0, unit_inertia, origin, origin).name,
            "lateral x (71%) with tilt theta_y (29%)");
  shape << 0, std::sqrt(0.06), std::sqrt(0.60), std::sqrt(0.04), 0, -std::sqrt(0.30);
  const ModeDescription d = describe_mode(shape, 1.0, unit_inertia, origin, origin);
  EXPECT_EQ(d.name, "vertical z (60%) with twist theta_z (30%), lateral y (6%)");
  EXPECT_NEAR(d.energy_share.sum(), 1.0, kDecoupledShareTolerance);
  shape << 0, 0, 0, 0, 0, 3;  // not normalized: the shares are
  EXPECT_EQ(describe_mode(shape, 1.0, unit_inertia, origin, origin).name, "twist theta_z (100%)");
}

TEST(ModalTest, DescribeModeWorksInCentreOfMassCoordinates) {
  // A pure rotation about a point 1 m below the CM moves the CM sideways: about the CM it is a
  // translation and a rotation of equal rate. With m = 1 kg and I = 1 kg m^2 they share equally.
  const Vec3<double> r_cm(0, 0, 1), r_p(0, 0, 0);
  Vec6<double> rotation_about_p;
  rotation_about_p << 0, 0, 0, 0, 1, 0;  // theta_y about p: the CM moves along +x
  const ModeDescription d =
      describe_mode(rotation_about_p, 1.0, Mat3<double>::Identity(), r_cm, r_p);
  EXPECT_EQ(d.name, "lateral x (50%) with tilt theta_y (50%)");
}

TEST(ModalTest, Configuration2ModesWithTheCylinderEstimate) {
  // Three-fold symmetry: two degenerate pairs of lateral-with-tilt modes at 90 degrees to each
  // other, then vertical and twist. Each pair is turned so its first vector has no y motion.
  const Geometry<double> g = note_geometry(2);
  const Modes modes = modes_at(g, ReferencePoint::kCentreOfMass);
  ASSERT_EQ(modes.status, ModalStatus::kOk);
  const std::vector<std::string> names = mode_names(g, ReferencePoint::kCentreOfMass);
  const std::vector<std::string> expected = {"lateral x (80%) with tilt theta_y (20%)",
                                             "lateral y (80%) with tip theta_x (20%)",
                                             "tilt theta_y (80%) with lateral x (20%)",
                                             "tip theta_x (80%) with lateral y (20%)",
                                             "vertical z (100%)",
                                             "twist theta_z (100%)"};
  EXPECT_EQ(names, expected);
  for (const int first : {0, 2}) {
    EXPECT_NEAR(modes.frequencies_hz[first + 1], modes.frequencies_hz[first],
                kFrequencyRelative * modes.frequencies_hz[first]);
    EXPECT_LT(std::abs(modes.shapes_p(1, first)), kZeroComponentTolerance);
  }
  for (int j = 0; j < kLegs; ++j) {
    support::report_measurement("configuration2_mode" + std::to_string(j + 1) + "_hz",
                                modes.frequencies_hz[j], "Hz (" + names[j] + ")");
  }
}

TEST(ModalTest, SingularDesignReportsAStatus) {
  // Every leg vertical (fixed joints straight below the motion joints): nothing resists a lateral
  // translation, so K is singular. A leg of zero stiffness does the same.
  Geometry<double> vertical = note_geometry(2);
  for (int i = 0; i < kLegs; ++i) {
    vertical.a_base[i] = vertical.r0_base(i);
    vertical.a_base[i].z() = 0;
  }
  const Model model = model_at(note_geometry(2), ReferencePoint::kCentreOfMass);
  const Mat6<double> stiffness_vertical =
      stiffness_matrix(nominal_jacobian(vertical, ReferencePoint::kCentreOfMass),
                       Vec6<double>(Vec6<double>::Constant(1e8)));
  Vec6<double> one_leg_missing = note_leg_stiffnesses(note_geometry(2));
  one_leg_missing[3] = 0;
  const Mat6<double> stiffness_missing = stiffness_matrix(
      nominal_jacobian(note_geometry(2), ReferencePoint::kCentreOfMass), one_leg_missing);
  for (const Mat6<double>& stiffness : {stiffness_vertical, stiffness_missing}) {
    const Modes modes = vibration_modes(stiffness, model.mass);
    EXPECT_EQ(modes.status, ModalStatus::kStiffnessNotPositiveDefinite);
    EXPECT_TRUE(modes.frequencies_hz.allFinite());
  }
}

TEST(ModalTest, NonPositiveMassReportsAStatus) {
  const Geometry<double> g = note_geometry(2);
  const Vec3<double> r_cm = base_point(g, ReferencePoint::kCentreOfMass);
  const Model model = model_at(g, ReferencePoint::kCentreOfMass);
  Mat3<double> flat = cylinder_inertia(g);
  flat(2, 2) = -1;
  for (const Mat6<double>& mass : {mass_matrix_at(0.0, cylinder_inertia(g), r_cm, r_cm),
                                   mass_matrix_at(kCameraMass, flat, r_cm, r_cm)}) {
    EXPECT_EQ(vibration_modes(model.stiffness, mass).status, ModalStatus::kMassNotPositiveDefinite);
  }
}

TEST(ModalTest, StatusMessagesAreDistinct) {
  const std::set<std::string> messages = {
      modal_status_message(ModalStatus::kOk),
      modal_status_message(ModalStatus::kStiffnessNotPositiveDefinite),
      modal_status_message(ModalStatus::kMassNotPositiveDefinite)};
  EXPECT_EQ(messages.size(), 3u);
}

template <int R, int C>
Eigen::Matrix<double, R, C> values(const Eigen::Matrix<Jet6, R, C>& m) {
  Eigen::Matrix<double, R, C> out;
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < C; ++j) out(i, j) = m(i, j).a;
  return out;
}

TEST(ModalTest, BuildersInstantiateWithJetAndDifferentiateTheLegStiffnesses) {
  // dK / dk_i = J^T e_i e_i^T J = row_i^T row_i, carried in derivative i.
  const Geometry<double> g = note_geometry(2);
  const Mat6<double> jacobian = nominal_jacobian(g, ReferencePoint::kFocalPlane);
  const Vec6<double> k = note_leg_stiffnesses(g);
  Vec6<Jet6> k_jet;
  for (int i = 0; i < kLegs; ++i) k_jet[i] = Jet6(k[i], i);
  const Mat6<Jet6> stiffness = stiffness_matrix<Jet6>(jacobian.cast<Jet6>(), k_jet);
  const Mat6<double> stiffness_double = stiffness_matrix(jacobian, k);
  const double scale = stiffness_double.cwiseAbs().maxCoeff();
  EXPECT_LT((values(stiffness) - stiffness_double).cwiseAbs().maxCoeff(), kJetRelative * scale);
  for (int i = 0; i < kLegs; ++i) {
    const Mat6<double> expected = jacobian.row(i).transpose() * jacobian.row(i);
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c)
        EXPECT_NEAR(stiffness(r, c).v[i], expected(r, c), kJetRelative * jacobian.squaredNorm());
  }

  const Vec3<double> r_cm = base_point(g, ReferencePoint::kCentreOfMass);
  const Vec3<double> r_fp = base_point(g, ReferencePoint::kFocalPlane);
  const Mat3<Jet6> inertia = solid_cylinder_inertia<Jet6>(
      Jet6(kCameraMass), Jet6(kCylinderRadius), Jet6(kCylinderHeight), Mat3<Jet6>::Identity());
  const Mat6<Jet6> mass = mass_matrix_at(Jet6(kCameraMass), inertia, r_cm.cast<Jet6>().eval(),
                                         r_fp.cast<Jet6>().eval());
  const Mat6<double> mass_double = model_at(g, ReferencePoint::kFocalPlane).mass;
  EXPECT_LT((values(mass) - mass_double).cwiseAbs().maxCoeff(),
            kJetRelative * mass_double.cwiseAbs().maxCoeff());
  EXPECT_LT((values(point_to_cm_transform<Jet6>(r_cm.cast<Jet6>(), r_fp.cast<Jet6>())) -
             point_to_cm_transform(r_cm, r_fp))
                .cwiseAbs()
                .maxCoeff(),
            kJetRelative);
}

}  // namespace
}  // namespace hexapod::modal_test
