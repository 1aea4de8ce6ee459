// A bound on YAML aliases, checked on the parser's events before the document is built: an alias
// (*name) stands for its anchor's whole node, so nested aliases multiply (ten levels of nine
// aliases, a "billion laughs", stand for 9^10 nodes in 200 bytes) and any walk of the document
// (the duplicate-key check, the loaders) would visit every repetition. The check counts, in one
// pass over the text, the nodes each anchor stands for and fails when the aliases repeat more than
// kMaxAliasNodes nodes in all, at the alias that passes the limit; an alias inside the node of its
// own anchor (a node that contains itself) is an error too. A document that passes is walked in
// time linear in its text plus kMaxAliasNodes.
#pragma once

#include <cstddef>
#include <string>

namespace hexapod::io {

// Far more than any input repeats (a design that reuses its angle list repeats seven nodes).
inline constexpr std::size_t kMaxAliasNodes = 10000;

// Throws InputError "FILE:LINE:COLUMN: too many aliases: ..." (or a YAML syntax error, as yaml-cpp
// reports it, for text it cannot parse: a YAML::ParserException).
void check_aliases(const std::string& text, const std::string& display_name);

}  // namespace hexapod::io
