#include "hexapod/io/markdown_width.hpp"

#include <algorithm>
#include <cctype>
#include <sstream>
#include <vector>

#include "hexapod/io/text_wrap.hpp"

namespace hexapod::io {
namespace {

// Whether a line starting with `word` would open a block instead of continuing a paragraph.
bool opens_block(const std::string& word) {
  const char c = word.front();
  if (std::string("#-+*>|=").find(c) != std::string::npos) return true;
  std::size_t digits = 0;
  while (digits < word.size() && std::isdigit(static_cast<unsigned char>(word[digits])) != 0)
    ++digits;
  return digits > 0 && digits < word.size() && (word[digits] == '.' || word[digits] == ')');
}

std::vector<std::string> words_of(const std::string& text) {
  std::vector<std::string> words;
  std::istringstream in(text);
  for (std::string word; in >> word;) words.push_back(word);
  return words;
}

// `line` broken into lines of at most `width` columns where it can be; a list item's "- " stays on
// its first line and its other lines are indented by two.
std::string wrap_markdown_line(const std::string& line, int width) {
  const bool item = line.rfind("- ", 0) == 0;
  const std::vector<std::string> words = words_of(item ? line.substr(2) : line);
  const std::string first = item ? "- " : "", indent = item ? "  " : "";
  std::vector<std::vector<std::string>> lines(1);
  int columns = text_columns(first);
  for (const std::string& word : words) {
    const int extra = (lines.back().empty() ? 0 : 1) + text_columns(word);
    if (!lines.back().empty() && columns + extra > width) {
      // Start the new line earlier if this word would open a block there.
      std::vector<std::string> next = {word};
      while (opens_block(next.front()) && lines.back().size() > 1) {
        next.insert(next.begin(), lines.back().back());
        lines.back().pop_back();
      }
      if (opens_block(next.front())) {
        lines.back().push_back(word);  // no break is safe: the line stays long
        columns += extra;
        continue;
      }
      lines.push_back(next);
      columns = text_columns(indent) - 1;
      for (const std::string& w : next) columns += 1 + text_columns(w);
      continue;
    }
    lines.back().push_back(word);
    columns += extra;
  }
  std::string out;
  for (std::size_t k = 0; k < lines.size(); ++k) {
    out += k == 0 ? first : indent;
    for (std::size_t w = 0; w < lines[k].size(); ++w) out += (w ? " " : "") + lines[k][w];
    out += '\n';
  }
  return out;
}

// A table row's cells, without the outer pipes; "\|" stays inside its cell.
std::vector<std::string> row_cells(const std::string& row) {
  std::vector<std::string> cells;
  std::string cell;
  for (std::size_t k = 1; k < row.size(); ++k) {
    if (row[k] == '|' && row[k - 1] != '\\') {
      const std::size_t begin = cell.find_first_not_of(' ');
      const std::size_t end = cell.find_last_not_of(' ');
      cells.push_back(begin == std::string::npos ? "" : cell.substr(begin, end - begin + 1));
      cell.clear();
    } else {
      cell += row[k];
    }
  }
  return cells;
}

// The delimiter row is written as the tables are: "|---|---:|".
std::string row_text(const std::vector<std::string>& cells, const std::vector<std::size_t>& use,
                     bool delimiter) {
  std::string out = "|";
  for (const std::size_t c : use) {
    const std::string cell = c < cells.size() ? cells[c] : "";
    out += delimiter ? cell + "|" : " " + cell + " |";
  }
  return out;
}

// The table split into parts that fit (a part takes at least one column after the keys).
std::string fit_table(const std::vector<std::string>& rows, int width, int key_columns) {
  std::vector<std::vector<std::string>> cells;
  for (const std::string& row : rows) cells.push_back(row_cells(row));
  const std::size_t columns = cells.front().size();
  std::vector<int> column_width(columns, 0);
  for (const std::vector<std::string>& r : cells)
    for (std::size_t c = 0; c < std::min(columns, r.size()); ++c)
      column_width[c] = std::max(column_width[c], text_columns(r[c]) + 3);  // " x |"
  const std::size_t keys = std::min<std::size_t>(key_columns, columns);
  int key_width = 1;
  for (std::size_t c = 0; c < keys; ++c) key_width += column_width[c];
  std::vector<std::vector<std::size_t>> parts;
  int part_width = 0;
  for (std::size_t c = keys; c < columns; ++c) {
    if (parts.empty() || key_width + part_width + column_width[c] > width) {
      parts.emplace_back();
      for (std::size_t k = 0; k < keys; ++k) parts.back().push_back(k);
      part_width = 0;
    }
    parts.back().push_back(c);
    part_width += column_width[c];
  }
  // As many parts, with the columns shared out evenly (4 + 2 of six reads worse than 3 + 3), when
  // those fit too.
  const std::size_t values = columns - keys, count = parts.size();
  std::vector<std::vector<std::size_t>> even(count);
  bool even_fits = true;
  for (std::size_t p = 0, c = keys; p < count; ++p) {
    for (std::size_t k = 0; k < keys; ++k) even[p].push_back(k);
    int part = key_width;
    for (std::size_t n = 0; n < (values + p) / count; ++n, ++c) {
      even[p].push_back(c);
      part += column_width[c];
    }
    even_fits = even_fits && part <= width;
  }
  if (even_fits) parts = even;
  std::string out;
  for (std::size_t p = 0; p < parts.size(); ++p) {
    if (p > 0) out += '\n';
    for (std::size_t r = 0; r < cells.size(); ++r)
      out += row_text(cells[r], parts[p], r == 1) + '\n';
  }
  return out;
}

}  // namespace

std::string fit_markdown(const std::string& markdown, int width, int key_columns) {
  std::vector<std::string> lines;
  std::istringstream in(markdown);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  std::string out;
  bool fenced = false;
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const std::string& line = lines[k];
    if (line.rfind("```", 0) == 0) fenced = !fenced;
    if (fenced || line.rfind("```", 0) == 0) {
      out += line + '\n';
    } else if (line.rfind("|", 0) == 0) {
      std::vector<std::string> rows;
      for (; k < lines.size() && lines[k].rfind("|", 0) == 0; ++k) rows.push_back(lines[k]);
      --k;
      const bool fits = std::all_of(rows.begin(), rows.end(),
                                    [&](const std::string& r) { return text_columns(r) <= width; });
      if (fits) {
        for (const std::string& r : rows) out += r + '\n';
      } else {
        out += fit_table(rows, width, key_columns);
      }
    } else if (line.rfind("#", 0) == 0 || text_columns(line) <= width) {
      out += line + '\n';
    } else {
      out += wrap_markdown_line(line, width);
    }
  }
  return out;
}

}  // namespace hexapod::io
