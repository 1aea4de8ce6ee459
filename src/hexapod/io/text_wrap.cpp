#include "hexapod/io/text_wrap.hpp"

#include <algorithm>
#include <cctype>
#include <vector>

namespace hexapod::io {
namespace {

bool is_number(std::string_view word) {
  const std::size_t first = word[0] == '+' || word[0] == '-' || word[0] == '(' ? 1 : 0;
  return first < word.size() && std::isdigit(static_cast<unsigned char>(word[first]));
}

bool is_unit(std::string_view word) {
  while (!word.empty() &&
         (word.back() == ',' || word.back() == ';' || word.back() == ')' || word.back() == '.'))
    word.remove_suffix(1);
  for (const char* unit : {"um", "mm", "m", "arcsec", "deg", "Hz", "N", "kg", "%", "arcsec/um"})
    if (word == unit) return true;
  return false;
}

std::vector<std::string_view> words_of(std::string_view text) {
  std::vector<std::string_view> words;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t start = text.find_first_not_of(' ', at);
    if (start == std::string_view::npos) break;
    const std::size_t end = std::min(text.find(' ', start), text.size());
    words.push_back(text.substr(start, end - start));
    at = end;
  }
  return words;
}

// The words of `text` in the groups no line break may split.
std::vector<std::string> groups_of(std::string_view text) {
  std::vector<std::string> groups;
  std::string_view previous;
  for (const std::string_view word : words_of(text)) {
    const bool glued = !groups.empty() && (word == "=" || previous == "=" || is_number(word) ||
                                           (is_number(previous) && is_unit(word)));
    if (glued)
      groups.back().append(" ").append(word);
    else
      groups.emplace_back(word);
    previous = word;
  }
  return groups;
}

}  // namespace

int text_columns(std::string_view text) {
  int columns = 0;
  for (const char c : text)
    if ((static_cast<unsigned char>(c) & 0xC0) != 0x80) ++columns;  // not a continuation byte
  return columns;
}

std::string wrap_text(std::string_view text, const std::string& first_indent,
                      const std::string& next_indent, int width) {
  std::string out, line = first_indent;
  bool line_has_word = false;
  for (const std::string& group : groups_of(text)) {
    if (line_has_word && text_columns(line) + 1 + text_columns(group) > width) {
      out += line + '\n';
      line = next_indent;
      line_has_word = false;
    }
    if (line_has_word) line += ' ';
    line += group;
    line_has_word = true;
  }
  return out + line + '\n';
}

std::string wrapped(std::string_view text, const std::string& indent, int width) {
  return words_of(text).empty() ? "" : wrap_text(text, indent, indent, width);
}

}  // namespace hexapod::io
