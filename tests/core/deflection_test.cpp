// Verifies core/deflection.hpp (note Section 5, Figures 8-9): V g is the leg shortening through
// the inverse Jacobian and agrees with forward kinematics of the shortened legs; configuration 2 at
// the zenith moves only in focus, by the mean shortening times the z row sum of J_fp^-1; the
// closed-form extremes per axis equal a fine (theta, gamma) sweep over the full cap and restricted
// ranges; the extremes relative to the zenith; the focus move of Figure 9 for both configurations;
// how far the note's recipe for it is from the full recomputation; and Jet instantiation.
#include "hexapod/core/deflection.hpp"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "hexapod/core/forward_kinematics.hpp"
#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/ring_geometry.hpp"
#include "hexapod/core/rotation.hpp"
#include "hexapod/core/statics.hpp"
#include "hexapod/core/units.hpp"
#include "support/note_designs.hpp"
#include "support/orientation_sweep.hpp"
#include "support/test_report.hpp"

namespace hexapod::deflection_test {
namespace {

using support::note_geometry;

using support::make_range;
using support::Sweep;

using units::kArcsec;
using units::kDeg;
using units::kMm;
using units::kUm;
using Jet3 = ceres::Jet<double, 3>;

constexpr double kCameraMass = 3000;                           // kg, the note's DECam
const double kWeight = kCameraMass * units::kStandardGravity;  // N
constexpr double kFocusMove = 10 * kMm;                        // m, the note's Figure 9

// The step V g = D_p (-c (w U^T g)) against the product V: a few ulps of the ~1e-4 m values.
constexpr double kProductRoundoff = 1e-17;
// "Pure focus": x, y and the rotations at the zenith vanish by the three-fold symmetry, up to the
// rounding of J^-1 (~1e-16 of dz); 1e-9 of |dz| (rotations in rad against 1 m of lever) is safe.
constexpr double kPureFocusRatio = 1e-9;
// dz against sum_j D_zj * mean(dL): the same products summed in another order, ~1e-16 relative.
constexpr double kZenithFormulaRelative = 1e-12;
// Sweep spacing. On a grid with spacing delta in theta and gamma the nearest point is at most
// delta / sqrt(2) away on the sphere, so the grid maximum of u . g falls short of the true one by
// at most |u| delta^2 / 4: 3.0e-10 |u| at 0.002 deg.
constexpr double kSweepStep = 0.002 * kDeg;
constexpr double kSweepRelativeTolerance = 1e-9;
// "Never below the sweep": the closed form may only lose rounding.
constexpr double kNeverBelowRelative = 1e-12;
// The reported (theta, gamma) reproduces the extreme: rounding of a dot product of unit size.
constexpr double kOrientationRoundoff = 1e-14;
// First-order deflection against exact forward kinematics of the shortened legs: the neglected
// terms are ~|dx|^2 / (lever ~ 0.5 m) ~ (230 um)^2 / 0.5 m = 1e-7 m, under 1e-3 of the motion.
constexpr double kFirstOrderRelative = 1e-3;
// Jet value parts against double: the same arithmetic, a few ulps of ~1e-4.
constexpr double kJetRoundoff = 1e-17;

// The note's tolerances (Section 4, after Table 5): +-25 um lateral, +-5 um focus, +-1 arcsec
// tip and tilt (twist has none).
constexpr std::array<double, 5> kRfiTolerance = {25 * kUm, 25 * kUm, 5 * kUm, 1 * kArcsec,
                                                 1 * kArcsec};

const std::array<const char*, 6> kAxisNames = {"x", "y", "z", "theta_x", "theta_y", "theta_z"};

// um for translations, arcsec for rotations.
double to_field_units(int axis, double value) { return value / (axis < 3 ? kUm : kArcsec); }
const char* field_unit(int axis) { return axis < 3 ? "um" : "arcsec"; }

// Every leg a one-inch steel bar of its own length (note Section 5).
std::array<LegCompliance<double>, kLegs> note_legs() {
  std::array<LegCompliance<double>, kLegs> legs;
  legs.fill({200e9, units::kPi * std::pow(units::kInch / 2, 2), 0.0, 0.0, 0.0});
  return legs;
}

DeflectionMatrix<double> nominal_deflection(int which) {
  const Geometry<double> g = note_geometry(which);
  return deflection_matrix_at(g, g.base_T_platform_nominal, note_legs(),
                              ReferencePoint::kFocalPlane, kWeight);
}

const Sweep& full_cap_sweep() {
  static const Sweep sweep(OrientationRange{}, kSweepStep);
  return sweep;
}

// Every axis: the closed-form max and min within the sweep tolerance of the sweep's and never on
// the inner side of them, and the range and max_abs consistent with them.
void expect_extremes_match_sweep(const DeflectionMatrix<double>& v, const OrientationRange& range,
                                 const Sweep& sweep) {
  const std::array<AxisExtremes<double>, 6> extremes = deflection_extremes(v, range);
  for (int k = 0; k < 6; ++k) {
    SCOPED_TRACE(kAxisNames[k]);
    const Vec3<double> row = v.row(k).transpose();
    const double scale = row.norm();
    const double sweep_max = sweep.max_over(row), sweep_min = sweep.min_over(row);
    EXPECT_NEAR(extremes[k].max.value, sweep_max, kSweepRelativeTolerance * scale);
    EXPECT_NEAR(extremes[k].min.value, sweep_min, kSweepRelativeTolerance * scale);
    EXPECT_GE(extremes[k].max.value, sweep_max - kNeverBelowRelative * scale);
    EXPECT_LE(extremes[k].min.value, sweep_min + kNeverBelowRelative * scale);
    EXPECT_NEAR(extremes[k].range, sweep_max - sweep_min, 2 * kSweepRelativeTolerance * scale);
    EXPECT_NEAR(extremes[k].max_abs, std::max(sweep_max, -sweep_min),
                kSweepRelativeTolerance * scale);
  }
}

void report_extremes(const std::string& prefix, const std::array<AxisExtremes<double>, 6>& e) {
  for (int k = 0; k < 6; ++k) {
    support::report_measurement(prefix + "_range_" + kAxisNames[k], to_field_units(k, e[k].range),
                                field_unit(k));
  }
}

TEST(DeflectionTest, DeflectionIsTheLegShorteningThroughTheInverseJacobian) {
  // F = w U^T g, dL = -c F, dx = D_fp dL, step by step, against V g.
  std::mt19937 rng(5);
  std::normal_distribution<double> normal;
  const Geometry<double> g = note_geometry(2);
  const Mat6<double> d_fp = nominal_jacobian(g, ReferencePoint::kFocalPlane).inverse();
  const Eigen::Matrix<double, 3, 6> u = force_per_weight_vectors<double>(
      nominal_jacobian(g, ReferencePoint::kCentreOfMass).inverse());
  const Vec6<double> compliances =
      leg_compliances(note_legs(), leg_lengths(g, g.base_T_platform_nominal));
  const DeflectionMatrix<double> v = nominal_deflection(2);
  for (int n = 0; n < 20; ++n) {
    const Vec3<double> gravity = Vec3<double>(normal(rng), normal(rng), normal(rng)).normalized();
    const Vec6<double> forces = kWeight * forces_per_weight(u, gravity);
    const Vec6<double> shortening = -compliances.cwiseProduct(forces);
    EXPECT_LT((d_fp * shortening - v * gravity).cwiseAbs().maxCoeff(), kProductRoundoff);
  }
}

TEST(DeflectionTest, DeflectionAgreesWithForwardKinematicsOfTheCompressedLegs) {
  // Independent of the inverse Jacobian: the exact pose with legs L + dL, about the focal plane.
  const Geometry<double> g = note_geometry(2);
  const Vec3<double> fp = g.reference(ReferencePoint::kFocalPlane);
  const Eigen::Matrix<double, 3, 6> u = force_per_weight_vectors<double>(
      nominal_jacobian(g, ReferencePoint::kCentreOfMass).inverse());
  const Vec6<double> lengths = leg_lengths(g, g.base_T_platform_nominal);
  const Vec6<double> compliances = leg_compliances(note_legs(), lengths);
  const DeflectionMatrix<double> v = nominal_deflection(2);
  for (const auto& [theta, gamma] :
       {std::pair{0.0, 0.0}, std::pair{60 * kDeg, 40 * kDeg}, std::pair{90 * kDeg, 200 * kDeg}}) {
    const Vec3<double> gravity = gravity_direction(theta, gamma);
    const Vec6<double> shortening =
        -compliances.cwiseProduct(kWeight * forces_per_weight(u, gravity));
    const FkResult<double> fk =
        forward_kinematics(g, (lengths + shortening).eval(), g.base_T_platform_nominal);
    ASSERT_EQ(fk.status, FkStatus::kConverged);
    Vec3<double> dt;
    Mat3<double> rot;
    displacement_about(g, fp, fk.pose, &dt, &rot);
    Vec6<double> exact;
    exact << dt, tip_tilt_twist_angles(rot);
    const Vec6<double> linear = v * gravity;
    EXPECT_LT((exact - linear).cwiseAbs().maxCoeff(),
              kFirstOrderRelative * linear.cwiseAbs().maxCoeff())
        << theta / kDeg << " " << gamma / kDeg;
  }
}

TEST(DeflectionTest, Configuration2ZenithDeflectionIsPureFocus) {
  const Vec6<double> zenith = nominal_deflection(2) * Vec3<double>(0, 0, -1);
  for (const int k : {0, 1, 3, 4, 5})
    EXPECT_LT(std::abs(zenith[k]), kPureFocusRatio * std::abs(zenith[2])) << kAxisNames[k];
}

TEST(DeflectionTest, Configuration2ZenithFocusIsTheMeanShorteningTimesTheZRowSum) {
  // At the zenith all six legs carry the same load and have the same length, so every leg
  // shortens by the same dL and dz = (sum_j D_zj) dL (the note's "dz = 1.37 dL", Section 5).
  const Geometry<double> g = note_geometry(2);
  const Mat6<double> d_fp = nominal_jacobian(g, ReferencePoint::kFocalPlane).inverse();
  const Vec6<double> forces =
      kWeight * forces_per_weight(force_per_weight_vectors<double>(
                                      nominal_jacobian(g, ReferencePoint::kCentreOfMass).inverse()),
                                  Vec3<double>(0, 0, -1));
  const Vec6<double> compliances =
      leg_compliances(note_legs(), leg_lengths(g, g.base_T_platform_nominal));
  const double mean_shortening = (-compliances.cwiseProduct(forces)).mean();
  const double expected = d_fp.row(2).sum() * mean_shortening;
  const double dz = (nominal_deflection(2) * Vec3<double>(0, 0, -1))[2];
  EXPECT_NEAR(dz, expected, kZenithFormulaRelative * std::abs(expected));
  EXPECT_LT(dz, 0.0);  // the camera sinks towards the fixed ring
  support::report_measurement("configuration2_zenith_dz", dz / kUm, "um");
  support::report_measurement("configuration2_zenith_leg_shortening", mean_shortening / kUm, "um");
}

TEST(DeflectionTest, Configuration2ExtremesMatchSweepOverTheFullCap) {
  const DeflectionMatrix<double> v = nominal_deflection(2);
  expect_extremes_match_sweep(v, OrientationRange{}, full_cap_sweep());
  report_extremes("configuration2_deflection", deflection_extremes(v, OrientationRange{}));
}

TEST(DeflectionTest, Configuration2ExtremesMatchSweepOverRestrictedRanges) {
  const DeflectionMatrix<double> v = nominal_deflection(2);
  for (const OrientationRange& range :
       {make_range(20, 50, 30, 100), make_range(20, 50, 300, 420), make_range(0, 60, 150, 250)}) {
    SCOPED_TRACE(::testing::PrintToString(range.theta_max / kDeg) + " " +
                 ::testing::PrintToString(range.gamma_min / kDeg));
    expect_extremes_match_sweep(v, range, Sweep(range, kSweepStep));
  }
}

TEST(DeflectionTest, ReportedOrientationsReproduceTheExtremes) {
  const DeflectionMatrix<double> v = nominal_deflection(2);
  for (const OrientationRange& range : {OrientationRange{}, make_range(20, 50, 300, 420)}) {
    const std::array<AxisExtremes<double>, 6> extremes = deflection_extremes(v, range);
    for (int k = 0; k < 6; ++k) {
      const double scale = v.row(k).norm();
      for (const OrientationExtremum<double>& e : {extremes[k].max, extremes[k].min}) {
        EXPECT_NEAR(v.row(k).dot(gravity_direction(e.theta, e.gamma)), e.value,
                    kOrientationRoundoff * scale)
            << kAxisNames[k];
      }
    }
  }
}

TEST(DeflectionTest, RelativeExtremesShiftByTheReferenceAndKeepTheRange) {
  const DeflectionMatrix<double> v = nominal_deflection(2);
  const OrientationRange range = make_range(0, 60, 30, 100);
  const std::array<AxisExtremes<double>, 6> absolute = deflection_extremes(v, range);
  for (const Vec3<double>& reference :
       {Vec3<double>(0, 0, -1), gravity_direction(30 * kDeg, 45 * kDeg)}) {
    const std::array<AxisExtremes<double>, 6> relative =
        deflection_extremes_relative(v, range, reference);
    const Vec6<double> at_reference = v * reference;
    for (int k = 0; k < 6; ++k) {
      const double scale = v.row(k).norm();
      EXPECT_NEAR(relative[k].max.value, absolute[k].max.value - at_reference[k],
                  kOrientationRoundoff * scale);
      EXPECT_NEAR(relative[k].min.value, absolute[k].min.value - at_reference[k],
                  kOrientationRoundoff * scale);
      EXPECT_NEAR(relative[k].range, absolute[k].range, kOrientationRoundoff * scale);
      EXPECT_EQ(relative[k].max.theta, absolute[k].max.theta);
      EXPECT_EQ(relative[k].max.gamma, absolute[k].max.gamma);
    }
  }
  // The default reference is the zenith: focus is then never below where it was aligned.
  EXPECT_NEAR(deflection_extremes_relative(v, range)[2].min.value, 0.0,
              kOrientationRoundoff * v.row(2).norm());
}

TEST(DeflectionTest, Configuration2DeflectionExceedsTheRfiTolerances) {
  // The note (Figure 8): the displacements "exceed our specifications by at least an order of
  // magnitude". Measured from the zenith alignment over the full cap: focus 12x, tip and tilt 20x,
  // but lateral 9.1x, just short of ten.
  const std::array<AxisExtremes<double>, 6> extremes =
      deflection_extremes_relative(nominal_deflection(2), OrientationRange{});
  for (int k = 0; k < 5; ++k) {
    const double ratio = extremes[k].max_abs / kRfiTolerance[k];
    support::report_measurement(
        std::string("configuration2_deflection_over_tolerance_") + kAxisNames[k], ratio, "");
    EXPECT_GT(ratio, k < 2 ? 9.0 : 10.0) << kAxisNames[k];
  }
  EXPECT_LT(extremes[0].max_abs / kRfiTolerance[0], 10.0);
}

TEST(DeflectionTest, FocusMoveExtremesMatchSweep) {
  for (const int which : {1, 2}) {
    SCOPED_TRACE(which);
    const DeflectionMatrix<double> change = focus_move_deflection_matrix(
        note_geometry(which), note_legs(), ReferencePoint::kFocalPlane, kWeight, kFocusMove);
    expect_extremes_match_sweep(change, OrientationRange{}, full_cap_sweep());
  }
}

TEST(DeflectionTest, FocusMoveIsWellWithinTheRfiTolerances) {
  // The note (Figure 9, configuration 1): "all motions are well within specifications".
  constexpr double kWellWithin = 0.25;  // at most a quarter of each tolerance
  for (const int which : {1, 2}) {
    const std::array<AxisExtremes<double>, 6> extremes =
        deflection_extremes(focus_move_deflection_matrix(note_geometry(which), note_legs(),
                                                         ReferencePoint::kFocalPlane, kWeight),
                            OrientationRange{});
    for (int k = 0; k < 6; ++k) {
      support::report_measurement(
          "configuration" + std::to_string(which) + "_focus_move_max_abs_" + kAxisNames[k],
          to_field_units(k, extremes[k].max_abs), field_unit(k));
      if (k < 5) {
        EXPECT_LT(extremes[k].max_abs, kWellWithin * kRfiTolerance[k]) << kAxisNames[k];
      }
    }
  }
}

TEST(DeflectionTest, FocusMoveIsTheChangeOfTheDeflectionBetweenTheTwoPoses) {
  const Geometry<double> g = note_geometry(1);
  const Pose<double> moved =
      pose_about(g, g.reference(ReferencePoint::kMotionPlate), Vec3<double>(0, 0, kFocusMove),
                 Mat3<double>(Mat3<double>::Identity()));
  const DeflectionMatrix<double> expected =
      deflection_matrix_at(g, moved, note_legs(), ReferencePoint::kFocalPlane, kWeight) -
      nominal_deflection(1);
  EXPECT_LT((focus_move_deflection_matrix(g, note_legs(), ReferencePoint::kFocalPlane, kWeight) -
             expected)
                .cwiseAbs()
                .maxCoeff(),
            kProductRoundoff);
}

// The note's recipe for Figure 9: the change of the loads only, through the nominal Eq. 17 with
// the nominal compliances.
DeflectionMatrix<double> note_focus_move(const Geometry<double>& g, double focus_move) {
  const auto cm = ReferencePoint::kCentreOfMass, fp = ReferencePoint::kFocalPlane;
  const Pose<double> moved = pose_about(g, g.reference(fp), Vec3<double>(0, 0, focus_move),
                                        Mat3<double>(Mat3<double>::Identity()));
  const Eigen::Matrix<double, 3, 6> load_change =
      force_per_weight_vectors<double>(length_jacobian(g, moved, g.reference(cm)).inverse()) -
      force_per_weight_vectors<double>(nominal_jacobian(g, cm).inverse());
  return deflection_matrix<double>(
      nominal_jacobian(g, fp).inverse(),
      leg_compliances(note_legs(), leg_lengths(g, g.base_T_platform_nominal)), load_change,
      kWeight);
}

TEST(DeflectionTest, NoteRecipeForTheFocusMoveMissesAFirstOrderTerm) {
  // The recipe leaves out the change of J_fp and of the leg lengths (compliances), a term linear
  // in d like the focus move itself: halving d halves the difference (a second-order term would
  // quarter it: ratio 4). The d^2 remainder moves the ratio off 2 by up to 6 % (measured 2.02 in
  // x, 2.11 in tip and tilt).
  constexpr double kFirstOrderRatioTolerance = 0.25;
  const Geometry<double> g = note_geometry(2);
  const auto difference = [&](double d) {
    return deflection_extremes(
        DeflectionMatrix<double>(
            focus_move_deflection_matrix(g, note_legs(), ReferencePoint::kFocalPlane, kWeight, d) -
            note_focus_move(g, d)),
        OrientationRange{});
  };
  const std::array<AxisExtremes<double>, 6> full = difference(kFocusMove);
  const std::array<AxisExtremes<double>, 6> half = difference(kFocusMove / 2);
  const std::array<AxisExtremes<double>, 6> focus_move =
      deflection_extremes(focus_move_deflection_matrix(g, note_legs(), ReferencePoint::kFocalPlane,
                                                       kWeight, kFocusMove),
                          OrientationRange{});
  for (int k = 0; k < 5; ++k) {
    EXPECT_NEAR(full[k].max_abs / half[k].max_abs, 2.0, kFirstOrderRatioTolerance) << kAxisNames[k];
    support::report_measurement(
        std::string("configuration2_note_recipe_error_over_range_") + kAxisNames[k],
        full[k].max_abs / focus_move[k].range, "");
  }
}

template <int R, int C>
Eigen::Matrix<double, R, C> values(const Eigen::Matrix<Jet3, R, C>& m) {
  Eigen::Matrix<double, R, C> out;
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < C; ++j) out(i, j) = m(i, j).a;
  return out;
}

TEST(DeflectionTest, InstantiatesWithJetAndDifferentiatesTheWeight) {
  // V is linear in w: dV/dw = V / w, carried in the first derivative.
  const Geometry<double> g = note_geometry(2);
  const Geometry<Jet3> gj = g.cast<Jet3>();
  const std::array<LegCompliance<double>, kLegs> legs_double = note_legs();
  std::array<LegCompliance<Jet3>, kLegs> legs;
  for (int i = 0; i < kLegs; ++i) {
    const LegCompliance<double>& leg = legs_double[i];
    legs[i] = {Jet3(leg.modulus), Jet3(leg.area), Jet3(leg.axial_stiffness),
               Jet3(leg.joint_compliance), Jet3(leg.actuator_compliance)};
  }
  const Jet3 weight(kWeight, 0);
  const DeflectionMatrix<Jet3> v = deflection_matrix_at(gj, gj.base_T_platform_nominal, legs,
                                                        ReferencePoint::kFocalPlane, weight);
  const DeflectionMatrix<double> v_double = nominal_deflection(2);
  EXPECT_LT((values(v) - v_double).cwiseAbs().maxCoeff(), kJetRoundoff);
  for (int k = 0; k < 6; ++k)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(v(k, j).v[0] * kWeight, v_double(k, j), kJetRoundoff);

  const DeflectionMatrix<Jet3> change =
      focus_move_deflection_matrix(gj, legs, ReferencePoint::kFocalPlane, weight, Jet3(kFocusMove));
  EXPECT_LT((values(change) -
             focus_move_deflection_matrix(g, note_legs(), ReferencePoint::kFocalPlane, kWeight))
                .cwiseAbs()
                .maxCoeff(),
            kJetRoundoff);

  const std::array<AxisExtremes<Jet3>, 6> extremes = deflection_extremes(v, OrientationRange{});
  const std::array<AxisExtremes<Jet3>, 6> relative =
      deflection_extremes_relative(v, OrientationRange{});
  const std::array<AxisExtremes<double>, 6> extremes_double =
      deflection_extremes(v_double, OrientationRange{});
  for (int k = 0; k < 6; ++k) {
    EXPECT_NEAR(extremes[k].range.a, extremes_double[k].range, kJetRoundoff);
    EXPECT_NEAR(extremes[k].max_abs.a, extremes_double[k].max_abs, kJetRoundoff);
    EXPECT_NEAR(relative[k].range.a, extremes_double[k].range, kJetRoundoff);
  }
}

}  // namespace
}  // namespace hexapod::deflection_test
