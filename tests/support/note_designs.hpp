// The note's two designs (Tables 1 and 2) as ring parameters, geometries and Designs (rings and
// geometry only, named "configuration N") for the tests, from the one table of them in
// src/hexapod/analysis/note_values.cpp, and the three reference points.
#pragma once

#include <array>
#include <string>

#include "hexapod/analysis/note_values.hpp"
#include "hexapod/core/design.hpp"
#include "hexapod/core/ring_geometry.hpp"

namespace hexapod::support {

inline RingParameters<double> note_configuration(int which) { return note::configuration(which); }

inline Geometry<double> note_geometry(int which) {
  return ring_geometry(note::configuration(which));
}

inline Design note_design(int which) {
  Design d;
  d.name = "configuration " + std::to_string(which);
  d.rings = note::configuration(which);
  d.geometry = ring_geometry(*d.rings);
  return d;
}

inline constexpr std::array<ReferencePoint, kReferencePoints> kAllReferencePoints = {
    ReferencePoint::kMotionPlate, ReferencePoint::kCentreOfMass, ReferencePoint::kFocalPlane};

}  // namespace hexapod::support
