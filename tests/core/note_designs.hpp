// The note's two designs (Tables 1 and 2) as ring parameters for the tests, from the one table of
// them in src/analysis/note_values.cpp.
#pragma once

#include "analysis/note_values.hpp"

namespace hexapod::testing {

inline RingParameters<double> note_configuration(int which) { return note::configuration(which); }

}  // namespace hexapod::testing
