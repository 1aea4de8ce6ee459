#include "hexapod/io/text_wrap.hpp"

#include <algorithm>
#include <vector>

namespace hexapod::io {

int text_columns(std::string_view text) {
  int columns = 0;
  for (const char c : text)
    if ((static_cast<unsigned char>(c) & 0xC0) != 0x80) ++columns;  // not a continuation byte
  return columns;
}

std::string wrap_text(std::string_view text, const std::string& first_indent,
                      const std::string& next_indent, int width) {
  std::vector<std::string_view> words;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t start = text.find_first_not_of(' ', at);
    if (start == std::string_view::npos) break;
    const std::size_t end = std::min(text.find(' ', start), text.size());
    words.push_back(text.substr(start, end - start));
    at = end;
  }
  // "theta = 0.0" stays on one line: an "=" joins the words on either side.
  std::vector<std::string> joined;
  for (std::size_t k = 0; k < words.size(); ++k) {
    const bool equals = words[k] == "=";
    if ((equals || (k > 0 && words[k - 1] == "=")) && !joined.empty())
      joined.back().append(" ").append(words[k]);
    else
      joined.emplace_back(words[k]);
  }
  std::string out, line = first_indent;
  bool line_has_word = false;
  for (const std::string& word : joined) {
    if (line_has_word && text_columns(line) + 1 + text_columns(word) > width) {
      out += line + '\n';
      line = next_indent;
      line_has_word = false;
    }
    if (line_has_word) line += ' ';
    line += word;
    line_has_word = true;
  }
  return out + line + '\n';
}

}  // namespace hexapod::io
