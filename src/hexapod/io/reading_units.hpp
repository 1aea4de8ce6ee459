// The units of actuator readings (core/design.hpp, ReadingUnit) as files and reports name them:
//
// clang-format off
//                      a length                 revolutions         counts
//   readings.unit      mm (default), um or m    rev                 count
//   CSV columns        L1_mm, L1_um or L1_m     L1_rev              L1_count
//   a reading, inside  m                        rev                 count
//   a gain, read       a bare number (m/m)      m/rev, mm/rev,      mm/count, um/count,
//                                               um/rev              nm/count
//   a gain, written    a bare number            mm/rev              nm/count
//   JSON keys          readings_mm, gains       readings_rev,       readings_count,
//                                               gains_mm_per_rev    gains_nm_per_count
// clang-format on
//
// A gain's change and uncertainty are shown relative to the nominal gain, (g - g0) / g0
// (io/display_columns.hpp, ratio_column).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "hexapod/core/design.hpp"
#include "hexapod/io/display_units.hpp"
#include "hexapod/io/quantity.hpp"

namespace hexapod::io {

struct ReadingUnitSymbol {
  std::string_view symbol;  // "mm": readings.unit: mm, the CSV columns L1_mm to L6_mm
  ReadingUnit unit;
  double per_symbol;  // one of it in the internal reading unit: m for a length, else 1
};

// In the order messages list them (the CSV's "L1_mm (or _m, _um, _rev, _count)").
inline constexpr std::array<ReadingUnitSymbol, 5> kReadingUnitSymbols = {{
    {"mm", ReadingUnit::kLength, 1e-3},
    {"m", ReadingUnit::kLength, 1.0},
    {"um", ReadingUnit::kLength, 1e-6},
    {"rev", ReadingUnit::kRevolution, 1.0},
    {"count", ReadingUnit::kCount, 1.0},
}};

// The largest magnitude of a reading in a metrology file, in its internal unit (io's readers).
// Revolutions: 100 m of stroke at a fine 10 um/rev is 1e7 rev. Counts: 1e15 is still exact in a
// double (integers are up to 2^53, 9e15), and 100 m at 0.1 nm/count. A length: max_length_m.
inline constexpr double kMaxRevolutions = 1e7;
inline constexpr double kMaxCounts = 1e15;
constexpr double max_reading_magnitude(ReadingUnit unit, double max_length_m) {
  return unit == ReadingUnit::kRevolution ? kMaxRevolutions
         : unit == ReadingUnit::kCount    ? kMaxCounts
                                          : max_length_m;
}

// "mm, m, um, rev, count".
std::string reading_unit_symbols();

// The entry `symbol` names, if any.
std::optional<ReadingUnitSymbol> reading_unit_symbol(std::string_view symbol);

// The readings' unit and, for a length, its display unit, as named by `symbol`.
// @pre symbol is one of kReadingUnitSymbols.
void set_reading_unit(std::string_view symbol, LegReadings* readings);

// "mm", "um", "m", "rev" or "count": what readings.unit of this design says.
std::string_view reading_unit_symbol_of(const LegReadings& readings);

// "lengths", "revolutions", "counts": what a reading of the unit is, for messages.
std::string_view reading_unit_words(ReadingUnit unit);

// The dimension a reading is given in on the command line (fk --readings): a length, rev, count.
Dimension reading_dimension(ReadingUnit unit);

// The dimension a gain is read in: a bare number for a length, a length per revolution or count.
Dimension gain_dimension(ReadingUnit unit);

// The unit a gain is written and reported in: m/m (a bare number, si_per_unit 1), mm/rev, nm/count.
DisplayUnit gain_unit(ReadingUnit unit);

// "1.0002" or "75.69 mm/rev": a gain with 12 significant digits in gain_unit, for design files.
std::string gain_text(double gain, ReadingUnit unit);

// The JSON key of readings and of gains, each with its unit: "readings_mm", "readings_rev", ...
// (`stem` "readings"); "gains", "gains_mm_per_rev", "gains_nm_per_count" (`stem` "gains").
std::string readings_key(std::string_view stem, ReadingUnit unit);
std::string gains_key(std::string_view stem, ReadingUnit unit);

// The fixed unit of readings in JSON (and on the terminal when not lengths): mm, rev, count.
DisplayUnit reading_unit(ReadingUnit unit);

}  // namespace hexapod::io
