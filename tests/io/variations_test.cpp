// The shipped variations of the note's Tables 3 and 4 (Figures 5 and 6) are exactly their base
// configuration with the changes the tables (or, for the garbled Table 3, the text) state.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "io/design_loader.hpp"

namespace hexapod::io {
namespace {

struct Variation {
  const char* file;
  const char* base;
  std::vector<std::string> overrides;
  friend void PrintTo(const Variation& v, std::ostream* os) { *os << v.file; }
};

class Variations : public ::testing::TestWithParam<Variation> {};

TEST_P(Variations, EqualTheBaseWithTheTablesChanges) {
  const Variation& v = GetParam();
  const std::string dir = std::string(HEXAPOD_SOURCE_DIR) + "/configs/";
  std::vector<Override> overrides;
  for (const std::string& text : v.overrides) overrides.push_back(parse_override(text));
  const Design expected = load_design_file(dir + v.base, overrides);
  const Design actual = load_design_file(dir + "variations/" + v.file);
  for (int i = 0; i < kLegs; ++i) {
    EXPECT_EQ(actual.geometry.a_base[i], expected.geometry.a_base[i]) << v.file;
    EXPECT_EQ(actual.geometry.b_platform[i], expected.geometry.b_platform[i]) << v.file;
  }
  EXPECT_EQ(actual.geometry.base_T_platform_nominal.translation,
            expected.geometry.base_T_platform_nominal.translation);
  for (int p = 0; p < kReferencePoints; ++p)
    EXPECT_EQ(actual.geometry.reference_platform[p], expected.geometry.reference_platform[p]);
  EXPECT_NE(actual.name.find(std::string(v.file).substr(7, 3)), std::string::npos) << actual.name;
}

const char* const kC1 = "decam-configuration-1.yaml";
const char* const kC2 = "decam-configuration-2.yaml";

INSTANTIATE_TEST_SUITE_P(
    Tables3And4, Variations,
    ::testing::Values(
        Variation{"figure-5.1.yaml", kC1, {"geometry.cm_above_motion_plate=0mm"}},
        Variation{"figure-5.2.yaml", kC1, {"geometry.cm_above_motion_plate=150mm"}},
        Variation{"figure-5.3.yaml", kC1, {"geometry.cm_above_motion_plate=200mm"}},
        Variation{"figure-5.4.yaml",
                  kC1,
                  {"geometry.plate_separation=460mm", "geometry.joint_plane_separation=460mm"}},
        Variation{"figure-5.5.yaml",
                  kC1,
                  {"geometry.plate_separation=350mm", "geometry.joint_plane_separation=350mm"}},
        Variation{"figure-5.6.yaml", kC1, {"geometry.fixed_ring_radius=612.5mm"}},
        Variation{"figure-6.1.yaml", kC2, {}},
        Variation{"figure-6.2.yaml", kC2, {"geometry.cm_above_motion_plate=0mm"}},
        Variation{"figure-6.3.yaml", kC2, {"geometry.cm_above_motion_plate=150mm"}},
        Variation{"figure-6.4.yaml", kC2, {"geometry.cm_above_motion_plate=200mm"}},
        Variation{"figure-6.5.yaml",
                  kC2,
                  {"geometry.plate_separation=460mm", "geometry.joint_plane_separation=300mm"}},
        Variation{"figure-6.6.yaml", kC2, {"geometry.fixed_ring_radius=612.5mm"}}),
    [](const ::testing::TestParamInfo<Variation>& info) {
      std::string name = std::string(info.param.file).substr(0, 10);
      for (char& c : name)
        if (c == '-' || c == '.') c = '_';
      return name;
    });

}  // namespace
}  // namespace hexapod::io

namespace hexapod::io {
namespace {

TEST(ShippedJointsFile, IsConfiguration2) {
  const std::string dir = std::string(HEXAPOD_SOURCE_DIR) + "/configs/";
  const Design joints = load_design_file(dir + "decam-configuration-2-joints.yaml");
  const Design rings = load_design_file(dir + "decam-configuration-2.yaml");
  EXPECT_FALSE(joints.rings.has_value());
  // Joints are written rounded to 1 nm.
  for (int i = 0; i < kLegs; ++i) {
    EXPECT_LT((joints.geometry.a_base[i] - rings.geometry.a_base[i]).norm(), 1e-9);
    EXPECT_LT((joints.geometry.r0_base(i) - rings.geometry.r0_base(i)).norm(), 1e-9);
  }
}

}  // namespace
}  // namespace hexapod::io
