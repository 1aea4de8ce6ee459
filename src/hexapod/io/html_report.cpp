#include "hexapod/io/html_report.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <system_error>
#include <utility>
#include <vector>

#include "hexapod/io/format.hpp"
#include "hexapod/io/input_error.hpp"

namespace hexapod::io {
namespace fs = std::filesystem;

namespace {

// Readable tables (borders, zebra rows, numbers right-aligned in tabular figures), monospace code,
// values with their units on one line, figures no wider than the page, PASS green, FAIL red and
// NOT EVALUATED amber.
constexpr std::string_view kStyle = R"(body {
  font-family: system-ui, -apple-system, "Segoe UI", Roboto, "DejaVu Sans", sans-serif;
  line-height: 1.5; color: #1f2328; background: #fff;
  max-width: 78rem; margin: 2rem auto; padding: 0 1.25rem;
}
h1, h2, h3, h4, h5, h6 { line-height: 1.25; margin: 1.6em 0 0.6em; }
h1 { border-bottom: 1px solid #d0d7de; padding-bottom: 0.3em; }
.table { overflow-x: auto; margin: 1em 0; }
table { border-collapse: collapse; }
th, td { border: 1px solid #c8ccd1; padding: 0.25em 0.6em; vertical-align: top; }
th { background: #f3f4f6; text-align: left; }
tbody tr:nth-child(even) td { background: #f9fafb; }
td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
td.value { font-variant-numeric: tabular-nums; white-space: nowrap; }
th.left, td.left { text-align: left; }
th.center, td.center { text-align: center; }
th.right, td.right { text-align: right; }
code, pre { font-family: "DejaVu Sans Mono", Menlo, Consolas, "Liberation Mono", monospace;
  font-size: 0.9em; }
code { background: #f3f4f6; padding: 0.1em 0.3em; border-radius: 4px; }
pre { background: #f6f8fa; border: 1px solid #d0d7de; padding: 0.75em 1em; overflow-x: auto; }
pre code { background: none; padding: 0; }
figure { margin: 1.5em 0; }
figure img { max-width: 100%; height: auto; border: 1px solid #d0d7de; }
figcaption { color: #57606a; font-size: 0.95em; margin-top: 0.4em; }
.pass { color: #1a7f37; font-weight: 600; }
.fail { color: #cf222e; font-weight: 600; }
.not-evaluated { color: #9a6700; font-weight: 600; }
)";

// No scripts and nothing loaded from outside the page: only the inline style and data: images.
constexpr std::string_view kContentSecurityPolicy =
    "default-src 'none'; img-src data:; style-src 'unsafe-inline'; base-uri 'none'; "
    "form-action 'none'";

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f'; }

bool is_ascii_punctuation(char c) {
  return std::ispunct(static_cast<unsigned char>(c)) != 0 && static_cast<unsigned char>(c) < 0x80;
}

// Letters, digits, '_' and every byte of a multi-byte UTF-8 character.
bool is_word_byte(char c) {
  const auto u = static_cast<unsigned char>(c);
  return u >= 0x80 || std::isalnum(u) != 0 || c == '_';
}

std::string_view trim_left(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  return s;
}

bool is_blank(std::string_view line) { return trim(line).empty(); }

bool starts_with(std::string_view s, std::string_view prefix) {
  return s.substr(0, prefix.size()) == prefix;
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(std::move(line));
  }
  return lines;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

size_t run_length(std::string_view s, size_t i, char c) {
  size_t n = 0;
  while (i + n < s.size() && s[i + n] == c) ++n;
  return n;
}

// The position of the backtick run closing the code span whose opening run of `length` backticks
// ends just before `from`, or npos.
size_t code_span_end(std::string_view s, size_t from, size_t length) {
  for (size_t j = from; j < s.size();) {
    if (s[j] != '`') {
      ++j;
      continue;
    }
    const size_t run = run_length(s, j, '`');
    if (run == length) return j;
    j += run;
  }
  return std::string_view::npos;
}

std::string read_binary(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::string image_mime_type(const fs::path& file) {
  const std::string extension = lower(file.extension().string());
  if (extension == ".png") return "image/png";
  if (extension == ".svg") return "image/svg+xml";
  if (extension == ".jpg" || extension == ".jpeg") return "image/jpeg";
  if (extension == ".gif") return "image/gif";
  return {};
}

// Whether a link target may be written as an href: relative, a #fragment, or http(s)/mailto. A
// target with whitespace or control characters is refused (browsers drop those inside schemes).
bool is_safe_href(std::string_view url) {
  for (char c : url)
    if (static_cast<unsigned char>(c) <= 0x20 || c == 0x7f) return false;
  const size_t colon = url.find(':');
  if (colon == std::string_view::npos) return true;
  const size_t delimiter = url.find_first_of("/?#");
  if (delimiter != std::string_view::npos && delimiter < colon) return true;  // "a/b:c" is relative
  const std::string scheme = lower(url.substr(0, colon));
  return scheme == "http" || scheme == "https" || scheme == "mailto";
}

// The text with backslash escapes of ASCII punctuation resolved.
std::string unescape(std::string_view s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '\\' && i + 1 < s.size() && is_ascii_punctuation(s[i + 1])) ++i;
    out += s[i];
  }
  return out;
}

// Tags we wrote removed from rendered inline HTML: what remains is its text, still escaped (every
// '<' of the text itself is "&lt;"), fit for an attribute value.
std::string strip_tags(std::string_view html) {
  std::string out;
  bool in_tag = false;
  for (char c : html) {
    if (c == '<') in_tag = true;
    if (!in_tag) out += c;
    if (c == '>') in_tag = false;
  }
  return out;
}

struct LinkSyntax {
  std::string_view text;  // between the brackets
  std::string url;        // backslash escapes resolved
  std::string title;      // optional "title" after the URL
  size_t end;             // just past the ')'
};

// [text](url "title") starting with the '[' at `open`.
std::optional<LinkSyntax> parse_link(std::string_view s, size_t open) {
  int depth = 0;
  size_t close = std::string_view::npos;
  for (size_t j = open; j < s.size(); ++j) {
    if (s[j] == '\\') {
      ++j;
    } else if (s[j] == '`') {
      const size_t run = run_length(s, j, '`');
      const size_t end = code_span_end(s, j + run, run);
      j = end == std::string_view::npos ? j + run - 1 : end + run - 1;
    } else if (s[j] == '[') {
      ++depth;
    } else if (s[j] == ']' && --depth == 0) {
      close = j;
      break;
    }
  }
  if (close == std::string_view::npos || close + 1 >= s.size() || s[close + 1] != '(')
    return std::nullopt;
  depth = 0;
  size_t end = std::string_view::npos;
  for (size_t j = close + 2; j < s.size(); ++j) {
    if (s[j] == '\\') {
      ++j;
    } else if (s[j] == '(') {
      ++depth;
    } else if (s[j] == ')' && depth-- == 0) {
      end = j;
      break;
    } else if (s[j] == '\n') {
      return std::nullopt;
    }
  }
  if (end == std::string_view::npos) return std::nullopt;
  const std::string_view inside = trim(s.substr(close + 2, end - close - 2));
  const size_t space = inside.find_first_of(" \t");
  LinkSyntax link{
      s.substr(open + 1, close - open - 1), unescape(inside.substr(0, space)), {}, end + 1};
  if (space != std::string_view::npos) {
    const std::string_view title = trim(inside.substr(space));
    if (title.size() < 2 || title.front() != title.back() ||
        (title.front() != '"' && title.front() != '\''))
      return std::nullopt;
    link.title = unescape(title.substr(1, title.size() - 2));
  }
  return link;
}

struct InlineOptions {
  bool mark_verdicts = false;  // PASS and FAIL in colour (table cells)
  bool links = true;           // false inside a link's text
};

class Renderer {
 public:
  explicit Renderer(const fs::path& image_dir) : image_dir_(image_dir) {}

  std::string document(const std::string& markdown, const std::string& title) {
    std::string body = blocks(split_lines(markdown));
    std::string out;
    out.reserve(body.size() + 4096);
    out += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
    out += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
    out += "<meta http-equiv=\"Content-Security-Policy\" content=\"";
    out += html_escape(kContentSecurityPolicy);
    out += "\">\n<title>" + html_escape(title) + "</title>\n<style>\n";
    out += kStyle;
    out += "</style>\n</head>\n<body>\n";
    out += body;
    out += "</body>\n</html>\n";
    return out;
  }

 private:
  const fs::path& image_dir_;

  // ---- blocks ----

  static std::optional<size_t> heading_level(std::string_view line) {
    line = trim_left(line);
    const size_t hashes = run_length(line, 0, '#');
    if (hashes == 0 || hashes > 6) return std::nullopt;
    if (hashes < line.size() && line[hashes] != ' ' && line[hashes] != '\t') return std::nullopt;
    return hashes;
  }

  static bool is_fence(std::string_view line) { return starts_with(trim_left(line), "```"); }

  static bool is_comment_start(std::string_view line) {
    return starts_with(trim_left(line), "<!--");
  }

  static bool is_list_item(std::string_view line) {
    line = trim_left(line);
    return line == "-" || starts_with(line, "- ") || starts_with(line, "-\t");
  }

  // A table row's cells: outer pipes dropped, split at every '|' that is not escaped, and "\|"
  // made a plain '|' (in code spans too, as on GitHub). Other escapes stay for the inline pass.
  static std::vector<std::string> split_row(std::string_view line) {
    line = trim(line);
    std::vector<std::string> cells(1);
    bool trailing_pipe = false;
    for (size_t i = 0; i < line.size(); ++i) {
      trailing_pipe = false;
      if (line[i] == '\\' && i + 1 < line.size()) {
        if (line[i + 1] != '|') cells.back() += '\\';
        cells.back() += line[++i];
      } else if (line[i] == '|') {
        cells.emplace_back();
        trailing_pipe = true;
      } else {
        cells.back() += line[i];
      }
    }
    if (trailing_pipe) cells.pop_back();
    if (starts_with(line, "|")) cells.erase(cells.begin());
    for (std::string& cell : cells) cell = std::string(trim(cell));
    return cells;
  }

  enum class Align { kNone, kLeft, kCenter, kRight };

  static std::optional<std::vector<Align>> delimiter_row(std::string_view line) {
    if (trim(line).find_first_of("|-") == std::string_view::npos) return std::nullopt;
    std::vector<Align> aligns;
    for (const std::string& cell : split_row(line)) {
      std::string_view c = cell;
      const bool left = starts_with(c, ":");
      const bool right = !c.empty() && c.back() == ':';
      if (left) c.remove_prefix(1);
      if (right && !c.empty()) c.remove_suffix(1);
      if (c.empty() || c.find_first_not_of('-') != std::string_view::npos) return std::nullopt;
      aligns.push_back(left && right ? Align::kCenter
                       : left        ? Align::kLeft
                       : right       ? Align::kRight
                                     : Align::kNone);
    }
    return aligns;
  }

  static bool is_table_start(const std::vector<std::string>& lines, size_t i) {
    if (i + 1 >= lines.size() || lines[i].find('|') == std::string::npos) return false;
    const auto aligns = delimiter_row(lines[i + 1]);
    return aligns && aligns->size() == split_row(lines[i]).size();
  }

  // Whether the line ends a paragraph, a list item or a table by starting another block.
  static bool starts_block(const std::vector<std::string>& lines, size_t i) {
    return heading_level(lines[i]) || is_fence(lines[i]) || is_comment_start(lines[i]) ||
           is_list_item(lines[i]) || is_table_start(lines, i);
  }

  // A number, a sign, a ratio or a list of them, with footnote marks: "-0.640", "0.264 / 0.2638",
  // "1.2e-3", "±5", "12%", "1.980 / 1.9777 ¹".
  static bool is_numeric(std::string_view cell) {
    static constexpr std::string_view kSymbols[] = {"−", "±", "¹", "²", "³", "⁴",
                                                    "⁵", "⁶", "⁷", "⁸", "⁹", "⁰"};
    bool digit = false;
    for (size_t i = 0; i < cell.size();) {
      const char c = cell[i];
      if (std::isdigit(static_cast<unsigned char>(c))) {
        digit = true;
        ++i;
        continue;
      }
      if (std::string_view(" .,+-eE%/").find(c) != std::string_view::npos) {
        ++i;
        continue;
      }
      const auto symbol =
          std::find_if(std::begin(kSymbols), std::end(kSymbols),
                       [&](std::string_view s) { return starts_with(cell.substr(i), s); });
      if (symbol == std::end(kSymbols)) return false;
      i += symbol->size();
    }
    return digit;
  }

  // A value with its unit, perhaps after a comparison: "<= 50.00 um", "+40.24 um", "25 kN", or
  // a compared number: ">= 1.000".
  static bool is_quantity(std::string_view cell) {
    bool compared = false;
    for (const std::string_view prefix : {"<=", ">=", "≤", "≥", "<", ">"})
      if (starts_with(cell, prefix)) {
        cell = trim(cell.substr(prefix.size()));
        compared = true;
        break;
      }
    if (compared && is_numeric(cell)) return true;
    const size_t space = cell.rfind(' ');
    return space != std::string_view::npos && is_numeric(cell.substr(0, space)) &&
           is_unit(cell.substr(space + 1));
  }

  static bool is_unit(std::string_view word) {
    static constexpr std::string_view kUnits[] = {
        "um", "μm", "µm", "mm",  "m", "nm", "arcsec", "deg",       "°",    "rad",  "N",
        "kN", "Hz", "kg", "ppm", "s", "%",  "um/um",  "arcsec/um", "N/um", "um/kN"};
    return std::find(std::begin(kUnits), std::end(kUnits), word) != std::end(kUnits);
  }

  // `text` with each space between a number and the unit after it (or between a comparison and
  // the number) a no-break space, so that a value never breaks across lines: "<= 50.00 um".
  static std::string units_kept_with_numbers(std::string_view text) {
    static constexpr std::string_view kNoBreakSpace = "\u00a0";
    std::string out;
    for (size_t i = 0; i < text.size(); ++i) {
      if (text[i] == ' ' && i > 0) {
        const std::string_view before = text.substr(0, i);
        const std::string_view after = text.substr(i + 1);
        const size_t end = after.find_first_of(" ,;)");
        const bool number_before = std::isdigit(static_cast<unsigned char>(before.back())) != 0;
        const bool comparison_before = before.ends_with("<=") || before.ends_with(">=");
        if ((number_before && is_unit(after.substr(0, end))) ||
            (comparison_before && !after.empty() &&
             std::string_view("+-−0123456789.").find(after.front()) != std::string_view::npos)) {
          out += kNoBreakSpace;
          continue;
        }
      }
      out += text[i];
    }
    return out;
  }

  std::string blocks(const std::vector<std::string>& lines) {
    std::string out;
    for (size_t i = 0; i < lines.size();) {
      const std::string& line = lines[i];
      if (is_blank(line)) {
        ++i;
      } else if (is_fence(line)) {
        i = code_block(lines, i, out);
      } else if (const auto level = heading_level(line)) {
        out += heading(line, *level);
        ++i;
      } else if (is_comment_start(line) && comment_end(lines, i)) {
        i = *comment_end(lines, i);
      } else if (is_table_start(lines, i)) {
        i = table(lines, i, out);
      } else if (is_list_item(line)) {
        i = list(lines, i, out);
      } else {
        i = paragraph(lines, i, out);
      }
    }
    return out;
  }

  size_t code_block(const std::vector<std::string>& lines, size_t i, std::string& out) {
    const std::string_view open = trim_left(lines[i]);
    const size_t fence = run_length(open, 0, '`');
    const std::string_view info = trim(open.substr(fence));
    out += "<pre><code";
    if (!info.empty())
      out += " class=\"language-" + html_escape(info.substr(0, info.find_first_of(" \t"))) + "\"";
    out += ">";
    for (++i; i < lines.size(); ++i) {
      const std::string_view t = trim(lines[i]);
      if (run_length(t, 0, '`') >= fence && t.find_first_not_of('`') == std::string_view::npos) {
        ++i;
        break;
      }
      out += html_escape(lines[i]) + "\n";
    }
    out += "</code></pre>\n";
    return i;
  }

  std::string heading(std::string_view line, size_t level) {
    std::string_view text = trim(trim_left(line).substr(level));
    // An optional closing sequence of '#' (after a space, or the whole text) is not content.
    const size_t closing = text.find_last_not_of('#');
    if (closing == std::string_view::npos)
      text = {};
    else if (closing + 1 < text.size() && is_space(text[closing]))
      text = trim(text.substr(0, closing));
    const std::string tag = "h" + std::to_string(level);
    return "<" + tag + ">" + render_inline(text, {}) + "</" + tag + ">\n";
  }

  // The line after the one holding the comment's "-->", or nothing when it is never closed (then
  // the lines are text).
  static std::optional<size_t> comment_end(const std::vector<std::string>& lines, size_t i) {
    const size_t start = lines[i].find("<!--") + 4;
    for (size_t j = i; j < lines.size(); ++j)
      if (lines[j].find("-->", j == i ? start : 0) != std::string::npos) return j + 1;
    return std::nullopt;
  }

  size_t table(const std::vector<std::string>& lines, size_t i, std::string& out) {
    const std::vector<Align> aligns = *delimiter_row(lines[i + 1]);
    const auto cell = [&](const std::string& tag, const std::string& text, size_t column) {
      std::string classes;
      switch (aligns[column]) {
        case Align::kLeft:
          classes = "left";
          break;
        case Align::kCenter:
          classes = "center";
          break;
        case Align::kRight:
          classes = "right";
          break;
        case Align::kNone:
          break;
      }
      if (tag == "td" && is_numeric(text)) classes += classes.empty() ? "num" : " num";
      if (tag == "td" && is_quantity(text)) classes += classes.empty() ? "value" : " value";
      InlineOptions options;
      options.mark_verdicts = true;
      return "<" + tag + (classes.empty() ? "" : " class=\"" + classes + "\"") + ">" +
             render_inline(units_kept_with_numbers(text), options) + "</" + tag + ">";
    };
    out += "<div class=\"table\">\n<table>\n<thead>\n<tr>";
    const std::vector<std::string> header = split_row(lines[i]);
    for (size_t c = 0; c < aligns.size(); ++c) out += cell("th", header[c], c);
    out += "</tr>\n</thead>\n";
    i += 2;
    bool body = false;
    for (; i < lines.size() && !is_blank(lines[i]) && !starts_block(lines, i); ++i) {
      if (!body) out += "<tbody>\n";
      body = true;
      std::vector<std::string> row = split_row(lines[i]);
      row.resize(aligns.size());
      out += "<tr>";
      for (size_t c = 0; c < aligns.size(); ++c) out += cell("td", row[c], c);
      out += "</tr>\n";
    }
    if (body) out += "</tbody>\n";
    out += "</table>\n</div>\n";
    return i;
  }

  size_t list(const std::vector<std::string>& lines, size_t i, std::string& out) {
    std::vector<std::string> items;
    while (i < lines.size()) {
      if (is_list_item(lines[i])) {
        items.emplace_back(trim(trim_left(lines[i]).substr(1)));
        ++i;
      } else if (is_blank(lines[i])) {
        // A blank line between items keeps the list going, as on GitHub.
        size_t next = i;
        while (next < lines.size() && is_blank(lines[next])) ++next;
        if (next == lines.size() || !is_list_item(lines[next])) break;
        i = next;
      } else if (starts_block(lines, i)) {
        break;
      } else {
        items.back().append("\n").append(trim(lines[i]));  // a continuation line
        ++i;
      }
    }
    out += "<ul>\n";
    for (const std::string& item : items) out += "<li>" + render_inline(item, {}) + "</li>\n";
    out += "</ul>\n";
    return i;
  }

  size_t paragraph(const std::vector<std::string>& lines, size_t i, std::string& out) {
    std::string text(trim(lines[i]));
    for (++i; i < lines.size() && !is_blank(lines[i]) && !starts_block(lines, i); ++i)
      text.append("\n").append(trim(lines[i]));
    if (const auto images = images_only(text)) {
      for (const LinkSyntax& image : *images) out += figure(image);
    } else {
      out += "<p>" + render_inline(text, {}) + "</p>\n";
    }
    return i;
  }

  // The images when the paragraph is nothing but images (and white space).
  static std::optional<std::vector<LinkSyntax>> images_only(std::string_view text) {
    std::vector<LinkSyntax> images;
    for (size_t i = 0; i < text.size();) {
      if (is_space(text[i])) {
        ++i;
        continue;
      }
      if (text[i] != '!' || i + 1 >= text.size() || text[i + 1] != '[') return std::nullopt;
      auto image = parse_link(text, i + 1);
      if (!image) return std::nullopt;
      i = image->end;
      images.push_back(std::move(*image));
    }
    if (images.empty()) return std::nullopt;
    return images;
  }

  std::string figure(const LinkSyntax& image) {
    InlineOptions caption;
    caption.links = false;
    return "<figure>\n" + img(image) + "\n<figcaption>" + render_inline(image.text, caption) +
           "</figcaption>\n</figure>\n";
  }

  std::string img(const LinkSyntax& image) {
    InlineOptions plain;
    plain.links = false;
    const fs::path file = image_dir_ / fs::path(image.url);
    const std::string name = "\"" + image.url + "\"";
    const std::string mime = image_mime_type(image.url);
    if (mime.empty())
      throw InputError(file.string() + ": image " + name +
                       " of the report is not .png, .svg, .jpg, .jpeg or .gif");
    std::error_code ec;
    if (!fs::is_regular_file(file, ec))
      throw InputError(file.string() + ": image " + name + " of the report does not exist");
    const std::string bytes = read_binary(file);
    if (bytes.empty())
      throw InputError(file.string() + ": image " + name + " of the report is empty or unreadable");
    std::string out = "<img src=\"data:" + mime + ";base64," + base64_encode(bytes) + "\" alt=\"" +
                      strip_tags(render_inline(image.text, plain)) + "\"";
    if (!image.title.empty()) out += " title=\"" + html_escape(image.title) + "\"";
    return out + ">";
  }

  // ---- inlines ----

  // The '*' run of `length` closing emphasis opened just before `from`: not preceded by white
  // space, and not part of a longer run; code spans and escapes are skipped.
  static size_t emphasis_end(std::string_view s, size_t from, size_t length) {
    for (size_t j = from; j < s.size();) {
      if (s[j] == '\\') {
        j += 2;
      } else if (s[j] == '`') {
        const size_t run = run_length(s, j, '`');
        const size_t end = code_span_end(s, j + run, run);
        j = end == std::string_view::npos ? j + run : end + run;
      } else if (s[j] == '*') {
        const size_t run = run_length(s, j, '*');
        if (run == length && j > from && !is_space(s[j - 1])) return j;
        j += run;
      } else {
        ++j;
      }
    }
    return std::string_view::npos;
  }

  static void append_text(std::string_view text, const InlineOptions& options, std::string& out) {
    if (!options.mark_verdicts) {
      out += html_escape(text);
      return;
    }
    // The check's statuses and the class each is marked with.
    static constexpr std::pair<std::string_view, const char*> kStatuses[] = {
        {"PASS", "pass"}, {"FAIL", "fail"}, {"NOT EVALUATED", "not-evaluated"}};
    size_t done = 0;
    for (size_t i = 0; i < text.size(); ++i) {
      for (const auto& [word, css] : kStatuses) {
        if (text.substr(i, word.size()) != word || (i > 0 && is_word_byte(text[i - 1])) ||
            (i + word.size() < text.size() && is_word_byte(text[i + word.size()])))
          continue;
        out += html_escape(text.substr(done, i - done));
        out += "<span class=\"" + std::string(css) + "\">" + std::string(word) + "</span>";
        done = i + word.size();
        i = done - 1;
        break;
      }
    }
    out += html_escape(text.substr(done));
  }

  std::string render_inline(std::string_view s, const InlineOptions& options) {
    std::string out, text;
    const auto flush = [&] {
      append_text(text, options, out);
      text.clear();
    };
    for (size_t i = 0; i < s.size();) {
      const char c = s[i];
      if (c == '\\' && i + 1 < s.size() && is_ascii_punctuation(s[i + 1])) {
        text += s[i + 1];
        i += 2;
      } else if (c == '`') {
        const size_t run = run_length(s, i, '`');
        const size_t end = code_span_end(s, i + run, run);
        if (end == std::string_view::npos) {
          text.append(run, '`');
          i += run;
          continue;
        }
        std::string code(s.substr(i + run, end - i - run));
        std::replace(code.begin(), code.end(), '\n', ' ');
        if (code.size() >= 2 && code.front() == ' ' && code.back() == ' ' &&
            code.find_first_not_of(' ') != std::string::npos)
          code = code.substr(1, code.size() - 2);
        flush();
        out += "<code>" + html_escape(code) + "</code>";
        i = end + run;
      } else if (c == '!' && options.links && i + 1 < s.size() && s[i + 1] == '[' &&
                 parse_link(s, i + 1)) {
        const LinkSyntax image = *parse_link(s, i + 1);
        flush();
        out += img(image);
        i = image.end;
      } else if (c == '[' && options.links && parse_link(s, i)) {
        const LinkSyntax link = *parse_link(s, i);
        InlineOptions inner = options;
        inner.links = false;
        const std::string label = render_inline(link.text, inner);
        flush();
        if (is_safe_href(link.url)) {
          out += "<a href=\"" + html_escape(link.url) + "\"";
          if (!link.title.empty()) out += " title=\"" + html_escape(link.title) + "\"";
          out += ">" + label + "</a>";
        } else {
          out += label;
        }
        i = link.end;
      } else if (c == '*') {
        const size_t run = run_length(s, i, '*');
        const auto opens = [&](size_t length) {
          return run >= length && i + length < s.size() && !is_space(s[i + length]);
        };
        size_t length = 0, end = std::string_view::npos;
        for (size_t l : {size_t{2}, size_t{1}}) {
          if (opens(l) && (end = emphasis_end(s, i + l, l)) != std::string_view::npos) {
            length = l;
            break;
          }
        }
        if (length == 0) {
          text.append(run, '*');
          i += run;
          continue;
        }
        const std::string tag = length == 2 ? "strong" : "em";
        const std::string inner = render_inline(s.substr(i + length, end - i - length), options);
        flush();
        out += "<" + tag + ">" + inner + "</" + tag + ">";
        i = end + length;
      } else {
        text += c;
        ++i;
      }
    }
    flush();
    return out;
  }
};

}  // namespace

std::string base64_encode(std::string_view bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 3 <= bytes.size(); i += 3) {
    const uint32_t v = static_cast<uint32_t>(static_cast<unsigned char>(bytes[i])) << 16 |
                       static_cast<uint32_t>(static_cast<unsigned char>(bytes[i + 1])) << 8 |
                       static_cast<uint32_t>(static_cast<unsigned char>(bytes[i + 2]));
    out += kAlphabet[v >> 18 & 63];
    out += kAlphabet[v >> 12 & 63];
    out += kAlphabet[v >> 6 & 63];
    out += kAlphabet[v & 63];
  }
  const size_t rest = bytes.size() - i;
  if (rest > 0) {
    uint32_t v = static_cast<uint32_t>(static_cast<unsigned char>(bytes[i])) << 16;
    if (rest == 2) v |= static_cast<uint32_t>(static_cast<unsigned char>(bytes[i + 1])) << 8;
    out += kAlphabet[v >> 18 & 63];
    out += kAlphabet[v >> 12 & 63];
    out += rest == 2 ? kAlphabet[v >> 6 & 63] : '=';
    out += '=';
  }
  return out;
}

std::string html_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string markdown_to_html(const std::string& markdown, const std::string& title,
                             const fs::path& image_dir) {
  return Renderer(image_dir).document(markdown, title);
}

}  // namespace hexapod::io
