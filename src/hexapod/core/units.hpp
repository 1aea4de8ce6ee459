// Unit conversions between the internal SI units and the field's units (note Section 4):
// 1 arcsec = pi / 648000 rad; lengths in mm and um; forces in N and kgf.
#pragma once

#include <numbers>

namespace hexapod::units {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kDeg = kPi / 180.0;          // rad per degree
inline constexpr double kArcsec = kPi / 648000.0;    // rad per arcsecond
inline constexpr double kMm = 1e-3;                  // m per millimetre
inline constexpr double kUm = 1e-6;                  // m per micrometre
inline constexpr double kInch = 0.0254;              // m per inch
inline constexpr double kStandardGravity = 9.80665;  // m/s^2, so 1 kgf = 9.80665 N

}  // namespace hexapod::units
