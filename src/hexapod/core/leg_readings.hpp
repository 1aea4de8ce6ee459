// The one conversion between actuator readings and leg lengths (core/design.hpp, LegReadings):
//
//   L_i = offset_i + gain_i * reading_i        reading_i = (L_i - offset_i) / gain_i
//
// L_i the length between the joint centres, m; a reading in the design's reading unit (m for a
// length, rev or count: ReadingUnit), the gain in m per reading unit. calibrate, plan,
// simulate-metrology, ik and fk all convert through these.
#pragma once

#include "hexapod/core/design.hpp"
#include "hexapod/core/types.hpp"

namespace hexapod {

inline double leg_length_from_reading(const LegReadings& r, int leg, double reading) {
  return r.offset[leg] + r.gain[leg] * reading;
}

inline double leg_reading_from_length(const LegReadings& r, int leg, double length_m) {
  return (length_m - r.offset[leg]) / r.gain[leg];
}

inline Vec6<double> leg_lengths_from_readings(const LegReadings& r, const Vec6<double>& readings) {
  Vec6<double> lengths;
  for (int i = 0; i < kLegs; ++i) lengths[i] = leg_length_from_reading(r, i, readings[i]);
  return lengths;
}

inline Vec6<double> leg_readings_from_lengths(const LegReadings& r, const Vec6<double>& lengths_m) {
  Vec6<double> readings;
  for (int i = 0; i < kLegs; ++i) readings[i] = leg_reading_from_length(r, i, lengths_m[i]);
  return readings;
}

}  // namespace hexapod
