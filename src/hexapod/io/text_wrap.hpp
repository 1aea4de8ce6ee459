// Terminal text that fits a width. `wrap_text` breaks a paragraph at spaces into lines of at most
// `width` columns (a word longer than the line stays whole on a line of its own; "a = b" counts as
// one word, so an equation is not broken at its "="): the first line
// starts with `first_indent`, the others with `next_indent`; every line ends in '\n'. Columns are
// counted as UTF-8 characters, not bytes.
#pragma once

#include <string>
#include <string_view>

namespace hexapod::io {

// The widest a line of a command's terminal output may be.
inline constexpr int kTerminalWidth = 100;

std::string wrap_text(std::string_view text, const std::string& first_indent,
                      const std::string& next_indent, int width = kTerminalWidth);

// The number of characters of UTF-8 `text` (its columns in a terminal, for the text we print).
int text_columns(std::string_view text);

}  // namespace hexapod::io
