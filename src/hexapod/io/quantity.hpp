// Quantities with units, as design files write them ("612.5 mm", "10 deg", "200 GPa"), parsed into
// the internal SI units: m, rad, kg, N, Pa, m^2, Hz. Every dimensional number carries its unit;
// only a dimensionless quantity is a bare number. The units accepted: docs/formats.md, "Units".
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
  kDimensionless
};

// "a length", "an angle", ...: the dimension as messages name it.
std::string_view dimension_name(Dimension dimension);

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
