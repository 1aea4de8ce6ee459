// Tests of io/reading_units.hpp: every readings.unit symbol names its unit (and, for a length, its
// display unit) and back; gains are written in mm/rev or nm/count with 12 significant digits and
// read back by the quantity parser; the JSON keys carry the unit.
#include "hexapod/io/reading_units.hpp"

#include <gtest/gtest.h>

#include <string>

#include "hexapod/core/units.hpp"

namespace hexapod::io::reading_units_test {
namespace {

TEST(ReadingUnits, EverySymbolNamesItsUnitAndBack) {
  EXPECT_EQ(reading_unit_symbols(), "mm, m, um, rev, count");
  for (const ReadingUnitSymbol& s : kReadingUnitSymbols) {
    LegReadings readings;
    set_reading_unit(s.symbol, &readings);
    EXPECT_EQ(readings.unit, s.unit) << s.symbol;
    EXPECT_EQ(reading_unit_symbol_of(readings), s.symbol);
  }
  EXPECT_FALSE(reading_unit_symbol("inch").has_value());
  LegReadings um;
  set_reading_unit("um", &um);
  EXPECT_EQ(um.length_unit_m, units::kUm);
  EXPECT_EQ(reading_unit_symbol_of(LegReadings{}), "mm") << "the default";
}

TEST(ReadingUnits, GainsAreWrittenInTheirUnitAndReadBack) {
  EXPECT_EQ(gain_text(1.0002, ReadingUnit::kLength), "1.0002");
  EXPECT_EQ(gain_text(75.69e-3, ReadingUnit::kRevolution), "75.69 mm/rev");
  EXPECT_EQ(gain_text(50e-9, ReadingUnit::kCount), "50 nm/count");
  for (const ReadingUnit unit :
       {ReadingUnit::kLength, ReadingUnit::kRevolution, ReadingUnit::kCount}) {
    const double gain = 0.123456789012345 * gain_unit(unit).si_per_unit;
    const double back = parse_quantity(gain_text(gain, unit), gain_dimension(unit));
    EXPECT_NEAR(back, gain, 5e-12 * gain) << gain_text(gain, unit);  // 12 significant digits
  }
}

TEST(ReadingUnits, TheJsonKeysCarryTheUnit) {
  EXPECT_EQ(readings_key("readings", ReadingUnit::kLength), "readings_mm");
  EXPECT_EQ(readings_key("readings", ReadingUnit::kRevolution), "readings_rev");
  EXPECT_EQ(readings_key("readings", ReadingUnit::kCount), "readings_count");
  EXPECT_EQ(gains_key("gains", ReadingUnit::kLength), "gains");
  EXPECT_EQ(gains_key("gains", ReadingUnit::kRevolution), "gains_mm_per_rev");
  EXPECT_EQ(gains_key("reading_gains", ReadingUnit::kCount), "reading_gains_nm_per_count");
}

TEST(ReadingUnits, DimensionsForTheCommandLineAndTheDesign) {
  EXPECT_EQ(reading_dimension(ReadingUnit::kLength), Dimension::kLength);
  EXPECT_EQ(reading_dimension(ReadingUnit::kRevolution), Dimension::kRevolutions);
  EXPECT_EQ(reading_dimension(ReadingUnit::kCount), Dimension::kCounts);
  EXPECT_EQ(gain_dimension(ReadingUnit::kLength), Dimension::kDimensionless);
  EXPECT_EQ(gain_dimension(ReadingUnit::kRevolution), Dimension::kLengthPerRevolution);
  EXPECT_EQ(gain_dimension(ReadingUnit::kCount), Dimension::kLengthPerCount);
  EXPECT_EQ(reading_unit_words(ReadingUnit::kCount), "counts");
}

}  // namespace
}  // namespace hexapod::io::reading_units_test
