// Writing an optimized ring design (src/io/design_writer.hpp): the file loads back with the
// design loader to the same rings (to the written precision), keeps the payload and legs, and
// says where it came from.
#include "io/design_writer.hpp"

#include <gtest/gtest.h>

#include <string>

#include "core/units.hpp"
#include "io/design_loader.hpp"
#include "io/yaml_document.hpp"

namespace hexapod::io {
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
      ring_design_yaml(read_file_text(kConfig), "optimized", "hexapod optimize", rings,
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

TEST(DesignWriter, RefusesAStartThatIsNotAMapping) {
  EXPECT_THROW(ring_design_yaml("- a\n- b\n", "x", "y", RingParameters<double>{}, {}), InputError);
  EXPECT_THROW(ring_design_yaml("a: [", "x", "y", RingParameters<double>{}, {}), InputError);
}

}  // namespace
}  // namespace hexapod::io
