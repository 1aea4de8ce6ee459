#include "hexapod/io/markdown_table.hpp"

namespace hexapod::io {

std::string markdown_cell(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

void markdown_header(std::ostream& out, const std::vector<std::string>& names) {
  out << "|";
  for (const std::string& name : names) out << " " << markdown_cell(name) << " |";
  out << "\n|---|";
  for (std::size_t k = 1; k < names.size(); ++k) out << "---:|";
  out << "\n";
}

void markdown_row(std::ostream& out, const std::vector<std::string>& cells) {
  out << "|";
  for (const std::string& cell : cells) out << " " << markdown_cell(cell) << " |";
  out << "\n";
}

}  // namespace hexapod::io
