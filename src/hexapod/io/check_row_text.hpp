// A check row (analysis/check.hpp) in words: its requirement ("positioning resolution x at S_L =
// 3 um", "range of motion theta_x alone, -100.0 to +100.0 arcsec (largest scale that fits)") and
// what drives its achieved value ("leg 2, |F/w| 0.5825 over the orientation range at x = +1.000
// mm"), and why a row is not evaluated ("the actuator load fails at the nominal pose (load)", "the
// design has no legs block"), as check's table, JSON and report print them. Lengths and rotations
// in the units of io/display_units.hpp, orientations in deg with gamma wrapped into [0, 360).
#pragma once

#include <string>

#include "hexapod/analysis/check.hpp"

namespace hexapod::io {

std::string check_requirement_text(const CheckRow& row);
// What drives the row, or "not evaluated: <why>".
std::string check_driver_text(const CheckRow& row);
// Why the row is not evaluated; "" when it is evaluated.
std::string not_evaluated_text(const CheckRow& row);
// "PASS", "FAIL", "NOT EVALUATED".
const char* check_status_text(CheckStatus status);

// "x = +5.000 mm, theta_y = -400.0 arcsec" (only the nonzero axes; "the nominal pose" if none).
std::string describe_displacement(const Vec6<double>& displacement);

}  // namespace hexapod::io
