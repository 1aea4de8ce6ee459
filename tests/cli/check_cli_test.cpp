// `hexapod check` end to end: the default (configuration 2 against the DECam RFI), the
// exit statuses, the JSON, bad requirement files, and --out with report.md and a report.html that a
// real browser renders with its verdict and every figure.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "support/browser.hpp"
#include "support/run_command.hpp"

namespace hexapod::support::check_cli_test {
namespace {

namespace fs = std::filesystem;

const std::string kSource = HEXAPOD_SOURCE_DIR;
const std::string kRubin = kSource + "/configs/rubin-camera-hexapod.yaml --requirements " +
                           kSource + "/configs/requirements/rubin-camera-hexapod.yaml";

TEST(CheckCli, DefaultIsConfiguration2AgainstTheDecamRfi) {
  const CommandResult r = run_hexapod("check");
  ASSERT_EQ(r.status, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("DECam configuration 2 against DECam RFI"), std::string::npos);
  EXPECT_NE(r.out.find("PASS: DECam configuration 2 meets all"), std::string::npos);
  for (const char* id : {"resolution.theta_x", "load", "range.box", "stroke", "joint_angle",
                         "clearance", "conditioning", "correction.x", "focus_move.z", "first_mode"})
    EXPECT_NE(r.out.find(id), std::string::npos) << id;
  EXPECT_EQ(r.out.find("nan"), std::string::npos);
  EXPECT_EQ(r.out.find("inf"), std::string::npos);
}

TEST(CheckCli, AFailingRequirementExitsOne) {
  const CommandResult r = run_hexapod("check " + kRubin);
  EXPECT_EQ(r.status, 1) << r.err;
  // The controller's per-axis limits each fit the stroke, but not all together.
  EXPECT_NE(r.out.find("FAIL: Rubin Observatory camera hexapod fails"), std::string::npos);
  EXPECT_NE(r.out.find("range.box"), std::string::npos);
  const CommandResult tight = run_hexapod("check --set payload.mass=30000kg");
  EXPECT_EQ(tight.status, 1);
  EXPECT_NE(tight.out.find("FAIL"), std::string::npos);
}

TEST(CheckCli, JsonHasTheVerdictAndEveryRequirement) {
  const CommandResult r = run_hexapod("check --json " + kRubin);
  ASSERT_EQ(r.status, 1) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["verdict"], "fail");
  ASSERT_FALSE(j["requirements"].empty());
  bool box_failed = false;
  for (const nlohmann::json& row : j["requirements"]) {
    for (const char* key : {"id", "required", "achieved", "unit", "margin", "pass"})
      EXPECT_TRUE(row.contains(key)) << key;
    const double margin = row["margin"].get<double>();
    EXPECT_EQ(row["pass"].get<bool>(), margin >= 0) << row["id"];
    const std::string id = row["id"];
    if (id.starts_with("range.") && id != "range.box") {
      EXPECT_TRUE(row["pass"].get<bool>()) << id;  // each axis alone fits
    }
    if (id == "range.box") box_failed = !row["pass"].get<bool>();
    if (id == "stroke") {
      EXPECT_EQ(row["unit"], "mm");
    }
  }
  EXPECT_TRUE(box_failed);
  EXPECT_LT(j["range_of_motion"]["largest_scale"]["box"].get<double>(), 1);
  EXPECT_FALSE(j["range_of_motion"]["largest_scale_capped"]["box"].get<bool>());
  EXPECT_TRUE(j["range_of_motion"]["largest_scale_capped"]["theta_z"].get<bool>());
  const nlohmann::json pass = nlohmann::json::parse(run_hexapod("check --json").out);
  EXPECT_EQ(pass["verdict"], "pass");
}

// The same design written as 12 explicit joints (rounded to 1 nm) checks the same, row by row.
TEST(CheckCli, ExplicitJointsCheckAsTheRings) {
  const nlohmann::json rings = nlohmann::json::parse(run_hexapod("check --json").out);
  const CommandResult r =
      run_hexapod("check --json " + kSource + "/configs/decam-configuration-2-joints.yaml");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json joints = nlohmann::json::parse(r.out);
  ASSERT_EQ(rings["requirements"].size(), joints["requirements"].size());
  // 1 nm of joint rounding moves a value by ~1e-9 of the ~1 m lever arms; the range scales are
  // found by bisection to 1e-4.
  constexpr double kRelative = 1e-6, kScaleTolerance = 2e-4;
  for (std::size_t k = 0; k < rings["requirements"].size(); ++k) {
    const nlohmann::json& a = rings["requirements"][k];
    const nlohmann::json& b = joints["requirements"][k];
    ASSERT_EQ(a["id"], b["id"]);
    const double x = a["achieved"].get<double>(), y = b["achieved"].get<double>();
    const std::string id = a["id"];
    const double tolerance = id.starts_with("range.") ? kScaleTolerance : kRelative * std::abs(x);
    EXPECT_NEAR(x, y, tolerance + 1e-12) << id;
    EXPECT_EQ(a["pass"], b["pass"]) << id;
  }
}

TEST(CheckCli, BadRequirementsExitTwoNamingThePlace) {
  const fs::path dir =
      fs::temp_directory_path() / ("hexapod-check-bad-" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / "bad.yaml";
  std::ofstream(file) << "name: bad\ntolerances:\n  source: rfi\n  basis: b\n  x: 25\n";
  const CommandResult r = run_hexapod("check --requirements " + file.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find(file.string() + ":5:6: tolerances.x"), std::string::npos) << r.err;
  const CommandResult missing = run_hexapod("check --requirements " + (dir / "no.yaml").string());
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("cannot open"), std::string::npos);
  // A requirement that needs design data the design does not give.
  std::ofstream(file)
      << "name: modes\nfirst_mode: {source: assumption, basis: b, min_frequency: 10 Hz}\n";
  const CommandResult no_legs = run_hexapod(
      "check " + kSource + "/configs/rubin-camera-hexapod.yaml --requirements " + file.string());
  EXPECT_EQ(no_legs.status, 2);
  EXPECT_NE(no_legs.err.find("first_mode requirement needs"), std::string::npos) << no_legs.err;
  EXPECT_TRUE(no_legs.out.empty());
  fs::remove_all(dir);
}

TEST(CheckCli, OutWritesTheReportAndABrowserRendersIt) {
  const fs::path out =
      fs::temp_directory_path() / ("hexapod-check-out-" + std::to_string(getpid()));
  fs::remove_all(out);
  const CommandResult r = run_hexapod("check --samples 200 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* name : {"report.md", "report.html", "check.json", "check.txt"})
    EXPECT_TRUE(fs::exists(out / name)) << name;
  const std::string markdown = read_file(out / "report.md");
  EXPECT_NE(markdown.find("**PASS: DECam configuration 2"), std::string::npos);
  EXPECT_EQ(run_hexapod("check --out " + out.string()).status, 2);  // not overwritten
  HEXAPOD_SKIP_OR_FAIL_WITHOUT_BROWSER();
  const BrowserResult page = open_in_browser(out / "report.html");
  ASSERT_TRUE(page.loaded) << page.error;
  EXPECT_NE(page.text.find("PASS: DECam configuration 2 meets all"), std::string::npos);
  ASSERT_EQ(page.images.size(), 4u);  // legs, scales, Figure 3, Figure 8
  for (const BrowserImage& image : page.images) {
    EXPECT_TRUE(image.complete) << image.alt;
    EXPECT_GT(image.natural_width, 0) << image.alt;
    EXPECT_GT(image.natural_height, 0) << image.alt;
  }
  fs::remove_all(out);
}

}  // namespace
}  // namespace hexapod::support::check_cli_test
