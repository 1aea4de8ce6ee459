#include "hexapod/io/display_units.hpp"

#include <algorithm>
#include <cmath>

#include "hexapod/core/units.hpp"
#include "hexapod/io/format.hpp"

namespace hexapod::io {
namespace {

double largest_finite(std::span<const double> values) {
  double largest = 0;
  for (double v : values)
    if (std::isfinite(v)) largest = std::max(largest, std::abs(v));
  return largest;
}

}  // namespace

std::string number_in(double value_si, DisplayUnit unit, int significant, int max_decimals);

namespace {

std::string with_unit(double value_si, DisplayUnit unit, int significant) {
  if (!std::isfinite(value_si)) return "n/a";
  return number_in(value_si, unit, significant, 6) + " " + unit.name;
}

}  // namespace

DisplayUnit length_unit_for(double largest_abs_m) {
  const double m = std::abs(largest_abs_m);
  if (m < 1000 * units::kUm) return {"um", units::kUm};
  if (m < 1000 * units::kMm) return {"mm", units::kMm};
  return {"m", 1.0};
}

DisplayUnit angle_unit_for(double largest_abs_rad) {
  if (std::abs(largest_abs_rad) < 3600 * units::kArcsec) return {"arcsec", units::kArcsec};
  return {"deg", units::kDeg};
}

DisplayUnit motion_unit_for(int axis, double largest_abs_si) {
  return axis < 3 ? length_unit_for(largest_abs_si) : angle_unit_for(largest_abs_si);
}

DisplayUnit length_unit_for(std::span<const double> values_m) {
  return length_unit_for(largest_finite(values_m));
}

DisplayUnit angle_unit_for(std::span<const double> values_rad) {
  return angle_unit_for(largest_finite(values_rad));
}

std::string number_in(double value_si, DisplayUnit unit, int significant, int max_decimals) {
  if (!std::isfinite(value_si)) return "n/a";
  const double value = value_si / unit.si_per_unit;
  if (value == 0) return "0";
  const int magnitude = static_cast<int>(std::floor(std::log10(std::abs(value))));
  return fixed(value, std::clamp(significant - 1 - magnitude, 0, max_decimals));
}

std::string length_text(double value_m, int significant) {
  return with_unit(value_m, length_unit_for(value_m), significant);
}

std::string angle_text(double value_rad, int significant) {
  return with_unit(value_rad, angle_unit_for(value_rad), significant);
}

std::string motion_text(int axis, double value_si, int significant) {
  return axis < 3 ? length_text(value_si, significant) : angle_text(value_si, significant);
}

}  // namespace hexapod::io
