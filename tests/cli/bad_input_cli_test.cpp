// Bad input through the command line: each case exits with status 2, names the file and
// the place (line:column and key, or the --set option), and prints nothing on standard output.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "support/run_command.hpp"

namespace hexapod::support::bad_input_cli_test {
namespace {

namespace fs = std::filesystem;

// Configuration 2 with one line replaced: the line `from` (a prefix) becomes `to`.
std::string configuration2_with(const std::string& from, const std::string& to) {
  std::istringstream in(
      read_file(fs::path(HEXAPOD_SOURCE_DIR) / "configs/decam-configuration-2.yaml"));
  std::string text, line;
  bool replaced = false;
  while (std::getline(in, line)) {
    if (!replaced && line.rfind(from, 0) == 0) {
      line = to;
      replaced = true;
    }
    text += line + "\n";
  }
  EXPECT_TRUE(replaced) << from;
  return text;
}

fs::path write_temp(const std::string& name, const std::string& text) {
  const fs::path path = fs::temp_directory_path() / (std::to_string(getpid()) + "-" + name);
  std::ofstream(path) << text;
  return path;
}

struct BadCase {
  const char* name;
  std::string yaml;
  const char* fragment;  // must appear in the message
  bool has_line = true;  // the message names line:column
  friend void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }
};

class BadDesign : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadDesign, ExitsTwoNamingThePlace) {
  const BadCase& c = GetParam();
  const fs::path path = write_temp(std::string(c.name) + ".yaml", c.yaml);
  const CommandResult r = run_hexapod("analyze " + path.string());
  fs::remove(path);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find(path.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(c.fragment), std::string::npos) << r.err;
  if (c.has_line) {
    EXPECT_TRUE(std::regex_search(r.err, std::regex(":[0-9]+:[0-9]+: "))) << r.err;
  }
}

const std::string kRadius = "  motion_ring_radius:";
const std::string kAngles = "  motion_ring_angles:";

INSTANTIATE_TEST_SUITE_P(
    Cases, BadDesign,
    ::testing::Values(
        BadCase{"syntax", configuration2_with(kRadius, "  motion_ring_radius: [612.5 mm"),
                "YAML syntax error"},
        BadCase{"unknown_key", configuration2_with(kRadius, "  motion_ring_radios: 612.5 mm"),
                "geometry.motion_ring_radios: unknown key"},
        BadCase{"missing_unit", configuration2_with(kRadius, "  motion_ring_radius: 612.5"),
                "geometry.motion_ring_radius: missing unit"},
        BadCase{"wrong_unit", configuration2_with(kRadius, "  motion_ring_radius: 612.5 kg"),
                "geometry.motion_ring_radius"},
        BadCase{"negative_radius", configuration2_with(kRadius, "  motion_ring_radius: -612.5 mm"),
                "must be positive"},
        BadCase{"nan", configuration2_with(kRadius, "  motion_ring_radius: nan mm"),
                "geometry.motion_ring_radius"},
        BadCase{"five_angles",
                configuration2_with(
                    kAngles, "  motion_ring_angles: [10 deg, 110 deg, 130 deg, 230 deg, 250 deg]"),
                "geometry.motion_ring_angles"},
        BadCase{"empty", "", "", false}),
    [](const ::testing::TestParamInfo<BadCase>& info) { return std::string(info.param.name); });

TEST(BadDesignCoincident, TwoLegsSharingBothJointsAreNamed) {
  // Legs 1 and 2 with alpha = 10 and beta = 50 deg both: the same two joints.
  std::string yaml = configuration2_with(
      kAngles, "  motion_ring_angles: [10 deg, 10 deg, 130 deg, 230 deg, 250 deg, 350 deg]");
  yaml = std::regex_replace(yaml, std::regex("fixed_ring_angles: \\[50 deg, 70 deg"),
                            "fixed_ring_angles: [50 deg, 50 deg");
  const fs::path path = write_temp("coincident2.yaml", yaml);
  const CommandResult r = run_hexapod("analyze " + path.string());
  fs::remove(path);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("legs 1 and 2 join the same two joints"), std::string::npos) << r.err;
  EXPECT_TRUE(std::regex_search(r.err, std::regex(":[0-9]+:[0-9]+: geometry"))) << r.err;
}

TEST(BadDesignSingular, VerticalLegsAreASingularJacobian) {
  // r = R and alpha = beta: six vertical legs cannot resist a sideways motion or a twist.
  std::string yaml = configuration2_with("  fixed_ring_radius:", "  fixed_ring_radius: 612.5 mm");
  yaml = std::regex_replace(
      yaml, std::regex("fixed_ring_angles: \\[[^\\]]*\\]"),
      "fixed_ring_angles: [10 deg, 110 deg, 130 deg, 230 deg, 250 deg, 350 deg]");
  const fs::path path = write_temp("singular.yaml", yaml);
  const CommandResult r = run_hexapod("analyze " + path.string());
  fs::remove(path);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("singular"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(path.string()), std::string::npos) << r.err;
  EXPECT_TRUE(std::regex_search(r.err, std::regex(":[0-9]+:[0-9]+: geometry"))) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST(BadDesignFile, MissingFileIsNamed) {
  const CommandResult r = run_hexapod("analyze /nonexistent/design.yaml");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("/nonexistent/design.yaml"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST(BadDesignFile, BadOverrideNamesTheOption) {
  const CommandResult r = run_hexapod("analyze --set geometry.plate_separation=460");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--set geometry.plate_separation=460: missing unit"), std::string::npos)
      << r.err;
  const CommandResult unknown = run_hexapod("analyze --set geometry.nonsense=1mm");
  EXPECT_EQ(unknown.status, 2);
  EXPECT_NE(unknown.err.find("geometry.nonsense"), std::string::npos) << unknown.err;
}

TEST(BadDesignFile, UnknownSubcommandOrOptionExitsTwo) {
  EXPECT_EQ(run_hexapod("analyse").status, 2);
  EXPECT_EQ(run_hexapod("analyze --no-such-option").status, 2);
}

}  // namespace
}  // namespace hexapod::support::bad_input_cli_test
