// Markdown that reads in a terminal of `width` columns, for `hexapod reproduce`: a paragraph or
// list item wider than that is broken at spaces into lines that Markdown joins again (a
// continuation never starts with a character that would begin another block: # - + * > | or
// "1."; a list item's continues indented by two); a pipe table wider than that is split into
// tables of its leading `key_columns` columns and as many of the others as fit, one after the
// other, separated by a blank line. Fenced code, headings and tables that fit pass unchanged.
// Columns are UTF-8 characters.
#pragma once

#include <string>

namespace hexapod::io {

std::string fit_markdown(const std::string& markdown, int width, int key_columns = 1);

}  // namespace hexapod::io
