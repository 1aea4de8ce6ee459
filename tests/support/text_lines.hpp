// A text's lines, without their line ends, for the tests that read a report line by line; the
// index of the first line with a prefix; and the columns of the widest line (UTF-8 characters, as
// a terminal shows them), for the tests that output fits 100 columns.
#pragma once

#include <sstream>
#include <string>
#include <vector>

namespace hexapod::support {

inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The index of the first line that starts with `prefix`, or -1.
inline int find_line(const std::vector<std::string>& lines, const std::string& prefix) {
  for (std::size_t k = 0; k < lines.size(); ++k)
    if (lines[k].rfind(prefix, 0) == 0) return static_cast<int>(k);
  return -1;
}

inline int columns_of(const std::string& line) {
  int columns = 0;
  for (const char c : line)
    if ((static_cast<unsigned char>(c) & 0xC0) != 0x80) ++columns;
  return columns;
}

// The widest line of `text` as "N columns: LINE", or "" when every line fits `width`.
inline std::string line_wider_than(const std::string& text, int width) {
  for (const std::string& line : lines_of(text))
    if (columns_of(line) > width) return std::to_string(columns_of(line)) + " columns: " + line;
  return "";
}

}  // namespace hexapod::support
