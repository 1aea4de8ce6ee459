// Tests of io/plot.hpp: the gnuplot script holds the data, the texts (quoted so gnuplot takes them
// literally) and one plot per panel in a multiplot layout; bad data is refused before anything is
// written; rendering (when gnuplot is installed) writes a script, an SVG and a PNG.
#include "hexapod/io/plot.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>

#include "hexapod/io/input_error.hpp"

namespace hexapod::io::plot_test {
namespace {

namespace fs = std::filesystem;

const std::string kTerminal = "set terminal svg size 800,600";

Panel panel(const std::string& title, int curves) {
  Panel p{title,
          "γ (deg)",
          "F/w",
          {},
          std::array<double, 2>{0, 360},
          {0, 120, 240, 360},
          std::array<double, 2>{-1, 1}};
  for (int c = 0; c < curves; ++c)
    p.curves.push_back(
        {"curve " + std::to_string(c + 1), "#ff0000", {0, 180, 360}, {0.25, -0.5 + c, 0.125}});
  return p;
}

Figure figure(int panels, int columns) {
  Figure f{"test-figure", "A test figure", columns, {}, "design: test (nowhere)"};
  for (int p = 0; p < panels; ++p) f.panels.push_back(panel("panel " + std::to_string(p + 1), 2));
  return f;
}

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(PlotScript, HoldsTheDataInline) {
  const std::string script = gnuplot_script(figure(1, 1), kTerminal, "out.svg");
  EXPECT_NE(script.find("$panel1_curve1 << EOD\n0 0.25\n180 -0.5\n360 0.125\nEOD\n"),
            std::string::npos)
      << script;
  EXPECT_NE(script.find("$panel1_curve2 << EOD\n0 0.25\n180 0.5\n360 0.125\nEOD\n"),
            std::string::npos);
}

TEST(PlotScript, HoldsTheTitlesLabelsAndLegend) {
  const std::string script = gnuplot_script(figure(1, 1), kTerminal, "out.svg");
  EXPECT_NE(script.find(kTerminal + "\n"), std::string::npos);
  EXPECT_NE(script.find("set output 'out.svg'"), std::string::npos);
  EXPECT_NE(script.find("title 'A test figure'"), std::string::npos);
  EXPECT_NE(script.find("set title 'panel 1'"), std::string::npos);
  EXPECT_NE(script.find("set xlabel 'γ (deg)'"), std::string::npos);
  EXPECT_NE(script.find("set ylabel 'F/w'"), std::string::npos);
  EXPECT_NE(script.find("'design: test (nowhere)'"), std::string::npos);
  EXPECT_NE(script.find("lc rgb '#ff0000' title 'curve 2'"), std::string::npos);
  EXPECT_NE(script.find("set key"), std::string::npos);
  EXPECT_NE(script.find("set grid"), std::string::npos);
  EXPECT_NE(script.find("set xrange [0:360]"), std::string::npos);
  EXPECT_NE(script.find("set yrange [-1:1]"), std::string::npos);
  EXPECT_NE(script.find("set xtics (0, 120, 240, 360)"), std::string::npos);
}

TEST(PlotScript, DrawsOnePlotPerPanelInAMultiplotLayout) {
  const std::string script = gnuplot_script(figure(5, 3), kTerminal, "out.svg");
  EXPECT_EQ(count(script, "\nplot "), 5);
  EXPECT_NE(script.find("set multiplot layout 2,3 title 'A test figure'"), std::string::npos)
      << script;
  EXPECT_EQ(count(script, "unset multiplot"), 1);
}

TEST(PlotScript, LeavesRangesAndTicsNotGivenToGnuplot) {
  Figure f = figure(1, 1);
  f.panels[0].x_range.reset();
  f.panels[0].x_tics.clear();
  f.panels[0].y_range.reset();
  const std::string script = gnuplot_script(f, kTerminal, "out.svg");
  EXPECT_NE(script.find("set xrange [*:*]"), std::string::npos);
  EXPECT_NE(script.find("set yrange [*:*]"), std::string::npos);
  EXPECT_NE(script.find("set xtics autofreq"), std::string::npos);
}

TEST(PlotScript, QuotesTextsLiterally) {
  Figure f = figure(1, 1);
  f.title = "it's `rm -rf x` @macro \"q\"";
  f.panels[0].curves[0].label = "leg's";
  const std::string script = gnuplot_script(f, kTerminal, "out.svg");
  // Single quotes: no escapes, no `command` or @macro substitution; a quote is doubled.
  EXPECT_NE(script.find("title 'it''s `rm -rf x` @macro \"q\"'"), std::string::npos) << script;
  EXPECT_NE(script.find("title 'leg''s'"), std::string::npos);
}

TEST(PlotScript, BreaksLinesWithNewlineEscapes) {
  Figure f = figure(1, 1);
  f.title = "first\nsecond";
  const std::string script = gnuplot_script(f, kTerminal, "out.svg");
  EXPECT_NE(script.find("title 'first'.\"\\n\".'second'"), std::string::npos) << script;
}

TEST(PlotScript, DrawsEachCurveInItsStyle) {
  Figure f = figure(1, 1);
  Panel& p = f.panels[0];
  p.curves[0].style = CurveStyle::kPoints;
  p.curves[1].style = CurveStyle::kBars;
  p.curves[1].bar_width = 0.25;
  p.curves.push_back({"hatched", "#808080", {1}, {2}, CurveStyle::kHatchedBars});
  p.curves.push_back({"band", "#00ff00", {0, 360}, {-1, -1}, CurveStyle::kBand, 0.8, {1, 1}});
  p.curves.push_back({"joined", "#0000ff", {0, 1}, {0, 1}, CurveStyle::kLinesPoints});
  p.x_tic_labels = {"a", "b", "c's", "d"};
  const std::string script = gnuplot_script(f, kTerminal, "out.svg");
  EXPECT_NE(script.find("$panel1_curve1 using 1:2 with points pt 7"), std::string::npos) << script;
  EXPECT_NE(script.find("$panel1_curve2 using 1:2:(0.25) with boxes fs solid"), std::string::npos);
  EXPECT_NE(script.find("$panel1_curve3 using 1:2:(0.8) with boxes fs pattern"), std::string::npos);
  EXPECT_NE(script.find("$panel1_curve4 using 1:2:3 with filledcurves"), std::string::npos);
  EXPECT_NE(script.find("$panel1_curve4 << EOD\n0 -1 1\n360 -1 1\nEOD\n"), std::string::npos);
  EXPECT_NE(script.find("$panel1_curve5 using 1:2 with linespoints"), std::string::npos);
  EXPECT_EQ(script.find("with lines "), std::string::npos);
  EXPECT_NE(script.find("set xtics ('a' 0, 'b' 120, 'c''s' 240, 'd' 360)"), std::string::npos);
}

TEST(PlotScript, DrawsADrawingsSegmentsMarksAndTextsOnEqualScales) {
  Figure f = figure(1, 1);
  Panel& p = f.panels[0];
  p.curves[0] = {"legs", "#606060", {0, 1, 2, 3}, {0, 1, 0, 1}, CurveStyle::kSegments};
  p.curves[0].dashed = true;
  p.curves[1] = {"joints", "#ff0000", {0, 1}, {0, 1}, CurveStyle::kMarks};
  p.curves[1].marker = Marker::kCircle;
  p.curves.push_back({"", "#000000", {5}, {5}, CurveStyle::kMarks});
  p.labels = {{"leg 1's", 0.5, 0.25}, {"A", -1, 2, Anchor::kRight, 90, "#00ff00"}};
  p.equal_scales = true;
  const std::string script = gnuplot_script(f, kTerminal, "out.svg");
  // A blank line between the segments, none after the last.
  EXPECT_NE(script.find("$panel1_curve1 << EOD\n0 0\n1 1\n\n2 0\n3 1\nEOD\n"), std::string::npos)
      << script;
  EXPECT_NE(script.find("$panel1_curve1 using 1:2 with lines lw 2 dt 2 lc rgb '#606060'"),
            std::string::npos);
  EXPECT_NE(script.find("$panel1_curve2 using 1:2 with points pt 6 ps 2.5"), std::string::npos);
  EXPECT_NE(script.find("$panel1_curve3 using 1:2 with points pt 7 ps 2.5"), std::string::npos);
  EXPECT_NE(script.find("title ''"), std::string::npos);  // no key entry
  EXPECT_NE(script.find("set label 100 'leg 1''s' at first 0.5,0.25 center rotate by 0 tc rgb "
                        "'#000000' front\n"),
            std::string::npos);
  EXPECT_NE(script.find("set label 101 'A' at first -1,2 right rotate by 90 tc rgb '#00ff00'"),
            std::string::npos);
  // Set before the plot and unset after it, as the equal scales: the next panel is clear.
  const std::size_t plot = script.find("\nplot ");
  EXPECT_LT(script.find("set size ratio -1\n"), plot);
  EXPECT_LT(script.find("set label 100"), plot);
  EXPECT_GT(script.find("unset label 101\n"), plot);
  EXPECT_GT(script.find("set size noratio\n"), plot);
  EXPECT_EQ(gnuplot_script(figure(1, 1), kTerminal, "out.svg").find("set size"), std::string::npos);
}

TEST(PlotScript, RefusesOddSegmentsAndBadLabels) {
  Figure odd = figure(1, 1);
  odd.panels[0].curves[0].style = CurveStyle::kSegments;  // three points
  EXPECT_THROW(gnuplot_script(odd, kTerminal, "out.svg"), InputError);
  Figure nan = figure(1, 1);
  nan.panels[0].labels = {{"x", std::numeric_limits<double>::quiet_NaN(), 0}};
  try {
    gnuplot_script(nan, kTerminal, "out.svg");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("label 'x'"), std::string::npos) << e.what();
  }
  Figure color = figure(1, 1);
  color.panels[0].labels = {{"x", 0, 0, Anchor::kLeft, 0, "black"}};
  EXPECT_THROW(gnuplot_script(color, kTerminal, "out.svg"), InputError);
}

TEST(PlotScript, RefusesBadBandsBarsAndTicLabels) {
  Figure band = figure(1, 1);
  band.panels[0].curves[0].style = CurveStyle::kBand;
  EXPECT_THROW(gnuplot_script(band, kTerminal, "out.svg"), InputError) << "no upper edges";
  Figure edges = figure(1, 1);
  edges.panels[0].curves[0].y_high = {1, 1, 1};
  EXPECT_THROW(gnuplot_script(edges, kTerminal, "out.svg"), InputError) << "edges, not a band";
  Figure bar = figure(1, 1);
  bar.panels[0].curves[0].style = CurveStyle::kBars;
  bar.panels[0].curves[0].bar_width = 0;
  EXPECT_THROW(gnuplot_script(bar, kTerminal, "out.svg"), InputError);
  Figure tics = figure(1, 1);
  tics.panels[0].x_tic_labels = {"one"};
  EXPECT_THROW(gnuplot_script(tics, kTerminal, "out.svg"), InputError);
}

TEST(PlotScript, RefusesANaN) {
  Figure f = figure(2, 2);
  f.panels[1].curves[1].y[1] = std::numeric_limits<double>::quiet_NaN();
  try {
    gnuplot_script(f, kTerminal, "out.svg");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("panel 'panel 2', curve 'curve 2', point 2"),
              std::string::npos)
        << e.what();
  }
}

TEST(PlotScript, RefusesAnInfinity) {
  Figure f = figure(1, 1);
  f.panels[0].curves[0].x[0] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(gnuplot_script(f, kTerminal, "out.svg"), InputError);
}

TEST(PlotScript, RefusesMismatchedOrEmptyCurves) {
  Figure mismatched = figure(1, 1);
  mismatched.panels[0].curves[0].y.pop_back();
  EXPECT_THROW(gnuplot_script(mismatched, kTerminal, "out.svg"), InputError);
  Figure empty = figure(1, 1);
  empty.panels[0].curves[0].x.clear();
  empty.panels[0].curves[0].y.clear();
  EXPECT_THROW(gnuplot_script(empty, kTerminal, "out.svg"), InputError);
}

TEST(PlotScript, RefusesABadColor) {
  Figure f = figure(1, 1);
  f.panels[0].curves[0].color = "red' lw 9 '";
  EXPECT_THROW(gnuplot_script(f, kTerminal, "out.svg"), InputError);
}

TEST(PlotScript, RefusesAFigureWithoutPanelsOrCurves) {
  EXPECT_THROW(gnuplot_script(figure(0, 1), kTerminal, "out.svg"), InputError);
  Figure no_curves = figure(1, 1);
  no_curves.panels[0].curves.clear();
  EXPECT_THROW(gnuplot_script(no_curves, kTerminal, "out.svg"), InputError);
  EXPECT_THROW(gnuplot_script(figure(2, 0), kTerminal, "out.svg"), InputError);
}

TEST(PlotScript, RefusesAFileStemThatIsNotAPlainName) {
  for (const char* stem : {"", "../escape", "a b", ".hidden"}) {
    Figure f = figure(1, 1);
    f.file_stem = stem;
    EXPECT_THROW(gnuplot_script(f, kTerminal, "out.svg"), InputError) << stem;
  }
}

TEST(PlotScript, KeepsTheFootnoteClearOfThePanels) {
  Figure f = figure(4, 2);
  f.footnote = "one\ntwo";
  const std::string script = gnuplot_script(f, kTerminal, "out.svg");
  // Two footnote lines of 0.025 below two rows: scale 1 - 0.05 * 2 / 0.9, offset 0.05 - (1 - s)
  // / 4.
  EXPECT_NE(script.find("scale 1,0.8888888889 offset 0,0.02222222222"), std::string::npos)
      << script;
  EXPECT_NE(script.find("set label 1 'one' at screen 0.01,0.035"), std::string::npos);
  EXPECT_NE(script.find("set label 2 'two' at screen 0.01,0.01"), std::string::npos);
  f.footnote = "1\n2\n3\n4\n5\n6\n7\n8\n9\n10";
  EXPECT_THROW(gnuplot_script(f, kTerminal, "out.svg"), InputError);
}

class PlotRender : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!gnuplot_available()) GTEST_SKIP() << "gnuplot is not installed (gnuplot --version fails)";
    dir_ = fs::temp_directory_path() / ("hexapod-plot-test-" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  fs::path dir_;
};

TEST_F(PlotRender, WritesTheScriptSvgAndPng) {
  render_figure(figure(4, 2), dir_);
  for (const char* name : {"test-figure.gp", "test-figure.svg", "test-figure.png"}) {
    ASSERT_TRUE(fs::exists(dir_ / name)) << name;
    EXPECT_GT(fs::file_size(dir_ / name), 0u) << name;
  }
  EXPECT_EQ(read(dir_ / "test-figure.png").substr(0, 8), "\x89PNG\r\n\x1a\n");
  EXPECT_NE(read(dir_ / "test-figure.svg").find("A test figure"), std::string::npos);
}

TEST_F(PlotRender, ReportsGnuplotsError) {
  Figure f = figure(1, 1);
  f.file_stem = "broken";
  f.panels[0].x_range = std::array<double, 2>{1, 1};  // an empty x range: gnuplot refuses
  try {
    render_figure(f, dir_);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("gnuplot"), std::string::npos) << e.what();
  }
}

TEST(PlotRenderDirectory, RefusesAMissingDirectory) {
  EXPECT_THROW(render_figure(figure(1, 1), "/nonexistent/hexapod-plot-test"), InputError);
}

}  // namespace
}  // namespace hexapod::io::plot_test
