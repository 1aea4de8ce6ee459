// Wrapping prose for the terminal: lines of at most `width` columns, each starting with `indent`,
// broken between words but never inside a quantity: a number stays with the word before it and
// with its unit, and "=" with both sides ("theta_x = -400.0 arcsec", "(Figure 9)"). A group longer
// than a line gets a line of its own.
#pragma once

#include <string>

namespace hexapod::io {

// The lines of `text`, each ended by '\n'.
std::string wrapped(const std::string& text, const std::string& indent, std::size_t width = 100);

}  // namespace hexapod::io
