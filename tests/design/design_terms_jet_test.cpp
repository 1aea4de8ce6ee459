// The optimizer's terms (src/hexapod/design/design_terms.hpp, design_terms_jet.hpp): every group's
// value equals the analysis's own computation of the same quantity, and every group's Jet gradient
// equals central differences, for both parametrisations; the isotropy defect vanishes at the
// closed-form orthogonal-leg geometry.
#include "hexapod/design/design_terms_jet.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "hexapod/analysis/analysis.hpp"
#include "hexapod/analysis/check.hpp"
#include "hexapod/analysis/elastic.hpp"
#include "hexapod/analysis/range_of_motion.hpp"
#include "hexapod/core/condition.hpp"
#include "hexapod/core/resolution.hpp"
#include "hexapod/design/design_nlp.hpp"
#include "hexapod/design/design_terms.hpp"
#include "hexapod/io/design_loader.hpp"
#include "hexapod/io/requirements_loader.hpp"

namespace hexapod::design_terms_jet_test {
namespace {

const std::string kSource = HEXAPOD_SOURCE_DIR;

// Same formulas, the same double arithmetic in another order: a few hundred ulps.
constexpr double kSameComputation = 1e-10;
// Central differences, h = 1e-6 in m or rad on values of order 1: truncation h^2 |f'''| ~ 1e-11
// (1e-7 where the smoothed |x| of h_a has curvature 1 / kAbsSmoothing), rounding eps / h ~ 1e-10.
constexpr double kStep = 1e-6;
constexpr double kCentralDifference = 2e-6;
constexpr double kDeflectionRounding = 1e-7;  // of the value, for the deflection measures

struct Fixture {
  Design design = io::load_design_file(kSource + "/configs/decam-configuration-2.yaml");
  Requirements requirements =
      io::load_requirements_file(kSource + "/configs/requirements/decam-rfi.yaml");
};

TermSetup everything(Parametrization p, const Fixture& f) {
  ProblemSpec spec;
  spec.parametrization = p;
  spec.objective.terms = {{Metric::kMaxForcePerWeight, 1}, {Metric::kAllowedStep, 1},
                          {Metric::kFirstMode, 1},         {Metric::kStrokeUse, 1},
                          {Metric::kIsotropyDefect, 1},    {Metric::kMaxDeflection, 1},
                          {Metric::kFocusMoveChange, 1},   {Metric::kConditioning, 1}};
  // The DECam deflection is corrected: the correction constraint, not the deflection one.
  for (int k = 0; k <= static_cast<int>(ConstraintFamily::kFocusMove); ++k)
    if (static_cast<ConstraintFamily>(k) != ConstraintFamily::kDeflection)
      spec.constraints.push_back(static_cast<ConstraintFamily>(k));
  return term_setup(spec, f.design, f.requirements);
}

TEST(DesignTerms, ValuesEqualTheAnalysis) {
  const Fixture f;
  TermSetup s = everything(Parametrization::kSymmetric, f);
  s.exact = true;
  TermPieces<double> pieces;
  ASSERT_TRUE(evaluate_terms<double>(
      s, values_from_rings(Parametrization::kSymmetric, *f.design.rings), &pieces));

  AnalysisOptions options;
  options.tolerances.half_width = f.requirements.tolerances->half_width;
  options.orientations = f.requirements.orientations.range;
  const Analysis a = analyze(f.design.geometry, options);
  const std::vector<double>& force = pieces[TermGroup::kForcePerWeight];
  ASSERT_EQ(force.size(), 6u);
  for (int i = 0; i < kLegs; ++i)
    EXPECT_NEAR(force[i], a.forces.by_leg[i].max_abs_per_weight, kSameComputation) << i;

  // Allowed steps at the nominal pose: the first five pieces (x, y, z, theta_x, theta_y).
  const std::vector<double>& step = pieces[TermGroup::kAllowedStep];
  ASSERT_EQ(step.size(), 5u * s.displacements.size());
  for (int k = 0; k < 5; ++k)
    EXPECT_NEAR(step[k] / *a.steps.allowed_step[k], 1, kSameComputation) << kAxisNames[k];

  const ElasticAnalysis e = analyze_elastic(f.design);
  const std::vector<double>& frequency = pieces[TermGroup::kFrequency];
  for (int m = 0; m < 6; ++m)
    EXPECT_NEAR(frequency[m] / e.modal->modes.frequencies_hz[m], 1, kSameComputation) << m;

  // Every corner against the range-of-motion evaluator.
  const MotionEvaluator evaluator(
      f.design.geometry, s.plane,
      motion_limits(f.design.geometry, f.requirements, f.design.payload.mass));
  const Vec6<double> nominal = a.leg_lengths;
  for (std::size_t k = 0; k < s.displacements.size(); ++k) {
    const PoseEvaluation pose = evaluator.evaluate(s.displacements[k]);
    for (int i = 0; i < kLegs; ++i) {
      const double span = f.requirements.stroke->max[i] - f.requirements.stroke->min[i];
      EXPECT_NEAR(pieces[TermGroup::kStroke][6 * k + i] * span, pose.leg_lengths[i] - nominal[i],
                  kSameComputation);
      const double cone = 1 - std::cos(f.requirements.joint_cone->half_angle);
      EXPECT_NEAR(pieces[TermGroup::kJointAngle][12 * k + 2 * i] * cone,
                  1 - std::cos(pose.base_joint_angles[i]), kSameComputation);
      EXPECT_NEAR(pieces[TermGroup::kJointAngle][12 * k + 2 * i + 1] * cone,
                  1 - std::cos(pose.platform_joint_angles[i]), kSameComputation);
    }
    double least_gap = 1e9;
    for (int q = 0; q < 15; ++q)
      least_gap = std::min(least_gap, pieces[TermGroup::kClearance][15 * k + q]);
    const double mean_diameter = f.requirements.clearance->leg_diameter[0];  // all equal here
    EXPECT_NEAR(least_gap * mean_diameter, pose.min_gap, kSameComputation) << "corner " << k;
    EXPECT_NEAR(pieces[TermGroup::kConditioning][k] * s.max_condition / pose.condition, 1, 1e-3)
        << "corner " << k << " (the evaluator's value is a bound within 0.1 %)";
    double worst_load = 0;
    for (int i = 0; i < kLegs; ++i)
      worst_load = std::max(worst_load, pieces[TermGroup::kLoad][6 * k + i]);
    EXPECT_NEAR(worst_load * s.load_rating / s.weight, pose.max_force_per_weight, kSameComputation);
    for (int a_k = 0; a_k < 5; ++a_k)
      EXPECT_NEAR(pieces[TermGroup::kResolution][5 * k + a_k] * 2 *
                      *f.requirements.tolerances->half_width[a_k] / s.step,
                  pose.h_per_S_L[a_k], kSameComputation);
  }
}

// Every piece of every group: the Jet gradient against central differences in each value.
void expect_gradients_match(const TermSetup& s, const std::vector<double>& values,
                            const std::string& what) {
  std::vector<int> all(values.size());
  for (std::size_t j = 0; j < all.size(); ++j) all[j] = static_cast<int>(j);
  TermDerivatives d;
  ASSERT_TRUE(evaluate_terms_with_gradients(s, values, all, &d)) << what;
  TermPieces<double> plain;
  ASSERT_TRUE(evaluate_terms<double>(s, values, &plain));
  const int n = static_cast<int>(values.size());
  double deflection = 0;  // |V| as the largest max_deflection piece (the measure's kind)
  for (double piece : plain[TermGroup::kMaxDeflection])
    deflection = std::max(deflection, std::abs(piece));
  for (int g = 0; g < kTermGroups; ++g)
    for (std::size_t q = 0; q < plain.groups[g].size(); ++q)
      EXPECT_NEAR(d.values.groups[g][q], plain.groups[g][q],
                  kSameComputation * std::max(1.0, std::abs(plain.groups[g][q])))
          << what << " group " << g;
  for (int j = 0; j < n; ++j) {
    std::vector<double> up = values, down = values;
    up[j] += kStep;
    down[j] -= kStep;
    TermPieces<double> hi, lo;
    ASSERT_TRUE(evaluate_terms<double>(s, up, &hi));
    ASSERT_TRUE(evaluate_terms<double>(s, down, &lo));
    for (int g = 0; g < kTermGroups; ++g) {
      for (std::size_t q = 0; q < plain.groups[g].size(); ++q) {
        const double numeric = (hi.groups[g][q] - lo.groups[g][q]) / (2 * kStep);
        const double exact = d.gradients[g][q * n + j];
        const double scale = std::max(1.0, std::abs(plain.groups[g][q]));
        // allowed_step is in m (~1e-6): compare relative to its value. The deflection measures
        // (m or rad, 1e-9 to 1e-3) come out of the LU solves behind V with a relative rounding
        // error of about 1e-14 of V, so the differences carry 1e-14 |V| / h = 1e-8 |V| (the
        // focus-move change is a difference of two V): allow ten times that.
        const bool measure = g == static_cast<int>(TermGroup::kMaxDeflection) ||
                             g == static_cast<int>(TermGroup::kFocusMoveChange);
        const double tolerance =
            measure ? kDeflectionRounding * std::max(std::abs(plain.groups[g][q]), deflection)
                    : (g == static_cast<int>(TermGroup::kAllowedStep) ? 1e-6 * scale : scale) *
                          kCentralDifference;
        EXPECT_NEAR(exact, numeric, std::max(tolerance, kCentralDifference * std::abs(numeric)))
            << what << ": group " << g << " piece " << q << " d/d "
            << design_variables(s.basis.parametrization)[j].name;
      }
    }
  }
}

// The check row `id`'s achieved value.
double achieved(const CheckResult& check, const std::string& id) {
  for (const CheckRow& row : check.rows)
    if (row.id == id) return row.achieved.value();
  ADD_FAILURE() << "no check row " << id;
  return 0;
}

double worst_of(const std::vector<double>& pieces) {
  return *std::max_element(pieces.begin(), pieces.end());
}

// The deflection groups against the check's rows: the largest of each axis's two pieces times
// its limit is the row's value; a one-axis measure is the same number; the lateral and tilt
// measures are the worst length on a fine grid of orientations, from above within the grid's
// error.
void expect_deflection_terms_equal_the_check(const Fixture& f, ConstraintFamily family,
                                             const std::string& row_prefix) {
  ProblemSpec spec;
  spec.objective.terms = {{Metric::kMaxDeflection, 1}, {Metric::kFocusMoveChange, 1}};
  spec.constraints = {family, ConstraintFamily::kFocusMove};
  const CheckResult check = run_check(f.design, f.requirements);
  const std::vector<double> values =
      values_from_rings(Parametrization::kSymmetric, *f.design.rings);
  for (int k = 0; k < 6; ++k) {
    spec.deflection.axes = DeflectionAxes::kWeighted;
    spec.deflection.weights = {};
    spec.deflection.weights[k] = 1;
    TermSetup s = term_setup(spec, f.design, f.requirements);
    s.exact = true;
    TermPieces<double> pieces;
    ASSERT_TRUE(evaluate_terms<double>(s, values, &pieces));
    const std::vector<double>& limited = pieces[family_group(family)];
    int q = 0;
    for (int a = 0; a < k; ++a) q += s.deflection_limit[a] ? 2 : 0;
    if (s.deflection_limit[k]) {
      const double row = achieved(check, row_prefix + kAxisNames[k]);
      EXPECT_NEAR(std::max(limited[q], limited[q + 1]) * *s.deflection_limit[k] / row, 1,
                  kSameComputation)
          << kAxisNames[k];
      EXPECT_NEAR(worst_of(pieces[TermGroup::kMaxDeflection]) / row, 1, kSameComputation)
          << kAxisNames[k];
    }
    q = 0;
    for (int a = 0; a < k; ++a) q += s.focus_limit[a] ? 2 : 0;
    if (s.focus_limit[k]) {
      const std::vector<double>& focus = pieces[TermGroup::kFocusMove];
      const double row = achieved(check, std::string("focus_move.") + kAxisNames[k]);
      EXPECT_NEAR(std::max(focus[q], focus[q + 1]) * *s.focus_limit[k] / row, 1, kSameComputation)
          << kAxisNames[k];
      EXPECT_NEAR(worst_of(pieces[TermGroup::kFocusMoveChange]) / row, 1, kSameComputation)
          << kAxisNames[k];
    }
  }
  // The pairs on a grid of 0.25 deg in theta and gamma.
  const ElasticAnalysis e = analyze_elastic(f.design);
  const Vec3<double> g_ref = gravity_direction(f.requirements.deflection->aligned_theta,
                                               f.requirements.deflection->aligned_gamma);
  for (const DeflectionAxes axes : {DeflectionAxes::kLateral, DeflectionAxes::kTilt}) {
    spec.deflection.axes = axes;
    TermSetup s = term_setup(spec, f.design, f.requirements);
    s.exact = true;
    TermPieces<double> pieces;
    ASSERT_TRUE(evaluate_terms<double>(s, values, &pieces));
    const int a = axes == DeflectionAxes::kTilt ? 3 : 0;
    double grid = 0;
    const DeflectionMatrix<double>& v = e.gravity->matrix;
    for (int i = 0; i <= 360; ++i)
      for (int j = 0; j < 1440; ++j) {
        const Vec3<double> g = gravity_direction(i * 0.25 * units::kDeg, j * 0.25 * units::kDeg);
        const Vec6<double> dx = v * (g - g_ref);
        grid = std::max(grid, std::hypot(dx[a], dx[a + 1]));
      }
    const double worst = pieces[TermGroup::kMaxDeflection].back();
    EXPECT_EQ(worst, worst_of(pieces[TermGroup::kMaxDeflection])) << "the last piece is the worst";
    // The grid misses the worst by at most |grad| x the half diagonal, 2 x |V| x 0.18 deg.
    EXPECT_GE(worst, grid * (1 - 1e-12));
    EXPECT_LE(worst, grid + 2 * v.row(a).norm() * 0.18 * units::kDeg +
                         2 * v.row(a + 1).norm() * 0.18 * units::kDeg);
  }
}

TEST(DesignTerms, DeflectionTermsEqualTheCheckRows) {
  Fixture f;  // corrected: the correction rows, limits from the range of motion
  expect_deflection_terms_equal_the_check(f, ConstraintFamily::kCorrection, "correction.");
  f.requirements.deflection->corrected = false;
  f.requirements.deflection->limit = {100e-6, 100e-6, 20e-6, 10e-6, 10e-6, std::nullopt};
  f.requirements.deflection->aligned_theta = 30 * units::kDeg;  // not at the zenith
  f.requirements.deflection->aligned_gamma = 50 * units::kDeg;
  f.requirements.focus_move->limit[2] = 3e-6;
  expect_deflection_terms_equal_the_check(f, ConstraintFamily::kDeflection, "deflection.");
}

TEST(DesignTerms, ConditioningMetricIsTheConstraintUnscaled) {
  const Fixture f;
  TermSetup s = everything(Parametrization::kSymmetric, f);
  TermPieces<double> pieces;
  ASSERT_TRUE(evaluate_terms<double>(
      s, values_from_rings(Parametrization::kSymmetric, *f.design.rings), &pieces));
  const std::vector<double>& metric = pieces[TermGroup::kConditionNumber];
  ASSERT_EQ(metric.size(), s.displacements.size());
  for (std::size_t k = 0; k < metric.size(); ++k)
    EXPECT_EQ(metric[k] / s.max_condition, pieces[TermGroup::kConditioning][k]) << k;
}

// The metrics of one axis or one mode and the leg lengths (every part: each group computes all).
ProblemSpec axis_and_mode_metrics(Parametrization p, bool spacing) {
  ProblemSpec spec;
  spec.parametrization = p;
  spec.objective.terms = {{Metric::h_per_step(0), 1},
                          {Metric::sigma_per_step(3), 1},
                          {Metric::mode_frequency(2), 1},
                          {Metric::kMaxLegLength, 1}};
  if (spacing) spec.objective.terms.push_back({Metric::kModeSpacing, 1});
  return spec;
}

TEST(DesignTerms, AxisAndModeMetricsEqualTheAnalysis) {
  const Fixture f;
  TermSetup s = term_setup(axis_and_mode_metrics(Parametrization::kSymmetric, true), f.design,
                           f.requirements);
  s.exact = true;
  ASSERT_EQ(s.plane, ReferencePoint::kFocalPlane);
  TermPieces<double> pieces;
  ASSERT_TRUE(evaluate_terms<double>(
      s, values_from_rings(Parametrization::kSymmetric, *f.design.rings), &pieces));
  const std::vector<double>& h = pieces[TermGroup::kHPerStep];
  const std::vector<double>& sigma = pieces[TermGroup::kSigmaPerStep];
  const std::vector<double>& length = pieces[TermGroup::kMaxLegLength];
  ASSERT_EQ(h.size(), 6 * s.displacements.size());
  ASSERT_EQ(sigma.size(), 6 * s.displacements.size());
  ASSERT_EQ(length.size(), 6 * s.displacements.size());

  // The nominal pose against analyze's focal plane (the note's um/um and arcsec/um: the rotation
  // rows times (1 arcsec in rad) / (1 um in m) are rad/m).
  const Analysis a = analyze(f.design.geometry, AnalysisOptions{});
  for (int k = 0; k < 6; ++k) {
    const double to_si = k < 3 ? 1.0 : kUmPerArcsecPerM;
    EXPECT_NEAR(h[k] / (a.focal_plane.h_per_S_L[k] * to_si), 1, kSameComputation) << k;
    EXPECT_NEAR(sigma[k] / (a.focal_plane.sigma_per_sigma_L[k] * to_si), 1, kSameComputation) << k;
    EXPECT_NEAR(length[k], a.leg_lengths[k], kSameComputation) << k;
  }
  // Every corner against the range-of-motion evaluator of check.
  const MotionEvaluator evaluator(
      f.design.geometry, s.plane,
      motion_limits(f.design.geometry, f.requirements, f.design.payload.mass));
  double worst_theta_x = 0, longest = 0;
  for (std::size_t k = 0; k < s.displacements.size(); ++k) {
    const PoseEvaluation pose = evaluator.evaluate(s.displacements[k]);
    for (int i = 0; i < 6; ++i) {
      EXPECT_NEAR(h[6 * k + i] / pose.h_per_S_L[i], 1, kSameComputation) << "corner " << k;
      EXPECT_NEAR(length[6 * k + i], pose.leg_lengths[i], kSameComputation) << "corner " << k;
      longest = std::max(longest, pose.leg_lengths[i]);
    }
    worst_theta_x = std::max(worst_theta_x, pose.h_per_S_L[3]);
  }
  // The metric h_per_S_L.theta_x is the worst of its axis's pieces over the poses.
  const std::vector<double> theta_x = metric_pieces(Metric::h_per_step(3), s, pieces);
  ASSERT_EQ(theta_x.size(), s.displacements.size());
  EXPECT_NEAR(worst_piece(Metric::h_per_step(3), theta_x) / worst_theta_x, 1, kSameComputation);
  EXPECT_NEAR(worst_piece(Metric::kMaxLegLength, length), longest, kSameComputation);

  // The modes against analyze_elastic: each frequency, and the relative gaps between them (the
  // symmetric design's lateral and tilt pairs are degenerate: those gaps are zero, to rounding).
  const ElasticAnalysis e = analyze_elastic(f.design);
  const Vec6<double>& hz = e.modal->modes.frequencies_hz;
  const std::vector<double>& frequency = pieces[TermGroup::kModeFrequency];
  const std::vector<double>& gap = pieces[TermGroup::kModeSpacing];
  ASSERT_EQ(gap.size(), 5u);
  for (int m = 0; m < 6; ++m) EXPECT_NEAR(frequency[m] / hz[m], 1, kSameComputation) << m;
  for (int m = 0; m < 5; ++m)
    EXPECT_NEAR(gap[m], (hz[m + 1] - hz[m]) / hz[m], kSameComputation) << "modes " << m + 1;
  const std::vector<double> third = metric_pieces(Metric::mode_frequency(2), s, pieces);
  ASSERT_EQ(third.size(), 1u);
  EXPECT_NEAR(third[0] / hz[2], 1, kSameComputation);
  EXPECT_NEAR(*std::min_element(gap.begin(), gap.end()), 0, 1e-8)
      << "a degenerate pair: the smallest gap is 0";
}

TEST(DesignTerms, AxisAndModeGradientsEqualCentralDifferences) {
  const Fixture f;
  // Without mode_spacing on the symmetric designs: their degenerate mode pairs have no gap
  // derivative (docs/optimization.md); h, sigma, the frequencies and the lengths are smooth.
  const TermSetup symmetric = term_setup(axis_and_mode_metrics(Parametrization::kSymmetric, false),
                                         f.design, f.requirements);
  std::vector<double> values = values_from_rings(Parametrization::kSymmetric, *f.design.rings);
  expect_gradients_match(symmetric, values, "configuration 2");
  values[0] *= 0.93;
  values[3] *= 1.07;
  values[4] += 0.05;
  expect_gradients_match(symmetric, values, "a perturbed symmetric design");
  // Every new metric, mode_spacing included, where no two modes coincide: the asymmetric design
  // splits the pairs (its smallest relative gap is checked to be well above the cluster width).
  const TermSetup free =
      term_setup(axis_and_mode_metrics(Parametrization::kFree, true), f.design, f.requirements);
  std::vector<double> asymmetric = values_from_rings(Parametrization::kFree, *f.design.rings);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> jitter(-0.02, 0.02);
  for (int j = 4; j < 16; ++j) asymmetric[j] += jitter(random);
  TermPieces<double> pieces;
  ASSERT_TRUE(evaluate_terms<double>(free, asymmetric, &pieces));
  const std::vector<double>& gap = pieces[TermGroup::kModeSpacing];
  EXPECT_GT(*std::min_element(gap.begin(), gap.end()), 1e-4);
  expect_gradients_match(free, asymmetric, "an asymmetric design");
}

TEST(DesignTerms, SymmetricGradientsEqualCentralDifferences) {
  const Fixture f;
  const TermSetup s = everything(Parametrization::kSymmetric, f);
  std::vector<double> values = values_from_rings(Parametrization::kSymmetric, *f.design.rings);
  expect_gradients_match(s, values, "configuration 2");
  values[0] *= 0.93;  // r
  values[3] *= 1.07;  // A'
  values[4] += 0.05;  // motion pair half angle
  values[6] += 0.03;  // fixed pair offset
  expect_gradients_match(s, values, "a perturbed symmetric design");
}

TEST(DesignTerms, FreeGradientsEqualCentralDifferences) {
  const Fixture f;
  const TermSetup s = everything(Parametrization::kFree, f);
  std::vector<double> values = values_from_rings(Parametrization::kFree, *f.design.rings);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> jitter(-0.02, 0.02);
  for (int j = 4; j < 16; ++j) values[j] += jitter(random);  // break the symmetry
  expect_gradients_match(s, values, "an asymmetric design");
}

TEST(DesignTerms, JointGradientsEqualCentralDifferences) {
  // The ring design taken as its joints: every joint coordinate and the nominal position, moved
  // off the rings by a few mm so that no symmetry hides a wrong column.
  const Fixture f;
  const TermSetup s = everything(Parametrization::kJoints, f);
  std::vector<double> values = values_of_design(Parametrization::kJoints, f.design);
  ASSERT_EQ(values.size(), design_variables(Parametrization::kJoints).size());
  std::mt19937 random(5);
  std::uniform_real_distribution<double> jitter(-0.004, 0.004);  // m
  for (double& v : values) v += jitter(random);
  expect_gradients_match(s, values, "an asymmetric joint design");
}

TEST(DesignTerms, SymmetricJointGradientsEqualCentralDifferences) {
  const Fixture f;
  const TermSetup s = everything(Parametrization::kSymmetricJoints, f);
  std::vector<double> values = values_of_design(Parametrization::kSymmetricJoints, f.design);
  std::mt19937 random(9);
  std::uniform_real_distribution<double> jitter(-0.004, 0.004);  // m
  for (double& v : values) v += jitter(random);
  expect_gradients_match(s, values, "a perturbed three-fold symmetric joint design");
}

TEST(DesignTerms, DeflectionMeasureGradientsEqualCentralDifferences) {
  Fixture f;  // uncorrected, aligned away from the zenith
  f.requirements.deflection->corrected = false;
  f.requirements.deflection->limit = {100e-6, 100e-6, 20e-6, 10e-6, 10e-6, std::nullopt};
  f.requirements.deflection->aligned_theta = 30 * units::kDeg;
  f.requirements.deflection->aligned_gamma = 50 * units::kDeg;
  ProblemSpec spec;
  spec.parametrization = Parametrization::kFree;
  spec.objective.terms = {{Metric::kMaxDeflection, 1}, {Metric::kFocusMoveChange, 1}};
  spec.constraints = {ConstraintFamily::kDeflection, ConstraintFamily::kFocusMove};
  std::vector<double> values = values_from_rings(Parametrization::kFree, *f.design.rings);
  std::mt19937 random(11);
  std::uniform_real_distribution<double> jitter(-0.02, 0.02);
  for (int j = 4; j < 16; ++j) values[j] += jitter(random);
  spec.deflection.axes = DeflectionAxes::kTilt;
  expect_gradients_match(term_setup(spec, f.design, f.requirements), values, "tilt");
  spec.deflection = {DeflectionAxes::kWeighted, {2, 0, 1, 0, 0, 0}, true};
  expect_gradients_match(term_setup(spec, f.design, f.requirements), values, "2 |x|, |z| absolute");
}

TEST(DesignTerms, GradientsWithRespectToASubsetAreThoseColumns) {
  // Passes of kJetWidth seeded values: any subset, in any order, gives the same columns.
  const Fixture f;
  const TermSetup s = everything(Parametrization::kFree, f);
  const std::vector<double> values = values_from_rings(Parametrization::kFree, *f.design.rings);
  std::vector<int> all(values.size());
  for (std::size_t j = 0; j < all.size(); ++j) all[j] = static_cast<int>(j);
  const std::vector<int> some = {11, 0, 3, 17, 5, 9, 2, 14};  // more than one pass
  TermDerivatives full, part;
  ASSERT_TRUE(evaluate_terms_with_gradients(s, values, all, &full));
  ASSERT_TRUE(evaluate_terms_with_gradients(s, values, some, &part));
  const int n = static_cast<int>(all.size()), m = static_cast<int>(some.size());
  for (int g = 0; g < kTermGroups; ++g)
    for (std::size_t q = 0; q < full.values.groups[g].size(); ++q)
      for (int k = 0; k < m; ++k)
        EXPECT_EQ(part.gradients[g][q * m + k], full.gradients[g][q * n + some[k]])
            << "group " << g << " piece " << q << " value " << some[k];
}

TEST(DesignTerms, IsotropyDefectVanishesForOrthogonalLegs) {
  // Three-fold symmetry makes sum f f^T = diag(a, a, b) with 2 a + b = 6, so the defect is zero
  // exactly when every leg has f_z^2 = 1/3: A'^2 = |r0_xy - R0_xy|^2 / 2.
  const Fixture f;
  ProblemSpec spec;
  spec.objective.terms = {{Metric::kIsotropyDefect, 1}};
  const TermSetup s = term_setup(spec, f.design, f.requirements);
  const RingParameters<double>& rings = *f.design.rings;
  const double r = rings.motion_radius, big_r = rings.fixed_radius;
  const double horizontal2 =
      r * r + big_r * big_r - 2 * r * big_r * std::cos(rings.alpha[0] - rings.beta[0]);
  std::vector<double> values = values_from_rings(Parametrization::kSymmetric, rings);
  values[3] = std::sqrt(horizontal2 / 2);
  TermPieces<double> pieces;
  ASSERT_TRUE(evaluate_terms<double>(s, values, &pieces));
  EXPECT_NEAR(pieces[TermGroup::kIsotropyDefect][0], 0, 1e-24);
  values[3] *= 1.01;
  ASSERT_TRUE(evaluate_terms<double>(s, values, &pieces));
  EXPECT_GT(pieces[TermGroup::kIsotropyDefect][0], 1e-5);
}

TEST(DesignTerms, SingularGeometryIsUndefined) {
  const Fixture f;
  const TermSetup s = everything(Parametrization::kSymmetric, f);
  std::vector<double> values = values_from_rings(Parametrization::kSymmetric, *f.design.rings);
  values[3] = 0;  // A' = 0: every leg in one plane, J has no z column
  TermPieces<double> pieces;
  EXPECT_FALSE(evaluate_terms<double>(s, values, &pieces));
  TermDerivatives d;
  EXPECT_FALSE(evaluate_terms_with_gradients(s, values, {0, 3}, &d));
}

}  // namespace
}  // namespace hexapod::design_terms_jet_test
