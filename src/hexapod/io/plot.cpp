#include "hexapod/io/plot.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "hexapod/io/format.hpp"
#include "hexapod/io/input_error.hpp"

namespace hexapod::io {
namespace fs = std::filesystem;
namespace {

// Canvas sizes, px, and the font sizes that stay readable on them, pt.
constexpr int kMultiPanelWidth_px = 1600, kMultiPanelHeight_px = 1000;
constexpr int kSinglePanelWidth_px = 1200, kSinglePanelHeight_px = 800;
constexpr int kFont_pt = 14, kTitleFont_pt = 18, kFootnoteFont_pt = 11;
constexpr double kLineWidth = 2;
// Marks: those of a short sequence stand out, those of scattered data (hundreds of points) stay
// apart; sizes in gnuplot's point-size units.
constexpr double kMarkSize = 1.5, kScatterMarkSize = 0.6, kLargeMarkSize = 2.5;
constexpr int kDashType = 2;  // gnuplot's dash pattern "-- "
// Text labels are numbered from here, clear of the footnote's (1, 2, ...).
constexpr int kFirstTextLabel = 100;
// A bar's fill lets the grid show through a little; a band's lets the curves over it show.
constexpr double kBarOpacity = 0.8, kBandOpacity = 0.2;
constexpr int kHatchPattern = 4;  // gnuplot's diagonal hatch
// pngcairo draws a point of font size as 96/72 px; the SVG's text is scaled to the same size.
constexpr double kSvgFontScale = 96.0 / 72;
// The screen fraction kept free at the bottom for each line of the footnote.
constexpr double kFootnoteLineHeight = 0.025;
// Ten significant digits, as in the CSV series: far finer than a plot resolves.
constexpr int kPlotDigits = 10;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// A gnuplot string expression for `text`: single-quoted pieces (no escapes, no `command` or
// @macro substitution; ' doubled) joined by "\n" where the text breaks lines.
std::string quoted(const std::string& text) {
  std::string out;
  const std::vector<std::string> lines = lines_of(text);
  for (std::size_t k = 0; k < lines.size(); ++k) {
    if (k > 0) out += ".\"\\n\".";
    out += '\'';
    for (const char c : lines[k]) {
      if (c == '\'') out += '\'';
      out += c;
    }
    out += '\'';
  }
  return out.empty() ? "''" : out;
}

bool is_color(const std::string& color) {
  if (color.size() != 7 || color[0] != '#') return false;
  for (std::size_t k = 1; k < color.size(); ++k)
    if (!std::isxdigit(static_cast<unsigned char>(color[k]))) return false;
  return true;
}

std::string range(const std::optional<std::array<double, 2>>& limits) {
  if (!limits) return "[*:*]";
  std::string text = "[";
  return text.append(significant((*limits)[0], kPlotDigits))
      .append(":")
      .append(significant((*limits)[1], kPlotDigits))
      .append("]");
}

std::string block_name(std::size_t panel, std::size_t curve) {
  return "$panel" + std::to_string(panel + 1) + "_curve" + std::to_string(curve + 1);
}

int rows_of(const Figure& figure) {
  const int panels = static_cast<int>(figure.panels.size());
  return (panels + figure.columns - 1) / figure.columns;
}

// The multiplot layout's `scale 1,s offset 0,o` that keeps the bottom `footnote_height` of the
// page free. gnuplot 5.4 shrinks each plot about the centre of its cell (of height
// (1 - title) / rows) and then adds the offset, so with
//   s = 1 - footnote rows / (1 - title),   o = footnote - (1 - s) / (2 rows)
// the bottom row starts at the footnote's top and the top row still ends below the title; every
// gap between rows grows by the footnote's height. kMaxTitleHeight bounds gnuplot's title band
// from above (a smaller band only leaves a little more room).
constexpr double kMaxTitleHeight = 0.1;
// Below this the panels would be mostly footnote.
constexpr double kMinLayoutScale = 0.5;

double footnote_height(const Figure& figure) {
  return kFootnoteLineHeight * static_cast<double>(lines_of(figure.footnote).size());
}

double layout_scale(int rows, double footnote_height) {
  return 1 - footnote_height * rows / (1 - kMaxTitleHeight);
}

std::string layout_scale_and_offset(int rows, double footnote_height) {
  const double scale = layout_scale(rows, footnote_height);
  const double offset = footnote_height - (1 - scale) / (2 * rows);
  return " scale 1," + significant(scale, kPlotDigits) + " offset 0," +
         significant(offset, kPlotDigits);
}

bool is_file_stem(const std::string& stem) {
  if (stem.empty() || stem[0] == '.') return false;
  for (const char c : stem)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.')
      return false;
  return true;
}

void check(const Curve& curve, const std::string& on) {
  if (!is_color(curve.color)) throw InputError(on + ": color '" + curve.color + "' is not #rrggbb");
  if (curve.x.empty()) throw InputError(on + ": no points");
  if (curve.x.size() != curve.y.size())
    throw InputError(on + ": " + std::to_string(curve.x.size()) + " x values but " +
                     std::to_string(curve.y.size()) + " y values");
  const bool band = curve.style == CurveStyle::kBand;
  if (band && curve.y_high.size() != curve.x.size())
    throw InputError(on + ": " + std::to_string(curve.x.size()) + " x values but " +
                     std::to_string(curve.y_high.size()) + " upper edges of the band");
  if (!band && !curve.y_high.empty()) throw InputError(on + ": upper edges on a curve not a band");
  if (curve.style == CurveStyle::kSegments && curve.x.size() % 2 != 0)
    throw InputError(on + ": " + std::to_string(curve.x.size()) +
                     " points do not pair into segments");
  if (!(std::isfinite(curve.bar_width) && curve.bar_width > 0))
    throw InputError(on + ": the bar width " + significant(curve.bar_width, kPlotDigits) +
                     " is not positive");
  for (std::size_t k = 0; k < curve.x.size(); ++k) {
    const double high = band ? curve.y_high[k] : 0;
    if (!std::isfinite(curve.x[k]) || !std::isfinite(curve.y[k]) || !std::isfinite(high))
      throw InputError(on + ", point " + std::to_string(k + 1) + ": (" +
                       significant(curve.x[k], kPlotDigits) + ", " +
                       significant(curve.y[k], kPlotDigits) +
                       (band ? ", " + significant(high, kPlotDigits) : "") + ") is not finite");
  }
}

void check(const Figure& figure) {
  const std::string where = "figure '" + figure.file_stem + "'";
  if (!is_file_stem(figure.file_stem))
    throw InputError(where + ": a file stem is letters, digits, '-', '_' and '.'");
  if (figure.panels.empty()) throw InputError(where + ": no panels");
  if (figure.columns < 1) throw InputError(where + ": columns must be at least 1");
  if (layout_scale(rows_of(figure), footnote_height(figure)) < kMinLayoutScale)
    throw InputError(where + ": the footnote leaves too little room for the panels");
  for (const Panel& panel : figure.panels) {
    const std::string at = where + ", panel '" + panel.title + "'";
    if (panel.curves.empty()) throw InputError(at + ": no curves");
    for (const auto& limits : {panel.x_range, panel.y_range})
      if (limits && !(std::isfinite((*limits)[0]) && std::isfinite((*limits)[1])))
        throw InputError(at + ": a range is not finite");
    for (const double tic : panel.x_tics)
      if (!std::isfinite(tic)) throw InputError(at + ": a tic is not finite");
    if (!panel.x_tic_labels.empty() && panel.x_tic_labels.size() != panel.x_tics.size())
      throw InputError(at + ": " + std::to_string(panel.x_tic_labels.size()) + " tic labels for " +
                       std::to_string(panel.x_tics.size()) + " tics");
    for (const Curve& curve : panel.curves) check(curve, at + ", curve '" + curve.label + "'");
    for (const TextLabel& label : panel.labels) {
      const std::string on = at + ", label '" + label.text + "'";
      if (!is_color(label.color))
        throw InputError(on + ": color '" + label.color + "' is not #rrggbb");
      if (!std::isfinite(label.x) || !std::isfinite(label.y) || !std::isfinite(label.rotation_deg))
        throw InputError(on + ": (" + significant(label.x, kPlotDigits) + ", " +
                         significant(label.y, kPlotDigits) + ") turned by " +
                         significant(label.rotation_deg, kPlotDigits) + " deg is not finite");
    }
  }
}

// The header comment and the datablocks: everything a script needs before its first plot.
std::string preamble(const Figure& figure) {
  std::ostringstream out;
  out << "# " << figure.file_stem << ": drawn by hexapod " << HEXAPOD_VERSION << "; run `gnuplot "
      << figure.file_stem << ".gp` here to draw it again.\n";
  for (std::size_t p = 0; p < figure.panels.size(); ++p) {
    for (std::size_t c = 0; c < figure.panels[p].curves.size(); ++c) {
      const Curve& curve = figure.panels[p].curves[c];
      out << '\n' << block_name(p, c) << " << EOD\n";
      for (std::size_t k = 0; k < curve.x.size(); ++k) {
        out << significant(curve.x[k], kPlotDigits) << ' ' << significant(curve.y[k], kPlotDigits);
        if (curve.style == CurveStyle::kBand)
          out << ' ' << significant(curve.y_high[k], kPlotDigits);
        out << '\n';
        // A blank line ends a segment: gnuplot joins no points across it.
        if (curve.style == CurveStyle::kSegments && k % 2 == 1 && k + 1 < curve.x.size())
          out << '\n';
      }
      out << "EOD\n";
    }
  }
  return out.str();
}

// gnuplot's point type of a marker (the same in pngcairo and svg).
int point_type(Marker marker) {
  switch (marker) {
    case Marker::kDisc:
      return 7;
    case Marker::kCircle:
      return 6;
    case Marker::kSquare:
      return 5;
    case Marker::kTriangle:
      return 9;
    case Marker::kDiamond:
      return 13;
  }
  return 7;
}

// The `using ... with ...` of a curve, up to its colour.
std::string style_clause(const Curve& curve) {
  const std::string width = "(" + significant(curve.bar_width, kPlotDigits) + ")";
  const std::string line = " lw " + significant(kLineWidth, kPlotDigits) +
                           (curve.dashed ? " dt " + std::to_string(kDashType) : "");
  const std::string points = " pt " + std::to_string(point_type(curve.marker)) + " ps ";
  switch (curve.style) {
    case CurveStyle::kLines:
    case CurveStyle::kSegments:
      return "using 1:2 with lines" + line;
    case CurveStyle::kLinesPoints:
      return "using 1:2 with linespoints" + points + significant(kMarkSize, kPlotDigits) + line;
    case CurveStyle::kPoints:
      return "using 1:2 with points" + points + significant(kScatterMarkSize, kPlotDigits);
    case CurveStyle::kMarks:
      return "using 1:2 with points" + points + significant(kLargeMarkSize, kPlotDigits) + line;
    case CurveStyle::kBars:
      return "using 1:2:" + width + " with boxes fs solid " +
             significant(kBarOpacity, kPlotDigits) + " noborder";
    case CurveStyle::kHatchedBars:
      return "using 1:2:" + width + " with boxes fs pattern " + std::to_string(kHatchPattern) +
             " border" + line;
    case CurveStyle::kBand:
      return "using 1:2:3 with filledcurves fs transparent solid " +
             significant(kBandOpacity, kPlotDigits) + " noborder";
  }
  return {};
}

const char* anchor_word(Anchor anchor) {
  switch (anchor) {
    case Anchor::kLeft:
      return "left";
    case Anchor::kCentre:
      return "center";
    case Anchor::kRight:
      return "right";
  }
  return "center";
}

// The panel's texts as numbered labels, set before its plot and unset after it.
std::string set_text_labels(const Panel& panel) {
  std::ostringstream out;
  for (std::size_t k = 0; k < panel.labels.size(); ++k) {
    const TextLabel& label = panel.labels[k];
    out << "set label " << kFirstTextLabel + k << ' ' << quoted(label.text) << " at first "
        << significant(label.x, kPlotDigits) << ',' << significant(label.y, kPlotDigits) << ' '
        << anchor_word(label.anchor) << " rotate by "
        << significant(label.rotation_deg, kPlotDigits) << " tc rgb '" << label.color
        << "' front\n";
  }
  return out.str();
}

std::string unset_text_labels(const Panel& panel) {
  std::string out;
  for (std::size_t k = 0; k < panel.labels.size(); ++k)
    out += "unset label " + std::to_string(kFirstTextLabel + k) + '\n';
  return out;
}

// Draws the figure from the datablocks into one output.
std::string drawing(const Figure& figure, const std::string& terminal_line,
                    const std::string& output_file) {
  const std::vector<std::string> footnote = lines_of(figure.footnote);
  std::ostringstream out;
  out << '\n'
      << terminal_line << '\n'
      << "set termoption noenhanced\n"
      << "set encoding utf8\n"
      << "set output " << quoted(output_file) << '\n'
      << "set multiplot layout " << rows_of(figure) << ',' << figure.columns << " title "
      << quoted(figure.title) << " font '," << kTitleFont_pt << "'"
      << layout_scale_and_offset(rows_of(figure), footnote_height(figure)) << '\n';
  // Footnote lines as screen labels, drawn with the first panel only.
  for (std::size_t k = 0; k < footnote.size(); ++k)
    out << "set label " << k + 1 << ' ' << quoted(footnote[k]) << " at screen 0.01,"
        << significant(kFootnoteLineHeight * (static_cast<double>(footnote.size() - k) - 0.6),
                       kPlotDigits)
        << " left font '," << kFootnoteFont_pt << "'\n";
  out << "set grid\n"
      << "set key outside right top vertical Left reverse samplen 2 width 1\n";
  for (std::size_t p = 0; p < figure.panels.size(); ++p) {
    const Panel& panel = figure.panels[p];
    out << "set title " << quoted(panel.title) << '\n'
        << "set xlabel " << quoted(panel.x_label) << '\n'
        << "set ylabel " << quoted(panel.y_label) << '\n';
    out << "set xrange " << range(panel.x_range) << '\n'
        << "set yrange " << range(panel.y_range) << '\n'
        << (panel.equal_scales ? "set size ratio -1\n" : "") << set_text_labels(panel);
    if (panel.x_tics.empty()) {
      out << "set xtics autofreq\n";
    } else {
      out << "set xtics (";
      for (std::size_t k = 0; k < panel.x_tics.size(); ++k)
        out << (k > 0 ? ", " : "")
            << (panel.x_tic_labels.empty() ? "" : quoted(panel.x_tic_labels[k]) + ' ')
            << significant(panel.x_tics[k], kPlotDigits);
      out << ")\n";
    }
    out << "plot ";
    for (std::size_t c = 0; c < panel.curves.size(); ++c) {
      const Curve& curve = panel.curves[c];
      out << (c > 0 ? ", \\\n     " : "") << block_name(p, c) << ' ' << style_clause(curve)
          << " lc rgb '" << curve.color << "' title " << quoted(curve.label);
    }
    out << '\n' << unset_text_labels(panel) << (panel.equal_scales ? "set size noratio\n" : "");
    if (p == 0)
      for (std::size_t k = 0; k < footnote.size(); ++k) out << "unset label " << k + 1 << '\n';
  }
  out << "unset multiplot\n"
      << "unset output\n";
  return out.str();
}

struct Run {
  int exit_status;  // -1 when gnuplot could not be started or did not exit normally
  std::string stderr_text;
};

// Runs gnuplot with `arguments` in `working_dir`, stdin and stdout on /dev/null, stderr captured.
Run run_gnuplot(const std::vector<std::string>& arguments, const fs::path& working_dir) {
  // Everything the child needs is made before fork: after it, only async-signal-safe calls.
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>("gnuplot"));
  for (const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  int pipe_fds[2];
  if (pipe(pipe_fds) != 0) return {-1, "cannot create a pipe"};
  const pid_t pid = fork();
  if (pid < 0) {
    close(pipe_fds[0]);
    close(pipe_fds[1]);
    return {-1, "cannot start a process"};
  }
  if (pid == 0) {
    const int null_fd = open("/dev/null", O_RDWR);
    dup2(null_fd, STDIN_FILENO);
    dup2(null_fd, STDOUT_FILENO);
    dup2(pipe_fds[1], STDERR_FILENO);
    close(pipe_fds[0]);
    if (chdir(working_dir.c_str()) == 0) execvp("gnuplot", argv.data());
    _exit(127);
  }
  close(pipe_fds[1]);
  Run run{-1, ""};
  char buffer[4096];
  for (;;) {
    const ssize_t n = read(pipe_fds[0], buffer, sizeof buffer);
    if (n > 0) {
      run.stderr_text.append(buffer, static_cast<std::size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      break;
    }
  }
  close(pipe_fds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return run;
  if (WIFEXITED(status)) run.exit_status = WEXITSTATUS(status);
  if (run.exit_status == 127 && run.stderr_text.empty())
    run.stderr_text = "gnuplot not found or " + working_dir.string() + " not accessible";
  return run;
}

// The large canvas for several panels, and for a drawing on equal scales, which a long key
// would otherwise squeeze.
std::string terminal_size(const Figure& figure) {
  const bool drawing = std::any_of(figure.panels.begin(), figure.panels.end(),
                                   [](const Panel& panel) { return panel.equal_scales; });
  return figure.panels.size() > 1 || drawing
             ? std::to_string(kMultiPanelWidth_px) + ',' + std::to_string(kMultiPanelHeight_px)
             : std::to_string(kSinglePanelWidth_px) + ',' + std::to_string(kSinglePanelHeight_px);
}

}  // namespace

bool gnuplot_available() { return run_gnuplot({"--version"}, ".").exit_status == 0; }

std::string gnuplot_script(const Figure& figure, const std::string& terminal_line,
                           const std::string& output_file) {
  check(figure);
  return preamble(figure) + drawing(figure, terminal_line, output_file);
}

void render_figure(const Figure& figure, const fs::path& dir) {
  check(figure);
  const std::string stem = figure.file_stem;
  const std::string font = "font 'Sans," + std::to_string(kFont_pt) + "'";
  const std::string script =
      preamble(figure) +
      drawing(figure,
              "set terminal svg size " + terminal_size(figure) + " dynamic fontscale " +
                  significant(kSvgFontScale, kPlotDigits) + ' ' + font + " background '#ffffff'",
              stem + ".svg") +
      drawing(figure, "set terminal pngcairo size " + terminal_size(figure) + ' ' + font,
              stem + ".png");
  const fs::path script_path = dir / (stem + ".gp");
  {
    std::ofstream out(script_path, std::ios::binary);
    out << script;
    out.close();
    if (!out) throw InputError(script_path.string() + ": cannot write");
  }
  const std::array<fs::path, 2> outputs = {dir / (stem + ".svg"), dir / (stem + ".png")};
  std::error_code ec;
  for (const fs::path& output : outputs) fs::remove(output, ec);  // so that a stale one is not kept
  const Run run = run_gnuplot({stem + ".gp"}, dir);
  if (run.exit_status != 0)
    throw InputError(script_path.string() + ": gnuplot failed: " + run.stderr_text);
  for (const fs::path& output : outputs) {
    if (!fs::exists(output, ec) || fs::file_size(output, ec) == 0)
      throw InputError(output.string() + ": gnuplot wrote nothing: " + run.stderr_text);
  }
}

}  // namespace hexapod::io
