// Tests of io/layout_figures.hpp on the note's configurations 1 and 2 (ring designs) and the Rubin
// camera hexapod (explicit joints, shipped file): the layout is the geometry's (joints, reference
// points), its A, A', B, C are the note's Table 2 for the rings and the joints' own heights for
// Rubin; each leg's segment in Figure 1 and 2 runs from a_i to R b_i + t, its number is beside it;
// the levels and the distances are named in Figure 2's key; a start design is drawn dashed; the
// rendered SVGs are well-formed XML.
#include "hexapod/io/layout_figures.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <stdexcept>
#include <string>

#include "hexapod/core/units.hpp"
#include "hexapod/io/design_loader.hpp"
#include "support/note_designs.hpp"

namespace hexapod::io::layout_figures_test {
namespace {

constexpr double kMm = units::kMm;
// The layout copies the geometry; a distance is one subtraction of heights of about 1 m.
constexpr double kSame_m = 1e-12;
// The figures hold the same numbers in mm, printed later to ten digits.
constexpr double kSame_mm = 1e-9;

const std::string kRubin = std::string(HEXAPOD_SOURCE_DIR) + "/configs/rubin-camera-hexapod.yaml";
const FigureDesign kNamed{"test design", "test.yaml"};

const Curve& curve_labelled(const Panel& panel, const std::string& label) {
  for (const Curve& curve : panel.curves)
    if (curve.label == label) return curve;
  throw std::runtime_error("no curve '" + label + "' in panel " + panel.title);
}

bool has_curve(const Panel& panel, const std::string& label) {
  for (const Curve& curve : panel.curves)
    if (curve.label == label) return true;
  return false;
}

// Leg i's segment in `legs` (kSegments: points 2i, 2i + 1) runs from a_i to r0_i on axes u, v.
void expect_legs_are_the_geometry(const Curve& legs, const Geometry<double>& g, int u, int v) {
  ASSERT_EQ(legs.style, CurveStyle::kSegments);
  ASSERT_EQ(legs.x.size(), 2u * kLegs);
  for (int i = 0; i < kLegs; ++i) {
    const Vec3<double> r0 = g.base_T_platform_nominal * g.b_platform[i];
    EXPECT_NEAR(legs.x[2 * i], g.a_base[i][u] / kMm, kSame_mm) << "leg " << i + 1;
    EXPECT_NEAR(legs.y[2 * i], g.a_base[i][v] / kMm, kSame_mm) << "leg " << i + 1;
    EXPECT_NEAR(legs.x[2 * i + 1], r0[u] / kMm, kSame_mm) << "leg " << i + 1;
    EXPECT_NEAR(legs.y[2 * i + 1], r0[v] / kMm, kSame_mm) << "leg " << i + 1;
  }
}

// Figure 1 numbers the legs 1..6, each number nearer its own leg's midpoint than any other's.
void expect_numbered_legs(const Panel& top, const Geometry<double>& g) {
  ASSERT_EQ(top.labels.size(), static_cast<std::size_t>(kLegs));
  for (int i = 0; i < kLegs; ++i) {
    const TextLabel& label = top.labels[i];
    EXPECT_EQ(label.text, std::to_string(i + 1));
    int nearest = -1;
    double nearest_distance = HUGE_VAL;
    for (int j = 0; j < kLegs; ++j) {
      const Vec3<double> mid = 0.5 * (g.a_base[j] + g.r0_base(j)) / kMm;
      const double distance = std::hypot(mid.x() - label.x, mid.y() - label.y);
      if (distance < nearest_distance) {
        nearest_distance = distance;
        nearest = j;
      }
    }
    EXPECT_EQ(nearest, i) << "label " << label.text;
  }
}

TEST(DesignLayout, RingDesignsHaveTheNotesDistancesAndRings) {
  // Table 2: A, A', B, C = 697, 697 (configuration 1) or 500 (2), 100, 578 mm.
  for (const int which : {1, 2}) {
    const Design design = support::note_design(which);
    const DesignLayout layout = design_layout(design);
    const std::array<double, 4> expected = {697, which == 1 ? 697.0 : 500.0, 100, 578};
    const std::array<const char*, 4> names = {"A", "A'", "B", "C"};
    for (int k = 0; k < 4; ++k) {
      EXPECT_EQ(layout.distances[k].name, names[k]);
      EXPECT_NEAR(layout.distances[k].to_z_m - layout.distances[k].from_z_m, expected[k] * kMm,
                  kSame_m)
          << names[k] << " of configuration " << which;
    }
    ASSERT_TRUE(layout.fixed_ring && layout.motion_ring);
    EXPECT_FALSE(layout.fixed_ring->through_joints);
    EXPECT_DOUBLE_EQ(layout.fixed_ring->radius_m, 715 * kMm);
    EXPECT_DOUBLE_EQ(layout.motion_ring->radius_m, 612.5 * kMm);
    for (const Vec3<double>& p : layout.motion_ring->points_base) {
      EXPECT_NEAR(std::hypot(p.x(), p.y()), 612.5 * kMm, kSame_m);
      EXPECT_NEAR(p.z(), 0.5 * (697 + expected[1]) * kMm, kSame_m);  // note Eq. 1
    }
    for (int i = 0; i < kLegs; ++i) {
      EXPECT_EQ(layout.fixed_joints_base[i], design.geometry.a_base[i]);
      EXPECT_EQ(layout.motion_joints_base[i], design.geometry.r0_base(i));
    }
    // The note's rings are mirrored about the x axis, so leg pairs hide each other seen along y.
    EXPECT_EQ(layout.side_axis, 1);
  }
  // Configuration 1: A = A', so the joint planes are the plates' planes.
  const DesignLayout layout = design_layout(support::note_design(1));
  ASSERT_EQ(layout.levels.size(), 4u);
  EXPECT_EQ(layout.levels[0].names, "focal plane");
  EXPECT_EQ(layout.levels[2].names, "motion plate, motion joints");
  EXPECT_EQ(layout.levels[3].names, "fixed joints, fixed plate");
  EXPECT_NEAR(layout.levels[0].z_m, 1375 * kMm, kSame_m);  // A + B + C
}

TEST(DesignLayout, RubinsExplicitJointsLieOnCirclesAndItsCameraHangsBelow) {
  const Design rubin = load_design_file(kRubin);
  ASSERT_FALSE(rubin.rings.has_value());
  const DesignLayout layout = design_layout(rubin);
  // Every base joint is 692.25 mm from the axis (e.g. hypot(227.647, 653.753)) and every
  // platform joint 697.09 mm (hypot(472.917, 512.146)), to the file's 1 um.
  ASSERT_TRUE(layout.fixed_ring && layout.motion_ring);
  EXPECT_TRUE(layout.fixed_ring->through_joints);
  EXPECT_NEAR(layout.fixed_ring->radius_m, std::hypot(227.647, 653.753) * kMm, 1e-3 * kMm);
  EXPECT_NEAR(layout.motion_ring->radius_m, std::hypot(472.917, 512.146) * kMm, 1e-3 * kMm);
  // A = A' = 403.918 mm; the pivot 2637.0 mm below the mirror plane, C = 0.
  const std::array<double, 4> expected = {403.918, 403.918, -2637.0, 0};
  for (int k = 0; k < 4; ++k)
    EXPECT_NEAR(layout.distances[k].to_z_m - layout.distances[k].from_z_m, expected[k] * kMm,
                kSame_m)
        << layout.distances[k].name;
  ASSERT_EQ(layout.levels.size(), 3u);
  EXPECT_EQ(layout.levels[0].names, "motion plate, motion joints");
  EXPECT_EQ(layout.levels[1].names, "fixed joints, fixed plate");
  EXPECT_EQ(layout.levels[2].names, "focal plane, centre of mass");
  // Mirrored about the y axis: seen along x, legs 1 and 2 would hide each other.
  EXPECT_EQ(layout.side_axis, 0);

  // Joints off any circle: no ring is drawn.
  Design off = rubin;
  off.geometry.a_base[0].x() += 5 * kMm;
  EXPECT_FALSE(design_layout(off).fixed_ring.has_value());
  EXPECT_TRUE(design_layout(off).motion_ring.has_value());
}

TEST(LayoutFigures, Figure1DrawsEachLegFromItsFixedToItsMotionJointNumbered) {
  for (const Design& design :
       {support::note_design(1), support::note_design(2), load_design_file(kRubin)}) {
    SCOPED_TRACE(design.name);
    const Figure figure = figure_1(design_layout(design), kNamed);
    EXPECT_EQ(figure.file_stem, "figure-1");
    ASSERT_EQ(figure.panels.size(), 1u);
    const Panel& top = figure.panels[0];
    EXPECT_TRUE(top.equal_scales);
    expect_legs_are_the_geometry(curve_labelled(top, "legs"), design.geometry, 0, 1);
    expect_numbered_legs(top, design.geometry);
    const Curve& fixed = curve_labelled(top, "fixed joints a_i");
    const Curve& motion = curve_labelled(top, "motion joints R b_i + t");
    EXPECT_EQ(fixed.style, CurveStyle::kMarks);
    EXPECT_NE(fixed.marker, motion.marker);
    EXPECT_NE(fixed.color, motion.color);
    EXPECT_NE(figure.footnote.find("Design: test design (test.yaml)"), std::string::npos);
    // The whole drawing, labels included, lies inside the axes.
    for (const Curve& curve : top.curves)
      for (std::size_t k = 0; k < curve.x.size(); ++k) {
        EXPECT_GT(curve.x[k], (*top.x_range)[0]);
        EXPECT_LT(curve.x[k], (*top.x_range)[1]);
        EXPECT_GT(curve.y[k], (*top.y_range)[0]);
        EXPECT_LT(curve.y[k], (*top.y_range)[1]);
      }
  }
  EXPECT_TRUE(has_curve(figure_1(design_layout(support::note_design(1)), kNamed).panels[0],
                        "fixed ring, radius 715.0 mm"));
  EXPECT_TRUE(has_curve(figure_1(design_layout(load_design_file(kRubin)), kNamed).panels[0],
                        "circle through the motion joints, radius 697.1 mm"));
}

TEST(LayoutFigures, Figure2NamesTheLevelsAndTheDistancesInMillimetres) {
  const Design config2 = support::note_design(2);
  const Figure figure = figure_2(design_layout(config2), kNamed);
  EXPECT_EQ(figure.file_stem, "figure-2");
  const Panel& side = figure.panels[0];
  EXPECT_EQ(side.x_label, "y (mm)");
  EXPECT_NE(side.title.find("y-z seen from +x"), std::string::npos) << side.title;
  expect_legs_are_the_geometry(curve_labelled(side, "legs"), config2.geometry, 1, 2);
  // Eqs. 1-2: the joint planes at (A -+ A') / 2 = 98.5 and 598.5 mm.
  for (const char* level :
       {"z = 1375.0 mm: focal plane", "z = 797.0 mm: centre of mass", "z = 697.0 mm: motion plate",
        "z = 598.5 mm: motion joints", "z = 98.5 mm: fixed joints", "z = 0.0 mm: fixed plate"}) {
    const Curve& line = curve_labelled(side, level);
    EXPECT_TRUE(line.dashed) << level;
    EXPECT_EQ(line.y[0], line.y[1]) << level;
  }
  for (const char* distance :
       {"A = 697.0 mm (plates)", "A' = 500.0 mm (joint planes)",
        "B = 100.0 mm (plate to centre of mass)", "C = 578.0 mm (centre of mass to focal plane)"}) {
    // The dimension line spans its distance, between its end ticks.
    const Curve& line = curve_labelled(side, distance);
    ASSERT_EQ(line.x.size(), 6u) << distance;
    EXPECT_EQ(line.x[0], line.x[1]) << distance;
  }
  EXPECT_NEAR(curve_labelled(side, "A' = 500.0 mm (joint planes)").y[0], 98.5, kSame_mm);
  EXPECT_NEAR(curve_labelled(side, "A' = 500.0 mm (joint planes)").y[1], 598.5, kSame_mm);
  std::set<std::string> letters;
  for (const TextLabel& label : side.labels) letters.insert(label.text);
  EXPECT_EQ(letters, (std::set<std::string>{"A", "A'", "B", "C"}));

  const Design rubin = load_design_file(kRubin);
  const Panel rubin_side = figure_2(design_layout(rubin), kNamed).panels[0];
  EXPECT_EQ(rubin_side.x_label, "x (mm)");
  expect_legs_are_the_geometry(curve_labelled(rubin_side, "legs"), rubin.geometry, 0, 2);
  EXPECT_TRUE(has_curve(rubin_side, "z = -2233.1 mm: focal plane, centre of mass"));
  EXPECT_TRUE(has_curve(rubin_side, "B = -2637.0 mm (plate to centre of mass)"));
  // C = 0: named in the key, no line drawn, no letter.
  const Curve& c = curve_labelled(rubin_side, "C = 0.0 mm (centre of mass to focal plane)");
  EXPECT_EQ(c.x.size(), 2u);
  EXPECT_EQ(c.x[0], c.x[1]);
  EXPECT_EQ(c.y[0], c.y[1]);
  for (const TextLabel& label : rubin_side.labels) EXPECT_NE(label.text, "C");
}

TEST(LayoutFigures, TheStartDesignIsDrawnFaintAndDashedUnderTheDesign) {
  const DesignLayout optimum = design_layout(support::note_design(2));
  const DesignLayout start = design_layout(support::note_design(1));
  const Figure top = figure_1(optimum, kNamed, start);
  const Panel& panel = top.panels[0];
  const Curve& start_legs = curve_labelled(panel, "start: legs");
  EXPECT_TRUE(start_legs.dashed);
  expect_legs_are_the_geometry(start_legs, support::note_geometry(1), 0, 1);
  EXPECT_TRUE(curve_labelled(panel, "start: rings").dashed);
  // Underneath: before the design's own legs.
  EXPECT_EQ(panel.curves[0].label, "start: rings");
  expect_legs_are_the_geometry(curve_labelled(panel, "legs"), support::note_geometry(2), 0, 1);
  EXPECT_NE(top.footnote.find("Faint, dashed: the start design"), std::string::npos);
  EXPECT_TRUE(curve_labelled(figure_2(optimum, kNamed, start).panels[0], "start: legs").dashed);
  const auto figures = layout_figures(support::note_design(2), kNamed);
  ASSERT_EQ(figures.size(), 2u);
  EXPECT_NE(figures[0].second.find("(note Figure 1)"), std::string::npos);
  EXPECT_EQ(figures[0].second.find("start"), std::string::npos);
}

TEST(LayoutFigures, RenderedSvgsAreWellFormed) {
  if (!gnuplot_available()) GTEST_SKIP() << "gnuplot is not installed";
  if (std::system("xmllint --version >/dev/null 2>&1") != 0) GTEST_SKIP() << "xmllint missing";
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("hexapod-layout-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const Design rubin = load_design_file(kRubin);
  const Design start = support::note_design(1);
  for (const auto& [figure, caption] : layout_figures(rubin, kNamed, &start)) {
    render_figure(figure, dir);
    const std::filesystem::path svg = dir / (figure.file_stem + ".svg");
    EXPECT_EQ(std::system(("xmllint --noout " + svg.string()).c_str()), 0) << svg;
    EXPECT_GT(std::filesystem::file_size(dir / (figure.file_stem + ".png")), 1000u);
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hexapod::io::layout_figures_test
