// Markdown pipe tables for report.md: a cell's text with '|' escaped ("max \|F/w\|"), a header
// with its delimiter row (the first column left-aligned, the others right-aligned) and a row.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace hexapod::io {

std::string markdown_cell(const std::string& text);
void markdown_header(std::ostream& out, const std::vector<std::string>& names);
void markdown_row(std::ostream& out, const std::vector<std::string>& cells);

}  // namespace hexapod::io
