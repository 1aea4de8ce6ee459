// Tests of io/check_figures.hpp on the note's configuration 2 over a small box: the legs figure
// shows each leg's range of length change and the stroke limits, the scales figure each axis's
// largest scale, the box's and the required 1; gnuplot scripts of both hold only finite numbers.
#include "hexapod/io/check_figures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <regex>
#include <string>
#include <vector>

#include "hexapod/analysis/note_values.hpp"
#include "hexapod/analysis/range_of_motion.hpp"
#include "hexapod/core/units.hpp"

namespace hexapod::io::check_figures_test {
namespace {

constexpr double kMm = units::kMm;
constexpr double kArcsec = units::kArcsec;
// The figures divide the analysis's SI values by the display unit: exact up to that division.
constexpr double kSameValue = 1e-12;
// The stroke limits of the test, m about each leg's nominal length.
constexpr double kStroke = 15 * kMm;

const FigureDesign kDesign{"DECam configuration 2", "configs/decam-configuration-2.yaml"};

Requirements requirements() {
  Requirements r;
  r.name = "test";
  r.plane = ReferencePoint::kFocalPlane;
  r.range_of_motion = RangeOfMotionRequirement{{SourceKind::kAssumption, "test"}, {}};
  r.range_of_motion->axes[0] = AxisRange{-2 * kMm, 2 * kMm};
  r.range_of_motion->axes[2] = AxisRange{-5 * kMm, 3 * kMm};
  r.range_of_motion->axes[4] = AxisRange{-200 * kArcsec, 200 * kArcsec};
  StrokeRequirement stroke;
  stroke.provenance = {SourceKind::kAssumption, "test"};
  stroke.min.fill(-kStroke);
  stroke.max.fill(kStroke);
  r.stroke = stroke;
  return r;
}

const RangeOfMotionAnalysis& range() {
  static const RangeOfMotionAnalysis analysis = [] {
    const Design design = note::design(2);
    const Requirements req = requirements();
    const MotionEvaluator evaluator(design.geometry, req.plane,
                                    motion_limits(design.geometry, req, design.payload.mass));
    RangeOptions options;
    options.samples = 32;
    return analyze_range_of_motion(evaluator, *req.range_of_motion, req.plane, options);
  }();
  return analysis;
}

// Every y of every curve lies in the panel's y range.
void expect_y_range_holds_everything(const Panel& panel) {
  ASSERT_TRUE(panel.y_range.has_value());
  const auto [lo, hi] = *panel.y_range;
  EXPECT_LT(lo, hi);
  for (const Curve& curve : panel.curves) {
    for (const double y : curve.y) {
      EXPECT_GE(y, lo) << curve.label;
      EXPECT_LE(y, hi) << curve.label;
    }
  }
}

void expect_script_is_finite(const Figure& figure) {
  std::string script;
  ASSERT_NO_THROW(script = gnuplot_script(figure, "set terminal svg size 800,600", "out.svg"));
  static const std::regex non_finite(R"(\b(nan|inf|infinity)\b)", std::regex::icase);
  EXPECT_FALSE(std::regex_search(script, non_finite));
}

TEST(CheckFigures, LegsFigureShowsEachLegsLengthChangeAndTheStroke) {
  const Figure figure = check_legs_figure(range(), requirements().stroke, kDesign);
  EXPECT_EQ(figure.file_stem, "check-legs");
  ASSERT_EQ(figure.panels.size(), 1u);
  const Panel& panel = figure.panels[0];
  ASSERT_EQ(panel.curves.size(), static_cast<std::size_t>(kLegs + 2));
  for (int i = 0; i < kLegs; ++i) {
    const Curve& leg = panel.curves[i];
    SCOPED_TRACE(leg.label);
    EXPECT_EQ(leg.label.rfind("leg " + std::to_string(i + 1) + ": ", 0), 0u);
    ASSERT_EQ(leg.x.size(), 2u);
    ASSERT_EQ(leg.y.size(), 2u);
    EXPECT_EQ(leg.x[0], i + 1);
    EXPECT_EQ(leg.x[1], i + 1);
    const double lo = range().length_change_min[i].value / kMm;
    const double hi = range().length_change_max[i].value / kMm;
    EXPECT_NEAR(leg.y[0], lo, kSameValue);
    EXPECT_NEAR(leg.y[1], hi, kSameValue);
    EXPECT_LT(lo, 0) << "the box moves every leg both ways";
    EXPECT_GT(hi, 0);
  }
  // The stroke: horizontal lines across all legs at +15 and -15 mm.
  const Curve& longest = panel.curves[kLegs];
  const Curve& shortest = panel.curves[kLegs + 1];
  EXPECT_EQ(longest.label, "stroke, longest");
  EXPECT_EQ(shortest.label, "stroke, shortest");
  for (const Curve* c : {&longest, &shortest}) {
    ASSERT_EQ(c->x.size(), 2u);
    EXPECT_EQ(c->x[0], 0.5);
    EXPECT_EQ(c->x[1], kLegs + 0.5);
  }
  for (const double y : longest.y) EXPECT_NEAR(y, kStroke / kMm, kSameValue);
  for (const double y : shortest.y) EXPECT_NEAR(y, -kStroke / kMm, kSameValue);
  ASSERT_TRUE(panel.y_range.has_value());
  EXPECT_EQ((*panel.y_range)[0], -(*panel.y_range)[1]) << "symmetric";
  expect_y_range_holds_everything(panel);
  EXPECT_NE(figure.footnote.find(std::to_string(range().poses.size()) + " poses"),
            std::string::npos);
  expect_script_is_finite(figure);
}

TEST(CheckFigures, LegsFigureWithoutAStrokeHasOnlyTheLegs) {
  const Figure figure = check_legs_figure(range(), std::nullopt, kDesign);
  ASSERT_EQ(figure.panels.size(), 1u);
  const Panel& panel = figure.panels[0];
  EXPECT_EQ(panel.curves.size(), static_cast<std::size_t>(kLegs));
  ASSERT_TRUE(panel.y_range.has_value());
  EXPECT_EQ((*panel.y_range)[0], -(*panel.y_range)[1]) << "symmetric";
  expect_y_range_holds_everything(panel);
  // The range now fits the legs' changes, well inside the +-15 mm stroke.
  EXPECT_LT((*panel.y_range)[1], kStroke / kMm);
  expect_script_is_finite(figure);
}

TEST(CheckFigures, AScaleThatFailsAtTheNominalPoseIsNotEvaluated) {
  RangeOfMotionAnalysis failing = range();
  ASSERT_TRUE(failing.axis_scale[0].has_value());
  failing.axis_scale[0]->scale = 0;
  failing.axis_scale[0]->fails_at_nominal = true;
  failing.axis_scale[0]->binding = MotionConstraint::kLoad;
  const Figure figure = check_scales_figure(failing, kDesign);
  const Curve& bar = figure.panels[0].curves[0];
  EXPECT_EQ(bar.style, CurveStyle::kHatchedBars);
  EXPECT_EQ(bar.label, "x: not evaluated");
  EXPECT_NE(bar.color, kRed);
  // The footnote says why, once per cause, with the slots it concerns.
  EXPECT_NE(figure.footnote.find("\nNot evaluated, " +
                                 std::string(motion_constraint_name(MotionConstraint::kLoad)) +
                                 " fails at the nominal pose: x"),
            std::string::npos)
      << figure.footnote;
  EXPECT_NE(figure.footnote.find("\nNot evaluated, no range required: y, theta_x, theta_z"),
            std::string::npos)
      << figure.footnote;
}

TEST(CheckFigures, ScalesFigureHasABarPerSlotColouredByVerdict) {
  const Figure figure = check_scales_figure(range(), kDesign);
  EXPECT_EQ(figure.file_stem, "check-scales");
  ASSERT_EQ(figure.panels.size(), 1u);
  const Panel& panel = figure.panels[0];
  // Six axes, all axes together, required: no slot is empty.
  ASSERT_EQ(panel.curves.size(), 8u);
  EXPECT_EQ(panel.x_tic_labels.size(), 7u);
  EXPECT_EQ(panel.x_tic_labels[6], "all");
  for (int k = 0; k < 6; ++k) {
    const Curve& bar = panel.curves[k];
    SCOPED_TRACE(bar.label);
    EXPECT_EQ(bar.label.rfind(std::string(kAxisNames[k]) + ": ", 0), 0u);
    EXPECT_EQ(bar.x, (std::vector<double>{k + 1.0}));
    if (range().axis_scale[k]) {
      const double scale = range().axis_scale[k]->scale;
      EXPECT_EQ(bar.style, CurveStyle::kBars);
      EXPECT_EQ(bar.y, (std::vector<double>{scale}));
      EXPECT_EQ(bar.color, scale >= 1 ? kGreen : kRed);
    } else {
      EXPECT_EQ(bar.style, CurveStyle::kHatchedBars) << "not evaluated";
      EXPECT_NE(bar.label.find("not evaluated"), std::string::npos);
      EXPECT_NE(bar.color, kGreen);
      EXPECT_NE(bar.color, kRed);
    }
  }
  // x, z and theta_y have ranges; y, theta_x, theta_z do not.
  EXPECT_EQ(panel.curves[1].style, CurveStyle::kHatchedBars);
  EXPECT_EQ(panel.curves[2].style, CurveStyle::kBars);
  const Curve& box = panel.curves[6];
  EXPECT_EQ(box.label.rfind("all axes: ", 0), 0u);
  EXPECT_EQ(box.y, (std::vector<double>{range().box_scale.scale}));
  EXPECT_EQ(box.color, range().box_scale.scale >= 1 ? kGreen : kRed)
      << "coloured by its verdict, not by being the box";
  const Curve& required = panel.curves[7];
  EXPECT_EQ(required.label, "required");
  EXPECT_EQ(required.y, (std::vector<double>{1, 1}));
  expect_y_range_holds_everything(panel);
  EXPECT_EQ((*panel.y_range)[0], 0);
  const std::string script = gnuplot_script(figure, "set terminal svg", "out.svg");
  EXPECT_NE(script.find("with boxes fs solid"), std::string::npos);
  EXPECT_NE(script.find("with boxes fs pattern"), std::string::npos);
  EXPECT_NE(script.find("lc rgb '" + std::string(kGreen) + "'"), std::string::npos) << script;
  expect_script_is_finite(figure);
}

}  // namespace
}  // namespace hexapod::io::check_figures_test
