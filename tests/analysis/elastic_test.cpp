// The elastic analysis as `hexapod analyze` runs it: what each part needs, the zenith
// deflection, the series behind Figures 8 and 9, and the modes with an estimated inertia.
#include "hexapod/analysis/elastic.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "hexapod/analysis/errors.hpp"
#include "hexapod/analysis/note_values.hpp"
#include "hexapod/analysis/series.hpp"
#include "hexapod/core/units.hpp"

namespace hexapod::elastic_test {
namespace {

Design configuration2_with_inertia() {
  Design d = note::design(2);
  d.payload.cylinder = {{0.6, 1.5}};
  return d;
}

TEST(Elastic, EachPartSaysWhatItNeeds) {
  Design d = note::design(2);
  d.legs.reset();
  d.payload = {};
  const ElasticAnalysis none = analyze_elastic(d);
  EXPECT_FALSE(none.compliances || none.gravity || none.focus_move || none.modal);
  EXPECT_EQ(none.missing.size(), 3u);
  const ElasticAnalysis no_inertia = analyze_elastic(note::design(2));
  EXPECT_TRUE(no_inertia.gravity && no_inertia.focus_move);
  EXPECT_FALSE(no_inertia.modal);
  ASSERT_EQ(no_inertia.missing.size(), 1u);
  EXPECT_NE(no_inertia.missing[0].find("inertia"), std::string::npos);
}

TEST(Elastic, ZenithDeflectionIsPureFocus) {
  const ElasticAnalysis e = analyze_elastic(note::design(2));
  const Vec6<double> z = e.gravity->zenith;
  EXPECT_LT(z[2], -50 * units::kUm);  // the legs shorten: the focal plane sinks
  for (const int k : {0, 1, 3, 4, 5}) EXPECT_LT(std::abs(z[k]), 1e-9 * std::abs(z[2])) << k;
  // The range of z is from the zenith to horizontal, where the legs carry no axial weight share.
  EXPECT_NEAR(e.gravity->absolute[2].range, -z[2], 1e-9 * std::abs(z[2]));
}

TEST(Elastic, SeriesIsTheMatrixTimesGravity) {
  const ElasticAnalysis e = analyze_elastic(note::design(2));
  const std::vector<DeflectionSeriesPoint> s =
      deflection_series(e.gravity->matrix, note_series_thetas(), units::kDeg);
  ASSERT_EQ(s.size(), 5u * 361u);
  double sweep_max = 0;
  for (const DeflectionSeriesPoint& p : s) {
    EXPECT_LT((p.dx - e.gravity->matrix * gravity_direction(p.theta, p.gamma)).norm(), 1e-18);
    sweep_max = std::max(sweep_max, std::abs(p.dx[0]));
  }
  // The plotted curves reach the exact maximum (at theta = 90 deg) but never pass it.
  EXPECT_LE(sweep_max, e.gravity->absolute[0].max_abs * (1 + 1e-12));
  EXPECT_GT(sweep_max, 0.999 * e.gravity->absolute[0].max_abs);
}

TEST(Elastic, FocusMoveScalesWithTheDistance) {
  ElasticOptions half;
  half.focus_move = 0.005;
  const ElasticAnalysis e10 = analyze_elastic(note::design(2));
  const ElasticAnalysis e5 = analyze_elastic(note::design(2), half);
  // First order in the move: halving it about halves the change (to a few percent).
  const double ratio = e10.focus_move->absolute[0].max_abs / e5.focus_move->absolute[0].max_abs;
  EXPECT_NEAR(ratio, 2.0, 0.1);
}

TEST(Elastic, ModesWithACylinderEstimate) {
  const ElasticAnalysis e = analyze_elastic(configuration2_with_inertia());
  ASSERT_TRUE(e.modal.has_value());
  const Vec6<double>& f = e.modal->modes.frequencies_hz;
  for (int j = 0; j + 1 < 6; ++j) EXPECT_LE(f[j], f[j + 1]);
  EXPECT_GT(f[0], 1.0);
  ASSERT_TRUE(e.modal->inertia_source.cylinder.has_value());
  EXPECT_EQ(*e.modal->inertia_source.cylinder, (std::array<double, 2>{0.6, 1.5}));
  // The vertical mode of a three-fold symmetric design is pure z.
  bool found_vertical = false;
  for (const ModeDescription& d : e.modal->descriptions)
    if (d.name == "vertical z (100%)") found_vertical = true;
  EXPECT_TRUE(found_vertical);
}

TEST(Elastic, OneStepForceIsTheStepOverTheCompliance) {
  ElasticOptions options;
  options.actuator_step = 2e-6;
  const ElasticAnalysis e = analyze_elastic(configuration2_with_inertia(), options);
  ASSERT_TRUE(e.one_step_forces.has_value());
  EXPECT_EQ(e.actuator_step, 2e-6);
  for (int i = 0; i < kLegs; ++i)
    EXPECT_NEAR((*e.one_step_forces)[i] * (*e.compliances)[i], 2e-6, 1e-20) << i;
  Design no_legs = configuration2_with_inertia();
  no_legs.legs.reset();
  EXPECT_FALSE(analyze_elastic(no_legs).one_step_forces.has_value());
}

TEST(Elastic, StifferLegsRaiseEveryFrequency) {
  Design stiff = configuration2_with_inertia();
  for (LegCompliance<double>& leg : *stiff.legs) leg.modulus *= 4;
  const ElasticAnalysis base = analyze_elastic(configuration2_with_inertia());
  const ElasticAnalysis doubled = analyze_elastic(stiff);
  // k scales by 4, so every frequency by 2.
  for (int j = 0; j < 6; ++j)
    EXPECT_NEAR(doubled.modal->modes.frequencies_hz[j], 2 * base.modal->modes.frequencies_hz[j],
                1e-9 * base.modal->modes.frequencies_hz[j]);
}

}  // namespace
}  // namespace hexapod::elastic_test
