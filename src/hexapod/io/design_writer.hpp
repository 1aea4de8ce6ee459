// Writing a derived design as a design file that `analyze` and `check` accept
// unchanged: the starting design's YAML with its name, source and geometry replaced (the payload
// and legs blocks are kept as they were written), led by comment lines that say where the values
// came from; an optimized design as rings, a calibrated one as explicit joints with its reading
// offsets and gains. Lengths are written in mm with 6 decimals (1 nm), or 9 (1 pm) for joints and
// offsets, angles in deg with 9 (5e-6 arcsec), gains with 12 significant digits (in mm/rev or
// nm/count for readings in rev or counts, io/reading_units.hpp, with the readings' unit unless it
// is the default mm): far below any tolerance, so reading the file back gives the same metrics.
#pragma once

#include <string>
#include <vector>

#include "hexapod/core/design.hpp"
#include "hexapod/core/ring_geometry.hpp"

namespace hexapod::io {

// `start_yaml` is the starting design's file text; `header` lines become "# " comments.
// Throws InputError when start_yaml is not a YAML mapping.
std::string ring_design_yaml(const std::string& start_yaml, const std::string& name,
                             const std::string& source, const RingParameters<double>& rings,
                             const std::vector<std::string>& header);

// The same with explicit joints (geometry.type: joints: base and platform joints, the nominal
// platform pose as translation and Rx Ry Rz angles, the reference points unless
// `with_reference_points` is false: a design that gave none) and a readings block.
std::string joints_design_yaml(const std::string& start_yaml, const std::string& name,
                               const std::string& source, const Geometry<double>& geometry,
                               const LegReadings& readings, const std::vector<std::string>& header,
                               bool with_reference_points = true);

}  // namespace hexapod::io
