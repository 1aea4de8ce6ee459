// Uses the installed headers and libraries: loads the design file named on the command line
// (io), checks it (analysis), computes its nominal leg lengths (core), and shows that a bad file
// reaches the caller as an InputError naming the file and line.
#include <cstdio>
#include <exception>

#include "hexapod/analysis/geometry_checks.hpp"
#include "hexapod/core/kinematics.hpp"
#include "hexapod/io/design_loader.hpp"
#include "hexapod/io/input_error.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer DESIGN.yaml\n");
    return 2;
  }
  const hexapod::Design design = hexapod::io::load_design_file(argv[1]);
  hexapod::check_geometry(design.geometry);
  const hexapod::Vec6<double> lengths =
      hexapod::leg_lengths(design.geometry, design.geometry.base_T_platform_nominal);
  std::printf("%s: leg 1 is %.3f mm long; Jacobian rcond %.3f\n", design.name.c_str(),
              lengths[0] * 1e3, hexapod::jacobian_rcond(design.geometry));
  try {
    hexapod::io::load_design_text("name: x\ngeometry: {type: rings}\nlegs: 3\n", "bad.yaml");
    return 1;
  } catch (const hexapod::io::InputError& e) {
    std::printf("bad.yaml: %s\n", e.what());
  }
  return lengths[0] > 0 ? 0 : 1;
}
