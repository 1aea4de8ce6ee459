// Units that read well. A length is shown in um below 1000 um, in mm below 1000 mm and in m
// beyond; an angle in arcsec below 3600 arcsec (1 deg) and in deg beyond. A column of a table
// takes one unit, chosen for its largest magnitude, so that its values compare by eye. Values
// keep `significant` significant digits in fixed notation (never scientific); a value that is not
// finite is "n/a". Only the display changes: JSON keeps its documented units.
#pragma once

#include <span>
#include <string>

namespace hexapod::io {

struct DisplayUnit {
  const char* name;    // "um", "mm", "m", "arcsec", "deg"
  double si_per_unit;  // metres or radians in one of it: value_in_unit = value_si / si_per_unit
};

// The unit for a quantity (or a column) whose largest magnitude is `largest_abs_si`.
DisplayUnit length_unit_for(double largest_abs_m);
DisplayUnit angle_unit_for(double largest_abs_rad);
// Axis 0..2 is a length, 3..5 an angle (x, y, z, theta_x, theta_y, theta_z).
DisplayUnit motion_unit_for(int axis, double largest_abs_si);
// The unit for the largest magnitude of `values_si` (non-finite values are ignored).
DisplayUnit length_unit_for(std::span<const double> values_m);
DisplayUnit angle_unit_for(std::span<const double> values_rad);

// `value_si` in `unit`, with `significant` significant digits in fixed notation: 3.296, 282.8,
// 0.01230; zero is "0", a non-finite value "n/a". At most `max_decimals` decimals.
std::string number_in(double value_si, DisplayUnit unit, int significant = 4, int max_decimals = 6);

// "3.296 um", "282.8 mm", "1.237 m"; "12.50 arcsec", "1.200 deg"; "n/a" when not finite.
std::string length_text(double value_m, int significant = 4);
std::string angle_text(double value_rad, int significant = 4);
std::string motion_text(int axis, double value_si, int significant = 4);

}  // namespace hexapod::io
