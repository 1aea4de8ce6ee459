#include "hexapod/io/calibration_figures.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/units.hpp"
#include "hexapod/io/figure_style.hpp"
#include "hexapod/io/format.hpp"

namespace hexapod::io {
namespace {

constexpr const char* kResidualLegColors[kLegs] = {kBlue,    kRed,       kGreen,
                                                   kMagenta, kLightBlue, kBlack};
constexpr const char* kHistogramColor = "#4a6fa5";
// A histogram's bars fill this fraction of their bin, so that neighbours stay apart.
constexpr double kBinFill = 0.9;
// At most this many labelled tics under a histogram: its panel is half the page wide.
constexpr int kHistogramTics = 7;

// The residuals of one model, [leg][pose], m.
using LegResiduals = std::array<std::vector<double>, kLegs>;

double rms_um(const LegResiduals& residuals) {
  double sum = 0;
  std::size_t n = 0;
  for (const std::vector<double>& leg : residuals)
    for (const double e : leg) {
      sum += e * e;
      ++n;
    }
  return n == 0 ? 0 : std::sqrt(sum / static_cast<double>(n)) / units::kUm;
}

Panel scatter_panel(const std::string& model, const LegResiduals& residuals,
                    const std::array<std::vector<double>, kLegs>& extension_mm) {
  Panel panel;
  panel.title =
      "Leg-length residuals, " + model + " model (RMS " + fixed(rms_um(residuals), 2) + " μm)";
  panel.x_label = "leg extension from nominal (mm)";
  panel.y_label = "residual (μm)";
  for (int i = 0; i < kLegs; ++i) {
    Curve curve{"leg " + std::to_string(i + 1),
                kResidualLegColors[i],
                extension_mm[i],
                {},
                CurveStyle::kPoints};
    for (const double e : residuals[i]) curve.y.push_back(e / units::kUm);
    panel.curves.push_back(std::move(curve));
  }
  return panel;
}

Panel histogram_panel(const std::string& model, const LegResiduals& residuals) {
  std::vector<double> values_um;
  for (const std::vector<double>& leg : residuals)
    for (const double e : leg) values_um.push_back(e / units::kUm);
  Panel panel;
  panel.title = "Histogram of the residuals, " + model + " model";
  panel.x_label = "residual (μm)";
  panel.y_label = "count (legs × poses)";
  Curve bars = histogram_curve(values_um, histogram_bins(values_um.size()),
                               std::to_string(values_um.size()) + " residuals", kHistogramColor);
  const double lo = bars.x.front() - bars.bar_width, hi = bars.x.back() + bars.bar_width;
  panel.x_range = std::array<double, 2>{lo, hi};
  panel.x_tics = round_tics(lo, hi, kHistogramTics);
  panel.curves.push_back(std::move(bars));
  return panel;
}

}  // namespace

int histogram_bins(std::size_t count) {
  return 1 + static_cast<int>(
                 std::ceil(std::log2(static_cast<double>(std::max<std::size_t>(count, 1)))));
}

Curve histogram_curve(const std::vector<double>& values, int bins, std::string label,
                      std::string color) {
  if (values.empty()) throw std::invalid_argument("histogram_curve: no values");
  const auto [min_it, max_it] = std::minmax_element(values.begin(), values.end());
  double lo = *min_it, hi = *max_it;
  if (hi == lo) {
    bins = 1;
    lo -= 0.5;
    hi += 0.5;
  }
  const double width = (hi - lo) / bins;
  Curve curve{std::move(label),  std::move(color), {}, std::vector<double>(bins, 0.0),
              CurveStyle::kBars, kBinFill * width};
  for (int b = 0; b < bins; ++b) curve.x.push_back(lo + (b + 0.5) * width);
  for (const double v : values)
    curve.y[std::min(bins - 1, static_cast<int>((v - lo) / width))] += 1;
  return curve;
}

Figure calibration_residual_figure(const Design& nominal, const MetrologyData& data,
                                   const CalibrationRun& run, const CalibrationContext& context) {
  const Vec6<double> nominal_lengths =
      leg_lengths(nominal.geometry, nominal.geometry.base_T_platform_nominal);
  std::array<std::vector<double>, kLegs> extension_mm;
  LegResiduals after;
  for (int i = 0; i < kLegs; ++i) {
    for (int n = 0; n < run.poses; ++n) {
      const double length =
          nominal.readings.offset[i] + nominal.readings.gain[i] * data.rows[n].readings[i];
      extension_mm[i].push_back((length - nominal_lengths[i]) / units::kMm);
    }
    after[i] = run.fit.legs[i].residuals_after;
  }
  return Figure{
      "residuals",
      "Calibration residuals per leg: the nominal model and the calibrated one",
      2,
      {scatter_panel("nominal", run.residuals_before, extension_mm),
       scatter_panel("calibrated", after, extension_mm),
       histogram_panel("nominal", run.residuals_before), histogram_panel("calibrated", after)},
      named({nominal.name, context.design_origin}) + ", data " + data.source +
          ".  Extension: the nominal model's length (offset + gain × reading) minus "
          "the nominal length."};
}

}  // namespace hexapod::io
