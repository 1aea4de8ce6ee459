// A rigid frame as `simulate-metrology --tracker-frame` (and --metrology-frame, --measured-frame)
// take it and the outputs write it: six comma-separated quantities with units,
//
//   "x, y, z, rx, ry, rz"      e.g. "12 mm, -5 mm, 30 mm, 0.2 deg, -0.1 deg, 0.5 deg"
//
// the pose x_outer = R x_inner + t with t = (x, y, z) and R = Rx(rx) Ry(ry) Rz(rz) (exact tip,
// tilt and twist, note Eq. 33), as the metrology CSV's angles. SI units.
#pragma once

#include <string>
#include <string_view>

#include "hexapod/core/geometry.hpp"

namespace hexapod::io {

// Throws QuantityError (io/quantity.hpp; the caller adds the place) unless `text` is three lengths
// and three angles.
Pose<double> parse_frame(std::string_view text);

// In mm and deg with 15 significant digits (parse_frame reads it back to 1e-12 m and rad); the
// angles those of tip_tilt_twist_angles (|ry| <= 90 deg).
std::string frame_text(const Pose<double>& pose);

}  // namespace hexapod::io
