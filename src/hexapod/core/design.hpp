// A hexapod design as the tool carries it: a name, where its numbers come from, its joint geometry
// (note Eqs. 1-2), with the ring parameters kept when the design was given as rings (so that
// studies such as Figure 7's sweep of delta0 can rebuild it), and, when given, the payload (mass
// and inertia, Appendix C), the legs' elastic properties (Section 5) and how their readings
// relate to their lengths (calibration). SI units.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "hexapod/core/compliance.hpp"
#include "hexapod/core/geometry.hpp"
#include "hexapod/core/ring_geometry.hpp"

namespace hexapod {

struct Payload {
  std::optional<double> mass;              // kg
  std::optional<Mat3<double>> inertia_cm;  // kg m^2 about the centre of mass, platform axes
  // When only the size is known: a solid cylinder about the platform z axis (radius, length; m).
  std::optional<std::array<double, 2>> cylinder;
};

// What an actuator reading counts: a length (the reading in m, the gain m/m), motor revolutions
// (the reading in rev, the gain in m/rev) or encoder counts (the gain in m/count).
enum class ReadingUnit { kLength, kRevolution, kCount };

// How the actuators report their lengths (calibration): L_i = offset_i + gain_i *
// reading_i, the length between the joint centres. By default a reading is the length itself.
struct LegReadings {
  std::array<double, kLegs> offset{};                   // m
  std::array<double, kLegs> gain = {1, 1, 1, 1, 1, 1};  // m of length per reading unit
  ReadingUnit unit = ReadingUnit::kLength;
  // For display only, when the readings are lengths: the unit the user gave them in, m per unit
  // (1e-3 for mm, the default; 1e-6 for um; 1 for m). Internally a length reading is in m.
  double length_unit_m = 1e-3;
};

struct Design {
  std::string name;
  std::string source;
  std::optional<RingParameters<double>> rings;  // set when the design is given as rings
  Geometry<double> geometry;                    // always set
  // False when a joints design gives no reference_points: each is then the platform frame's
  // origin.
  bool reference_points_given = true;
  Payload payload;
  std::optional<std::array<LegCompliance<double>, kLegs>> legs;  // set when `legs` is given
  LegReadings readings;
};

}  // namespace hexapod
