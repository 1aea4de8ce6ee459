// The optimizer's terms (src/hexapod/design/design_terms.hpp, design_terms_jet.hpp): every group's
// value equals the analysis's own computation of the same quantity, and every group's Jet gradient
// equals central differences, for both parametrisations; the isotropy defect vanishes at the
// closed-form orthogonal-leg geometry.
#include "hexapod/design/design_terms_jet.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "hexapod/analysis/analysis.hpp"
#include "hexapod/analysis/elastic.hpp"
#include "hexapod/analysis/range_of_motion.hpp"
#include "hexapod/core/condition.hpp"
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

struct Fixture {
  Design design = io::load_design_file(kSource + "/configs/decam-configuration-2.yaml");
  Requirements requirements =
      io::load_requirements_file(kSource + "/configs/requirements/decam-rfi.yaml");
};

TermSetup everything(Parametrization p, const Fixture& f) {
  ProblemSpec spec;
  spec.parametrization = p;
  spec.objective.terms = {{Metric::kMaxForcePerWeight, 1},
                          {Metric::kAllowedStep, 1},
                          {Metric::kFirstMode, 1},
                          {Metric::kStrokeUse, 1},
                          {Metric::kIsotropyDefect, 1}};
  for (int k = 0; k < 7; ++k) spec.constraints.push_back(static_cast<ConstraintFamily>(k));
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
        // allowed_step is in m (~1e-6): compare relative to its value.
        const double tolerance =
            (g == static_cast<int>(TermGroup::kAllowedStep) ? 1e-6 * scale : scale) *
            kCentralDifference;
        EXPECT_NEAR(exact, numeric, std::max(tolerance, kCentralDifference * std::abs(numeric)))
            << what << ": group " << g << " piece " << q << " d/d "
            << design_variables(s.parametrization)[j].name;
      }
    }
  }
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
