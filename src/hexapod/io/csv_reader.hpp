// A CSV file's text, line by line, with the place of every message (docs/formats.md, "Metrology
// data (CSV)": comments, quoting, numbers): the reader of the laser-tracker CSV
// (io/target_csv.hpp). A line that is blank or starts with '#' is skipped but counted; a UTF-8
// byte-order mark is skipped; a cell is trimmed and may be double-quoted. Messages are
// "FILE:LINE: column NAME (column K): message" for a cell, "FILE:LINE: message" for a row or the
// header and "FILE: message" for the whole file, lines and columns 1-based; each is an InputError.
// (io/metrology_csv.cpp keeps a reader of its own with the same rules.)
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace hexapod::io {

class CsvReader {
 public:
  // `text` (LF line ends, as io/input_file.hpp's input_text gives) and `source` must outlive it.
  CsvReader(const std::string& text, const std::string& source);

  // The next line that is not a comment, without its line end; false at the end of the text.
  bool next_line(std::string_view* line);
  int line() const { return line_; }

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

 private:
  const std::string& text_;
  const std::string& source_;
  std::size_t next_ = 0;
  int line_ = 0;
};

// `text` as a cell that reads back as it is: double-quoted (a quote doubled inside) when it holds
// a comma or a quote, starts with '#' or has spaces or tabs around it.
std::string csv_cell(const std::string& text);

}  // namespace hexapod::io
