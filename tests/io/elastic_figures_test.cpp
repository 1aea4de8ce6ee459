// Tests of io/elastic_figures.hpp on the built-in design (configuration 2 with its payload and
// legs): the mode summary draws bars grouped by mode (nothing joined across the modes), Figure 8
// draws each tolerance as a band about the motion at the alignment orientation, and only when it
// is given.
#include "hexapod/io/elastic_figures.hpp"

#include <gtest/gtest.h>

#include <string>

#include "hexapod/analysis/analysis.hpp"
#include "hexapod/core/units.hpp"
#include "hexapod/io/builtin_inputs.hpp"
#include "hexapod/io/design_loader.hpp"
#include "hexapod/io/format.hpp"

namespace hexapod::io::elastic_figures_test {
namespace {

const FigureDesign kDesign{"DECam configuration 2", "built-in"};
// The figure divides the analysis's SI values by the display unit: exact up to that division.
constexpr double kSameValue = 1e-9;

const ElasticAnalysis& elastic() {
  static const ElasticAnalysis e =
      analyze_elastic(load_design_text(kDefaultDesignText, "built-in", {}));
  return e;
}

std::string script_of(const Figure& figure) {
  return gnuplot_script(figure, "set terminal svg", "out.svg");
}

TEST(ElasticFigures, ModeSummaryDrawsBarsGroupedByMode) {
  ASSERT_TRUE(elastic().modal.has_value());
  const Figure figure = mode_summary(*elastic().modal, kDesign);
  ASSERT_EQ(figure.panels.size(), 2u);
  const Panel& shares = figure.panels[1];
  ASSERT_EQ(shares.curves.size(), 6u);
  for (std::size_t k = 0; k < shares.curves.size(); ++k) {
    const Curve& c = shares.curves[k];
    EXPECT_EQ(c.style, CurveStyle::kBars) << c.label;
    ASSERT_EQ(c.x.size(), 6u);
    for (int j = 0; j < 6; ++j) {
      // Within mode j's group, beside the other coordinates' bars, and never overlapping them.
      EXPECT_NEAR(c.x[j], j + 1, 0.5);
      EXPECT_EQ(c.y[j], elastic().modal->descriptions[j].energy_share[k]);
      if (k > 0) {
        EXPECT_GE(c.x[j] - shares.curves[k - 1].x[j], c.bar_width - 1e-12);
      }
    }
  }
  EXPECT_EQ(figure.panels[0].curves[0].style, CurveStyle::kBars);
  const std::string script = script_of(figure);
  EXPECT_EQ(script.find("with lines"), std::string::npos) << script;
  EXPECT_EQ(script.find("with linespoints"), std::string::npos);
  EXPECT_NE(script.find("with boxes"), std::string::npos);
}

TEST(ElasticFigures, Figure8DrawsTheTolerancesAsBandsAboutTheAlignedMotion) {
  ASSERT_TRUE(elastic().gravity.has_value());
  const DeflectionAnalysis& g = *elastic().gravity;
  const Tolerances rfi = note_rfi_tolerances();
  const Figure figure = figure_8(g, kDesign, tolerance_bands(rfi, "RFI"));
  ASSERT_EQ(figure.panels.size(), 6u);
  for (int axis = 0; axis < 6; ++axis) {
    const Panel& panel = figure.panels[axis];
    SCOPED_TRACE(panel.title);
    const bool banded = panel.curves.front().style == CurveStyle::kBand;
    EXPECT_EQ(banded, rfi.half_width[axis].has_value()) << "theta_z has no tolerance";
    if (!banded) continue;
    const Curve& band = panel.curves.front();
    const double half = motion_display(axis, *rfi.half_width[axis]);
    const double aligned =
        motion_display(axis, g.absolute[axis].max.value - g.from_alignment[axis].max.value);
    EXPECT_NEAR(band.y_high[0] - band.y[0], 2 * half, kSameValue);
    EXPECT_NEAR((band.y_high[0] + band.y[0]) / 2, aligned, kSameValue);
    EXPECT_EQ(band.label.rfind("±", 0), 0u) << band.label;
  }
  EXPECT_NE(figure.footnote.find("the tolerances (source: RFI)"), std::string::npos);
  EXPECT_NE(script_of(figure).find("with filledcurves"), std::string::npos);
}

TEST(ElasticFigures, Figure8HasNoBandWithoutALimitOrAtAnotherPlane) {
  const DeflectionAnalysis& g = *elastic().gravity;
  EXPECT_EQ(script_of(figure_8(g, kDesign)).find("filledcurves"), std::string::npos);
  Tolerances elsewhere = note_rfi_tolerances();
  elsewhere.plane = ReferencePoint::kMotionPlate;
  ASSERT_NE(elsewhere.plane, g.plane);
  const Figure figure = figure_8(g, kDesign, tolerance_bands(elsewhere, "RFI"));
  EXPECT_EQ(script_of(figure).find("filledcurves"), std::string::npos);
}

}  // namespace
}  // namespace hexapod::io::elastic_figures_test
