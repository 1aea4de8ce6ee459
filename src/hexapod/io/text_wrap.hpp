// Terminal text that fits a width. `wrap_text` breaks a paragraph between words into lines of at
// most `width` columns, but never inside a quantity: a number stays with the word before it and
// with its unit, and "=" with both sides ("theta_x = -400.0 arcsec"). A group longer than a line
// stays whole on a line of its own. The first line starts with `first_indent`, the others with
// `next_indent`; every line ends in '\n'. Columns are counted as UTF-8 characters, not bytes.
#pragma once

#include <string>
#include <string_view>

namespace hexapod::io {

// The widest a line of a command's terminal output may be.
inline constexpr int kTerminalWidth = 100;

std::string wrap_text(std::string_view text, const std::string& first_indent,
                      const std::string& next_indent, int width = kTerminalWidth);

// wrap_text with one indent for every line; "" for a text with no word.
std::string wrapped(std::string_view text, const std::string& indent, int width = kTerminalWidth);

// The number of characters of UTF-8 `text` (its columns in a terminal, for the text we print).
int text_columns(std::string_view text);

}  // namespace hexapod::io
