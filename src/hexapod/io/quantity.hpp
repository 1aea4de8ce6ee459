// Quantities with units, as design files write them ("612.5 mm", "10 deg", "200 GPa"), parsed into
// the internal SI units: m, rad, kg, N, Pa, m^2, Hz, rad/m; an actuator reading's units
// (core/design.hpp, ReadingUnit) are their own: a reading in rev or count, a gain in m/rev or
// m/count. Every dimensional number carries its unit; a dimensionless quantity is a bare number, or
// a ratio in % or ppm ("100 ppm" is 1e-4). The units accepted: docs/formats.md, "Units".
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace hexapod::io {

enum class Dimension {
  kLength,
  kAngle,
  kMass,
  kForce,
  kPressure,
  kArea,
  kFrequency,
  kStiffness,
  kInertia,
  kTorque,
  kRevolutions,          // a reading in motor revolutions: rev
  kCounts,               // a reading in encoder counts: count
  kLengthPerRevolution,  // a gain for readings in rev: m/rev
  kLengthPerCount,       // a gain for readings in counts: m/count
  kAnglePerLength,       // a rotation per leg-length change: rad/m (h_per_S_L.theta_x)
  kDimensionless         // the last: the command line's checks run over those before it
};

// "a length", "an angle", ...: the dimension as messages name it.
std::string_view dimension_name(Dimension dimension);

// "612.5 mm", "10 deg", "75.69 mm/rev", "0.3": a quantity of the dimension, for messages.
std::string_view quantity_example(Dimension dimension);

// A malformed quantity. The message says what is wrong but not where: the caller adds the place.
class QuantityError : public std::runtime_error {
 public:
  explicit QuantityError(const std::string& message) : std::runtime_error(message) {}
};

// The SI value of `text`: a number followed by a unit of `dimension`, with optional spaces around
// and between them ("612.5 mm", "612.5mm", " -3e-2 m "). The whole text must be used. Throws
// QuantityError for a missing or wrong unit, a text that is not a number, or a value that is not
// finite.
double parse_quantity(std::string_view text, Dimension dimension);

}  // namespace hexapod::io
