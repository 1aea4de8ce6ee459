// Tests of io/display_columns.hpp: a column takes the unit its largest magnitude reads well in and
// the decimals that give that value the asked significant digits; every value of the column uses
// them; non-finite values are n/a and do not choose; rounding noise stays below the decimals cap.
#include "hexapod/io/display_columns.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "hexapod/core/units.hpp"

namespace hexapod::io::display_columns_test {
namespace {

using units::kArcsec;
using units::kDeg;
using units::kMm;
using units::kUm;

TEST(DisplayColumns, TheLargestValueChoosesTheUnitAndTheDecimals) {
  const std::vector<double> um = {226.96 * kUm, -61.45 * kUm, 0.0};
  const DisplayColumn a = length_column(um);
  EXPECT_STREQ(a.unit.name, "um");
  EXPECT_EQ(a.decimals, 1);
  EXPECT_EQ(a.text(um[0]), "227.0");
  EXPECT_EQ(a.text(um[1]), "-61.5");
  EXPECT_EQ(a.text(um[2]), "0.0");
  // 1410.72 um is past 1000 um: the column is in mm, 1.411 and 0.269.
  const std::vector<double> mm = {1410.72 * kUm, 269.4 * kUm};
  const DisplayColumn b = length_column(mm);
  EXPECT_STREQ(b.unit.name, "mm");
  EXPECT_EQ(b.text(mm[0]), "1.411");
  EXPECT_EQ(b.text(mm[1]), "0.269");
  const std::vector<double> m = {2233.1 * kMm};
  EXPECT_STREQ(length_column(m).unit.name, "m");
  EXPECT_EQ(length_column(m).text(m[0]), "2.233");
}

TEST(DisplayColumns, AnglesGoToDegreesPastOneDegree) {
  const std::vector<double> arcsec = {0.9375 * kDeg, -0.4375 * kDeg};
  const DisplayColumn a = angle_column(arcsec);
  EXPECT_STREQ(a.unit.name, "arcsec");
  EXPECT_EQ(a.text(arcsec[0]), "3375");
  EXPECT_EQ(a.text(arcsec[1]), "-1575");
  const std::vector<double> deg = {1.5 * kDeg, 20 * kArcsec};
  EXPECT_STREQ(angle_column(deg).unit.name, "deg");
  EXPECT_EQ(angle_column(deg).text(deg[1]), "0.006");
  EXPECT_STREQ(motion_column(0, deg).unit.name, "mm") << "axis 0 takes its values as lengths";
  EXPECT_STREQ(motion_column(3, deg).unit.name, "deg");
}

TEST(DisplayColumns, NonFiniteValuesAreNotAvailableAndDoNotChoose) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> values = {nan, 12.5 * kUm, std::numeric_limits<double>::infinity()};
  const DisplayColumn c = length_column(values);
  EXPECT_STREQ(c.unit.name, "um");
  EXPECT_EQ(c.decimals, 2);
  EXPECT_EQ(c.text(nan), "n/a");
  EXPECT_EQ(c.text(values[1]), "12.50");
}

TEST(DisplayColumns, RoundingNoiseStaysWithinTheDecimalsCap) {
  const std::vector<double> noise = {3e-17, -2e-17};  // m: zero but for rounding
  const DisplayColumn c = length_column(noise, 4, 4);
  EXPECT_EQ(c.decimals, 4);
  EXPECT_EQ(c.text(noise[0]), "0.0000");
  EXPECT_EQ(c.text(noise[1]), "0.0000") << "no sign on a value that rounds to zero";
}

TEST(DisplayColumns, AGivenUnitKeepsItsName) {
  const std::vector<double> gains = {6.21e-6, -3.26e-6};
  const DisplayColumn c = fixed_unit_column({"ppm", 1e-6}, gains, 3);
  EXPECT_STREQ(c.unit.name, "ppm");
  EXPECT_EQ(c.text(gains[0]), "6.21");
  EXPECT_EQ(c.text(gains[1]), "-3.26");
}

TEST(DisplayColumns, RatiosInPpmBelowOnePercentThenInPercent) {
  const std::vector<double> small = {1.5e-4, -2.5e-5, 9.9e-3};
  const DisplayColumn ppm = ratio_column(small);
  EXPECT_STREQ(ppm.unit.name, "ppm");
  EXPECT_EQ(ppm.text(small[0]), "150");
  EXPECT_EQ(ppm.text(small[2]), "9900");
  const std::vector<double> large = {-0.0666, 1e-4};
  const DisplayColumn percent = ratio_column(large);
  EXPECT_STREQ(percent.unit.name, "%");
  EXPECT_EQ(percent.text(large[0]), "-6.660");
  EXPECT_EQ(percent.text(large[1]), "0.010");
  EXPECT_STREQ(ratio_column(std::vector<double>{1e-2}).unit.name, "%") << "1e4 ppm is 1 %";
}

}  // namespace
}  // namespace hexapod::io::display_columns_test
