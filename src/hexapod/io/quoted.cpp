#include "hexapod/io/quoted.hpp"

namespace hexapod::io {
namespace {

bool continuation_byte(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

std::size_t code_points(std::string_view text) {
  std::size_t count = 0;
  for (const char c : text) count += continuation_byte(c) ? 0 : 1;
  return count;
}

// The bytes of the first `characters` code points of `text`.
std::size_t prefix_bytes(std::string_view text, std::size_t characters) {
  std::size_t seen = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (continuation_byte(text[i])) continue;
    if (seen == characters) return i;
    ++seen;
  }
  return text.size();
}

// The text cut, and the length note after the closing quote ("" when not cut).
std::pair<std::string, std::string> cut(std::string_view text) {
  const std::size_t length = code_points(text);
  if (length <= kQuotedCharacters) return {std::string(text), ""};
  return {std::string(text.substr(0, prefix_bytes(text, kQuotedCharacters))) + "\u2026",
          " (" + std::to_string(length) + " characters)"};
}

}  // namespace

std::string quote_value(std::string_view text) {
  const auto [shown, note] = cut(text);
  return "'" + shown + "'" + note;
}

std::string clipped(std::string_view text) {
  const auto [shown, note] = cut(text);
  return shown + note;
}

}  // namespace hexapod::io
