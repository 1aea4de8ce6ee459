// Figures as data, rendered with gnuplot (docs/formats.md).
//
// A Figure is a page of Panels in a grid (`set multiplot layout rows,columns title ...`), each
// Panel a set of labelled, coloured Curves y(x) with a title, axis labels (which carry the units),
// a key outside the plot (it never covers the data), a grid, texts placed at data coordinates
// and, for a drawing (a layout), equal scales on both axes. A Curve is drawn in the style its
// data calls for: lines for a finely sampled function, points for scattered measurements, bars
// for categories and histograms (hatched for a category without a value), a filled band between
// two edges for a tolerance, separate segments, large marks for a few points that matter; a line
// may be dashed. Curves are drawn in order, so a band given first lies under the rest; a curve
// with an empty label has no key entry.
// gnuplot_script turns a Figure into a self-contained gnuplot script: the data inline as
// $panel<p>_curve<c> datablocks, every text in single quotes (where gnuplot substitutes neither
// `command` nor @macro; ' is written '') and rendered literally (noenhanced: '_' and '^' stay as
// they are). Only finite numbers are ever written.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace hexapod::io {

enum class CurveStyle {
  kLines,        // joined by lines: a function sampled finely
  kLinesPoints,  // each point marked and joined: a short ordered sequence
  kPoints,       // each point marked, nothing joined: scattered data
  kBars,         // a filled bar from 0 to y at each x, bar_width wide: categories, histograms
  kHatchedBars,  // the same outlined and hatched: a category that has no value
  kBand,         // filled between y (the lower edge) and y_high at each x: a tolerance band
  kSegments,     // points 1-2, 3-4, ... each joined, the pairs apart: separate segments
  kMarks,        // each point marked large, nothing joined: a few points that matter
};

// The mark of kPoints, kLinesPoints and kMarks.
enum class Marker { kDisc, kCircle, kSquare, kTriangle, kDiamond };

// A text at data coordinates (x, y), anchored there by its left end, centre or right end, turned
// by `rotation_deg` counter-clockwise (90: read from below).
enum class Anchor { kLeft, kCentre, kRight };
struct TextLabel {
  std::string text;
  double x, y;
  Anchor anchor = Anchor::kCentre;
  double rotation_deg = 0;
  std::string color = "#000000";
};

struct Curve {
  std::string label;  // the key entry
  std::string color;  // "#rrggbb"
  std::vector<double> x, y;
  CurveStyle style = CurveStyle::kLines;
  double bar_width = 0.8;           // kBars and kHatchedBars: in x units
  std::vector<double> y_high = {};  // kBand only: the upper edge at each x
  Marker marker = Marker::kDisc;
  bool dashed = false;  // the line dashed: kLines, kLinesPoints, kSegments
};

struct Panel {
  std::string title, x_label, y_label;  // labels with units, e.g. "γ (deg)"
  std::vector<Curve> curves;
  std::optional<std::array<double, 2>> x_range;  // empty: gnuplot's autoscale
  std::vector<double> x_tics;                    // tic positions; empty: automatic
  std::optional<std::array<double, 2>> y_range;  // empty: gnuplot's autoscale
  std::vector<std::string> x_tic_labels = {};    // one per x tic, for categories; empty: numbers
  std::vector<TextLabel> labels = {};            // drawn over the curves
  bool equal_scales = false;                     // one data unit as long on both axes (a drawing)
};

struct Figure {
  std::string file_stem;  // "figure-3": figure-3.gp, figure-3.svg, figure-3.png
  std::string title;
  int columns = 1;  // panels fill the grid row by row
  std::vector<Panel> panels;
  std::string footnote;  // printed small at the bottom, e.g. the design and its file; '\n' breaks
};

// Whether `gnuplot --version` runs and succeeds (its output is discarded).
bool gnuplot_available();

// A gnuplot script drawing `figure` on the terminal set by `terminal_line` (a whole command, e.g.
// "set terminal pngcairo size 1600,1000") into `output_file`. Throws InputError when the figure
// cannot be drawn: no panels, columns < 1, a panel without curves, tic labels not one per tic, an
// empty curve, x and y (or a band's y_high) of different lengths, y_high on a curve that is not a
// band, segments with an odd number of points, a bar width not positive, a color not "#rrggbb",
// or a number that is not finite (named by figure, panel, curve or label, and point).
std::string gnuplot_script(const Figure& figure, const std::string& terminal_line,
                           const std::string& output_file);

// Writes <stem>.gp into `dir`, a script as above (the data written once) that draws <stem>.svg and
// <stem>.png (pngcairo; 1600 x 1000 px for several panels or a panel on equal scales, 1200 x 800
// px for one other), and renders both by running gnuplot on it in `dir`, so `gnuplot <stem>.gp`
// there re-renders them by hand.
// Throws InputError as gnuplot_script does, when a file cannot be written, or with gnuplot's
// stderr when gnuplot fails or leaves an output missing or empty.
void render_figure(const Figure& figure, const std::filesystem::path& dir);

}  // namespace hexapod::io
