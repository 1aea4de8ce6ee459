#include "hexapod/io/elastic_figures.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "hexapod/analysis/analysis.hpp"
#include "hexapod/analysis/series.hpp"
#include "hexapod/core/units.hpp"
#include "hexapod/io/elastic_report.hpp"
#include "hexapod/io/format.hpp"

namespace hexapod::io {
namespace {

constexpr double kNarrowTicStep_deg = 90;  // six panels with outside legends are narrow
constexpr const char* kMotionNames[6] = {"Δx", "Δy", "Δz", "Δθx", "Δθy", "Δθz"};

// Motions below this (um or arcsec) are rounding, not physics: a symmetric design's theta_z at
// 1e-14 arcsec, say. A panel with nothing above it is drawn as the zero it is.
constexpr double kNoiseFloor = 1e-9;

void zero_rounding_noise(Panel& panel) {
  for (const Curve& curve : panel.curves)
    for (const double y : curve.y)
      if (std::abs(y) > kNoiseFloor) return;
  for (Curve& curve : panel.curves) std::fill(curve.y.begin(), curve.y.end(), 0.0);
  panel.y_range = std::array<double, 2>{-1, 1};
  panel.title += " (zero to rounding)";
}

// Six panels, one per axis, each with the five theta curves of the note.
Figure motion_figure(std::string file_stem, std::string title, const DeflectionMatrix<double>& v,
                     std::string footnote) {
  const std::vector<double> thetas = note_series_thetas();
  const std::vector<DeflectionSeriesPoint> series = deflection_series(v, thetas, kCurveStep_rad);
  Figure figure{std::move(file_stem), std::move(title), 3, {}, std::move(footnote)};
  for (int axis = 0; axis < 6; ++axis) {
    const std::string unit = axis < 3 ? "μm" : "arcsec";
    Panel panel =
        full_turn_panel(std::to_string(axis + 1) + ": " + kMotionNames[axis], kGammaLabel,
                        std::string(kMotionNames[axis]) + " (" + unit + ")", kNarrowTicStep_deg);
    for (std::size_t t = 0; t < thetas.size(); ++t) {
      Curve curve{theta_label(thetas[t]), kThetaColors.at(t), {}, {}};
      for (const DeflectionSeriesPoint& p : series) {
        if (p.theta != thetas[t]) continue;
        curve.x.push_back(p.gamma / units::kDeg);
        curve.y.push_back(motion_display(axis, p.dx[axis]));
      }
      panel.curves.push_back(std::move(curve));
    }
    zero_rounding_noise(panel);
    figure.panels.push_back(std::move(panel));
  }
  return figure;
}

std::string weight_note(const DeflectionAnalysis& d) {
  return "payload " + fixed(d.weight / units::kStandardGravity, 0) + " kg, at the " +
         std::string(reference_point_words(d.plane));
}

}  // namespace

Figure figure_8(const DeflectionAnalysis& gravity, const FigureDesign& design) {
  return motion_figure(
      "figure-8",
      "Figure 8. Focal-plane motions from the elastic deformation of the legs as "
      "the telescope moves (" +
          weight_note(gravity) + ")",
      gravity.matrix,
      named(design) + ".  Lengths in μm, angles in arcsec.  hexapod " + HEXAPOD_VERSION);
}

Figure figure_9(const DeflectionAnalysis& focus_move, double distance_m,
                const FigureDesign& design) {
  return motion_figure(
      "figure-9",
      "Figure 9. Change of the focal-plane motions when the camera moves " +
          fixed(distance_m / units::kMm, 0) + " mm along its axis (" + weight_note(focus_move) +
          ")",
      focus_move.matrix,
      named(design) + ".  Lengths in μm, angles in arcsec.  hexapod " + HEXAPOD_VERSION);
}

Figure mode_summary(const ModalAnalysis& modal, const FigureDesign& design) {
  Panel frequencies;
  frequencies.title = "frequencies";
  frequencies.x_label = "mode";
  frequencies.y_label = "frequency (Hz)";
  frequencies.x_range = std::array<double, 2>{0.5, 6.5};
  Panel shares;
  shares.title = "kinetic-energy share of each coordinate at the centre of mass";
  shares.x_label = "mode";
  shares.y_label = "share";
  shares.x_range = frequencies.x_range;
  shares.y_range = std::array<double, 2>{0, 1};
  for (int j = 1; j <= 6; ++j) {
    frequencies.x_tics.push_back(j);
    shares.x_tics.push_back(j);
  }
  Curve f{"f (Hz)", kBlack, {}, {}, true};
  for (int j = 0; j < 6; ++j) {
    f.x.push_back(j + 1);
    f.y.push_back(modal.modes.frequencies_hz[j]);
  }
  frequencies.curves.push_back(std::move(f));
  constexpr const char* kLabels[6] = {"x", "y", "z", "θx", "θy", "θz"};
  constexpr const char* kColors[6] = {kBlack, kRed, kGreen, kBlue, kMagenta, kLightBlue};
  for (int k = 0; k < 6; ++k) {
    Curve c{kLabels[k], kColors[k], {}, {}, true};
    for (int j = 0; j < 6; ++j) {
      c.x.push_back(j + 1);
      c.y.push_back(modal.descriptions[j].energy_share[k]);
    }
    shares.curves.push_back(std::move(c));
  }
  std::ostringstream footnote;
  for (int j = 0; j < 6; ++j)
    footnote << (j ? "\n" : "") << "mode " << j + 1 << ": "
             << fixed(modal.modes.frequencies_hz[j], 2) << " Hz, " << modal.descriptions[j].name;
  footnote << "\n"
           << named(design) << ".  Inertia " << inertia_source_text(modal.inertia_source)
           << ".  hexapod " << HEXAPOD_VERSION;
  return {"modes",
          "Vibration modes (note Appendix C): K v = ω² M v at the centre of mass",
          2,
          {std::move(frequencies), std::move(shares)},
          footnote.str()};
}

}  // namespace hexapod::io
