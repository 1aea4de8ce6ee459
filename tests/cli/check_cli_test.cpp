// `hexapod check` end to end: the default (configuration 2 against the DECam RFI), the
// exit statuses, the JSON, bad requirement files, and --out with report.md and a report.html that a
// real browser renders with its verdict and every figure.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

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
  EXPECT_NE(r.out.find("PASS: all 27 requirements pass"), std::string::npos);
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
  EXPECT_NE(r.out.find("FAIL: 2 requirements fail, 7 pass\n  fail: range.box, stroke\n"),
            std::string::npos)
      << r.out;
  const CommandResult tight = run_hexapod("check --set payload.mass=30000kg");
  EXPECT_EQ(tight.status, 1);
  EXPECT_NE(tight.out.find("FAIL"), std::string::npos);
}

// One cause counts once: a payload whose weight the nominal pose cannot carry fails the load, and
// the range rows are not evaluated because of it, each saying so.
TEST(CheckCli, ARequirementFailingAtTheNominalPoseIsOneCause) {
  const CommandResult r = run_hexapod("check --set payload.mass=4500kg");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(
      r.out.find("FAIL: 1 requirement fails, 6 not evaluated because of it, 20 pass\n"
                 "  fail: load\n"
                 "  not evaluated because the actuator load fails at the nominal pose (load): "
                 "range.x,"),
      std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("NOT EVALUATED\n    not evaluated: the actuator load fails at the nominal "
                       "pose (load)\n"),
            std::string::npos)
      << r.out;
  const CommandResult one =
      run_hexapod("check --json " + kSource + "/configs/decam-configuration-1.yaml");
  EXPECT_EQ(one.status, 1);
  const nlohmann::json j = nlohmann::json::parse(one.out);
  int failed = 0, not_evaluated = 0;
  for (const nlohmann::json& row : j["requirements"]) {
    if (row["status"] == "fail") ++failed;
    if (row["status"] != "not_evaluated") continue;
    ++not_evaluated;
    EXPECT_EQ(row["not_evaluated_because"],
              "the leg clearance fails at the nominal pose (clearance)");
    EXPECT_TRUE(row["achieved"].is_null());
  }
  EXPECT_EQ(failed, 2);  // resolution.theta_x and clearance
  EXPECT_EQ(not_evaluated, 6);
}

// A design without a legs block: the elastic rows are not evaluated, everything else is checked,
// and the verdict is fail or incomplete (exit 1), never an input error.
TEST(CheckCli, MissingDesignDataLeavesOnlyItsRowsUnevaluated) {
  const CommandResult r = run_hexapod("check " + kSource + "/configs/rubin-camera-hexapod.yaml");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_NE(r.out.find("not evaluated because the design has no legs block: correction.x,"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("\nresolution.theta_x "), std::string::npos) << "the rest is checked";
  const nlohmann::json j = nlohmann::json::parse(
      run_hexapod("check --json " + kSource + "/configs/rubin-camera-hexapod.yaml").out);
  for (const nlohmann::json& row : j["requirements"]) {
    const std::string id = row["id"];
    const bool elastic = id.starts_with("correction.") || id.starts_with("focus_move.") ||
                         id.starts_with("deflection.") || id == "first_mode";
    // The rest is evaluated, or not because of another row (the range, after the load).
    const bool for_legs = row["not_evaluated_because"] == "the design has no legs block";
    EXPECT_EQ(for_legs, elastic) << id;
    if (elastic) {
      EXPECT_EQ(row["status"], "not_evaluated") << id;
    }
  }
}

// No line of check's output is wider than 100 columns, for the default design, configuration 1
// (with its failures) and the Rubin design (no legs block), against their requirement sets.
TEST(CheckCli, EveryLineFitsOneHundredColumns) {
  for (const std::string& args : {std::string(""), kSource + "/configs/decam-configuration-1.yaml",
                                  kSource + "/configs/rubin-camera-hexapod.yaml", kRubin}) {
    const CommandResult r = run_hexapod("check " + args);
    ASSERT_NE(r.status, 2) << args << r.err;
    std::istringstream lines(r.out);
    for (std::string line; std::getline(lines, line);)
      EXPECT_LE(line.size(), 100u) << args << ": " << line;
  }
}

TEST(CheckCli, JsonHasTheVerdictAndEveryRequirement) {
  const CommandResult r = run_hexapod("check --json " + kRubin);
  ASSERT_EQ(r.status, 1) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["verdict"], "fail");
  ASSERT_FALSE(j["requirements"].empty());
  bool box_failed = false;
  for (const nlohmann::json& row : j["requirements"]) {
    for (const char* key :
         {"id", "required", "achieved", "unit", "margin", "status", "not_evaluated_because"})
      EXPECT_TRUE(row.contains(key)) << key;
    const double margin = row["margin"].get<double>();
    EXPECT_EQ(row["status"], margin >= 0 ? "pass" : "fail") << row["id"];
    EXPECT_TRUE(row["not_evaluated_because"].is_null());
    const std::string id = row["id"];
    if (id.starts_with("range.") && id != "range.box") {
      EXPECT_EQ(row["status"], "pass") << id;  // each axis alone fits
    }
    if (id == "range.box") box_failed = row["status"] == "fail";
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
    EXPECT_EQ(a["status"], b["status"]) << id;
  }
}

// A joints design without reference points: analyze and check each say once where they are.
TEST(CheckCli, ADesignWithoutReferencePointsIsSaidOnce) {
  std::string joints = read_file(kSource + "/configs/decam-configuration-2-joints.yaml");
  const std::size_t at = joints.find("  reference_points:");
  joints.erase(at, joints.find("payload:") - at);
  const fs::path design =
      fs::temp_directory_path() / ("hexapod-no-references-" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(design) << joints;
  for (const std::string command : {"check ", "analyze "}) {
    const CommandResult r = run_hexapod(command + design.string());
    EXPECT_LE(r.status, 1) << command << r.err;
    const std::size_t note = r.out.find("reference points: the design gives none");
    EXPECT_NE(note, std::string::npos) << command << r.out;
    EXPECT_EQ(r.out.find("reference points:", note + 1), std::string::npos) << command;
  }
  fs::remove(design);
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
  // A requirement that needs design data the design does not give: not evaluated, incomplete.
  std::ofstream(file)
      << "name: modes\nfirst_mode: {source: assumption, basis: b, min_frequency: 10 Hz}\n";
  const CommandResult no_legs = run_hexapod(
      "check " + kSource + "/configs/rubin-camera-hexapod.yaml --requirements " + file.string());
  EXPECT_EQ(no_legs.status, 1) << no_legs.err;
  EXPECT_NE(no_legs.out.find("INCOMPLETE: 1 not evaluated for missing design data, 0 pass\n"),
            std::string::npos)
      << no_legs.out;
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
  EXPECT_NE(markdown.find("**PASS: all 27 requirements pass**"), std::string::npos);
  EXPECT_EQ(run_hexapod("check --out " + out.string()).status, 2);  // not overwritten
  HEXAPOD_SKIP_OR_FAIL_WITHOUT_BROWSER();
  const BrowserResult page = open_in_browser(out / "report.html");
  ASSERT_TRUE(page.loaded) << page.error;
  EXPECT_NE(page.text.find("PASS: all 27 requirements pass"), std::string::npos);
  ASSERT_EQ(page.images.size(), 6u);  // Figures 1 and 2, legs, scales, Figure 3, Figure 8
  for (const BrowserImage& image : page.images) {
    EXPECT_TRUE(image.complete) << image.alt;
    EXPECT_GT(image.natural_width, 0) << image.alt;
    EXPECT_GT(image.natural_height, 0) << image.alt;
  }
  fs::remove_all(out);
}

}  // namespace
}  // namespace hexapod::support::check_cli_test
