#include "hexapod/io/text_wrap.hpp"

#include <cctype>
#include <sstream>
#include <vector>

namespace hexapod::io {
namespace {

bool is_number(const std::string& word) {
  const std::size_t first = word[0] == '+' || word[0] == '-' || word[0] == '(' ? 1 : 0;
  return first < word.size() && std::isdigit(static_cast<unsigned char>(word[first]));
}

bool is_unit(std::string word) {
  while (!word.empty() &&
         (word.back() == ',' || word.back() == ';' || word.back() == ')' || word.back() == '.'))
    word.pop_back();
  for (const char* unit : {"um", "mm", "m", "arcsec", "deg", "Hz", "N", "kg", "%", "arcsec/um"})
    if (word == unit) return true;
  return false;
}

// The words of `text` in the groups no line break may split.
std::vector<std::string> groups_of(const std::string& text) {
  std::vector<std::string> groups;
  std::istringstream words(text);
  std::string previous;
  for (std::string word; words >> word; previous = word) {
    const bool glued = !groups.empty() && (word == "=" || previous == "=" || is_number(word) ||
                                           (is_number(previous) && is_unit(word)));
    if (glued)
      groups.back() += " " + word;
    else
      groups.push_back(word);
  }
  return groups;
}

}  // namespace

std::string wrapped(const std::string& text, const std::string& indent, std::size_t width) {
  std::string line, out;
  for (const std::string& group : groups_of(text)) {
    if (!line.empty() && line.size() + 1 + group.size() > width) {
      out += line + "\n";
      line.clear();
    }
    line += line.empty() ? indent + group : " " + group;
  }
  if (!line.empty()) out += line + "\n";
  return out;
}

}  // namespace hexapod::io
