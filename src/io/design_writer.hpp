// Writing an optimized ring design as a design file (DESIGN section 5) that `analyze` and `check`
// accept unchanged: the starting design's YAML with its name, source and geometry replaced (the
// payload and legs blocks are kept as they were written), led by comment lines that say where
// the values came from. Lengths are written in mm with 6 decimals (1 nm) and angles in deg with 9
// (5e-6 arcsec), far below any tolerance, so reading the file back gives the same metrics.
#pragma once

#include <string>
#include <vector>

#include "core/ring_geometry.hpp"

namespace hexapod::io {

// `start_yaml` is the starting design's file text; `header` lines become "# " comments.
// Throws InputError when start_yaml is not a YAML mapping.
std::string ring_design_yaml(const std::string& start_yaml, const std::string& name,
                             const std::string& source, const RingParameters<double>& rings,
                             const std::vector<std::string>& header);

}  // namespace hexapod::io
