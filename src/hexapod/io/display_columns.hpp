// A table column (or row) of quantities in one unit that reads well (io/display_units.hpp: um,
// mm or m; arcsec or deg; ppm or % for a ratio), chosen for its largest magnitude, and one number
// of decimals for all its values, so that the largest shows `significant` significant digits and
// the values line up: a column whose largest magnitude is 226.96 um shows 226.96, -61.45 and 0 as
// 227.0, -61.5 and 0.0 (um, 4 digits). Non-finite values are "n/a" and ignored for the choice; a
// value that rounds to zero has no sign.
#pragma once

#include <span>
#include <string>

#include "hexapod/io/display_units.hpp"

namespace hexapod::io {

struct DisplayColumn {
  DisplayUnit unit;
  int decimals = 0;
  std::string text(double value_si) const;  // the number without the unit
};

// At most `max_decimals` decimals: a column of values that are zero but for rounding noise shows
// 0.0000, not 0.0000000001.
DisplayColumn length_column(std::span<const double> values_m, int significant = 4,
                            int max_decimals = 6);
DisplayColumn angle_column(std::span<const double> values_rad, int significant = 4,
                           int max_decimals = 6);
// Axis 0..2 is a length, 3..5 an angle.
DisplayColumn motion_column(int axis, std::span<const double> values_si, int significant = 4,
                            int max_decimals = 6);
// In a given unit (such as ppm).
DisplayColumn fixed_unit_column(DisplayUnit unit, std::span<const double> values_si,
                                int significant = 4, int max_decimals = 6);
// Ratios (a relative change: 1e-4 is 100 ppm) in ppm while the largest magnitude is below 1e4 ppm
// (1 %), in % from there.
DisplayColumn ratio_column(std::span<const double> ratios, int significant = 4,
                           int max_decimals = 6);

}  // namespace hexapod::io
