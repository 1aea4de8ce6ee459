// A value from the input, quoted for a message and cut so that a hostile or mistaken value (a
// 1 MiB cell, a whole file read as one YAML scalar) cannot flood the terminal: up to
// kQuotedCharacters characters between single quotes, or that many with an ellipsis and the full
// length after the quote: 'aaaa…' (1048576 characters). Characters are UTF-8 code points; the
// text is never cut inside one.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace hexapod::io {

inline constexpr std::size_t kQuotedCharacters = 60;

// "'612.5 mm'", or "'aaaa…' (1048576 characters)" for a longer value.
std::string quote_value(std::string_view text);

// The same without the quotes, for names set in a message as they are (a key, a column name).
std::string clipped(std::string_view text);

}  // namespace hexapod::io
