// The shipped variations of the note's Tables 3 and 4 (configs/variations/figure-5.*.yaml and
// figure-6.*.yaml, Figures 5 and 6) are exactly the note's designs (analysis/note_values.cpp),
// and the explicit-joint example is configuration 2.
#include <gtest/gtest.h>

#include <string>

#include "hexapod/analysis/note_values.hpp"
#include "hexapod/io/design_loader.hpp"

namespace hexapod::io::variations_test {
namespace {

const std::string kConfigs = std::string(HEXAPOD_SOURCE_DIR) + "/configs/";

// Lengths written in mm are read by dividing by 1000, the note's by multiplying by 1e-3: the
// two may differ in the last bit.
constexpr double kRoundingTolerance_m = 1e-15;

void expect_file_is(const std::string& file, const note::Variant& v) {
  const Design design = load_design_file(kConfigs + "variations/" + file);
  ASSERT_TRUE(design.rings.has_value()) << file;
  const Geometry<double> expected = ring_geometry(v.parameters);
  for (int i = 0; i < kLegs; ++i) {
    EXPECT_LT((design.geometry.a_base[i] - expected.a_base[i]).norm(), kRoundingTolerance_m)
        << file << " leg " << i + 1;
    EXPECT_LT((design.geometry.r0_base(i) - expected.r0_base(i)).norm(), kRoundingTolerance_m)
        << file << " leg " << i + 1;
  }
  for (int p = 0; p < kReferencePoints; ++p)
    EXPECT_LT((design.geometry.reference_platform[p] - expected.reference_platform[p]).norm(),
              kRoundingTolerance_m)
        << file;
  EXPECT_NE(design.name.find(std::string(v.label).substr(0, 3)), std::string::npos)
      << design.name << " / " << v.label;
}

TEST(Variations, Table3FilesAreTheNotesDesigns) {
  const std::vector<note::Variant> variants = note::table3_variants();
  ASSERT_EQ(variants.size(), 6u);
  for (int k = 0; k < 6; ++k)
    expect_file_is("figure-5." + std::to_string(k + 1) + ".yaml", variants[k]);
}

TEST(Variations, Table4FilesAreTheNotesDesigns) {
  const std::vector<note::Variant> variants = note::table4_variants();
  ASSERT_EQ(variants.size(), 6u);
  for (int k = 0; k < 6; ++k)
    expect_file_is("figure-6." + std::to_string(k + 1) + ".yaml", variants[k]);
}

TEST(ShippedConfigs, CarrySection5sLegsAndCamera) {
  for (const int which : {1, 2}) {
    const Design file =
        load_design_file(kConfigs + "decam-configuration-" + std::to_string(which) + ".yaml");
    const Design note_design = note::design(which);
    ASSERT_TRUE(file.payload.mass && file.legs);
    EXPECT_EQ(*file.payload.mass, *note_design.payload.mass);
    for (int i = 0; i < kLegs; ++i) {
      EXPECT_EQ((*file.legs)[i].modulus, (*note_design.legs)[i].modulus);
      EXPECT_NEAR((*file.legs)[i].area, (*note_design.legs)[i].area, 1e-18);
    }
  }
}

TEST(ShippedJointsFile, IsConfiguration2) {
  const Design joints = load_design_file(kConfigs + "decam-configuration-2-joints.yaml");
  const Design rings = load_design_file(kConfigs + "decam-configuration-2.yaml");
  EXPECT_FALSE(joints.rings.has_value());
  // Joints are written rounded to 1 nm.
  for (int i = 0; i < kLegs; ++i) {
    EXPECT_LT((joints.geometry.a_base[i] - rings.geometry.a_base[i]).norm(), 1e-9);
    EXPECT_LT((joints.geometry.r0_base(i) - rings.geometry.r0_base(i)).norm(), 1e-9);
  }
}

}  // namespace
}  // namespace hexapod::io::variations_test
