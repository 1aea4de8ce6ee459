// The note's two designs (Tables 1 and 2) as ring parameters, for tests of the core that must not
// depend on the YAML loader. SI units.
#pragma once

#include "core/ring_geometry.hpp"
#include "core/units.hpp"

namespace hexapod::testing {

inline RingParameters<double> note_configuration(int which) {
  constexpr double mm = units::kMm, deg = units::kDeg;
  constexpr double alpha1[6] = {0, 120, 120, 240, 240, 360}, beta1[6] = {60, 60, 180, 180, 300, 300};
  constexpr double alpha2[6] = {10, 110, 130, 230, 250, 350}, beta2[6] = {50, 70, 170, 190, 290, 310};
  RingParameters<double> p;
  p.motion_radius = 612.5 * mm;
  p.fixed_radius = 715.0 * mm;
  p.plate_separation = 697 * mm;
  p.joint_separation = (which == 1 ? 697 : 500) * mm;
  p.delta0 = 0;
  p.cm_above_plate = 100 * mm;
  p.focal_above_cm = 578 * mm;
  for (int i = 0; i < 6; ++i) {
    p.alpha[i] = (which == 1 ? alpha1[i] : alpha2[i]) * deg;
    p.beta[i] = (which == 1 ? beta1[i] : beta2[i]) * deg;
  }
  return p;
}

}  // namespace hexapod::testing
