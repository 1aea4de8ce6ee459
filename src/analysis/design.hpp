// A hexapod design as the tool carries it: a name, where its numbers come from, and its joint
// geometry (note Eqs. 1-2), with the ring parameters kept when the design was given as rings
// (so that studies such as Figure 7's sweep of delta0 can rebuild it). SI units.
#pragma once

#include <optional>
#include <string>

#include "core/geometry.hpp"
#include "core/ring_geometry.hpp"

namespace hexapod {

struct Design {
  std::string name;
  std::string source;
  std::optional<RingParameters<double>> rings;  // set when the design is given as rings
  Geometry<double> geometry;                    // always set
};

}  // namespace hexapod
