#include "hexapod/io/force_figures.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <utility>

#include "hexapod/analysis/series.hpp"
#include "hexapod/core/units.hpp"

namespace hexapod::io {
namespace {
namespace fs = std::filesystem;

constexpr double kForceRangeStep = 0.1, kForceRangeMargin = 1.05;

const char* const kForceLabel = "F/w (+ = compression)";

std::string force_footnote(const std::string& designs) {
  return designs + ".  F/w: leg force per unit payload weight.  hexapod " + HEXAPOD_VERSION;
}

// One symmetric F/w range for every panel, with a margin and rounded up to kForceRangeStep, so
// that the panels compare at a glance.
void share_force_range(Figure& figure) {
  double max_abs = 0;
  for (const Panel& panel : figure.panels)
    for (const Curve& curve : panel.curves)
      for (const double f : curve.y) max_abs = std::max(max_abs, std::abs(f));
  const double limit =
      std::max(1.0, std::ceil(kForceRangeMargin * max_abs / kForceRangeStep)) * kForceRangeStep;
  for (Panel& panel : figure.panels) panel.y_range = std::array<double, 2>{-limit, limit};
}

// F/w of `leg` over gamma at `theta_rad`, from a series that may hold other theta too.
Curve force_curve(const std::vector<ForceSeriesPoint>& series, double theta_rad, int leg,
                  std::string label, std::string color) {
  Curve curve{std::move(label), std::move(color), {}, {}};
  for (const ForceSeriesPoint& p : series) {
    if (p.theta != theta_rad) continue;
    curve.x.push_back(p.gamma / units::kDeg);
    curve.y.push_back(p.per_weight[leg]);
  }
  return curve;
}

Panel theta_panel(const ForceAnalysis& forces, int leg, std::string title) {
  const std::vector<double> thetas = note_series_thetas();  // rad
  const std::vector<ForceSeriesPoint> series = force_series(forces, thetas, kCurveStep_rad);
  Panel panel = full_turn_panel(std::move(title), kGammaLabel, kForceLabel);
  for (std::size_t k = 0; k < thetas.size(); ++k)
    panel.curves.push_back(
        force_curve(series, thetas[k], leg, theta_label(thetas[k]), kThetaColors.at(k)));
  return panel;
}

Figure leg_1_figure(std::string file_stem, std::string title,
                    const std::vector<LabelledForces>& designs) {
  constexpr int kColumns = 3;
  Figure figure{std::move(file_stem), std::move(title), kColumns, {}, {}};
  // The files in panel order, those in the first one's directory by their name only.
  std::string origins;
  fs::path directory;
  for (std::size_t k = 0; k < designs.size(); ++k) {
    figure.panels.push_back(theta_panel(designs[k].forces, 0, designs[k].label));
    const fs::path origin(designs[k].design.origin);
    if (k == 0) directory = origin.parent_path();
    origins += k == 0 ? origin.string()
                      : ", " + (origin.parent_path() == directory ? origin.filename().string()
                                                                  : origin.string());
  }
  share_force_range(figure);
  figure.footnote = force_footnote("Designs, by panel: " + origins);
  return figure;
}

}  // namespace

Figure figure_3(const ForceAnalysis& forces, const FigureDesign& design) {
  const double theta_rad = 90 * units::kDeg;
  const std::vector<ForceSeriesPoint> series = force_series(forces, {theta_rad}, kCurveStep_rad);
  Figure figure{"figure-3",
                "Figure 3. F/w for θ = 90° as a function of γ, the legs paired by their "
                "motion-ring joint",
                3,
                {},
                force_footnote(named(design))};
  for (const auto& [first, second] : {std::pair{5, 0}, std::pair{1, 2}, std::pair{3, 4}}) {
    Panel panel =
        full_turn_panel("legs " + std::to_string(first + 1) + " and " + std::to_string(second + 1),
                        kGammaLabel, kForceLabel);
    for (const int leg : {first, second})
      panel.curves.push_back(force_curve(series, theta_rad, leg, "leg " + std::to_string(leg + 1),
                                         leg % 2 == 1 ? kRed : kBlack));
    figure.panels.push_back(std::move(panel));
  }
  share_force_range(figure);
  return figure;
}

Figure figure_4(const ForceAnalysis& forces, const FigureDesign& design) {
  Figure figure{"figure-4",
                "Figure 4. F/w as a function of γ for legs 1 and 6",
                2,
                {theta_panel(forces, 0, "leg 1"), theta_panel(forces, 5, "leg 6")},
                force_footnote(named(design))};
  share_force_range(figure);
  return figure;
}

Figure figure_5(const std::vector<LabelledForces>& designs) {
  return leg_1_figure("figure-5",
                      "Figure 5. F/w of leg 1 as a function of γ: configuration 1 with the "
                      "parameters of Table 3",
                      designs);
}

Figure figure_6(const std::vector<LabelledForces>& designs) {
  return leg_1_figure("figure-6",
                      "Figure 6. F/w of leg 1 as a function of γ: configuration 2 with the "
                      "parameters of Table 4",
                      designs);
}

Figure figure_7(const Geometry<double>& geometry, const FigureDesign& design) {
  const std::vector<ResolutionSeriesPoint> series =
      resolution_series(geometry, ReferencePoint::kFocalPlane, kCurveStep_rad);
  Panel panel = full_turn_panel(design.name, "δ0 (deg)", "h/S_L (μm/μm, arcsec/μm)");
  constexpr std::array<const char*, 6> kLabels = {"h_x", "h_y", "h_z", "h_θx", "h_θy", "h_θz"};
  constexpr std::array<const char*, 6> kColors = {kBlack, kRed,     kGreen,
                                                  kBlue,  kMagenta, kLightBlue};
  for (int axis = 0; axis < 6; ++axis) {
    Curve curve{kLabels[axis], kColors[axis], {}, {}};
    for (const ResolutionSeriesPoint& p : series) {
      curve.x.push_back(p.delta0 / units::kDeg);
      curve.y.push_back(p.h_per_S_L[axis]);
    }
    panel.curves.push_back(std::move(curve));
  }
  return {"figure-7",
          "Figure 7. (h_x, h_y, h_z, h_θx, h_θy, h_θz)/S_L as a function of δ0 at the focal "
          "plane",
          1,
          {std::move(panel)},
          named(design) + ".  h_i: the interval of all errors from leg steps S_L (Eq. 11).  " +
              "hexapod " + HEXAPOD_VERSION};
}

}  // namespace hexapod::io
