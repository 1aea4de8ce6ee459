#include "hexapod/io/format.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "hexapod/core/units.hpp"

namespace hexapod::io {

std::string fixed(double value, int decimals) {
  if (!std::isfinite(value)) return "n/a";
  if (value == 0) value = 0;  // no "-0.000"
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  std::string text = buffer;
  // A value that rounds to zero prints without its sign.
  if (text[0] == '-' && text.find_first_not_of("-0.") == std::string::npos) text.erase(0, 1);
  return text;
}

std::string scientific(double value, int digits) {
  if (!std::isfinite(value)) return "n/a";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*e", digits, value);
  return buffer;
}

std::string significant(double value, int digits) {
  if (!std::isfinite(value)) return "n/a";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, value == 0 ? 0.0 : value);
  return buffer;
}

std::string_view trim(std::string_view text) {
  constexpr std::string_view kSpace = " \t\r\n\f\v";
  const std::size_t first = text.find_first_not_of(kSpace);
  if (first == std::string_view::npos) return {};
  return text.substr(first, text.find_last_not_of(kSpace) - first + 1);
}

bool equal_ignoring_case(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

double degrees(double rad) { return rad / units::kDeg; }

double turn_degrees(double rad) {
  double d = std::fmod(degrees(rad), 360.0);
  if (d < 0) d += 360;
  return std::abs(d - 360) < 1e-9 ? 0.0 : d;
}

std::string turn_degrees_text(double rad, int decimals) {
  const std::string text = fixed(turn_degrees(rad), decimals);
  return text == fixed(360, decimals) ? fixed(0, decimals) : text;
}

double motion_display(int axis, double value_si) {
  return value_si / (axis < 3 ? units::kUm : units::kArcsec);
}

const char* motion_unit(int axis) { return axis < 3 ? "um" : "arcsec"; }

std::string pad_left(const std::string& text, int width) {
  return text.size() >= static_cast<size_t>(width) ? text
                                                   : std::string(width - text.size(), ' ') + text;
}

std::string pad_right(const std::string& text, int width) {
  return text.size() >= static_cast<size_t>(width) ? text
                                                   : text + std::string(width - text.size(), ' ');
}

}  // namespace hexapod::io
