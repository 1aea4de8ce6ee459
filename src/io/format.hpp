// Number formatting for reports: fixed decimals, right-aligned columns. A value that is not
// finite is a bug upstream (analysis throws before that); it is printed as "n/a", never "nan".
#pragma once

#include <string>

namespace hexapod::io {

std::string fixed(double value, int decimals);
std::string pad_left(const std::string& text, int width);
std::string pad_right(const std::string& text, int width);

}  // namespace hexapod::io
