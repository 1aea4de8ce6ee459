// The metrology CSV's text, line by line, with the place of every message: the one reader of both
// forms, the pose form (io/metrology_csv.hpp) and the laser-tracker target form
// (io/target_csv.hpp), and of the rules they share (docs/formats.md, "Metrology data (CSV)"). A
// line that is blank or starts with '#' is skipped but counted; a UTF-8 byte-order mark is
// skipped; a cell is trimmed and may be double-quoted. The first other line is the header row;
// the data rows after it are at least one and at most kMaxPoses (io/input_limits.hpp), each with
// one cell per header column, a pose_id (when given) unique and a weight (when given) in (0, 1e6].
// Messages are "FILE:LINE: column NAME (column K): message" for a cell, "FILE:LINE: message" for
// a row or the header and "FILE: message" for the whole file, lines and columns 1-based; each is
// an InputError.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace hexapod::io {

class CsvReader {
 public:
  // `text` as io/input_file.hpp's input_text checks it (and makes its line ends LF); `source`
  // names it in messages.
  CsvReader(std::string_view text, std::string source);

  // The next line that is not a comment, without its line end; false at the end of the text.
  bool next_line(std::string_view* line);
  int line() const { return line_; }

  // The header row: the first line that is not a comment. Fails naming the file when there is
  // none, and naming the kind of file when the text is YAML of a kind the tool reads
  // (io/file_kinds.hpp).
  std::string_view header_row();
  // The cells of the next data row, `columns` of them (the header's count); false at the end of
  // the text. Fails on the row past kMaxPoses, and at the end at the header when no row came.
  bool next_row(std::size_t columns, std::vector<std::string>* cells);
  // The 1-based number of the data row next_row gave last.
  int data_row() const { return data_rows_; }

  [[noreturn]] void fail_file(const std::string& message) const;
  [[noreturn]] void fail_line(const std::string& message) const;
  [[noreturn]] void fail_at(int line, const std::string& message) const;
  // `column` 0-based.
  [[noreturn]] void fail_cell(int column, const std::string& name,
                              const std::string& message) const;

  // The cells of `line`, trimmed and unquoted.
  std::vector<std::string> cells(std::string_view line) const;

  // The number a cell holds: the whole cell, decimal, finite.
  double number(int column, const std::string& name, const std::string& cell) const;
  // A pose_id cell of the current row: not empty, and used on no earlier row.
  std::string pose_id(int column, const std::string& name, const std::string& cell);
  // A weight cell: a number > 0 and at most 1e6 (weights are relative: a larger one is a slip).
  double weight(int column, const std::string& name, const std::string& cell) const;

 private:
  std::string source_;
  std::string text_;
  std::size_t next_ = 0;
  int line_ = 0;
  int header_line_ = 0;
  int data_rows_ = 0;
  std::map<std::string, int> pose_id_lines_;
};

// `text` as a cell that reads back as it is: double-quoted (a quote doubled inside) when it holds
// a comma or a quote, starts with '#' or has spaces or tabs around it.
std::string csv_cell(const std::string& text);

}  // namespace hexapod::io
