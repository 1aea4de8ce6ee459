#include "hexapod/io/csv_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <system_error>
#include <utility>

#include "hexapod/io/file_kinds.hpp"
#include "hexapod/io/format.hpp"
#include "hexapod/io/input_error.hpp"
#include "hexapod/io/input_file.hpp"
#include "hexapod/io/input_limits.hpp"
#include "hexapod/io/quoted.hpp"

namespace hexapod::io {
namespace {

// Weights are relative: 1e6 is more spread than any fit should see.
constexpr double kMaxWeight = 1e6;

}  // namespace

CsvReader::CsvReader(std::string_view text, std::string source)
    : source_(std::move(source)), text_(input_text(text, source_, TextFormat::kCsv)) {
  if (text_.starts_with("\xEF\xBB\xBF")) next_ = 3;  // as spreadsheets write it
}

bool CsvReader::next_line(std::string_view* line) {
  while (next_ < text_.size()) {
    const std::size_t end = std::min(text_.find('\n', next_), text_.size());
    const std::string_view text = std::string_view(text_).substr(next_, end - next_);
    next_ = end + 1;
    ++line_;
    const std::string_view content = trim(text);
    if (content.empty() || content.starts_with('#')) continue;
    *line = text;
    return true;
  }
  return false;
}

std::string_view CsvReader::header_row() {
  std::string_view line;
  if (!next_line(&line))
    fail_file("no header row (the file is empty or holds only blank and comment lines)");
  // A first line "key: ..." is YAML: say which kind of file it is, if its keys tell.
  if (!yaml_top_level_keys(line).empty()) {
    if (const std::optional<FileKind> kind = yaml_kind_of(yaml_top_level_keys(text_)))
      fail_line(wrong_kind_message(*kind, FileKind::kMetrology));
  }
  header_line_ = line_;
  return line;
}

bool CsvReader::next_row(std::size_t columns, std::vector<std::string>* cells) {
  std::string_view line;
  if (!next_line(&line)) {
    if (data_rows_ == 0) fail_at(header_line_, "no data rows after the header");
    return false;
  }
  if (data_rows_ == kMaxPoses)
    fail_line("more than " + std::to_string(kMaxPoses) +
              " data rows, the most a metrology CSV may hold");
  *cells = this->cells(line);
  if (cells->size() != columns)
    fail_line("expected " + std::to_string(columns) + " cells (one per header column), found " +
              std::to_string(cells->size()));
  ++data_rows_;
  return true;
}

void CsvReader::fail_file(const std::string& message) const {
  throw InputError(source_ + ": " + message);
}

void CsvReader::fail_line(const std::string& message) const { fail_at(line_, message); }

void CsvReader::fail_at(int line, const std::string& message) const {
  throw InputError(source_ + ":" + std::to_string(line) + ": " + message);
}

void CsvReader::fail_cell(int column, const std::string& name, const std::string& message) const {
  fail_line("column " + clipped(name) + " (column " + std::to_string(column + 1) + "): " + message);
}

std::vector<std::string> CsvReader::cells(std::string_view line) const {
  std::vector<std::string> out;
  std::size_t at = 0;
  while (true) {
    const int column = static_cast<int>(out.size()) + 1;
    const std::size_t start = line.find_first_not_of(" \t", at);
    if (start != std::string_view::npos && line[start] == '"') {
      std::string cell;
      std::size_t i = start + 1;
      while (true) {
        if (i >= line.size())
          fail_line("column " + std::to_string(column) + ": unterminated quote");
        if (line[i] == '"' && i + 1 < line.size() && line[i + 1] == '"') {
          cell += '"';
          i += 2;
        } else if (line[i] == '"') {
          break;
        } else {
          cell += line[i++];
        }
      }
      const std::size_t comma = std::min(line.find(',', i + 1), line.size());
      if (!trim(line.substr(i + 1, comma - i - 1)).empty())
        fail_line("column " + std::to_string(column) + ": text after the closing quote");
      out.push_back(cell);
      at = comma;
    } else {
      const std::size_t comma = std::min(line.find(',', at), line.size());
      out.emplace_back(trim(line.substr(at, comma - at)));
      at = comma;
    }
    if (at >= line.size()) return out;
    ++at;  // past the comma
  }
}

double CsvReader::number(int column, const std::string& name, const std::string& cell) const {
  if (cell.empty()) fail_cell(column, name, "empty cell");
  std::string_view digits = cell;
  // from_chars takes a leading '-' but not a '+'.
  if (digits.size() > 1 && digits[0] == '+' && digits[1] != '-') digits.remove_prefix(1);
  double value = 0;
  const char* const last = digits.data() + digits.size();
  const auto [end, error] = std::from_chars(digits.data(), last, value);
  if (error == std::errc::invalid_argument || end != last)
    fail_cell(column, name, quote_value(cell) + " is not a number");
  if (error == std::errc::result_out_of_range) {
    // from_chars reports overflow and underflow alike; strtod tells them apart.
    if (std::isinf(std::strtod(cell.c_str(), nullptr)))
      fail_cell(column, name, quote_value(cell) + " is not finite (it overflows a double)");
    fail_cell(column, name, quote_value(cell) + " underflows a double (write 0)");
  }
  if (!std::isfinite(value)) fail_cell(column, name, quote_value(cell) + " is not finite");
  return value;
}

std::string CsvReader::pose_id(int column, const std::string& name, const std::string& cell) {
  if (cell.empty()) fail_cell(column, name, "empty cell");
  const auto [earlier, added] = pose_id_lines_.emplace(cell, line_);
  if (!added)
    fail_cell(column, name,
              "pose_id " + quote_value(cell) + " is already used on line " +
                  std::to_string(earlier->second));
  return cell;
}

double CsvReader::weight(int column, const std::string& name, const std::string& cell) const {
  const double value = number(column, name, cell);
  if (!(value > 0)) fail_cell(column, name, "the weight must be > 0, got " + quote_value(cell));
  if (value > kMaxWeight)
    fail_cell(column, name,
              quote_value(cell) + " is out of range: the weight may be at most " +
                  significant(kMaxWeight, 6));
  return value;
}

std::string csv_cell(const std::string& text) {
  const bool plain = text.find_first_of(",\"") == std::string::npos && trim(text) == text &&
                     !text.starts_with('#');
  if (plain) return text;
  std::string cell = "\"";
  for (const char c : text) cell += c == '"' ? std::string("\"\"") : std::string(1, c);
  return cell + '"';
}

}  // namespace hexapod::io
