#include "hexapod/io/display_columns.hpp"

#include <algorithm>
#include <cmath>

#include "hexapod/io/format.hpp"

namespace hexapod::io {
namespace {

double largest_finite_abs(std::span<const double> values) {
  double largest = 0;
  for (const double v : values)
    if (std::isfinite(v)) largest = std::max(largest, std::abs(v));
  return largest;
}

}  // namespace

std::string DisplayColumn::text(double value_si) const {
  if (!std::isfinite(value_si)) return "n/a";
  std::string number = fixed(value_si / unit.si_per_unit, decimals);
  // A value that rounds to zero prints without its sign.
  if (number.front() == '-' && number.find_first_not_of("-0.") == std::string::npos)
    number.erase(0, 1);
  return number;
}

DisplayColumn fixed_unit_column(DisplayUnit unit, std::span<const double> values_si,
                                int significant, int max_decimals) {
  const double largest = largest_finite_abs(values_si) / unit.si_per_unit;
  const int magnitude = largest > 0 ? static_cast<int>(std::floor(std::log10(largest))) : 0;
  return {unit, std::clamp(significant - 1 - magnitude, 0, max_decimals)};
}

DisplayColumn ratio_column(std::span<const double> ratios, int significant, int max_decimals) {
  constexpr DisplayUnit kPpm{"ppm", 1e-6}, kPercent{"%", 1e-2};
  constexpr double kLargestInPpm = 1e-2;  // 1e4 ppm: beyond, the digits before the point blur
  const DisplayUnit unit = largest_finite_abs(ratios) < kLargestInPpm ? kPpm : kPercent;
  return fixed_unit_column(unit, ratios, significant, max_decimals);
}

DisplayColumn length_column(std::span<const double> values_m, int significant, int max_decimals) {
  return fixed_unit_column(length_unit_for(values_m), values_m, significant, max_decimals);
}

DisplayColumn angle_column(std::span<const double> values_rad, int significant, int max_decimals) {
  return fixed_unit_column(angle_unit_for(values_rad), values_rad, significant, max_decimals);
}

DisplayColumn motion_column(int axis, std::span<const double> values_si, int significant,
                            int max_decimals) {
  return axis < 3 ? length_column(values_si, significant, max_decimals)
                  : angle_column(values_si, significant, max_decimals);
}

}  // namespace hexapod::io
