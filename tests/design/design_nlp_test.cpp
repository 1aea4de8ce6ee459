// A design problem as an Nlp (src/hexapod/design/design_nlp.hpp): the scaled variables map back to
// the design, the epigraph variables start tight, configuration 2 is a feasible start for the DECam
// requirements, and the objective gradient and constraint Jacobian equal central differences.
#include "hexapod/design/design_nlp.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "hexapod/analysis/errors.hpp"
#include "hexapod/io/design_loader.hpp"
#include "hexapod/io/requirements_loader.hpp"

namespace hexapod::design_nlp_test {
namespace {

const std::string kSource = HEXAPOD_SOURCE_DIR;
constexpr double kMm = units::kMm, kDeg = units::kDeg;
// x is scaled to [0, 1] over ranges of ~0.3 m or ~0.5 rad: h = 1e-6 there is ~3e-7 m; the
// pieces are ratios of order 1 (design_terms_test.cpp has the error budget).
constexpr double kStep = 1e-6;
constexpr double kCentralDifference = 1e-6;
constexpr double kRoundTrip = 1e-12;

struct Fixture {
  Design design = io::load_design_file(kSource + "/configs/decam-configuration-2.yaml");
  Requirements requirements =
      io::load_requirements_file(kSource + "/configs/requirements/decam-rfi.yaml");
};

ProblemSpec min_force_problem() {
  ProblemSpec spec;
  spec.name = "test";
  spec.variables = {{0, 450 * kMm, 700 * kMm},
                    {1, 500 * kMm, 760 * kMm},
                    {3, 350 * kMm, 650 * kMm},
                    {4, 3 * kDeg, 30 * kDeg},
                    {5, 3 * kDeg, 30 * kDeg}};
  spec.objective.terms = {{Metric::kMaxForcePerWeight, 1}};
  for (int k = 0; k < 7; ++k) spec.constraints.push_back(static_cast<ConstraintFamily>(k));
  spec.metric_bounds = {{Metric::kFirstMode, 20.0, std::nullopt}};
  return spec;
}

TEST(DesignNlp, ConfigurationTwoIsAFeasibleStartWithTightEpigraph) {
  const Fixture f;
  const DesignNlp nlp(min_force_problem(), f.design, f.requirements);
  EXPECT_EQ(nlp.variables(), 6);  // five design variables and t
  EXPECT_EQ(nlp.variable_name(0), "motion_ring_radius");
  EXPECT_EQ(nlp.variable_name(5), "t[max_force_per_weight]");
  NlpEvaluation e;
  ASSERT_TRUE(nlp.evaluate(nlp.start().data(), false, &e));
  EXPECT_NEAR(e.objective, 1, kRoundTrip);  // t = the worst |F/w| over its own value
  EXPECT_LE(max_violation(nlp, e.constraints), kRoundTrip);
  double tightest = -1;
  for (int i = 0; i < nlp.constraints(); ++i)
    if (nlp.constraint_name(i).find(" - t") != std::string::npos)
      tightest = std::max(tightest, e.constraints[i]);
  EXPECT_NEAR(tightest, 0, kRoundTrip);
  const std::vector<double> values = nlp.design_values(nlp.start().data());
  const std::vector<double> expected =
      values_from_rings(Parametrization::kSymmetric, *f.design.rings);
  for (std::size_t j = 0; j < values.size(); ++j) EXPECT_NEAR(values[j], expected[j], kRoundTrip);
}

TEST(DesignNlp, ConstraintsAreNamedByPieceAndPose) {
  const Fixture f;
  const DesignNlp nlp(min_force_problem(), f.design, f.requirements);
  EXPECT_EQ(nlp.constraint_name(0), "resolution[x, nominal pose]");
  bool found_clearance = false, found_bound = false;
  for (int i = 0; i < nlp.constraints(); ++i) {
    found_clearance |= nlp.constraint_name(i) == "clearance[legs 2-3, corner 4]";
    found_bound |= nlp.constraint_name(i) == "first_mode[mode 1] (bound)";
  }
  EXPECT_TRUE(found_clearance);
  EXPECT_TRUE(found_bound);
}

void expect_derivatives_match(const Nlp& nlp, const std::vector<double>& x) {
  const int n = nlp.variables(), m = nlp.constraints();
  NlpEvaluation exact;
  ASSERT_TRUE(nlp.evaluate(x.data(), true, &exact));
  for (int j = 0; j < n; ++j) {
    std::vector<double> up = x, down = x;
    up[j] += kStep;
    down[j] -= kStep;
    NlpEvaluation hi, lo;
    ASSERT_TRUE(nlp.evaluate(up.data(), false, &hi));
    ASSERT_TRUE(nlp.evaluate(down.data(), false, &lo));
    EXPECT_NEAR(exact.gradient[j], (hi.objective - lo.objective) / (2 * kStep), kCentralDifference)
        << nlp.variable_name(j);
    for (int i = 0; i < m; ++i)
      EXPECT_NEAR(exact.jacobian[i * n + j], (hi.constraints[i] - lo.constraints[i]) / (2 * kStep),
                  kCentralDifference * std::max(1.0, std::abs(exact.jacobian[i * n + j])))
          << nlp.constraint_name(i) << " d/d " << nlp.variable_name(j);
  }
}

TEST(DesignNlp, DerivativesEqualCentralDifferences) {
  const Fixture f;
  const DesignNlp nlp(min_force_problem(), f.design, f.requirements);
  expect_derivatives_match(nlp, nlp.start());
  std::vector<double> x = nlp.start();
  for (int j = 0; j < 5; ++j) x[j] = 0.2 + 0.15 * j;
  nlp.complete_start(x.data());
  expect_derivatives_match(nlp, x);
}

TEST(DesignNlp, MaximizedWeightedSumNegatesTheObjective) {
  const Fixture f;
  ProblemSpec spec = min_force_problem();
  spec.objective = {true, {{Metric::kAllowedStep, 2}, {Metric::kFirstMode, 1}}};
  const DesignNlp nlp(spec, f.design, f.requirements);
  EXPECT_EQ(nlp.variables(), 7);
  NlpEvaluation e;
  ASSERT_TRUE(nlp.evaluate(nlp.start().data(), true, &e));
  EXPECT_NEAR(e.objective, -3, kRoundTrip);
  EXPECT_EQ(e.gradient[5], -2);
  EXPECT_EQ(e.gradient[6], -1);
  expect_derivatives_match(nlp, nlp.start());
}

TEST(DesignNlp, MissingDataIsADesignError) {
  Fixture f;
  f.design.legs.reset();
  EXPECT_THROW(DesignNlp(min_force_problem(), f.design, f.requirements), DesignError);
  Fixture g;
  g.requirements.stroke.reset();
  EXPECT_THROW(DesignNlp(min_force_problem(), g.design, g.requirements), DesignError);
}

// resolution.theta_x keeps that axis's rows at every pose, first_mode.2 mode 2's row, and a bound
// on mode_frequency.3 or h_per_S_L.z one piece or one per pose.
TEST(DesignNlp, OnePartOfAFamilyOrAMetric) {
  const Fixture f;
  ProblemSpec spec = min_force_problem();
  spec.constraints = {{ConstraintFamily::kResolution, 3}, {ConstraintFamily::kFirstMode, 1}};
  spec.metric_bounds = {{Metric::mode_frequency(2), 20.0, std::nullopt},
                        {Metric::h_per_step(2), std::nullopt, 10.0}};
  const DesignNlp nlp(spec, f.design, f.requirements);
  const int poses = static_cast<int>(nlp.setup().displacements.size());
  std::vector<std::string> family, bound;
  for (int i = 0; i < nlp.constraints(); ++i) {
    const DesignNlp::ConstraintOrigin o = nlp.constraint_origin(i);
    if (o.kind == DesignNlp::ConstraintKind::kFamily) family.push_back(nlp.constraint_name(i));
    if (o.kind == DesignNlp::ConstraintKind::kBound) bound.push_back(nlp.constraint_name(i));
  }
  ASSERT_EQ(static_cast<int>(family.size()), poses + 1);
  for (int k = 0; k < poses; ++k)
    EXPECT_EQ(family[k].rfind("resolution[theta_x, ", 0), 0u) << family[k];
  EXPECT_EQ(family.back(), "first_mode[mode 2]");
  ASSERT_EQ(static_cast<int>(bound.size()), 1 + poses);
  EXPECT_EQ(bound.front(), "mode_frequency[mode 3] (bound)");
  for (int k = 1; k <= poses; ++k) EXPECT_EQ(bound[k].rfind("h_per_S_L[z, ", 0), 0u) << bound[k];
}

}  // namespace
}  // namespace hexapod::design_nlp_test
