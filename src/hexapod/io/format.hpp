// Number formatting for reports: fixed decimals, right-aligned columns. A value that is not
// finite is a bug upstream (analysis throws before that); it is printed as "n/a", never "nan".
#pragma once

#include <string>
#include <string_view>

namespace hexapod::io {

std::string fixed(double value, int decimals);
// "1.23e-05": `digits` after the point in scientific notation ("n/a" when not finite).
std::string scientific(double value, int digits);

// "0.1234567891", "1.5e-07": `digits` significant digits, the shorter of fixed and scientific
// notation ("%.*g"); zero without a sign; "n/a" when not finite.
std::string significant(double value, int digits);

// True if `a` and `b` are the same but for the case of ASCII letters ("RFI" and "rfi").
bool equal_ignoring_case(std::string_view a, std::string_view b);

// `text` without its leading and trailing white space (space, tab, CR, LF, FF, VT).
std::string_view trim(std::string_view text);

// Angles for display: degrees, and a rotation gamma wrapped into [0, 360) deg.
double degrees(double rad);
double turn_degrees(double rad);
// turn_degrees as text with `decimals` decimals, in [0, 360) as printed: a value that rounds to
// 360 (359.97 at one decimal) is printed as 0.
std::string turn_degrees_text(double rad, int decimals);

// A motion along axis 0..5 (x, y, z, theta_x, theta_y, theta_z) in the field's units: um for
// translations, arcsec for rotations.
double motion_display(int axis, double value_si);
const char* motion_unit(int axis);
// The axes' symbols in Markdown and figures: x, y, z, θx, θy, θz.
inline constexpr const char* kAxisSymbols[6] = {"x", "y", "z", "θx", "θy", "θz"};
std::string pad_left(const std::string& text, int width);
std::string pad_right(const std::string& text, int width);

}  // namespace hexapod::io
