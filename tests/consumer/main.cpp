// Uses the installed headers and library: configuration 2 of the note (analysis/note_values.hpp)
// through the core's ring geometry and inverse kinematics, and the analysis's conditioning.
#include <cstdio>

#include "analysis/geometry_checks.hpp"
#include "analysis/note_values.hpp"
#include "core/kinematics.hpp"
#include "core/ring_geometry.hpp"

int main() {
  const hexapod::Geometry<double> g = hexapod::ring_geometry(hexapod::note::configuration(2));
  const hexapod::Vec6<double> lengths = hexapod::leg_lengths(g, g.base_T_platform_nominal);
  hexapod::check_geometry(g);
  std::printf("configuration 2: leg 1 is %.3f mm long; Jacobian rcond %.3f\n", lengths[0] * 1e3,
              hexapod::jacobian_rcond(g));
  return lengths[0] > 0 ? 0 : 1;
}
