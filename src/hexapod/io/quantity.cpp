#include "hexapod/io/quantity.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>
#include <utility>

#include "hexapod/core/units.hpp"
#include "hexapod/io/format.hpp"
#include "hexapod/io/quoted.hpp"

namespace hexapod::io {
namespace {

struct Unit {
  std::string_view symbol;
  Dimension dimension;
  // SI value = number * numerator / denominator. Decimal sub-units divide, so that "612.5 mm"
  // and "0.6125 m" give the same double.
  double numerator;
  double denominator;
};

constexpr double kPoundMass_kg = 0.45359237;                               // exact by definition
constexpr double kPoundForce_N = kPoundMass_kg * units::kStandardGravity;  // 1 lbf
constexpr double kPsi_Pa = kPoundForce_N / (units::kInch * units::kInch);  // 1 lbf / in^2

using enum Dimension;

constexpr Unit kUnits[] = {
    {"m", kLength, 1, 1},
    {"cm", kLength, 1, 1e2},
    {"mm", kLength, 1, 1e3},
    {"um", kLength, 1, 1e6},
    {"nm", kLength, 1, 1e9},
    {"in", kLength, units::kInch, 1},
    {"rad", kAngle, 1, 1},
    {"mrad", kAngle, 1, 1e3},
    {"urad", kAngle, 1, 1e6},
    {"deg", kAngle, units::kDeg, 1},
    {"arcmin", kAngle, units::kPi / 10800.0, 1},
    {"arcsec", kAngle, units::kArcsec, 1},
    {"kg", kMass, 1, 1},
    {"g", kMass, 1, 1e3},
    {"t", kMass, 1e3, 1},
    {"N", kForce, 1, 1},
    {"kN", kForce, 1e3, 1},
    {"kgf", kForce, units::kStandardGravity, 1},
    {"lbf", kForce, kPoundForce_N, 1},
    {"Pa", kPressure, 1, 1},
    {"kPa", kPressure, 1e3, 1},
    {"MPa", kPressure, 1e6, 1},
    {"GPa", kPressure, 1e9, 1},
    {"psi", kPressure, kPsi_Pa, 1},
    {"m^2", kArea, 1, 1},
    {"cm^2", kArea, 1, 1e4},
    {"mm^2", kArea, 1, 1e6},
    {"m2", kArea, 1, 1},
    {"cm2", kArea, 1, 1e4},
    {"mm2", kArea, 1, 1e6},
    {"Hz", kFrequency, 1, 1},
    {"kHz", kFrequency, 1e3, 1},
    {"N/m", kStiffness, 1, 1},
    {"N/mm", kStiffness, 1e3, 1},
    {"N/um", kStiffness, 1e6, 1},
    {"kN/mm", kStiffness, 1e6, 1},
    {"MN/m", kStiffness, 1e6, 1},
    {"kg m^2", kInertia, 1, 1},
    {"kg*m^2", kInertia, 1, 1},
    {"kg m2", kInertia, 1, 1},
    {"kg mm^2", kInertia, 1, 1e6},
    {"kg*mm^2", kInertia, 1, 1e6},
    {"N m", kTorque, 1, 1},
    {"N*m", kTorque, 1, 1},
    {"N mm", kTorque, 1, 1e3},
    {"N*mm", kTorque, 1, 1e3},
    {"rev", kRevolutions, 1, 1},
    {"count", kCounts, 1, 1},
    {"m/rev", kLengthPerRevolution, 1, 1},
    {"mm/rev", kLengthPerRevolution, 1, 1e3},
    {"um/rev", kLengthPerRevolution, 1, 1e6},
    {"mm/count", kLengthPerCount, 1, 1e3},
    {"um/count", kLengthPerCount, 1, 1e6},
    {"nm/count", kLengthPerCount, 1, 1e9},
    {"rad/m", kAnglePerLength, 1, 1},
    {"urad/um", kAnglePerLength, 1, 1},
    {"arcsec/um", kAnglePerLength, units::kArcsec * 1e6, 1},
    {"%", kDimensionless, 1, 1e2},
    {"ppm", kDimensionless, 1, 1e6},
};

}  // namespace

std::string_view quantity_example(Dimension dimension) {
  switch (dimension) {
    case kLength:
      return "612.5 mm";
    case kAngle:
      return "10 deg";
    case kMass:
      return "250 kg";
    case kForce:
      return "1000 N";
    case kPressure:
      return "200 GPa";
    case kArea:
      return "100 mm^2";
    case kFrequency:
      return "10 Hz";
    case kStiffness:
      return "150 N/um";
    case kInertia:
      return "900 kg m^2";
    case kTorque:
      return "2 N m";
    case kRevolutions:
      return "12.5 rev";
    case kCounts:
      return "250000 count";
    case kLengthPerRevolution:
      return "75.69 mm/rev";
    case kLengthPerCount:
      return "50 nm/count";
    case kAnglePerLength:
      return "0.5 arcsec/um";
    case kDimensionless:
      return "0.3";
  }
  return "";
}

namespace {

// "m, cm, mm, um, nm, in": the units of a dimension.
std::string unit_list(Dimension dimension) {
  std::string list;
  for (const Unit& unit : kUnits) {
    if (unit.dimension != dimension) continue;
    if (!list.empty()) list += ", ";
    list += unit.symbol;
  }
  return list;
}

// "expected a length such as '612.5 mm' (units: m, cm, mm, um, nm, in)"; "expected a bare
// number such as '0.3' (or a ratio in %, ppm)".
std::string expectation(Dimension dimension) {
  return "expected " + std::string(dimension_name(dimension)) + " such as '" +
         std::string(quantity_example(dimension)) + "'" +
         (dimension == kDimensionless ? " (or a ratio in " : " (units: ") + unit_list(dimension) +
         ")";
}

// The micro sign (U+00B5) and the Greek mu (U+03BC) look alike; both mean the "u" prefix.
std::string ascii_micro(std::string_view symbol) {
  for (const std::string_view mu : {"\u00B5", "\u03BC"}) {
    if (symbol.starts_with(mu)) return std::string("u").append(symbol.substr(mu.size()));
  }
  return std::string(symbol);
}

const Unit* find_unit(std::string_view symbol) {
  for (const Unit& unit : kUnits) {
    if (unit.symbol == symbol) return &unit;
  }
  return nullptr;
}

// The finite number at the start of `text` (not empty, trimmed) and the text after it.
std::pair<double, std::string_view> parse_number(std::string_view text) {
  std::string_view digits = text;
  // from_chars takes a leading '-' but not a '+'.
  if (digits.size() > 1 && digits[0] == '+' && digits[1] != '-') digits.remove_prefix(1);
  double value = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (error == std::errc::invalid_argument)
    throw QuantityError(quote_value(text) + " is not a number");
  const std::string number(digits.data(), end);
  if (error == std::errc::result_out_of_range) {
    // from_chars reports overflow and underflow alike; strtod tells them apart.
    if (std::isinf(std::strtod(number.c_str(), nullptr)))
      throw QuantityError("value is not finite: " + quote_value(number) + " overflows a double");
    throw QuantityError(quote_value(number) + " underflows a double (write 0)");
  }
  if (!std::isfinite(value)) throw QuantityError("value is not finite: " + quote_value(number));
  return {value, text.substr(static_cast<std::size_t>(end - text.data()))};
}

}  // namespace

std::string_view dimension_name(Dimension dimension) {
  switch (dimension) {
    case kLength:
      return "a length";
    case kAngle:
      return "an angle";
    case kMass:
      return "a mass";
    case kForce:
      return "a force";
    case kPressure:
      return "a pressure";
    case kArea:
      return "an area";
    case kFrequency:
      return "a frequency";
    case kStiffness:
      return "a stiffness";
    case kInertia:
      return "a moment of inertia";
    case kTorque:
      return "a torque";
    case kRevolutions:
      return "a number of revolutions";
    case kCounts:
      return "a number of counts";
    case kLengthPerRevolution:
      return "a length per revolution";
    case kLengthPerCount:
      return "a length per count";
    case kAnglePerLength:
      return "an angle per length";
    case kDimensionless:
      return "a bare number";
  }
  return "";
}

double parse_quantity(std::string_view text, Dimension dimension) {
  const std::string_view trimmed = trim(text);
  if (trimmed.empty()) throw QuantityError("missing value: " + expectation(dimension));
  const auto [number, rest] = parse_number(trimmed);
  const std::string_view symbol = trim(rest);
  if (symbol.empty()) {
    if (dimension == kDimensionless) return number;
    throw QuantityError("missing unit: " + expectation(dimension));
  }
  const Unit* unit = find_unit(ascii_micro(symbol));
  if (unit == nullptr && dimension == kDimensionless)
    throw QuantityError("unexpected " + quote_value(symbol) +
                        " after the number: " + expectation(dimension));
  if (unit == nullptr)
    throw QuantityError("unknown unit " + quote_value(symbol) + ": " + expectation(dimension));
  if (unit->dimension != dimension)
    throw QuantityError("unit " + quote_value(symbol) + " is " +
                        (unit->dimension == kDimensionless
                             ? std::string("a ratio")
                             : std::string(dimension_name(unit->dimension))) +
                        ", not " + std::string(dimension_name(dimension)) +
                        (dimension == kDimensionless ? " (or a ratio in " : " (units: ") +
                        unit_list(dimension) + ")");
  const double value_si = number * unit->numerator / unit->denominator;
  if (!std::isfinite(value_si))
    throw QuantityError("value is not finite: " + quote_value(trimmed) + " overflows a double");
  return value_si;
}

}  // namespace hexapod::io
