// `hexapod analyze` end to end: the default run, the JSON keys later tools read, --out, overrides.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "support/run_command.hpp"

namespace hexapod::support::analyze_cli_test {
namespace {

namespace fs = std::filesystem;

TEST(AnalyzeCli, DefaultIsConfiguration2) {
  const CommandResult r = run_hexapod("analyze");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("DECam configuration 2"), std::string::npos);
  EXPECT_NE(r.out.find(
                "allowed actuator step: 3.30 um at the nominal pose, focal plane (set by theta_x)"),
            std::string::npos);
  EXPECT_NE(r.out.find("maximum |F/w| = 0.5825"), std::string::npos);
  EXPECT_EQ(r.out.find("nan"), std::string::npos);
}

TEST(AnalyzeCli, JsonCarriesThePromisedKeys) {
  const CommandResult r = run_hexapod("analyze --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["leg_lengths_mm"].size(), 6u);
  EXPECT_NEAR(j["leg_lengths_mm"][0].get<double>(), 682.2185, 1e-4);
  for (const char* plane : {"motion_plate", "focal_plane"}) {
    const nlohmann::json& p = j["planes"][plane];
    ASSERT_EQ(p["jacobian"].size(), 6u);
    ASSERT_EQ(p["jacobian"][0].size(), 6u);
    ASSERT_EQ(p["inverse"].size(), 6u);
    ASSERT_EQ(p["sigma_per_sigma_L"].size(), 6u);
    ASSERT_EQ(p["h_per_S_L"].size(), 6u);
  }
  // Eq. 16, leg 1, theta_y column, and Eq. 19's h_x.
  EXPECT_NEAR(j["planes"]["focal_plane"]["jacobian"][0][4].get<double>(), -2.9357, 1e-4);
  EXPECT_NEAR(j["planes"]["focal_plane"]["h_per_S_L"][0].get<double>(), 3.2477, 1e-4);
  ASSERT_EQ(j["forces"]["zenith_per_weight"].size(), 6u);
  ASSERT_EQ(j["forces"]["max_abs_per_weight_by_leg"].size(), 6u);
  EXPECT_NEAR(j["forces"]["max_abs_per_weight"].get<double>(), 0.5825, 1e-4);
  for (const char* axis : {"x", "y", "z", "theta_x", "theta_y"})
    EXPECT_TRUE(j["steps"]["allowed_um"].contains(axis)) << axis;
  EXPECT_NEAR(j["steps"]["required_um"].get<double>(), 3.305, 1e-3);
}

TEST(AnalyzeCli, ConfigurationFileAndOverride) {
  const CommandResult c1 = run_hexapod("analyze configs/decam-configuration-1.yaml --json");
  ASSERT_EQ(c1.status, 0) << c1.err;
  EXPECT_NEAR(nlohmann::json::parse(c1.out)["forces"]["max_abs_per_weight"].get<double>(), 0.6026,
              1e-4);
  const CommandResult moved = run_hexapod(
      "analyze --json --set geometry.plate_separation=460mm "
      "--set geometry.joint_plane_separation=300mm");
  ASSERT_EQ(moved.status, 0) << moved.err;
  // Table 4, figure 6.5: A = 460, A' = 300 mm; legs sqrt(464.3^2 + 300^2).
  EXPECT_NEAR(nlohmann::json::parse(moved.out)["leg_lengths_mm"][0].get<double>(), 552.65, 0.01);
}

TEST(AnalyzeCli, OutWritesEverySeriesAndRefusesToOverwrite) {
  const fs::path dir =
      fs::temp_directory_path() / ("hexapod-analyze-out-" + std::to_string(getpid()));
  fs::remove_all(dir);
  const CommandResult r = run_hexapod("analyze --out " + dir.string());
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* name :
       {"analysis.txt", "analysis.json", "forces_vs_gamma.csv", "resolution_vs_delta0.csv"})
    EXPECT_TRUE(fs::exists(dir / name)) << name;
  const std::string csv = read_file(dir / "forces_vs_gamma.csv");
  EXPECT_NE(csv.find("theta_deg,gamma_deg,F1_per_w"), std::string::npos);
  EXPECT_NE(csv.find("\n90,360,"), std::string::npos);
  const CommandResult again = run_hexapod("analyze --out " + dir.string());
  EXPECT_EQ(again.status, 2);
  EXPECT_NE(again.err.find(" exists: pass --force to replace it, or --out NEWDIR"),
            std::string::npos);
  EXPECT_TRUE(again.out.empty());
  EXPECT_EQ(run_hexapod("analyze --force --out " + dir.string()).status, 0);
  fs::remove_all(dir);
}

TEST(AnalyzeCli, HelpShowsAnExampleAndVersionPrints) {
  const CommandResult help = run_hexapod("analyze --help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("Example: hexapod analyze"), std::string::npos);
  const CommandResult version = run_hexapod("--version");
  EXPECT_EQ(version.status, 0);
  EXPECT_NE(version.out.find("hexapod "), std::string::npos);
}

// --requirements takes the tolerances and the orientation range from a requirement set.
TEST(AnalyzeCli, RequirementsGiveTolerancesAndOrientations) {
  const std::string source = HEXAPOD_SOURCE_DIR;
  const nlohmann::json note = nlohmann::json::parse(run_hexapod("analyze --json").out);
  const CommandResult decam = run_hexapod("analyze --json --requirements " + source +
                                          "/configs/requirements/decam-rfi.yaml");
  ASSERT_EQ(decam.status, 0) << decam.err;
  const nlohmann::json d = nlohmann::json::parse(decam.out);
  // The shipped DECam set has the note's tolerances and orientations: the same steps and forces.
  EXPECT_DOUBLE_EQ(d["steps"]["required_um"].get<double>(), note["steps"]["required_um"]);
  EXPECT_DOUBLE_EQ(d["forces"]["max_abs_per_weight"].get<double>(),
                   note["forces"]["max_abs_per_weight"]);
  EXPECT_NE(d["steps"]["tolerance_source"].get<std::string>().find("decam-rfi.yaml"),
            std::string::npos);
  const CommandResult rubin = run_hexapod(
      "analyze --json " + source + "/configs/rubin-camera-hexapod.yaml --requirements " + source +
      "/configs/requirements/rubin-camera-hexapod.yaml");
  ASSERT_EQ(rubin.status, 0) << rubin.err;
  const nlohmann::json r = nlohmann::json::parse(rubin.out);
  EXPECT_DOUBLE_EQ(r["forces"]["orientation_range_deg"]["theta"][1].get<double>(), 75);
  EXPECT_TRUE(r["steps"]["required_um"].is_null());  // that set gives no tolerances
  EXPECT_TRUE(r["steps"]["limiting_axis"].is_null());
  const CommandResult text =
      run_hexapod("analyze " + source + "/configs/rubin-camera-hexapod.yaml --requirements " +
                  source + "/configs/requirements/rubin-camera-hexapod.yaml");
  EXPECT_NE(text.out.find("no axis has a tolerance"), std::string::npos);
  EXPECT_EQ(text.out.find("inf"), std::string::npos);
  EXPECT_EQ(run_hexapod("analyze --requirements /nonexistent.yaml").status, 2);
}

}  // namespace
}  // namespace hexapod::support::analyze_cli_test
