// Tests of io/design_loader.hpp: the shipped configs give the note's Tables 1 and 2, explicit
// joints give the same geometry as rings, overrides change exactly their value, and every bad input
// is reported at its file, line, column and key path (or at its --set option).
#include "hexapod/io/design_loader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "hexapod/core/rotation.hpp"
#include "hexapod/core/units.hpp"
#include "hexapod/io/builtin_inputs.hpp"
#include "hexapod/io/input_error.hpp"
#include "support/note_designs.hpp"

namespace hexapod::io::design_loader_test {
namespace {

constexpr double kDeg = units::kDeg;
constexpr double kMm = units::kMm;
// Joint coordinates written with 17 significant digits in mm and read back.
constexpr double kJointTolerance_m = 1e-12;

std::string config_path(int which) {
  return std::string(HEXAPOD_SOURCE_DIR) + "/configs/decam-configuration-" + std::to_string(which) +
         ".yaml";
}

// Configuration 2 with known lines: `geometry` is at 2:1, plate_separation at 6:3, its value at
// 6:21; motion_ring_radius's value at 4:23; motion_ring_angles's '[' at 8:23, entry [3] at 8:41.
const std::string kRings =
    "name: test design\n"
    "geometry:\n"
    "  type: rings\n"
    "  motion_ring_radius: 612.5 mm\n"
    "  fixed_ring_radius: 715.0 mm\n"
    "  plate_separation: 697 mm\n"
    "  joint_plane_separation: 500 mm\n"
    "  motion_ring_angles: [10 deg, 110 deg, 130 deg, 230 deg, 250 deg, 350 deg]\n"
    "  fixed_ring_angles: [50 deg, 70 deg, 170 deg, 190 deg, 290 deg, 310 deg]\n"
    "  ring_rotation: 0 deg\n"
    "  cm_above_motion_plate: 100 mm\n"
    "  focal_plane_above_cm: 578 mm\n";

// `text` with its only occurrence of `from` replaced by `to`.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  EXPECT_EQ(text.find(from, at + 1), std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

// A type: joints design with the given joints (mm, 17 digits) and platform pose.
std::string joints_yaml(const Geometry<double>& g, bool with_pose) {
  std::ostringstream out;
  out.precision(17);
  const auto point = [&](const Vec3<double>& p_m) {
    out << "[" << p_m.x() / kMm << " mm, " << p_m.y() / kMm << " mm, " << p_m.z() / kMm << " mm]\n";
  };
  out << "name: joints design\ngeometry:\n  type: joints\n  base_joints:\n";
  for (const Vec3<double>& a : g.a_base) {
    out << "    - ";
    point(a);
  }
  out << "  platform_joints:\n";
  for (const Vec3<double>& b : g.b_platform) {
    out << "    - ";
    point(b);
  }
  if (with_pose) {
    out << "  platform_pose:\n    translation: ";
    point(g.base_T_platform_nominal.translation);
    out << "    rotation: [0 deg, 0 deg, 0 deg]\n";
  }
  out << "  reference_points:\n";
  for (int k = 0; k < kReferencePoints; ++k) {
    out << "    " << reference_point_name(static_cast<ReferencePoint>(k)) << ": ";
    point(g.reference_platform[k]);
  }
  return out.str();
}

void expect_same_geometry(const Geometry<double>& actual, const Geometry<double>& expected) {
  for (int i = 0; i < kLegs; ++i) {
    EXPECT_LT((actual.a_base[i] - expected.a_base[i]).norm(), kJointTolerance_m) << "leg " << i;
    EXPECT_LT((actual.r0_base(i) - expected.r0_base(i)).norm(), kJointTolerance_m) << "leg " << i;
  }
  for (int k = 0; k < kReferencePoints; ++k) {
    const Vec3<double> actual_base = actual.base_T_platform_nominal * actual.reference_platform[k];
    const Vec3<double> expected_base =
        expected.base_T_platform_nominal * expected.reference_platform[k];
    EXPECT_LT((actual_base - expected_base).norm(), kJointTolerance_m) << "reference " << k;
  }
}

std::vector<Override> overrides(const std::vector<std::string>& texts) {
  std::vector<Override> result;
  for (const std::string& text : texts) result.push_back(parse_override(text));
  return result;
}

::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "'\ndoes not contain\n'" << part << "'";
}

TEST(DesignLoaderTest, Configuration2IsTables1And2) {
  const Design design = load_design_file(config_path(2));
  EXPECT_EQ(design.name, "DECam configuration 2");
  EXPECT_EQ(design.source, "Gutierrez & Stefanik (2008), Tables 1 and 2");
  ASSERT_TRUE(design.rings.has_value());
  const RingParameters<double>& p = *design.rings;
  EXPECT_EQ(p.motion_radius, 0.6125);
  EXPECT_EQ(p.fixed_radius, 0.715);
  EXPECT_EQ(p.plate_separation, 0.697);
  EXPECT_EQ(p.joint_separation, 0.5);
  EXPECT_EQ(p.delta0, 0.0);
  EXPECT_EQ(p.cm_above_plate, 0.1);
  EXPECT_EQ(p.focal_above_cm, 0.578);
  const double alpha_deg[kLegs] = {10, 110, 130, 230, 250, 350};
  const double beta_deg[kLegs] = {50, 70, 170, 190, 290, 310};
  for (int i = 0; i < kLegs; ++i) {
    EXPECT_EQ(p.alpha[i], alpha_deg[i] * kDeg) << i;
    EXPECT_EQ(p.beta[i], beta_deg[i] * kDeg) << i;
  }
  expect_same_geometry(design.geometry, ring_geometry(support::note_configuration(2)));
}

TEST(DesignLoaderTest, Configuration1IsTables1And2) {
  const Design design = load_design_file(config_path(1));
  EXPECT_EQ(design.name, "DECam configuration 1");
  ASSERT_TRUE(design.rings.has_value());
  const RingParameters<double>& p = *design.rings;
  EXPECT_EQ(p.motion_radius, 0.6125);
  EXPECT_EQ(p.fixed_radius, 0.715);
  EXPECT_EQ(p.plate_separation, 0.697);
  EXPECT_EQ(p.joint_separation, 0.697);
  EXPECT_EQ(p.cm_above_plate, 0.1);
  EXPECT_EQ(p.focal_above_cm, 0.578);
  const double alpha_deg[kLegs] = {0, 120, 120, 240, 240, 360};
  const double beta_deg[kLegs] = {60, 60, 180, 180, 300, 300};
  for (int i = 0; i < kLegs; ++i) {
    EXPECT_EQ(p.alpha[i], alpha_deg[i] * kDeg) << i;
    EXPECT_EQ(p.beta[i], beta_deg[i] * kDeg) << i;
  }
  expect_same_geometry(design.geometry, ring_geometry(support::note_configuration(1)));
}

TEST(DesignLoaderTest, BuiltInDefaultIsConfiguration2) {
  const Design design = load_design_text(kDefaultDesignText, kDefaultDesignName);
  EXPECT_EQ(design.name, "DECam configuration 2");
  expect_same_geometry(design.geometry, load_design_file(config_path(2)).geometry);
}

TEST(DesignLoaderTest, JointsGiveTheSameGeometryAsRings) {
  const Design rings = load_design_file(config_path(2));
  const Design joints = load_design_text(joints_yaml(rings.geometry, true), "joints.yaml");
  EXPECT_FALSE(joints.rings.has_value());
  expect_same_geometry(joints.geometry, rings.geometry);
  EXPECT_TRUE(joints.geometry.base_T_platform_nominal.rotation.isIdentity(0.0));
  EXPECT_NEAR(joints.geometry.base_T_platform_nominal.translation.z(), 0.697, kJointTolerance_m);
}

TEST(DesignLoaderTest, WithoutPlatformPoseThePlatformFrameIsTheBaseFrame) {
  const Design rings = load_design_file(config_path(2));
  Geometry<double> in_base = rings.geometry;
  for (int i = 0; i < kLegs; ++i) in_base.b_platform[i] = rings.geometry.r0_base(i);
  for (Vec3<double>& p : in_base.reference_platform) p = rings.geometry.base_T_platform_nominal * p;
  in_base.base_T_platform_nominal = Pose<double>();
  const Design joints = load_design_text(joints_yaml(in_base, false), "joints.yaml");
  EXPECT_TRUE(joints.geometry.base_T_platform_nominal.rotation.isIdentity(0.0));
  EXPECT_TRUE(joints.geometry.base_T_platform_nominal.translation.isZero(0.0));
  expect_same_geometry(joints.geometry, rings.geometry);
}

TEST(DesignLoaderTest, ReferencePointsAreOptionalAndThenThePlatformOrigin) {
  const Design rings = load_design_file(config_path(2));
  EXPECT_TRUE(rings.reference_points_given);
  const std::string yaml = joints_yaml(rings.geometry, true);
  EXPECT_TRUE(load_design_text(yaml, "joints.yaml").reference_points_given);
  const Design joints =
      load_design_text(yaml.substr(0, yaml.find("  reference_points:")), "joints.yaml");
  EXPECT_FALSE(joints.reference_points_given);
  for (const Vec3<double>& p : joints.geometry.reference_platform) EXPECT_TRUE(p.isZero(0.0));
  for (int i = 0; i < kLegs; ++i)
    EXPECT_LT((joints.geometry.a_base[i] - rings.geometry.a_base[i]).norm(), kJointTolerance_m);
}

TEST(DesignLoaderTest, PlatformPoseRotationIsTipTiltTwist) {
  const Design rings = load_design_file(config_path(2));
  const std::string yaml =
      replaced(joints_yaml(rings.geometry, true), "[0 deg, 0 deg, 0 deg]", "[1 deg, 2 deg, 3 deg]");
  const Design joints = load_design_text(yaml, "joints.yaml");
  const Mat3<double> expected = tip_tilt_twist(1 * kDeg, 2 * kDeg, 3 * kDeg);
  EXPECT_TRUE(joints.geometry.base_T_platform_nominal.rotation.isApprox(expected, 1e-15));
}

TEST(DesignLoaderTest, ParseOverrideSplitsAtTheFirstEquals) {
  const Override o = parse_override("geometry.plate_separation=460mm");
  EXPECT_EQ(o.path, "geometry.plate_separation");
  EXPECT_EQ(o.value, "460mm");
  EXPECT_EQ(o.text, "geometry.plate_separation=460mm");
  EXPECT_EQ(parse_override(" name = a=b").path, "name");
  EXPECT_EQ(parse_override(" name = a=b").value, " a=b");
}

TEST(DesignLoaderTest, OverrideChangesExactlyThePlateSeparation) {
  const RingParameters<double> before = *load_design_file(config_path(2)).rings;
  const Design design =
      load_design_file(config_path(2), overrides({"geometry.plate_separation=460mm"}));
  RingParameters<double> expected = before;
  expected.plate_separation = 0.46;
  const RingParameters<double>& p = *design.rings;
  EXPECT_EQ(p.plate_separation, 0.46);
  EXPECT_EQ(p.motion_radius, expected.motion_radius);
  EXPECT_EQ(p.fixed_radius, expected.fixed_radius);
  EXPECT_EQ(p.joint_separation, expected.joint_separation);
  EXPECT_EQ(p.alpha, expected.alpha);
  EXPECT_EQ(p.beta, expected.beta);
  EXPECT_EQ(p.delta0, expected.delta0);
  EXPECT_EQ(p.cm_above_plate, expected.cm_above_plate);
  EXPECT_EQ(p.focal_above_cm, expected.focal_above_cm);
  expect_same_geometry(design.geometry, ring_geometry(expected));
}

TEST(DesignLoaderTest, OverrideOfOneSequenceEntry) {
  const RingParameters<double> before = *load_design_file(config_path(2)).rings;
  const RingParameters<double> p =
      *load_design_file(config_path(2), overrides({"geometry.motion_ring_angles[3]=135deg"})).rings;
  for (int i = 0; i < kLegs; ++i) EXPECT_EQ(p.alpha[i], i == 2 ? 135 * kDeg : before.alpha[i]);
  EXPECT_EQ(p.beta, before.beta);
}

TEST(DesignLoaderTest, OverrideWithASequenceValue) {
  const RingParameters<double> before = *load_design_file(config_path(2)).rings;
  const RingParameters<double> p =
      *load_design_file(config_path(2), overrides({"geometry.fixed_ring_angles=[55 deg, 65 deg, "
                                                   "175 deg, 185 deg, 295 deg, 305 deg]"}))
           .rings;
  const double beta_deg[kLegs] = {55, 65, 175, 185, 295, 305};
  for (int i = 0; i < kLegs; ++i) EXPECT_EQ(p.beta[i], beta_deg[i] * kDeg);
  EXPECT_EQ(p.alpha, before.alpha);
}

TEST(DesignLoaderTest, OverrideAddsAnOptionalKeyAndLaterOverridesWin) {
  const std::string text = replaced(kRings, "  ring_rotation: 0 deg\n", "");
  const Design design = load_design_text(
      text, "rings.yaml", overrides({"geometry.ring_rotation=5 deg", "name=first", "name=second"}));
  EXPECT_EQ(design.rings->delta0, 5 * kDeg);
  EXPECT_EQ(design.name, "second");
}

// Bad input: each test writes its YAML to a file named after the test and checks the message.
class DesignLoaderErrorTest : public ::testing::Test {
 protected:
  // The message of the InputError that loading `yaml` with `sets` throws.
  std::string error_of(const std::string& yaml, const std::vector<std::string>& sets = {}) {
    {
      std::ofstream out(path_);
      out << yaml;
    }
    try {
      load_design_file(path_, overrides(sets));
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no error for\n" << yaml;
    return "";
  }

  void TearDown() override { std::filesystem::remove(path_); }

  const std::string path_ = ::testing::TempDir() +
                            ::testing::UnitTest::GetInstance()->current_test_info()->name() +
                            ".yaml";
};

TEST_F(DesignLoaderErrorTest, MissingFile) {
  const std::string path = ::testing::TempDir() + "no-such-design.yaml";
  try {
    load_design_file(path);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": cannot open: No such file or directory");
  }
}

TEST_F(DesignLoaderErrorTest, DirectoryIsNotADesign) {
  try {
    load_design_file(::testing::TempDir());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_TRUE(Contains(e.what(), ": not a regular file (a directory)"));
  }
}

TEST_F(DesignLoaderErrorTest, EmptyFile) {
  EXPECT_TRUE(Contains(error_of("# nothing here\n"), path_ + ": the design is empty"));
}

TEST_F(DesignLoaderErrorTest, DocumentThatIsNotAMapping) {
  EXPECT_TRUE(Contains(
      error_of("- 1\n- 2\n"),
      path_ + ":1:1: expected a mapping with the keys name, source, geometry, payload, legs, "
              "readings, got a sequence"));
}

TEST_F(DesignLoaderErrorTest, SecondDocument) {
  EXPECT_TRUE(Contains(error_of(kRings + "---\nname: other\n"), path_ + ":14:1: a second YAML"));
}

TEST_F(DesignLoaderErrorTest, YamlSyntaxError) {
  const std::string yaml = replaced(kRings, "[10 deg, 110 deg, 130 deg, 230 deg, 250 deg, 350 deg]",
                                    "[10 deg, 110 deg, 130 deg, 230 deg, 250 deg, 350 deg");
  EXPECT_TRUE(Contains(error_of(yaml), path_ + ":9:20: YAML syntax error: "));
}

TEST_F(DesignLoaderErrorTest, UnknownKeyWithDidYouMean) {
  const std::string message =
      error_of(replaced(kRings, "plate_separation: 697", "plate_seperation: 697"));
  EXPECT_TRUE(Contains(message, path_ + ":6:3: geometry.plate_seperation: unknown key, "
                                        "did you mean 'plate_separation'? (known keys: type, "
                                        "motion_ring_radius, "));
}

TEST_F(DesignLoaderErrorTest, UnknownKeyFarFromEveryKnownKey) {
  const std::string message = error_of(kRings + "colour: red\n");
  EXPECT_TRUE(Contains(message, path_ + ":13:1: colour: unknown key (known keys: name, source, "
                                        "geometry, payload, legs, readings)"));
  EXPECT_FALSE(Contains(message, "did you mean"));
}

TEST_F(DesignLoaderErrorTest, KeyOfTheOtherGeometryType) {
  EXPECT_TRUE(Contains(error_of(kRings + "  base_joints: []\n"),
                       path_ + ":13:3: geometry.base_joints: unknown key"));
}

TEST_F(DesignLoaderErrorTest, DuplicateKey) {
  EXPECT_TRUE(Contains(error_of(kRings + "  plate_separation: 460 mm\n"),
                       path_ + ":13:3: geometry.plate_separation: duplicate key (first given at "
                               "line 6)"));
}

TEST_F(DesignLoaderErrorTest, DuplicateKeyIsInTheFileEvenWhenOverridden) {
  EXPECT_TRUE(Contains(
      error_of(kRings + "  plate_separation: 460 mm\n", {"geometry.plate_separation=400mm"}),
      path_ + ":13:3: geometry.plate_separation: duplicate key"));
}

TEST_F(DesignLoaderErrorTest, DuplicateKeyInAnOverrideValue) {
  const std::string set = "name={a: 1, a: 2}";
  EXPECT_EQ(error_of(kRings, {set}), "--set " + set + ": name.a: duplicate key");
}

TEST_F(DesignLoaderErrorTest, MissingRequiredKey) {
  EXPECT_TRUE(Contains(error_of(replaced(kRings, "  fixed_ring_radius: 715.0 mm\n", "")),
                       path_ + ":2:1: geometry: missing required key 'fixed_ring_radius'"));
}

TEST_F(DesignLoaderErrorTest, MissingName) {
  EXPECT_TRUE(Contains(error_of(replaced(kRings, "name: test design\n", "")),
                       path_ + ":1:1: missing required key 'name'"));
}

TEST_F(DesignLoaderErrorTest, EmptyValue) {
  EXPECT_TRUE(
      Contains(error_of(replaced(kRings, "plate_separation: 697 mm", "plate_separation:")),
               path_ + ":6:3: geometry.plate_separation: missing value: expected a length"));
}

TEST_F(DesignLoaderErrorTest, MissingUnit) {
  EXPECT_TRUE(Contains(error_of(replaced(kRings, "697 mm", "697")),
                       path_ + ":6:21: geometry.plate_separation: missing unit: expected a length "
                               "such as '612.5 mm' (units: m, cm, mm, um, nm, in)"));
}

TEST_F(DesignLoaderErrorTest, WrongUnit) {
  EXPECT_TRUE(Contains(error_of(replaced(kRings, "697 mm", "697 deg")),
                       path_ + ":6:21: geometry.plate_separation: unit 'deg' is an angle, not a "
                               "length"));
}

TEST_F(DesignLoaderErrorTest, NonNumeric) {
  EXPECT_TRUE(Contains(error_of(replaced(kRings, "612.5 mm", "big mm")),
                       path_ + ":4:23: geometry.motion_ring_radius: 'big mm' is not a number"));
}

TEST_F(DesignLoaderErrorTest, NaN) {
  EXPECT_TRUE(Contains(error_of(replaced(kRings, "715.0 mm", "nan mm")),
                       path_ + ":5:22: geometry.fixed_ring_radius: value is not finite"));
}

TEST_F(DesignLoaderErrorTest, NegativeRadius) {
  EXPECT_TRUE(Contains(error_of(replaced(kRings, "612.5 mm", "-612.5 mm")),
                       path_ + ":4:23: geometry.motion_ring_radius: must be positive, got "
                               "'-612.5 mm'"));
}

TEST_F(DesignLoaderErrorTest, SequenceWhereAQuantityIsWanted) {
  EXPECT_TRUE(Contains(error_of(replaced(kRings, "697 mm", "[697 mm]")),
                       path_ + ":6:21: geometry.plate_separation: expected a length, got a "
                               "sequence"));
}

TEST_F(DesignLoaderErrorTest, WrongSequenceLength) {
  EXPECT_TRUE(Contains(error_of(replaced(kRings, "[10 deg, 110 deg, ", "[110 deg, ")),
                       path_ + ":8:23: geometry.motion_ring_angles: expected 6 angles, got 5"));
}

TEST_F(DesignLoaderErrorTest, BadSequenceEntry) {
  EXPECT_TRUE(Contains(error_of(replaced(kRings, "130 deg", "130 mm")),
                       path_ + ":8:41: geometry.motion_ring_angles[3]: unit 'mm' is a length, "
                               "not an angle"));
}

TEST_F(DesignLoaderErrorTest, UnknownGeometryType) {
  EXPECT_TRUE(Contains(error_of(replaced(kRings, "type: rings", "type: ring")),
                       path_ + ":3:9: geometry.type: unknown geometry type 'ring' (types: rings, "
                               "joints)"));
}

TEST_F(DesignLoaderErrorTest, JointWithTwoComponents) {
  const std::string yaml = joints_yaml(load_design_file(config_path(2)).geometry, true);
  const std::size_t second_joint = yaml.find("    - [", yaml.find("    - [") + 1);
  const std::size_t z = yaml.rfind(", ", yaml.find(']', second_joint));
  const std::string bad = yaml.substr(0, z) + yaml.substr(yaml.find(']', second_joint));
  EXPECT_TRUE(Contains(error_of(bad), path_ + ":6:7: geometry.base_joints[2]: expected 3 lengths "
                                              "[x, y, z], got 2"));
}

TEST_F(DesignLoaderErrorTest, MissingReferencePoint) {
  const std::string yaml = joints_yaml(load_design_file(config_path(2)).geometry, true);
  const std::size_t focal = yaml.find("    focal_plane:");
  EXPECT_TRUE(Contains(error_of(yaml.substr(0, focal)),
                       path_ + ":21:3: geometry.reference_points: missing required key "
                               "'focal_plane'"));
}

// Joints given in frames whose origins are apart (base and platform joints each at z = 0 of their
// own frame) are a hexapod only at their pose: without platform_pose the message says so.
TEST_F(DesignLoaderErrorTest, AMissingPlatformPoseIsNamed) {
  Geometry<double> g = load_design_file(config_path(2)).geometry;
  for (int i = 0; i < kLegs; ++i) g.a_base[i].z() = g.b_platform[i].z() = 0;
  g.base_T_platform_nominal.translation = Vec3<double>(0, 0, 0.5);
  const std::string yaml = joints_yaml(g, false);
  const std::string message = error_of(yaml);
  EXPECT_TRUE(Contains(message, path_ + ":2:1: geometry: no platform_pose: at the identity pose"));
  EXPECT_TRUE(Contains(message,
                       "give geometry.platform_pose, the nominal pose of the platform "
                       "frame in the base frame (translation: [x, y, z]"));
  EXPECT_FALSE(Contains(message, "Jacobian"));
  // With the pose it loads.
  EXPECT_NO_THROW(load_design_text(joints_yaml(g, true), "joints.yaml"));
  // Two legs on the same joints are not a missing pose.
  g.a_base[1] = g.a_base[0];
  g.b_platform[1] = g.b_platform[0];
  EXPECT_TRUE(Contains(error_of(joints_yaml(g, false)), "legs 1 and 2 join the same two joints"));
}

TEST_F(DesignLoaderErrorTest, CoincidentJoints) {
  std::string yaml = replaced(kRings, "[10 deg, 110 deg,", "[10 deg, 10 deg,");
  yaml = replaced(yaml, "[50 deg, 70 deg,", "[50 deg, 50 deg,");
  EXPECT_TRUE(Contains(error_of(yaml), path_ + ":2:1: geometry: legs 1 and 2 join the same two "
                                               "joints"));
}

TEST_F(DesignLoaderErrorTest, SingularJacobianOfVerticalLegs) {
  std::string yaml = replaced(kRings, "715.0 mm", "612.5 mm");
  yaml = replaced(yaml, "[50 deg, 70 deg, 170 deg, 190 deg, 290 deg, 310 deg]",
                  "[10 deg, 110 deg, 130 deg, 230 deg, 250 deg, 350 deg]");
  EXPECT_TRUE(Contains(error_of(yaml), path_ + ":2:1: geometry: the leg-length Jacobian is "
                                               "singular at the nominal pose"));
}

TEST_F(DesignLoaderErrorTest, OverrideThatMakesTheGeometrySingular) {
  const std::string set_radius = "geometry.fixed_ring_radius=612.5 mm";
  const std::string set_angles =
      "geometry.fixed_ring_angles=[10 deg, 110 deg, 130 deg, 230 deg, 250 deg, 350 deg]";
  const std::string message = error_of(kRings, {set_radius, set_angles});
  EXPECT_TRUE(Contains(message, path_ + ":2:1: geometry: the leg-length Jacobian is singular"));
  EXPECT_TRUE(Contains(message, "(with --set " + set_radius + ", --set " + set_angles + ")"));
}

TEST_F(DesignLoaderErrorTest, OverrideWithoutEquals) {
  try {
    parse_override("geometry.plate_separation");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_TRUE(Contains(e.what(), "--set geometry.plate_separation: expected KEY=VALUE"));
  }
  EXPECT_THROW(parse_override(" =460mm"), InputError);
}

TEST_F(DesignLoaderErrorTest, OverridePathThroughAMissingMapping) {
  EXPECT_EQ(error_of(kRings, {"geometry.platform_pose.translation=[0 mm, 0 mm, 1 mm]"}),
            "--set geometry.platform_pose.translation=[0 mm, 0 mm, 1 mm]: "
            "'geometry.platform_pose' is not in the design (set the mapping around it)");
}

TEST_F(DesignLoaderErrorTest, OverridePathThroughAScalar) {
  EXPECT_EQ(error_of(kRings, {"geometry.plate_separation.x=1 mm"}),
            "--set geometry.plate_separation.x=1 mm: 'geometry.plate_separation' is not a mapping");
}

TEST_F(DesignLoaderErrorTest, OverrideIndexOutOfRange) {
  EXPECT_EQ(error_of(kRings, {"geometry.motion_ring_angles[7]=1 deg"}),
            "--set geometry.motion_ring_angles[7]=1 deg: 'geometry.motion_ring_angles' has 6 "
            "entries, not 7");
}

TEST_F(DesignLoaderErrorTest, OverrideIndexIsOneBased) {
  EXPECT_TRUE(Contains(error_of(kRings, {"geometry.motion_ring_angles[0]=1 deg"}),
                       "--set geometry.motion_ring_angles[0]=1 deg: '[0]' is not an entry number"));
}

TEST_F(DesignLoaderErrorTest, OverrideValueWithAYamlSyntaxError) {
  EXPECT_TRUE(Contains(error_of(kRings, {"geometry.motion_ring_angles=[1 deg, 2 deg"}),
                       "--set geometry.motion_ring_angles=[1 deg, 2 deg: YAML syntax error"));
}

TEST_F(DesignLoaderErrorTest, BadOverrideValueIsReportedAtTheOverride) {
  EXPECT_EQ(error_of(kRings, {"geometry.plate_separation=-460mm"}),
            "--set geometry.plate_separation=-460mm: must be positive, got '-460mm'");
}

TEST_F(DesignLoaderErrorTest, BadEntryInAnOverrideSequence) {
  const std::string set =
      "geometry.motion_ring_angles=[10 deg, 110 deg, 130 deg, 230 deg, 250 deg, 350 mm]";
  EXPECT_TRUE(Contains(error_of(kRings, {set}),
                       "--set " + set + ": geometry.motion_ring_angles[6]: unit 'mm' is a length"));
}

TEST_F(DesignLoaderErrorTest, UnknownKeyFromAnOverride) {
  EXPECT_TRUE(Contains(error_of(kRings, {"geometry.plate_seperation=460mm"}),
                       "--set geometry.plate_seperation=460mm: unknown key, did you mean "
                       "'plate_separation'?"));
}

}  // namespace
}  // namespace hexapod::io::design_loader_test
