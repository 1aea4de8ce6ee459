// Report number formatting (io/format.hpp): fixed decimals without "-0.000", scientific notation,
// significant digits, "n/a" instead of NaN or infinity, padding, trimming, and the field's display
// units for motions.
#include "hexapod/io/format.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "hexapod/core/units.hpp"

namespace hexapod::io::format_test {
namespace {

TEST(Format, FixedRoundsAndDropsTheSignOfZero) {
  EXPECT_EQ(fixed(1.23456, 3), "1.235");
  EXPECT_EQ(fixed(-0.0001, 3), "0.000");
  EXPECT_EQ(fixed(-0.0, 2), "0.00");
  EXPECT_EQ(fixed(-2.5, 1), "-2.5");
}

TEST(Format, ScientificKeepsTheGivenDigits) {
  EXPECT_EQ(scientific(6.0912e-5, 2), "6.09e-05");
  EXPECT_EQ(scientific(-1234.5, 3), "-1.234e+03");  // round half to even of the binary value
  EXPECT_EQ(scientific(0, 1), "0.0e+00");
}

TEST(Format, NotFiniteIsNeverPrintedAsANumber) {
  for (const double v :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
        -std::numeric_limits<double>::infinity()}) {
    EXPECT_EQ(fixed(v, 2), "n/a");
    EXPECT_EQ(scientific(v, 2), "n/a");
  }
}

TEST(Format, SignificantDigitsRoundTripAndNeverPrintNan) {
  EXPECT_EQ(significant(0.1234567891234, 10), "0.1234567891");
  EXPECT_EQ(significant(1.5e-7, 10), "1.5e-07");
  EXPECT_EQ(significant(-0.0, 10), "0");
  EXPECT_EQ(significant(612.5, 15), "612.5");
  // 15 digits give a decimal of up to 15 digits back as it was written (0.1 + 0.2 is not the
  // double nearest 0.3, yet prints as 0.3); 17 digits give back the very double.
  const double v = 0.1 + 0.2;
  EXPECT_EQ(std::stod(significant(v, 15)), 0.3);
  EXPECT_EQ(std::stod(significant(v, 17)), v);
  for (double bad : {std::nan(""), std::numeric_limits<double>::infinity(), -1e308 * 10})
    EXPECT_EQ(significant(bad, 10), "n/a");
}

TEST(Format, TrimRemovesSurroundingWhiteSpaceOnly) {
  EXPECT_EQ(trim("  a b \t\r\n"), "a b");
  EXPECT_EQ(trim("\f\vx"), "x");
  EXPECT_EQ(trim(" \t "), "");
  EXPECT_EQ(trim(""), "");
  EXPECT_EQ(trim("a"), "a");
}

TEST(Format, PaddingAlignsColumns) {
  EXPECT_EQ(pad_left("ab", 5), "   ab");
  EXPECT_EQ(pad_right("ab", 5), "ab   ");
  EXPECT_EQ(pad_left("abcdef", 3), "abcdef");  // never truncated
}

TEST(Format, RotationsArePrintedInZeroTo360) {
  EXPECT_EQ(turn_degrees_text(-90 * units::kDeg, 1), "270.0");
  EXPECT_EQ(turn_degrees_text(450 * units::kDeg, 2), "90.00");
  // Just below a full turn: rounds to 360, printed as 0.
  EXPECT_EQ(turn_degrees_text(359.97 * units::kDeg, 1), "0.0");
  EXPECT_EQ(turn_degrees_text(359.97 * units::kDeg, 2), "359.97");
  EXPECT_EQ(turn_degrees_text(2 * units::kPi, 0), "0");
}

TEST(Format, MotionsInTheFieldsUnits) {
  EXPECT_DOUBLE_EQ(motion_display(0, 2 * units::kUm), 2.0);
  EXPECT_DOUBLE_EQ(motion_display(4, 3 * units::kArcsec), 3.0);
  EXPECT_STREQ(motion_unit(2), "um");
  EXPECT_STREQ(motion_unit(5), "arcsec");
}

}  // namespace
}  // namespace hexapod::io::format_test
