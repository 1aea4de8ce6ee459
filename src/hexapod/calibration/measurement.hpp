// One metrology measurement of a built hexapod: the platform pose as the instrument measured it
// (x_base = R x_platform + t, m) and the six leg readings as the actuators reported them (in the
// design's reading unit: m for a length, rev or count; core/design.hpp, ReadingUnit), with
// a weight for the fit. The model that ties them together is
// |R b_i + t - a_i| = offset_i + gain_i * reading_i (docs/calibration.md, "The model").
#pragma once

#include "hexapod/core/geometry.hpp"

namespace hexapod {

struct Measurement {
  Pose<double> base_T_platform;
  Vec6<double> readings = Vec6<double>::Zero();  // the reading unit
  double weight = 1;
};

}  // namespace hexapod
