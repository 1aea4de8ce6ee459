// The note's Figures 1 and 2 for any design (ring or explicit joints), as plot descriptions
// (io/plot.hpp), from its geometry at the nominal pose (no I/O):
//   DesignLayout: the fixed joints a_i and the motion joints r0_i = R b_i + t (base frame), the
//   rings
//           (a ring design's circles of radius R and r; for explicit joints, a plate's circle only
//           when all its joints lie on one about its frame's z axis, else none), the levels (the
//           fixed plate z = 0, the joint planes at the joints' mean z, the reference points) and
//           the note's distances (Table 2, Figure 2):
//             A  = z(motion plate) - z(fixed plate)      A' = z(motion joints) - z(fixed joints)
//             B  = z(centre of mass) - z(motion plate)   C  = z(focal plane) - z(centre of mass)
//           signed: negative when the second lies below the first (e.g. a camera hanging below).
//   Figure 1: top view (base x-y, equal scales): rings, legs a_i -> r0_i numbered 1..6 beside
//             their midpoints, the joints marked by plate.
//   Figure 2: side view (base x-z seen from -y, or y-z seen from +x: DesignLayout::side_axis;
//             equal scales): the legs and joints, each level a dashed line named with its height
//             in the key (levels at one height share a line), the reference points marked, and A,
//             A', B, C as dimension lines left of the legs, lettered, their values in the key.
// Given a start design (optimize), its rings, legs and joints are drawn faint and dashed under
// the design's, in the same axes. Lengths in the figures in mm.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hexapod/core/design.hpp"
#include "hexapod/io/figure_style.hpp"
#include "hexapod/io/plot.hpp"

namespace hexapod::io {

// A height of the side view: the names of what lies there ("motion joints, motion plate").
struct LayoutLevel {
  std::string names;
  double z_m;  // base frame
};

// One of the note's distances between two levels: to_z_m - from_z_m, signed.
struct LayoutDistance {
  std::string name;     // "A", "A'", "B", "C"
  std::string between;  // "plates", "joint planes", ...
  double from_z_m, to_z_m;
};

// A ring: its radius and the circle as a closed polyline in the base frame (first point last too).
struct LayoutRing {
  double radius_m;
  std::vector<Vec3<double>> points_base;
  bool through_joints;  // found through explicit joints, not given as a ring
};

struct DesignLayout {
  std::array<Vec3<double>, kLegs> fixed_joints_base;   // a_i
  std::array<Vec3<double>, kLegs> motion_joints_base;  // r0_i = R b_i + t, nominal pose
  std::array<Vec3<double>, kReferencePoints> reference_base;
  std::optional<LayoutRing> fixed_ring, motion_ring;  // empty when not drawn
  std::vector<LayoutLevel> levels;          // top to bottom, merged where they share a height
  std::array<LayoutDistance, 4> distances;  // A, A', B, C
  // The base axis across the side view, 0 (x) or 1 (y): the one on which the legs' midpoints,
  // projected with z, lie furthest apart (the closest two of them; x on a tie), so that legs
  // mirrored about it do not hide each other.
  int side_axis;
};

DesignLayout design_layout(const Design& design);

// `start`: the design an optimization started from, drawn faint and dashed underneath.
Figure figure_1(const DesignLayout& layout, const FigureDesign& design,
                const std::optional<DesignLayout>& start = std::nullopt);
Figure figure_2(const DesignLayout& layout, const FigureDesign& design,
                const std::optional<DesignLayout>& start = std::nullopt);

// Figures 1 and 2 of `design` with their captions in a report, `start` drawn under them.
std::vector<std::pair<Figure, std::string>> layout_figures(const Design& design,
                                                           const FigureDesign& figure_design,
                                                           const Design* start = nullptr);

}  // namespace hexapod::io
