// A calibration's near-null directions (calibration/null_direction.hpp) in words, as calibrate
// and plan-calibration print them: "leg 3: the offset and the position of its joints along the
// leg cannot be told apart with these poses (a larger range of motion separates them)", or for
// a combination "leg 2: a_z and offset cannot be told apart with these poses (direction: a_z
// 0.80, offset -0.60)" (components to 2 decimals).
#pragma once

#include <string>
#include <vector>

#include "hexapod/calibration/null_direction.hpp"

namespace hexapod::io {

std::string describe_null_direction(const NullDirection& direction);

// One line per distinct description of a leg's directions, in order of first appearance, with
// " (N directions)" after one that stands for N > 1.
std::vector<std::string> undetermined_directions(const std::vector<NullDirection>& directions);

}  // namespace hexapod::io
