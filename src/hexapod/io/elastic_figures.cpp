#include "hexapod/io/elastic_figures.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>
#include <variant>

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

// A band far wider than the curves would squeeze them flat: beyond this many times their extent
// the panel keeps to the curves and the band fills it.
constexpr double kBandZoomOut = 4;
constexpr double kBandMargin = 0.1;  // of the curves' extent, above and below a clipped band
constexpr const char* kBandColor = kGreen;
constexpr double kUmPerMm = 1000;  // a band this wide in um is written in mm

// Adds the band about dx(aligned) (display units) under the curves of `panel`.
void add_band(Panel& panel, int axis, double half_width, double aligned_display) {
  const double half = motion_display(axis, half_width);
  double lo = 1e300, hi = -1e300;
  for (const Curve& curve : panel.curves)
    for (const double y : curve.y) {
      lo = std::min(lo, y);
      hi = std::max(hi, y);
    }
  const double extent = std::max(hi - lo, kNoiseFloor);
  const std::string value = axis >= 3          ? significant(half, 3) + " arcsec"
                            : half >= kUmPerMm ? significant(half / kUmPerMm, 3) + " mm"
                                               : significant(half, 3) + " μm";
  if (2 * half > kBandZoomOut * extent)
    panel.y_range = std::array<double, 2>{lo - kBandMargin * extent, hi + kBandMargin * extent};
  Curve curve{"±" + value, kBandColor, {0, 360}, {}, CurveStyle::kBand};
  curve.y = {aligned_display - half, aligned_display - half};
  curve.y_high = {aligned_display + half, aligned_display + half};
  panel.curves.insert(panel.curves.begin(), std::move(curve));
}

// Six panels, one per axis, each with the five theta curves of the note and, where `bands` has
// one for the axis, its band.
Figure motion_figure(std::string file_stem, std::string title, const DeflectionAnalysis& d,
                     const std::optional<DeflectionBands>& bands, std::string footnote) {
  const std::vector<double> thetas = note_series_thetas();
  const std::vector<DeflectionSeriesPoint> series =
      deflection_series(d.matrix, thetas, kCurveStep_rad);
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
    if (bands && bands->plane == d.plane && bands->axes[axis]) {
      // shifted_extremes: from_alignment = absolute - dx(aligned), value by value.
      const double aligned = d.absolute[axis].max.value - d.from_alignment[axis].max.value;
      add_band(panel, axis, *bands->axes[axis], motion_display(axis, aligned));
    }
    figure.panels.push_back(std::move(panel));
  }
  return figure;
}

std::string band_note(const DeflectionAnalysis& d, const std::optional<DeflectionBands>& bands) {
  if (!bands || bands->plane != d.plane) return "";
  for (const auto& band : bands->axes)
    if (band)
      return ".\nGreen band: " + bands->description + ",\nabout the motion at the alignment " +
             "orientation (" + theta_label(d.aligned_theta) +
             ", γ = " + turn_degrees_text(d.aligned_gamma, 0) +
             "°), from which the motion is limited; a band far wider than the curves fills its "
             "panel";
  return "";
}

std::string weight_note(const DeflectionAnalysis& d) {
  return "payload " + fixed(d.weight / units::kStandardGravity, 0) + " kg, at the " +
         std::string(reference_point_words(d.plane));
}

}  // namespace

DeflectionBands tolerance_bands(const Tolerances& tolerances, const std::string& source) {
  DeflectionBands bands{tolerances.plane, {}, "the tolerances (source: " + source + ")"};
  for (int k = 0; k < 6; ++k)
    if (tolerances.half_width[k]) bands.axes[k] = *tolerances.half_width[k];
  return bands;
}

std::optional<DeflectionBands> check_deflection_bands(const CheckResult& result,
                                                      ReferencePoint plane) {
  DeflectionBands bands{plane, {}, ""};
  for (const CheckRow& row : result.rows) {
    const auto* detail = std::get_if<DeflectionDetail>(&row.detail);
    if (!detail) continue;
    const bool corrected = detail->correction != Correction::kNone;
    bands.axes[detail->axis] = row.required;
    bands.description =
        std::string(corrected ? "the range the correction must fit in" : "the deflection limits") +
        " (source: " + source_kind_name(row.provenance.kind) +
        (detail->correction == Correction::kWithinRange ? "; the required range of motion)" : ")");
  }
  if (bands.description.empty()) return std::nullopt;
  return bands;
}

Figure figure_8(const DeflectionAnalysis& gravity, const FigureDesign& design,
                const std::optional<DeflectionBands>& bands) {
  return motion_figure("figure-8",
                       "Figure 8. Focal-plane motions from the elastic deformation of the legs as "
                       "the telescope moves (" +
                           weight_note(gravity) + ")",
                       gravity, bands,
                       named(design) + ".  Lengths in μm, angles in arcsec.  hexapod " +
                           HEXAPOD_VERSION + band_note(gravity, bands));
}

Figure figure_9(const DeflectionAnalysis& focus_move, double distance_m,
                const FigureDesign& design) {
  return motion_figure(
      "figure-9",
      "Figure 9. Change of the focal-plane motions when the camera moves " +
          fixed(distance_m / units::kMm, 0) + " mm along its axis (" + weight_note(focus_move) +
          ")",
      focus_move, std::nullopt,
      named(design) + ".  Lengths in μm, angles in arcsec.  hexapod " + HEXAPOD_VERSION);
}

Figure mode_summary(const ModalAnalysis& modal, const FigureDesign& design) {
  // Six categories, the modes, each a group of bars: one bar for the frequency, six for the
  // shares (x, y, z, θx, θy, θz side by side within the group).
  constexpr double kGroupWidth = 0.84;
  constexpr double kShareBar = kGroupWidth / 6;
  Panel frequencies;
  frequencies.title = "frequencies";
  frequencies.x_label = "mode";
  frequencies.y_label = "frequency (Hz)";
  frequencies.x_range = std::array<double, 2>{0.5, 6.5};
  Panel shares;
  shares.title = "kinetic-energy share of each coordinate at the centre of mass";
  shares.x_label = "mode";
  shares.y_label = "share of the mode's kinetic energy";
  shares.x_range = frequencies.x_range;
  shares.y_range = std::array<double, 2>{0, 1.05};
  for (int j = 1; j <= 6; ++j) {
    frequencies.x_tics.push_back(j);
    shares.x_tics.push_back(j);
  }
  Curve f{"f (Hz)", kBlue, {}, {}, CurveStyle::kBars, kGroupWidth * 0.6};
  for (int j = 0; j < 6; ++j) {
    f.x.push_back(j + 1);
    f.y.push_back(modal.modes.frequencies_hz[j]);
  }
  frequencies.y_range = std::array<double, 2>{0, 1.1 * *std::max_element(f.y.begin(), f.y.end())};
  frequencies.curves.push_back(std::move(f));
  constexpr const char* kLabels[6] = {"x", "y", "z", "θx", "θy", "θz"};
  constexpr const char* kColors[6] = {kBlack, kRed, kGreen, kBlue, kMagenta, kLightBlue};
  for (int k = 0; k < 6; ++k) {
    Curve c{kLabels[k], kColors[k], {}, {}, CurveStyle::kBars, kShareBar};
    for (int j = 0; j < 6; ++j) {
      c.x.push_back(j + 1 + (k - 2.5) * kShareBar);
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
