// Verifies analysis/design_analysis.hpp: one call gives the nominal analysis of the geometry and
// the elastic analysis of the design with their options, as the two functions do separately.
#include "hexapod/analysis/design_analysis.hpp"

#include <gtest/gtest.h>

#include "hexapod/analysis/errors.hpp"
#include "hexapod/analysis/note_values.hpp"
#include "hexapod/core/units.hpp"

namespace hexapod::design_analysis_test {
namespace {

TEST(DesignAnalysis, IsTheNominalAndTheElasticAnalysis) {
  const Design d = note::design(2);
  AnalysisOptions analysis;
  analysis.orientations.theta_max = 60 * units::kDeg;
  ElasticOptions elastic;
  elastic.focus_move = 5 * units::kMm;
  const DesignAnalysis r = analyze_design(d, analysis, elastic);
  const Analysis nominal = analyze(d.geometry, analysis);
  const ElasticAnalysis e = analyze_elastic(d, elastic);
  EXPECT_EQ(r.nominal.leg_lengths, nominal.leg_lengths);
  EXPECT_EQ(r.nominal.forces.max_abs_per_weight, nominal.forces.max_abs_per_weight);
  EXPECT_EQ(r.nominal.steps.h_per_S_L, nominal.steps.h_per_S_L);
  ASSERT_TRUE(r.elastic.focus_move.has_value());
  EXPECT_EQ(r.elastic.focus_move_distance, 5 * units::kMm);
  EXPECT_EQ(r.elastic.focus_move->zenith, e.focus_move->zenith);
  EXPECT_EQ(r.elastic.missing, e.missing);
}

TEST(DesignAnalysis, ASingularGeometryIsADesignError) {
  Design d = note::design(2);
  for (int i = 0; i < kLegs; ++i) d.geometry.a_base[i] = Vec3<double>::Zero();
  EXPECT_THROW(analyze_design(d, {}, {}), DesignError);
}

}  // namespace
}  // namespace hexapod::design_analysis_test
