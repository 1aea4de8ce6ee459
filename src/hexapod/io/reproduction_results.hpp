// The results directory of `hexapod reproduce --out` (filled into an io/output_dir.hpp
// directory, which the caller commits): reproduction.md (io/reproduction.hpp) and the note's
// Figures 3-9 rendered from the note's designs (Figures 5 and 6 from the variants of its Tables 3
// and 4, named as the files configs/variations/figure-5.K.yaml and figure-6.K.yaml).
#pragma once

#include <string>

#include "hexapod/io/output_dir.hpp"

namespace hexapod::io {

// @pre gnuplot is installed (gnuplot_available()). Throws InputError when gnuplot fails.
void write_reproduction_results(OutputDirectory& dir, const std::string& markdown);

}  // namespace hexapod::io
