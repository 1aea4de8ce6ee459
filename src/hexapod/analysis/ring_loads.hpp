// The load each insertion point puts on its ring (the note's closing comment, Section 6: pairing
// the insertion points minimizes the moments on the rings; opening the pairs shortens the legs).
//
// clang-format off
//   leg i             F_i = w u_i . g (statics.hpp, Eqs. 38-44; + = compression) along its unit
//                     vector n_i, from the fixed-ring joint a_i to the motion-ring joint r_i
//   on the rings      +F_i n_i on the motion ring, -F_i n_i on the fixed ring
//   a pair (i, j)     resultant f = sum over i, j of +-n_k u_k^T g = W_f g
//                     couple about the joints' midpoint m: M = sum (x_k - m) x f_k = W_M g
//                     (zero when the two joints coincide)
// clang-format on
//
// The joints of each ring are paired from the geometry: the two nearest each other, then the two
// nearest of the other four, then the last two (ties to the lower leg numbers). DECam's pairs are
// the note's: motion ring (6, 1), (2, 3), (4, 5); fixed ring (1, 2), (3, 4), (5, 6). Both maps are
// linear in g, so their worst magnitudes over the orientation range come from
// core/load_worst.hpp. The resultant at its worst is split into radial (from the ring's axis to m,
// in the ring's plane), tangential (axis x radial) and axial (the ring's normal: the base z for
// the fixed ring, the platform z at the nominal pose for the motion ring) parts. All per unit
// payload weight (m for the couple); the nominal pose.
#pragma once

#include <array>

#include "hexapod/analysis/analysis.hpp"
#include "hexapod/core/geometry.hpp"

namespace hexapod {

enum class Ring { kFixed = 0, kMotion = 1 };

struct InsertionPairLoad {
  std::array<int, 2> legs;             // 0-based, lower first
  double separation;                   // m between the two joints
  double worst_per_weight;             // max |f| / w
  double theta, gamma;                 // rad, where
  Vec3<double> components_per_weight;  // radial, tangential, axial at the worst, per unit weight
  double worst_couple_per_weight;      // max |M| / w, m
  double couple_theta, couple_gamma;   // rad, where
};

struct RingLoads {
  std::array<InsertionPairLoad, 3> fixed;
  std::array<InsertionPairLoad, 3> motion;
};

// The three pairs of six joints, as above, ordered by their lower leg.
std::array<std::array<int, 2>, 3> nearest_joint_pairs(
    const std::array<Vec3<double>, kLegs>& joints);

// The force leg i puts on `ring` per unit weight at gravity direction g: +-(u_i . g) n_i.
Vec3<double> joint_force_per_weight(const Geometry<double>& geometry, const ForceAnalysis& forces,
                                    Ring ring, int leg, const Vec3<double>& gravity);

RingLoads analyze_ring_loads(const Geometry<double>& geometry, const ForceAnalysis& forces);

}  // namespace hexapod
