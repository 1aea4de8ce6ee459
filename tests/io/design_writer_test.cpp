// Writing derived designs (src/hexapod/io/design_writer.hpp): an optimized ring design and a
// calibrated design of explicit joints with reading offsets and gains each load back with the
// design loader to the same values (to the written precision), keep the payload and legs, and say
// where they came from.
#include "hexapod/io/design_writer.hpp"

#include <gtest/gtest.h>

#include <string>

#include "hexapod/core/rotation.hpp"
#include "hexapod/core/units.hpp"
#include "hexapod/io/design_loader.hpp"
#include "hexapod/io/reading_units.hpp"
#include "hexapod/io/yaml_document.hpp"
#include "support/run_command.hpp"

namespace hexapod::io::design_writer_test {
namespace {

const std::string kConfig = std::string(HEXAPOD_SOURCE_DIR) + "/configs/decam-configuration-2.yaml";
// Written with 6 decimals in mm and 9 in deg: half a unit of the last place.
constexpr double kLengthPrecision = 0.5e-9;               // m
constexpr double kAnglePrecision = 0.5e-9 * units::kDeg;  // rad

TEST(DesignWriter, RoundTripsThroughTheDesignLoader) {
  const Design start = load_design_file(kConfig);
  RingParameters<double> rings = *start.rings;
  rings.motion_radius = 0.6012345678;
  rings.joint_separation = 0.4876543219;
  rings.alpha[2] += 0.0123456789;
  rings.beta[5] -= 0.0234567891;
  const std::string text =
      ring_design_yaml(support::read_file(kConfig), "optimized", "hexapod optimize", rings,
                       {"from a test", "second line"});
  EXPECT_EQ(text.rfind("# from a test\n# second line\n", 0), 0u);
  const Design back = load_design_text(text, "optimized.yaml");
  EXPECT_EQ(back.name, "optimized");
  EXPECT_EQ(back.source, "hexapod optimize");
  ASSERT_TRUE(back.rings);
  EXPECT_NEAR(back.rings->motion_radius, rings.motion_radius, kLengthPrecision);
  EXPECT_NEAR(back.rings->fixed_radius, rings.fixed_radius, kLengthPrecision);
  EXPECT_NEAR(back.rings->plate_separation, rings.plate_separation, kLengthPrecision);
  EXPECT_NEAR(back.rings->joint_separation, rings.joint_separation, kLengthPrecision);
  EXPECT_NEAR(back.rings->cm_above_plate, rings.cm_above_plate, kLengthPrecision);
  EXPECT_NEAR(back.rings->focal_above_cm, rings.focal_above_cm, kLengthPrecision);
  EXPECT_NEAR(back.rings->delta0, rings.delta0, kAnglePrecision);
  for (int i = 0; i < kLegs; ++i) {
    EXPECT_NEAR(back.rings->alpha[i], rings.alpha[i], kAnglePrecision);
    EXPECT_NEAR(back.rings->beta[i], rings.beta[i], kAnglePrecision);
  }
  ASSERT_TRUE(back.payload.mass && back.legs);
  EXPECT_EQ(*back.payload.mass, *start.payload.mass);
  EXPECT_EQ((*back.legs)[3].area, (*start.legs)[3].area);
  EXPECT_EQ((*back.legs)[3].modulus, (*start.legs)[3].modulus);
}

// Joints and offsets with 9 decimals in mm: half a picometre; angles as above.
constexpr double kFineLengthPrecision = 0.5e-12;  // m

TEST(DesignWriter, JointsAndReadingsRoundTrip) {
  const Design start = load_design_file(kConfig);
  Geometry<double> g = start.geometry;
  g.a_base[2] += Vec3<double>(0.0012345678912, -0.0004, 0.0002);
  g.b_platform[4] -= Vec3<double>(0.0003, 0.0001234567891, -0.0006);
  g.base_T_platform_nominal.rotation = tip_tilt_twist(1e-4, -2e-4, 3e-4);
  LegReadings readings;
  readings.offset = {0.001, -0.0005, 0.0000123456789, 0, 0.002, -0.003};
  readings.gain = {1, 1.0002, 0.9999, 1, 1.00001234567, 1};
  const std::string text =
      ring_design_yaml(support::read_file(kConfig), "x", "y", *start.rings, {});
  const std::string joints =
      joints_design_yaml(text, "calibrated", "hexapod calibrate", g, readings, {"from a test"});
  const Design back = load_design_text(joints, "calibrated.yaml");
  EXPECT_FALSE(back.rings.has_value());
  for (int i = 0; i < kLegs; ++i) {
    EXPECT_LT((back.geometry.a_base[i] - g.a_base[i]).norm(), 2 * kFineLengthPrecision) << i;
    EXPECT_LT((back.geometry.b_platform[i] - g.b_platform[i]).norm(), 2 * kFineLengthPrecision);
    EXPECT_NEAR(back.readings.offset[i], readings.offset[i], kFineLengthPrecision);
    EXPECT_NEAR(back.readings.gain[i], readings.gain[i], 1e-12);
  }
  for (int k = 0; k < kReferencePoints; ++k)
    EXPECT_LT((back.geometry.reference_platform[k] - g.reference_platform[k]).norm(),
              2 * kFineLengthPrecision);
  EXPECT_LT(
      (back.geometry.base_T_platform_nominal.rotation - g.base_T_platform_nominal.rotation).norm(),
      4 * kAnglePrecision);
  EXPECT_LT(
      (back.geometry.base_T_platform_nominal.translation - g.base_T_platform_nominal.translation)
          .norm(),
      2 * kFineLengthPrecision);
  ASSERT_TRUE(back.payload.mass && back.legs);
  EXPECT_EQ(*back.payload.mass, *start.payload.mass);
}

TEST(DesignWriter, ADesignWithoutReferencePointsIsWrittenWithoutThem) {
  const Design start = load_design_file(kConfig);
  const std::string text = joints_design_yaml(support::read_file(kConfig), "calibrated", "test",
                                              start.geometry, start.readings, {}, false);
  EXPECT_EQ(text.find("reference_points"), std::string::npos);
  const Design back = load_design_text(text, "calibrated.yaml");
  EXPECT_FALSE(back.reference_points_given);
  EXPECT_TRUE(load_design_text(joints_design_yaml(support::read_file(kConfig), "calibrated", "test",
                                                  start.geometry, start.readings, {}),
                               "calibrated.yaml")
                  .reference_points_given);
}

// A value that rounds to zero is written 0, never -0 (the identity rotation recovered from a
// matrix has angles of -0 or -1e-17).
TEST(DesignWriter, NoNegativeZeros) {
  Design start = load_design_file(kConfig);
  start.geometry.base_T_platform_nominal.rotation = tip_tilt_twist(-1e-17, -0.0, -1e-13);
  start.geometry.a_base[0].z() = -1e-16;
  start.geometry.b_platform[0].z() = -2e-12;  // m: -2e-9 mm, two units of the last decimal
  const std::string text = joints_design_yaml(support::read_file(kConfig), "calibrated", "test",
                                              start.geometry, start.readings, {});
  EXPECT_EQ(text.find("-0.000000000 "), std::string::npos) << text;
  EXPECT_NE(text.find("rotation: [0.000000000 deg, 0.000000000 deg, 0.000000000 deg]"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("-0.000000002 mm"), std::string::npos) << "a small value keeps its sign";
}

// Gains are written with 12 significant digits: relative 5e-12 at most.
constexpr double kGainRelativePrecision = 5e-12;

// Each reading unit is written (but for the default mm) and read back, with its gains in their
// unit; a start whose readings were in another unit gives way to the written one.
TEST(DesignWriter, ReadingUnitsAndTheirGainsRoundTrip) {
  const Design start = load_design_file(kConfig);
  struct Case {
    const char* symbol;
    std::array<double, kLegs> gain;
    const char* written;  // in the file: the unit line and the first gain
  };
  const Case cases[] = {
      {"rev", {75.69e-3, 75.7123456789e-3, 0.0756, 75.69e-3, 75.69e-3, 0.08}, "75.69 mm/rev"},
      {"count", {50e-9, 50.0000123e-9, 1e-6, 5e-9, 50e-9, 50e-9}, "50 nm/count"},
      {"um", {1, 1.0002, 0.9999, 1, 1, 1}, "[1, 1.0002"},
      {"mm", {1, 1.0002, 0.9999, 1, 1, 1}, "[1, 1.0002"}};
  std::string previous = support::read_file(kConfig);
  for (const Case& c : cases) {
    LegReadings readings;
    set_reading_unit(c.symbol, &readings);
    readings.offset.fill(0.65);
    readings.gain = c.gain;
    const std::string text =
        joints_design_yaml(previous, "calibrated", "test", start.geometry, readings, {});
    EXPECT_NE(text.find(c.written), std::string::npos) << c.symbol << "\n" << text;
    const bool unit_line = std::string(c.symbol) != "mm";
    EXPECT_EQ(text.find("unit: " + std::string(c.symbol)) != std::string::npos, unit_line)
        << c.symbol << "\n"
        << text;
    const Design back = load_design_text(text, "calibrated.yaml");
    EXPECT_EQ(back.readings.unit, readings.unit) << c.symbol;
    EXPECT_EQ(back.readings.length_unit_m, readings.length_unit_m) << c.symbol;
    for (int i = 0; i < kLegs; ++i) {
      EXPECT_NEAR(back.readings.gain[i], c.gain[i], kGainRelativePrecision * c.gain[i])
          << c.symbol << " leg " << i + 1;
      EXPECT_NEAR(back.readings.offset[i], 0.65, kFineLengthPrecision);
    }
    previous = text;  // the next start has this one's readings block, which is replaced
  }
}

TEST(DesignWriter, RefusesAStartThatIsNotAMapping) {
  EXPECT_THROW(ring_design_yaml("- a\n- b\n", "x", "y", RingParameters<double>{}, {}), InputError);
  EXPECT_THROW(ring_design_yaml("a: [", "x", "y", RingParameters<double>{}, {}), InputError);
}

}  // namespace
}  // namespace hexapod::io::design_writer_test
