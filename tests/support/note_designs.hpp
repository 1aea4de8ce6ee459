// The note's two designs (Tables 1 and 2) as ring parameters and geometries for the tests, from the
// one table of them in src/hexapod/analysis/note_values.cpp, and the three reference points.
#pragma once

#include <array>

#include "hexapod/analysis/note_values.hpp"

namespace hexapod::support {

inline RingParameters<double> note_configuration(int which) { return note::configuration(which); }

inline Geometry<double> note_geometry(int which) {
  return ring_geometry(note::configuration(which));
}

inline constexpr std::array<ReferencePoint, kReferencePoints> kAllReferencePoints = {
    ReferencePoint::kMotionPlate, ReferencePoint::kCentreOfMass, ReferencePoint::kFocalPlane};

}  // namespace hexapod::support
