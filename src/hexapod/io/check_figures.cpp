#include "hexapod/io/check_figures.hpp"

#include <algorithm>
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hexapod/analysis/analysis.hpp"
#include "hexapod/core/units.hpp"
#include "hexapod/io/format.hpp"

namespace hexapod::io {
namespace {

constexpr const char* kLegColors[kLegs] = {kRed, kBlue, kGreen, kMagenta, kLightBlue, kBlack};
constexpr const char* kGrey = "#808080";
constexpr double kHeadroom = 1.25;  // the y range beyond the largest value shown
constexpr const char* kPassColor = kGreen;
constexpr const char* kFailColor = kRed;
constexpr double kScaleBarWidth = 0.6;  // of the unit spacing of the slots

}  // namespace

Figure check_legs_figure(const RangeOfMotionAnalysis& range,
                         const std::optional<StrokeRequirement>& stroke,
                         const FigureDesign& design) {
  Panel panel{"Each leg's length change from nominal over the range of motion (min to max)",
              "leg",
              "ΔL (mm)",
              {},
              std::array<double, 2>{0.5, kLegs + 0.5},
              {1, 2, 3, 4, 5, 6},
              {}};
  double extent = 0;
  for (int i = 0; i < kLegs; ++i) {
    const double lo = range.length_change_min[i].value / units::kMm;
    const double hi = range.length_change_max[i].value / units::kMm;
    extent = std::max({extent, -lo, hi});
    panel.curves.push_back(
        {"leg " + std::to_string(i + 1) + ": " + fixed(lo, 2) + " to " + fixed(hi, 2) + " mm",
         kLegColors[i],
         {i + 1.0, i + 1.0},
         {lo, hi},
         CurveStyle::kLinesPoints});
  }
  if (stroke) {
    for (int side = 0; side < 2; ++side) {
      // The tightest limit over the legs, as a change from each leg's nominal length.
      double value = side == 0 ? 1e300 : -1e300;
      for (int i = 0; i < kLegs; ++i) {
        const double base = stroke->relative_to_nominal ? 0.0 : range.nominal_lengths[i];
        const double change = ((side == 0 ? stroke->max[i] : stroke->min[i]) - base) / units::kMm;
        value = side == 0 ? std::min(value, change) : std::max(value, change);
      }
      extent = std::max(extent, std::abs(value));
      panel.curves.push_back({side == 0 ? "stroke, longest" : "stroke, shortest",
                              kGrey,
                              {0.5, kLegs + 0.5},
                              {value, value}});
    }
  }
  panel.y_range = std::array<double, 2>{-kHeadroom * extent, kHeadroom * extent};
  const int poses = static_cast<int>(range.poses.size());
  return Figure{"check-legs",
                "Leg lengths over the required range of motion",
                1,
                {panel},
                named(design) + "\n" + std::to_string(poses) +
                    " poses: the corners, the axis ends and a Sobol sample of the box"};
}

Figure check_scales_figure(const RangeOfMotionAnalysis& range, const FigureDesign& design) {
  constexpr int kSlots = 7;  // the six axes alone, then all of them together
  Panel panel{"The largest scale of the required range that fits (1 = exactly the range)",
              "the range scaled: each axis alone, then all axes together",
              "scale",
              {},
              std::array<double, 2>{0.5, kSlots + 0.5},
              {1, 2, 3, 4, 5, 6, 7},
              {},
              {}};
  for (int k = 0; k < 6; ++k) panel.x_tic_labels.push_back(kAxisSymbols[k]);
  panel.x_tic_labels.push_back("all");
  std::array<std::optional<ScaleResult>, kSlots> scales;
  for (int k = 0; k < 6; ++k) scales[k] = range.axis_scale[k];
  scales[6] = range.box_scale;
  double top = 1;
  for (const auto& scale : scales)
    if (scale) top = std::max(top, scale->scale);
  top *= kHeadroom;
  // Why a slot is not evaluated, with its slots, for the footnote (the key stays short).
  std::vector<std::pair<std::string, std::string>> not_evaluated;
  for (int k = 0; k < kSlots; ++k) {
    const std::string name = k < 6 ? std::string(kAxisNames[k]) : "all axes";
    const double x = k + 1.0;
    if (!scales[k] || scales[k]->fails_at_nominal) {
      // No range required on the axis, or a limit that the nominal pose itself violates: nothing
      // to scale, the slot hatched to the top.
      const std::string why = scales[k] ? std::string(motion_constraint_name(scales[k]->binding)) +
                                              " fails at the nominal pose"
                                        : std::string("no range required");
      const auto same = std::find_if(not_evaluated.begin(), not_evaluated.end(),
                                     [&](const auto& entry) { return entry.first == why; });
      if (same == not_evaluated.end())
        not_evaluated.emplace_back(why, name);
      else
        same->second += ", " + name;
      panel.curves.push_back(
          {name + ": not evaluated", kGrey, {x}, {top}, CurveStyle::kHatchedBars, kScaleBarWidth});
      continue;
    }
    const bool pass = scales[k]->scale >= 1;
    panel.curves.push_back({name + ": " + fixed(scales[k]->scale, 3) +
                                (scales[k]->capped ? " (search cap)" : "") +
                                (pass ? ", fits" : ", does not fit"),
                            pass ? kPassColor : kFailColor,
                            {x},
                            {scales[k]->scale},
                            CurveStyle::kBars,
                            kScaleBarWidth});
  }
  panel.curves.push_back({"required", kBlack, {0.5, kSlots + 0.5}, {1, 1}});
  panel.y_range = std::array<double, 2>{0, top};
  std::string footnote = named(design) +
                         "\nGreen: the range fits (scale at least 1); red: it does not; grey, "
                         "hatched: not evaluated";
  for (const auto& [why, slots] : not_evaluated)
    footnote += "\nNot evaluated, " + why + ": " + slots;
  return Figure{
      "check-scales", "Range of motion: how far each range could grow", 1, {panel}, footnote};
}

}  // namespace hexapod::io
