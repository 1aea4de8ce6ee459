#include "hexapod/io/display_units.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "hexapod/core/units.hpp"

namespace hexapod::io {
namespace {

TEST(DisplayUnits, LengthsChangeUnitAtAThousand) {
  EXPECT_EQ(length_text(3.2957 * units::kUm), "3.296 um");
  EXPECT_EQ(length_text(999.4 * units::kUm), "999.4 um");
  EXPECT_EQ(length_text(1000 * units::kUm), "1.000 mm");
  EXPECT_EQ(length_text(282846.37 * units::kUm), "282.8 mm");
  EXPECT_EQ(length_text(-123836.2409 * units::kUm), "-123.8 mm");
  EXPECT_EQ(length_text(1.2374), "1.237 m");
  EXPECT_EQ(length_text(12.5 * units::kMm, 3), "12.5 mm");
}

TEST(DisplayUnits, AnglesChangeToDegreesAboveOneDegree) {
  EXPECT_EQ(angle_text(12.5 * units::kArcsec), "12.50 arcsec");
  EXPECT_EQ(angle_text(3599 * units::kArcsec), "3599 arcsec");
  EXPECT_EQ(angle_text(-30793.3515 * units::kArcsec), "-8.554 deg");
  EXPECT_EQ(motion_text(1, 25 * units::kUm), "25.00 um");
  EXPECT_EQ(motion_text(5, 1.2 * units::kDeg), "1.200 deg");
}

TEST(DisplayUnits, SmallValuesKeepTheirDigitsUpToTheDecimalCap) {
  EXPECT_EQ(length_text(0.0123 * units::kUm), "0.01230 um");
  EXPECT_EQ(number_in(1e-15, length_unit_for(0.0), 4, 6), "0.000000");
  EXPECT_EQ(length_text(0.0), "0 um");
  EXPECT_EQ(length_text(-1e-13), "0.000000 um");  // below the decimal cap: zero, without a sign
}

TEST(DisplayUnits, ANonFiniteValueIsNotAvailable) {
  EXPECT_EQ(length_text(std::numeric_limits<double>::quiet_NaN()), "n/a");
  EXPECT_EQ(angle_text(std::numeric_limits<double>::infinity()), "n/a");
}

TEST(DisplayUnits, AColumnTakesTheUnitOfItsLargestFiniteValue) {
  const std::vector<double> column = {2 * units::kUm, -1.5 * units::kMm,
                                      std::numeric_limits<double>::quiet_NaN()};
  const DisplayUnit unit = length_unit_for(column);
  EXPECT_STREQ(unit.name, "mm");
  EXPECT_EQ(number_in(column[0], unit), "0.002000");
  EXPECT_EQ(number_in(column[1], unit), "-1.500");
  EXPECT_STREQ(angle_unit_for(std::vector<double>{}).name, "arcsec");
}

}  // namespace
}  // namespace hexapod::io
