#include "hexapod/io/layout_figures.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

#include "hexapod/core/units.hpp"
#include "hexapod/io/format.hpp"

namespace hexapod::io {
namespace {

// Joints within this of their mean radius lie on one circle: a tenth of the 1 mm the figures
// resolve, far above the rounding of a file's numbers (0.001 mm for Rubin's).
constexpr double kOnCircle_m = 0.1 * units::kMm;
// Levels closer than this share a line: their heights print the same at 0.1 mm.
constexpr double kSameHeight_m = 0.05 * units::kMm;
constexpr int kRingSegments = 360;  // a ring drawn every 1 deg
constexpr int kHeightDecimals = 1;  // heights and distances in 0.1 mm

// Sizes in the drawing as fractions of its larger extent ("span"): the room around the parts, the
// leg numbers' distance from the legs, the dimension lines' spacing, their end ticks and the
// distance of their names from them.
constexpr double kMargin = 0.08, kLegNumberOffset = 0.035;
constexpr double kDimensionGap = 0.08, kDimensionTick = 0.012, kDimensionLabelGap = 0.02;

const char* const kFixedColor = kBlue;
const char* const kMotionColor = kRed;
const char* const kLegColor = "#606060";
const char* const kStartColor = "#b4b4b4";  // the start design, faint
// Each level's colour, that of the joints on the joint planes; a shared line takes its first's.
const char* level_color(const std::string& names) {
  for (const auto& [name, color] :
       {std::pair{"focal plane", kMagenta}, std::pair{"centre of mass", kGreen},
        std::pair{"motion plate", "#ff7f00"}, std::pair{"motion joints", kMotionColor},
        std::pair{"fixed joints", kFixedColor}})
    if (names.starts_with(name)) return color;
  return kBlack;  // the fixed plate
}
// At most this many tics across: their numbers (up to "-1000") stay apart.
constexpr int kMaxAcrossTics = 7;

double mm(double m) { return m / units::kMm; }

std::string millimetres(double m) { return fixed(mm(m), kHeightDecimals) + " mm"; }

double mean_z(const std::array<Vec3<double>, kLegs>& points) {
  double z = 0;
  for (const Vec3<double>& p : points) z += p.z() / kLegs;
  return z;
}

// The circle through points given in a plate's frame, when they all lie on one about its z axis
// (or `radius_m` when the design gives it), mapped into the base frame by `base_T_plate`.
std::optional<LayoutRing> ring_through(const std::array<Vec3<double>, kLegs>& points_plate,
                                       const Pose<double>& base_T_plate,
                                       std::optional<double> radius_m) {
  const double plane_z = mean_z(points_plate);
  double mean_radius = 0;
  for (const Vec3<double>& p : points_plate) mean_radius += p.head<2>().norm() / kLegs;
  const bool radius_m_given = radius_m.has_value();
  if (!radius_m) {
    for (const Vec3<double>& p : points_plate)
      if (std::abs(p.head<2>().norm() - mean_radius) > kOnCircle_m) return std::nullopt;
    radius_m = mean_radius;
  }
  LayoutRing ring{*radius_m, {}, !radius_m_given};
  for (int k = 0; k <= kRingSegments; ++k) {
    const double angle = 2 * units::kPi * k / kRingSegments;
    ring.points_base.push_back(base_T_plate * Vec3<double>(*radius_m * std::cos(angle),
                                                           *radius_m * std::sin(angle), plane_z));
  }
  return ring;
}

// The levels top to bottom, those at one height merged (their names in order of height, then as
// listed).
std::vector<LayoutLevel> merged_levels(std::vector<LayoutLevel> levels) {
  std::stable_sort(levels.begin(), levels.end(),
                   [](const LayoutLevel& a, const LayoutLevel& b) { return a.z_m > b.z_m; });
  std::vector<LayoutLevel> merged;
  for (const LayoutLevel& level : levels) {
    if (!merged.empty() && merged.back().z_m - level.z_m <= kSameHeight_m)
      merged.back().names += ", " + level.names;
    else
      merged.push_back(level);
  }
  return merged;
}

// The drawing's extent in two base axes (0 = x, 1 = y, 2 = z).
struct Extent {
  double lo[2] = {HUGE_VAL, HUGE_VAL}, hi[2] = {-HUGE_VAL, -HUGE_VAL};
  void add(const Vec3<double>& p, int u, int v) {
    const double c[2] = {p[u], p[v]};
    for (int k = 0; k < 2; ++k) {
      lo[k] = std::min(lo[k], c[k]);
      hi[k] = std::max(hi[k], c[k]);
    }
  }
  double span() const { return std::max({hi[0] - lo[0], hi[1] - lo[1], units::kMm}); }
};

void add_layout(Extent& extent, const DesignLayout& layout, int u, int v) {
  for (int i = 0; i < kLegs; ++i) {
    extent.add(layout.fixed_joints_base[i], u, v);
    extent.add(layout.motion_joints_base[i], u, v);
  }
  for (const auto& ring : {layout.fixed_ring, layout.motion_ring})
    if (ring)
      for (const Vec3<double>& p : ring->points_base) extent.add(p, u, v);
}

// Points of the base frame as a curve in mm, axes u and v.
Curve curve_of(const std::vector<Vec3<double>>& points, int u, int v, std::string label,
               std::string color, CurveStyle style) {
  Curve curve{std::move(label), std::move(color), {}, {}, style};
  for (const Vec3<double>& p : points) {
    curve.x.push_back(mm(p[u]));
    curve.y.push_back(mm(p[v]));
  }
  return curve;
}

Curve legs_curve(const DesignLayout& layout, int u, int v, std::string label, std::string color) {
  std::vector<Vec3<double>> ends;
  for (int i = 0; i < kLegs; ++i) {
    ends.push_back(layout.fixed_joints_base[i]);
    ends.push_back(layout.motion_joints_base[i]);
  }
  return curve_of(ends, u, v, std::move(label), std::move(color), CurveStyle::kSegments);
}

Curve joints_curve(const std::array<Vec3<double>, kLegs>& joints, int u, int v, std::string label,
                   std::string color, Marker marker) {
  Curve curve = curve_of({joints.begin(), joints.end()}, u, v, std::move(label), std::move(color),
                         CurveStyle::kMarks);
  curve.marker = marker;
  return curve;
}

// The start design faint and dashed: its rings (top view only) and legs, one key entry each.
void add_start(Panel& panel, const DesignLayout& start, int u, int v, bool rings) {
  if (rings) {
    std::string label = "start: rings";
    for (const auto& ring : {start.fixed_ring, start.motion_ring}) {
      if (!ring) continue;
      panel.curves.push_back(curve_of(ring->points_base, u, v, std::exchange(label, ""),
                                      kStartColor, CurveStyle::kLines));
      panel.curves.back().dashed = true;
    }
  }
  panel.curves.push_back(legs_curve(start, u, v, "start: legs", kStartColor));
  panel.curves.back().dashed = true;
}

std::array<double, 2> range_of(double lo, double hi) { return {mm(lo), mm(hi)}; }

std::string layout_footnote(const FigureDesign& design, const std::optional<DesignLayout>& start) {
  return named(design) + (start ? ".  Faint, dashed: the start design" : "") + ".  hexapod " +
         HEXAPOD_VERSION;
}

}  // namespace

DesignLayout design_layout(const Design& design) {
  const Geometry<double>& g = design.geometry;
  DesignLayout layout;
  for (int i = 0; i < kLegs; ++i) {
    layout.fixed_joints_base[i] = g.a_base[i];
    layout.motion_joints_base[i] = g.r0_base(i);
  }
  for (int p = 0; p < kReferencePoints; ++p)
    layout.reference_base[p] = g.base_T_platform_nominal * g.reference_platform[p];
  const auto& rings = design.rings;
  layout.fixed_ring = ring_through(g.a_base, Pose<double>{},
                                   rings ? std::optional(rings->fixed_radius) : std::nullopt);
  layout.motion_ring = ring_through(g.b_platform, g.base_T_platform_nominal,
                                    rings ? std::optional(rings->motion_radius) : std::nullopt);
  const double fixed_joints_z = mean_z(layout.fixed_joints_base);
  const double motion_joints_z = mean_z(layout.motion_joints_base);
  const double plate_z = layout.reference_base[0].z(), cm_z = layout.reference_base[1].z();
  const double focal_z = layout.reference_base[2].z();
  layout.levels = merged_levels({{"focal plane", focal_z},
                                 {"centre of mass", cm_z},
                                 {"motion plate", plate_z},
                                 {"motion joints", motion_joints_z},
                                 {"fixed joints", fixed_joints_z},
                                 {"fixed plate", 0}});
  layout.distances = {LayoutDistance{"A", "plates", 0, plate_z},
                      {"A'", "joint planes", fixed_joints_z, motion_joints_z},
                      {"B", "plate to centre of mass", plate_z, cm_z},
                      {"C", "centre of mass to focal plane", cm_z, focal_z}};
  double best_closest = -1;
  for (const int axis : {0, 1}) {
    double closest = HUGE_VAL;
    for (int i = 0; i < kLegs; ++i)
      for (int j = i + 1; j < kLegs; ++j) {
        const Vec3<double> d = layout.fixed_joints_base[i] + layout.motion_joints_base[i] -
                               layout.fixed_joints_base[j] - layout.motion_joints_base[j];
        closest = std::min(closest, 0.5 * std::hypot(d[axis], d.z()));
      }
    if (closest > best_closest) {
      best_closest = closest;
      layout.side_axis = axis;
    }
  }
  return layout;
}

Figure figure_1(const DesignLayout& layout, const FigureDesign& design,
                const std::optional<DesignLayout>& start) {
  constexpr int kX = 0, kY = 1;
  Panel panel;
  panel.title = "top view, base frame, nominal pose";
  panel.x_label = "x (mm)";
  panel.y_label = "y (mm)";
  panel.equal_scales = true;
  Extent extent;
  add_layout(extent, layout, kX, kY);
  if (start) {
    add_layout(extent, *start, kX, kY);
    add_start(panel, *start, kX, kY, true);
  }
  for (const auto& [ring, name, color] :
       {std::tuple{&layout.fixed_ring, "fixed", kFixedColor},
        std::tuple{&layout.motion_ring, "motion", kMotionColor}}) {
    if (!*ring) continue;
    const std::string what = (*ring)->through_joints
                                 ? std::string("circle through the ") + name + " joints"
                                 : std::string(name) + " ring";
    panel.curves.push_back(curve_of((*ring)->points_base, kX, kY,
                                    what + ", radius " + millimetres((*ring)->radius_m), color,
                                    CurveStyle::kLines));
  }
  panel.curves.push_back(legs_curve(layout, kX, kY, "legs", kLegColor));
  panel.curves.push_back(joints_curve(layout.fixed_joints_base, kX, kY, "fixed joints a_i",
                                      kFixedColor, Marker::kDisc));
  panel.curves.push_back(joints_curve(layout.motion_joints_base, kX, kY, "motion joints R b_i + t",
                                      kMotionColor, Marker::kCircle));
  // Each leg's number beside its midpoint, away from the centre of the joints (or, for a leg
  // through the centre, to its side).
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (int i = 0; i < kLegs; ++i)
    centre += (layout.fixed_joints_base[i] + layout.motion_joints_base[i]).head<2>() / (2 * kLegs);
  const double span = extent.span();
  for (int i = 0; i < kLegs; ++i) {
    const Vec3<double>& a = layout.fixed_joints_base[i];
    const Vec3<double>& r = layout.motion_joints_base[i];
    const Eigen::Vector2d mid = 0.5 * (a + r).head<2>();
    Eigen::Vector2d away = mid - centre;
    if (away.norm() < kMargin * span) away = Eigen::Vector2d(r.y() - a.y(), a.x() - r.x());
    if (away.norm() == 0) away = Eigen::Vector2d(1, 0);
    const Eigen::Vector2d at = mid + kLegNumberOffset * span * away.normalized();
    panel.labels.push_back({std::to_string(i + 1), mm(at.x()), mm(at.y())});
  }
  const double half = (0.5 + kMargin) * span;
  const double cx = 0.5 * (extent.lo[0] + extent.hi[0]), cy = 0.5 * (extent.lo[1] + extent.hi[1]);
  panel.x_range = range_of(cx - half, cx + half);
  panel.x_tics = round_tics(mm(cx - half), mm(cx + half), kMaxAcrossTics);
  panel.y_range = range_of(cy - half, cy + half);
  return {"figure-1",
          "Figure 1. The joints and the legs seen from above",
          1,
          {std::move(panel)},
          layout_footnote(design, start)};
}

Figure figure_2(const DesignLayout& layout, const FigureDesign& design,
                const std::optional<DesignLayout>& start) {
  const int kH = layout.side_axis, kZ = 2;
  Panel panel;
  panel.title = kH == 0 ? "side view, base x-z seen from -y, nominal pose"
                        : "side view, base y-z seen from +x, nominal pose";
  panel.x_label = kH == 0 ? "x (mm)" : "y (mm)";
  panel.y_label = "z (mm)";
  panel.equal_scales = true;
  Extent extent;
  add_layout(extent, layout, kH, kZ);
  if (start) add_layout(extent, *start, kH, kZ);
  for (const Vec3<double>& p : layout.reference_base) extent.add(p, kH, kZ);
  extent.add(Vec3<double>::Zero(), kH, kZ);  // the fixed plate
  const double span = extent.span();

  // The distances as dimension lines left of the parts, each in the first column where it
  // overlaps none already there, lettered on the left, its value in the key (a distance of zero
  // draws nothing: its levels share a line).
  std::vector<std::vector<std::array<double, 2>>> columns;
  std::vector<Curve> dimensions;
  for (const LayoutDistance& d : layout.distances) {
    const double lo = std::min(d.from_z_m, d.to_z_m), hi = std::max(d.from_z_m, d.to_z_m);
    Curve line{d.name + " = " + millimetres(d.to_z_m - d.from_z_m) + " (" + d.between + ")",
               kBlack,
               {},
               {},
               CurveStyle::kSegments};
    if (hi - lo <= kSameHeight_m) {
      // Its key entry only: a segment of no length where the line would start.
      line.x = {mm(extent.lo[0]), mm(extent.lo[0])};
      line.y = {mm(lo), mm(lo)};
      dimensions.push_back(std::move(line));
      continue;
    }
    std::size_t c = 0;
    while (c < columns.size() &&
           std::any_of(columns[c].begin(), columns[c].end(),
                       [&](const auto& taken) { return lo < taken[1] && taken[0] < hi; }))
      ++c;
    if (c == columns.size()) columns.emplace_back();
    columns[c].push_back({lo, hi});
    const double h = extent.lo[0] - kDimensionGap * span * static_cast<double>(c + 1);
    const double tick = kDimensionTick * span;
    for (const auto& [h0, z0, h1, z1] :
         {std::array{h, lo, h, hi}, std::array{h - tick, lo, h + tick, lo},
          std::array{h - tick, hi, h + tick, hi}}) {
      line.x.insert(line.x.end(), {mm(h0), mm(h1)});
      line.y.insert(line.y.end(), {mm(z0), mm(z1)});
    }
    dimensions.push_back(std::move(line));
    panel.labels.push_back(
        {d.name, mm(h - kDimensionLabelGap * span), mm(0.5 * (lo + hi)), Anchor::kRight});
  }
  const double h_lo =
      extent.lo[0] - kDimensionGap * span * static_cast<double>(columns.size()) - kMargin * span;
  const double h_hi = extent.hi[0] + kMargin * span;

  if (start) add_start(panel, *start, kH, kZ, false);
  for (std::size_t k = 0; k < layout.levels.size(); ++k) {
    const LayoutLevel& level = layout.levels[k];
    Curve line{"z = " + millimetres(level.z_m) + ": " + level.names,
               level_color(level.names),
               {mm(h_lo), mm(h_hi)},
               {mm(level.z_m), mm(level.z_m)}};
    line.dashed = true;
    panel.curves.push_back(std::move(line));
  }
  panel.curves.push_back(legs_curve(layout, kH, kZ, "legs", kLegColor));
  panel.curves.push_back(
      joints_curve(layout.fixed_joints_base, kH, kZ, "fixed joints", kFixedColor, Marker::kDisc));
  panel.curves.push_back(joints_curve(layout.motion_joints_base, kH, kZ, "motion joints",
                                      kMotionColor, Marker::kCircle));
  // The reference points, each in its level's colour (named in the key by the level).
  for (const Vec3<double>& p : layout.reference_base) {
    std::size_t k = 0;
    while (k + 1 < layout.levels.size() && layout.levels[k].z_m - p.z() > kSameHeight_m) ++k;
    Curve mark = curve_of({p}, kH, kZ, "", level_color(layout.levels[k].names), CurveStyle::kMarks);
    mark.marker = Marker::kDiamond;
    panel.curves.push_back(std::move(mark));
  }
  for (Curve& line : dimensions) panel.curves.push_back(std::move(line));
  panel.x_range = range_of(h_lo, h_hi);
  panel.x_tics = round_tics(mm(h_lo), mm(h_hi), kMaxAcrossTics);
  panel.y_range = range_of(extent.lo[1] - kMargin * span, extent.hi[1] + kMargin * span);
  return {"figure-2",
          "Figure 2. Side view: the plates, the joint planes, the centre of mass and the focal "
          "plane",
          1,
          {std::move(panel)},
          layout_footnote(design, start)};
}

std::vector<std::pair<Figure, std::string>> layout_figures(const Design& design,
                                                           const FigureDesign& figure_design,
                                                           const Design* start) {
  const DesignLayout layout = design_layout(design);
  const std::optional<DesignLayout> start_layout =
      start ? std::optional(design_layout(*start)) : std::nullopt;
  const std::string under = start ? ", the start design faint and dashed under it" : "";
  const std::string what = start ? "The optimum's joints and legs" : "The joints and the legs";
  std::vector<std::pair<Figure, std::string>> figures;
  figures.emplace_back(figure_1(layout, figure_design, start_layout),
                       what + " seen from above, legs numbered" + under + " (note Figure 1)");
  figures.emplace_back(figure_2(layout, figure_design, start_layout),
                       "Side view along the base axis that keeps the legs apart (named in the "
                       "figure): the plates, the joint planes, the centre of mass and the focal "
                       "plane with their heights and the note's A, A', B, C" +
                           under + " (note Figure 2)");
  return figures;
}

}  // namespace hexapod::io
