// Tests of io/quantity.hpp: every unit family to SI, the spellings users write, each error kind.
#include "hexapod/io/quantity.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "hexapod/core/units.hpp"

namespace hexapod::io::quantity_test {
namespace {

// SI values are a product or quotient of the number and an exact factor: one rounding at most.
constexpr double kRelativeTolerance = 1e-15;

using enum Dimension;

void expect_si(std::string_view text, Dimension dimension, double expected_si) {
  const double value_si = parse_quantity(text, dimension);
  EXPECT_NEAR(value_si, expected_si, kRelativeTolerance * std::abs(expected_si)) << text;
}

// The QuantityError message for `text`, or a failure if it parses.
std::string error_of(std::string_view text, Dimension dimension) {
  try {
    parse_quantity(text, dimension);
  } catch (const QuantityError& e) {
    return e.what();
  }
  ADD_FAILURE() << "'" << text << "' parsed";
  return "";
}

::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "' does not contain '" << part << "'";
}

TEST(QuantityTest, Lengths) {
  expect_si("2 m", kLength, 2.0);
  expect_si("61.25 cm", kLength, 0.6125);
  expect_si("612.5 mm", kLength, 0.6125);
  expect_si("5 um", kLength, 5e-6);
  expect_si("5 nm", kLength, 5e-9);
  expect_si("2 in", kLength, 0.0508);
}

TEST(QuantityTest, DecimalSubUnitsGiveTheSameDoubleAsMetres) {
  EXPECT_EQ(parse_quantity("612.5 mm", kLength), parse_quantity("0.6125 m", kLength));
  EXPECT_EQ(parse_quantity("697 mm", kLength), 0.697);
}

TEST(QuantityTest, Angles) {
  expect_si("1.5 rad", kAngle, 1.5);
  expect_si("2 mrad", kAngle, 2e-3);
  expect_si("3 urad", kAngle, 3e-6);
  expect_si("10 deg", kAngle, 10 * units::kPi / 180);
  expect_si("30 arcmin", kAngle, units::kPi / 360);
  expect_si("1 arcsec", kAngle, units::kPi / 648000);
}

TEST(QuantityTest, Masses) {
  expect_si("250 kg", kMass, 250.0);
  expect_si("500 g", kMass, 0.5);
  expect_si("1.2 t", kMass, 1200.0);
}

TEST(QuantityTest, Forces) {
  expect_si("1000 N", kForce, 1000.0);
  expect_si("2.5 kN", kForce, 2500.0);
  expect_si("1 kgf", kForce, 9.80665);
  expect_si("1 lbf", kForce, 4.4482216152605);
}

TEST(QuantityTest, Pressures) {
  expect_si("101325 Pa", kPressure, 101325.0);
  expect_si("3 kPa", kPressure, 3e3);
  expect_si("70 MPa", kPressure, 7e7);
  expect_si("200 GPa", kPressure, 2e11);
  expect_si("1 psi", kPressure, 6894.757293168361);
}

TEST(QuantityTest, Areas) {
  expect_si("0.01 m^2", kArea, 0.01);
  expect_si("3 cm^2", kArea, 3e-4);
  expect_si("100 mm^2", kArea, 1e-4);
  expect_si("0.01 m2", kArea, 0.01);
  expect_si("100 mm2", kArea, 1e-4);
}

TEST(QuantityTest, Frequencies) {
  expect_si("12 Hz", kFrequency, 12.0);
  expect_si("1.5 kHz", kFrequency, 1500.0);
}

TEST(QuantityTest, Stiffnesses) {
  expect_si("150 N/um", kStiffness, 150e6);
  expect_si("2 kN/mm", kStiffness, 2e6);
  expect_si("3e8 N/m", kStiffness, 3e8);
}

TEST(QuantityTest, MomentsOfInertia) {
  expect_si("900 kg m^2", kInertia, 900.0);
  expect_si("900kg*m^2", kInertia, 900.0);
  expect_si("5e6 kg mm^2", kInertia, 5.0);
}

TEST(QuantityTest, DimensionlessIsABareNumber) {
  expect_si("0.3", kDimensionless, 0.3);
  expect_si(" -2e3 ", kDimensionless, -2000.0);
}

TEST(QuantityTest, DimensionlessMayBeARatioInPercentOrPpm) {
  expect_si("100 ppm", kDimensionless, 1e-4);
  expect_si("0.01 %", kDimensionless, 1e-4);
  expect_si("5%", kDimensionless, 0.05);
  expect_si("-250ppm", kDimensionless, -2.5e-4);
  EXPECT_EQ(parse_quantity("100 ppm", kDimensionless), parse_quantity("0.01 %", kDimensionless));
}

TEST(QuantityTest, ReadingsAndGainsInRevolutionsAndCounts) {
  expect_si("12.5 rev", kRevolutions, 12.5);
  expect_si("250000 count", kCounts, 250000.0);
  expect_si("75.69 mm/rev", kLengthPerRevolution, 0.07569);
  expect_si("500 um/rev", kLengthPerRevolution, 5e-4);
  expect_si("0.005 m/rev", kLengthPerRevolution, 0.005);
  expect_si("50 nm/count", kLengthPerCount, 5e-8);
  expect_si("0.2 um/count", kLengthPerCount, 2e-7);
  expect_si("1e-4 mm/count", kLengthPerCount, 1e-7);
  expect_si("2 \u00B5m/rev", kLengthPerRevolution, 2e-6);
}

TEST(QuantityTest, AGainOfTheWrongKindSaysWhichItIs) {
  EXPECT_EQ(error_of("1.2", kLengthPerRevolution),
            "missing unit: expected a length per revolution such as '75.69 mm/rev' (units: m/rev, "
            "mm/rev, um/rev)");
  EXPECT_EQ(error_of("50 nm/count", kLengthPerRevolution),
            "unit 'nm/count' is a length per count, not a length per revolution (units: m/rev, "
            "mm/rev, um/rev)");
  EXPECT_EQ(error_of("75.69 mm/rev", kDimensionless),
            "unit 'mm/rev' is a length per revolution, not a bare number (or a ratio in %, ppm)");
  EXPECT_EQ(error_of("3 mm", kLengthPerCount),
            "unit 'mm' is a length, not a length per count (units: mm/count, um/count, nm/count)");
  EXPECT_EQ(error_of("100 ppm", kLength),
            "unit 'ppm' is a ratio, not a length (units: m, cm, mm, um, nm, in)");
  EXPECT_EQ(error_of("3 furlong", kDimensionless),
            "unexpected 'furlong' after the number: expected a bare number such as '0.3' (or a "
            "ratio in %, ppm)");
}

TEST(QuantityTest, SpacingSignsAndExponents) {
  expect_si("612.5mm", kLength, 0.6125);
  expect_si(" 5 um ", kLength, 5e-6);
  expect_si("\t5 \t um\t", kLength, 5e-6);
  expect_si("-3e-2 m", kLength, -0.03);
  expect_si("+4 mm", kLength, 0.004);
  expect_si(".5 mm", kLength, 0.0005);
  expect_si("1E3 um", kLength, 1e-3);
}

TEST(QuantityTest, MicroSignAndGreekMuMeanMicro) {
  expect_si("5 \u00B5m", kLength, 5e-6);
  expect_si("5 \u03BCm", kLength, 5e-6);
  expect_si("7 \u00B5rad", kAngle, 7e-6);
}

TEST(QuantityTest, MissingUnitNamesTheDimensionAndItsUnits) {
  EXPECT_EQ(error_of("612.5", kLength),
            "missing unit: expected a length such as '612.5 mm' (units: m, cm, mm, um, nm, in)");
}

TEST(QuantityTest, BareZeroStillNeedsAUnit) {
  EXPECT_TRUE(Contains(error_of("0", kAngle), "missing unit: expected an angle"));
}

TEST(QuantityTest, UnitOfAnotherDimension) {
  EXPECT_EQ(error_of("12 kg", kLength),
            "unit 'kg' is a mass, not a length (units: m, cm, mm, um, nm, in)");
}

TEST(QuantityTest, UnknownUnit) {
  EXPECT_TRUE(Contains(error_of("3 furlong", kLength),
                       "unknown unit 'furlong': expected a length such as '612.5 mm'"));
}

TEST(QuantityTest, UnitsAreCaseSensitive) {
  EXPECT_TRUE(Contains(error_of("3 MM", kLength), "unknown unit 'MM'"));
}

TEST(QuantityTest, NotANumber) {
  EXPECT_EQ(error_of("abc", kLength), "'abc' is not a number");
  EXPECT_EQ(error_of("mm", kLength), "'mm' is not a number");
  EXPECT_EQ(error_of("+-3 mm", kLength), "'+-3 mm' is not a number");
}

TEST(QuantityTest, EmptyText) {
  EXPECT_TRUE(Contains(error_of("  ", kForce), "missing value: expected a force such as '1000 N'"));
}

TEST(QuantityTest, NanAndInfinityAreNotFinite) {
  EXPECT_TRUE(Contains(error_of("nan mm", kLength), "value is not finite"));
  EXPECT_TRUE(Contains(error_of("inf", kDimensionless), "value is not finite"));
  EXPECT_TRUE(Contains(error_of("-infinity deg", kAngle), "value is not finite"));
}

TEST(QuantityTest, OverflowIsNotFinite) {
  EXPECT_TRUE(Contains(error_of("1e999 mm", kLength), "value is not finite"));
  EXPECT_TRUE(Contains(error_of("1e308 GPa", kPressure), "value is not finite"));
}

TEST(QuantityTest, Underflow) {
  EXPECT_TRUE(Contains(error_of("1e-999 mm", kLength), "underflows a double"));
}

TEST(QuantityTest, TrailingTextIsAnError) {
  EXPECT_TRUE(Contains(error_of("12 mm x", kLength), "unknown unit 'mm x'"));
  EXPECT_TRUE(Contains(error_of("12 mm x", kDimensionless), "unexpected 'mm x' after the number"));
  EXPECT_TRUE(Contains(error_of("12 mm", kDimensionless), "unit 'mm' is a length, not a bare"));
}

TEST(QuantityTest, DimensionNames) {
  EXPECT_EQ(dimension_name(kLength), "a length");
  EXPECT_EQ(dimension_name(kAngle), "an angle");
  EXPECT_EQ(dimension_name(kMass), "a mass");
  EXPECT_EQ(dimension_name(kForce), "a force");
  EXPECT_EQ(dimension_name(kPressure), "a pressure");
  EXPECT_EQ(dimension_name(kArea), "an area");
  EXPECT_EQ(dimension_name(kFrequency), "a frequency");
  EXPECT_EQ(dimension_name(kRevolutions), "a number of revolutions");
  EXPECT_EQ(dimension_name(kCounts), "a number of counts");
  EXPECT_EQ(dimension_name(kLengthPerRevolution), "a length per revolution");
  EXPECT_EQ(dimension_name(kLengthPerCount), "a length per count");
  EXPECT_EQ(dimension_name(kDimensionless), "a bare number");
}

}  // namespace
}  // namespace hexapod::io::quantity_test
