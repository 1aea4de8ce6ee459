// docs/reproduction.md, generated: every number of the note's Eqs. 8-19, Table 5, Eq. 20, the
// Section 3 forces and the step sizes after Eq. 19 beside ours, with the difference and the
// reason where they differ, at most 100 columns wide (io/markdown_width.hpp: long paragraphs
// wrapped, wide tables split). `hexapod reproduce` prints it; a test fails when the committed file
// and this output disagree.
#pragma once

#include <string>

namespace hexapod::io {

std::string reproduction_markdown();

}  // namespace hexapod::io
