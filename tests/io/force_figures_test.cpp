// Tests of io/force_figures.hpp on configuration 1: the figures have the note's panels, curves,
// colours and point counts, and their values are the analysis's.
#include "hexapod/io/force_figures.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "hexapod/analysis/note_values.hpp"
#include "hexapod/core/ring_geometry.hpp"
#include "hexapod/core/statics.hpp"
#include "hexapod/core/units.hpp"

namespace hexapod::io::force_figures_test {
namespace {

constexpr double kDeg = units::kDeg;
// The figures copy the analysis's numbers unchanged.
constexpr double kSameValue = 1e-15;

class ForceFigures : public ::testing::Test {
 protected:
  const Geometry<double> geometry_ = ring_geometry(note::configuration(1));
  const Analysis analysis_ = analyze(geometry_);
  const FigureDesign design_{"DECam configuration 1", "configs/decam-configuration-1.yaml"};
};

const Curve& curve_labelled(const Panel& panel, const std::string& label) {
  for (const Curve& curve : panel.curves)
    if (curve.label == label) return curve;
  throw std::runtime_error("no curve " + label + " in panel " + panel.title);
}

TEST_F(ForceFigures, Figure3PairsTheLegsAsTheNote) {
  const Figure figure = figure_3(analysis_.forces, design_);
  EXPECT_EQ(figure.file_stem, "figure-3");
  ASSERT_EQ(figure.panels.size(), 3u);
  const std::vector<std::vector<std::string>> legs = {
      {"leg 6", "leg 1"}, {"leg 2", "leg 3"}, {"leg 4", "leg 5"}};
  const std::vector<std::string> titles = {"legs 6 and 1", "legs 2 and 3", "legs 4 and 5"};
  for (std::size_t p = 0; p < 3; ++p) {
    const Panel& panel = figure.panels[p];
    EXPECT_EQ(panel.title, titles[p]);
    ASSERT_EQ(panel.curves.size(), 2u);
    for (std::size_t c = 0; c < 2; ++c) {
      EXPECT_EQ(panel.curves[c].label, legs[p][c]);
      EXPECT_EQ(panel.curves[c].color, c == 0 ? "#e41a1c" : "#000000") << "even legs red";
      EXPECT_EQ(panel.curves[c].x.size(), 361u);
      EXPECT_EQ(panel.curves[c].y.size(), 361u);
    }
  }
}

TEST_F(ForceFigures, Figure3IsTheForceAtThetaNinety) {
  const Figure figure = figure_3(analysis_.forces, design_);
  const Curve& leg_1 = curve_labelled(figure.panels[0], "leg 1");
  const Vec6<double> at_gamma_0 =
      forces_per_weight<double>(analysis_.forces.vectors, gravity_direction(90 * kDeg, 0.0));
  EXPECT_EQ(leg_1.x.front(), 0);
  EXPECT_NEAR(leg_1.x.back(), 360, 1e-12);
  EXPECT_NEAR(leg_1.y.front(), at_gamma_0[0], kSameValue);
  const Vec6<double> at_gamma_60 =
      forces_per_weight<double>(analysis_.forces.vectors, gravity_direction(90 * kDeg, 60 * kDeg));
  const Curve& leg_3 = curve_labelled(figure.panels[1], "leg 3");
  EXPECT_NEAR(leg_3.x[60], 60, 1e-12);
  EXPECT_NEAR(leg_3.y[60], at_gamma_60[2], kSameValue);
}

TEST_F(ForceFigures, Figure4HasFiveThetaCurvesForLegs1And6) {
  const Figure figure = figure_4(analysis_.forces, design_);
  ASSERT_EQ(figure.panels.size(), 2u);
  EXPECT_EQ(figure.panels[0].title, "leg 1");
  EXPECT_EQ(figure.panels[1].title, "leg 6");
  for (const Panel& panel : figure.panels) {
    ASSERT_EQ(panel.curves.size(), 5u);
    for (const Curve& curve : panel.curves) EXPECT_EQ(curve.x.size(), 361u);
    EXPECT_EQ(panel.curves[4].label, "θ = 90°");
    EXPECT_EQ(panel.curves[4].color, "#000000");
  }
  // At the zenith every leg carries the same force, whatever gamma (Eq. 44).
  const Curve& zenith = curve_labelled(figure.panels[1], "θ = 0°");
  for (const double f : zenith.y) EXPECT_NEAR(f, analysis_.forces.zenith_per_weight[5], 1e-12);
}

TEST_F(ForceFigures, Figure5HasAPanelPerDesign) {
  std::vector<LabelledForces> designs;
  for (int k = 1; k <= 6; ++k)
    designs.push_back({"5." + std::to_string(k), design_, analysis_.forces});
  const Figure figure = figure_5(designs);
  EXPECT_EQ(figure.columns, 3);
  ASSERT_EQ(figure.panels.size(), 6u);
  EXPECT_EQ(figure.panels[3].title, "5.4");
  for (const Panel& panel : figure.panels) EXPECT_EQ(panel.curves.size(), 5u);
  EXPECT_NE(figure.footnote.find(design_.origin), std::string::npos);
}

TEST_F(ForceFigures, Figure7HasSixResolutionCurves) {
  const Figure figure = figure_7(geometry_, design_);
  ASSERT_EQ(figure.panels.size(), 1u);
  const Panel& panel = figure.panels[0];
  ASSERT_EQ(panel.curves.size(), 6u);
  for (const Curve& curve : panel.curves) EXPECT_EQ(curve.x.size(), 360u);
  EXPECT_EQ(panel.curves[0].label, "h_x");
  EXPECT_NEAR(panel.curves[2].y[0], analysis_.focal_plane.h_per_S_L[kZ], 1e-12);
}

TEST_F(ForceFigures, FootnoteNamesTheDesignAndItsFile) {
  const Figure figure = figure_4(analysis_.forces, design_);
  EXPECT_NE(figure.footnote.find(design_.name), std::string::npos);
  EXPECT_NE(figure.footnote.find(design_.origin), std::string::npos);
}

}  // namespace
}  // namespace hexapod::io::force_figures_test
