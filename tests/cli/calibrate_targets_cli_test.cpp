// `hexapod simulate-metrology --targets` and `hexapod calibrate` on its laser-tracker data, end to
// end: the target form and its survey are written; calibrate tells the form by the header, fits
// the bundle with the survey or estimating the targets, validates on fresh tracker data, reports
// the targets (text and JSON) and writes its results; the pose form's frames reach truth.yaml;
// every bad input exits 2 naming the file or option and writes nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "support/run_command.hpp"

namespace hexapod::support::calibrate_targets_cli_test {
namespace {

namespace fs = std::filesystem;

const std::string kDesign = std::string(HEXAPOD_SOURCE_DIR) + "/configs/decam-configuration-2.yaml";
const std::string kTracker = "--tracker-frame '2000 mm, -500 mm, 300 mm, 0.5 deg, -1 deg, 30 deg'";

fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("hexapod-targets-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

fs::path simulated(const std::string& name, const std::string& options) {
  const fs::path dir = scratch(name);
  const CommandResult r =
      run_hexapod("simulate-metrology " + kDesign + " " + options + " --out " + dir.string());
  EXPECT_EQ(r.status, 0) << r.err << r.out;
  return dir;
}

::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "'\ndoes not contain\n'" << part << "'";
}

TEST(CalibrateTargetsCli, SimulatesTrackerDataAndCalibratesFromIt) {
  const fs::path data =
      simulated("data", "--poses 120 --seed 3 --targets 4 --base-targets 3 " + kTracker);
  const fs::path fresh = simulated(
      "fresh", "--poses 30 --seed 3 --pose-seed 8 --targets 4 --base-targets 3 " + kTracker);
  EXPECT_TRUE(Contains(read_file(data / "data.csv"), "\npose_id,T1_x_mm,T1_y_mm,T1_z_mm,T2_x_mm,"));
  EXPECT_TRUE(Contains(read_file(data / "truth.yaml"),
                       "# frames (truth; x, y, z, rx, ry, rz with R = Rx Ry Rz): base_T_tracker "
                       "2000 mm, -500 mm, 300 mm, 0.5 deg, -1 deg, 30 deg\n"));
  EXPECT_TRUE(Contains(read_file(data / "targets.yaml"), "\nbase_targets:\n  B1: ["));
  const fs::path out = scratch("out");
  const std::string calibrate = "calibrate " + kDesign + " " + (data / "data.csv").string() +
                                " --targets " + (data / "targets.yaml").string() + " --validate " +
                                (fresh / "data.csv").string();
  const CommandResult text = run_hexapod(calibrate + " --out " + out.string());
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_TRUE(Contains(text.out,
                       "laser-tracker targets: 4 on the platform, 3 on the base, "
                       "positions from the survey"));
  EXPECT_TRUE(Contains(text.out, "fixed by the base targets"));
  EXPECT_TRUE(Contains(text.out, "validation on "));
  EXPECT_TRUE(Contains(text.out, "survey: " + (data / "targets.yaml").string()));
  EXPECT_TRUE(fs::exists(out / "design.yaml"));
  EXPECT_TRUE(Contains(read_file(out / "calibrate.txt"), "laser-tracker targets:"));
  EXPECT_EQ(run_hexapod("analyze " + (out / "design.yaml").string()).status, 0);

  const CommandResult json = run_hexapod(calibrate + " --json");
  ASSERT_EQ(json.status, 0) << json.err;
  const nlohmann::json j = nlohmann::json::parse(json.out);
  const nlohmann::json& t = j["targets"];
  EXPECT_EQ(t["platform_targets"].size(), 4u);
  EXPECT_EQ(t["base_targets"].size(), 3u);
  EXPECT_TRUE(t["moved_targets"].empty());
  EXPECT_TRUE(t["tracker_frame"]["from_base_targets"].get<bool>());
  // The frame, fixed by base targets, is the simulated truth to within five of its sigmas (a few
  // micrometres).
  const double truth_mm[] = {2000.0, -500.0, 300.0};
  for (int a = 0; a < 3; ++a)
    EXPECT_NEAR(t["tracker_frame"]["position_mm"][a].get<double>(), truth_mm[a],
                5 * t["tracker_frame"]["sigma_position_um"][a].get<double>() * 1e-3)
        << a;
  EXPECT_EQ(t["poses"].size(), 120u);
  EXPECT_EQ(j["validation"]["legs"].size(), 6u);
  // The calibrated model explains fresh data far better than the nominal one.
  EXPECT_LT(j["validation"]["legs"][0]["rms_calibrated_mm"].get<double>(),
            0.2 * j["validation"]["legs"][0]["rms_nominal_mm"].get<double>());
  fs::remove_all(out);
  fs::remove_all(data);
  fs::remove_all(fresh);
}

TEST(CalibrateTargetsCli, EstimatesTheTargetsWithoutASurvey) {
  const fs::path data = simulated("estimated", "--poses 80 --targets 5 " + kTracker);
  const CommandResult r = run_hexapod("calibrate " + kDesign + " " + (data / "data.csv").string());
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, "laser-tracker targets: 5 on the platform, positions estimated;"));
  EXPECT_TRUE(Contains(r.out, "the targets' positions as estimated (platform frame"));
  EXPECT_TRUE(Contains(r.out, "bundle: 543 unknowns (12 of them the gauge)"));
  fs::remove_all(data);
}

TEST(CalibrateTargetsCli, PoseFormFramesReachTheTruth) {
  const std::string frames =
      "--metrology-frame '12 mm, -5 mm, 30 mm, 0.2 deg, -0.1 deg, 0.5 deg' --measured-frame '0 "
      "mm, 0 mm, 100 mm, 0 deg, 0 deg, 90 deg'";
  const fs::path framed = simulated("framed", "--poses 5 " + frames);
  const fs::path plain = simulated("plain", "--poses 5");
  const std::string truth = read_file(framed / "truth.yaml");
  EXPECT_TRUE(Contains(truth,
                       "# frames (truth; x, y, z, rx, ry, rz with R = Rx Ry Rz): "
                       "base_T_metrology 12 mm, -5 mm, 30 mm, 0.2 deg, -0.1 deg, 0.5 deg; "
                       "platform_T_measured 0 mm, 0 mm, 100 mm, 0 deg, 0 deg, 90 deg\n"));
  EXPECT_NE(read_file(framed / "data.csv").substr(read_file(framed / "data.csv").find("\nP1,")),
            read_file(plain / "data.csv").substr(read_file(plain / "data.csv").find("\nP1,")));
  fs::remove_all(framed);
  fs::remove_all(plain);
}

void expect_bad(const std::string& arguments, const std::string& fragment, const fs::path& out) {
  const CommandResult r = run_hexapod(arguments + " --out " + out.string());
  EXPECT_EQ(r.status, 2) << arguments << "\n" << r.out << r.err;
  EXPECT_TRUE(Contains(r.err, fragment)) << arguments;
  EXPECT_EQ(r.out, "") << arguments;
  EXPECT_FALSE(fs::exists(out)) << arguments;
}

TEST(CalibrateTargetsCli, BadInputExitsTwoNamingThePlace) {
  const fs::path data = simulated("bad", "--poses 20 --targets 4 --base-targets 3");
  const fs::path poses = simulated("poses", "--poses 20");
  const fs::path out = scratch("never");
  const std::string csv = (data / "data.csv").string(), survey = (data / "targets.yaml").string();
  const std::string calibrate = "calibrate " + kDesign + " ";
  expect_bad(calibrate + (poses / "data.csv").string() + " --targets " + survey,
             "--targets " + survey + ": " + (poses / "data.csv").string() +
                 " gives measured poses, not sighted targets",
             out);
  expect_bad(calibrate + csv,
             csv +
                 ": the data sights 3 base targets (B1 to B3), whose positions in the base "
                 "frame a survey gives",
             out);
  expect_bad(
      calibrate + csv + " --targets " + survey + " --validate " + (poses / "data.csv").string(),
      "--validate takes data of the form of", out);
  expect_bad(calibrate + csv + " --targets " + survey + " --target-noise 0um",
             csv + ": calibrate: the target noise must be positive", out);
  const fs::path bad_survey = scratch("survey.yaml");
  { std::ofstream(bad_survey) << "platform_targets:\n  T1: [1 mm, 2 mm]\n"; }
  expect_bad(calibrate + csv + " --targets " + bad_survey.string(),
             bad_survey.string() + ":2:7: platform_targets.T1: expected 3 lengths", out);
  fs::remove(bad_survey);

  const std::string simulate = "simulate-metrology " + kDesign + " ";
  expect_bad(simulate + "--targets 2", "--targets 2: a pose needs at least three targets", out);
  expect_bad(simulate + "--tracker-frame '1 m, 0 m, 0 m, 0 deg, 0 deg, 0 deg'",
             "--tracker-frame: the tracker frame is for the target form", out);
  expect_bad(simulate + "--targets 4 --metrology-frame '1 m, 0 m, 0 m, 0 deg, 0 deg, 0 deg'",
             "--metrology-frame: a frame of the pose form", out);
  expect_bad(simulate + "--targets 4 --tracker-frame '1 m, 0 m, 0 m'",
             "--tracker-frame \"1 m, 0 m, 0 m\": expected six comma-separated values", out);
  expect_bad(simulate + "--targets 4 --survey " + survey,
             "--targets and --survey: give one of them", out);
  expect_bad(simulate + "--targets 4 --position-noise 5um",
             "--position-noise and --angle-noise are the pose form's", out);
  fs::remove_all(data);
  fs::remove_all(poses);
}

// Readings in motor revolutions: simulate-metrology writes them as L1_rev.., the bundle fits the
// gains as ratios (their changes in ppm) and agrees with the truth; the data against a design of
// length readings is bad input naming the column; a design for another hexapod (configuration 1)
// is implausible at the poses the targets give; --fit-frames has no meaning here.
TEST(CalibrateTargetsCli, ReadingsInRevolutionsAndPlausibility) {
  const fs::path dir = scratch("rev");
  fs::create_directories(dir);
  const fs::path design = dir / "rev.yaml";
  std::ofstream(design) << read_file(kDesign)
                        << "readings:\n  unit: rev\n  offset: 600 mm\n  gain: 75.69 mm/rev\n";
  const std::string targets = " --targets 4 --base-targets 3 " + kTracker;
  const fs::path sim = dir / "sim";
  ASSERT_EQ(run_hexapod("simulate-metrology " + design.string() + " --poses 120 --seed 21 " +
                        "--gain-error 0.1%" + targets + " --out " + sim.string())
                .status,
            0);
  const std::string csv = (sim / "data.csv").string(), survey = (sim / "targets.yaml").string();
  EXPECT_TRUE(Contains(read_file(csv), ",L1_rev,L2_rev,L3_rev,L4_rev,L5_rev,L6_rev,weight\n"));
  const CommandResult fit =
      run_hexapod("calibrate " + design.string() + " " + csv + " --targets " + survey +
                  " --fit-gains --json --truth " + (sim / "truth.yaml").string());
  ASSERT_EQ(fit.status, 0) << fit.err << fit.out;
  const nlohmann::json j = nlohmann::json::parse(fit.out);
  ASSERT_TRUE(j.contains("gains_mm_per_rev")) << fit.out;
  ASSERT_TRUE(j.contains("gain_changes_ppm")) << fit.out;
  // 48 normalized errors: their RMS is 1 +- 0.1 for a right fit and sigmas; 1.5 is 5 standard
  // deviations out, and an absolute gain mistaken for a ratio would be off by orders.
  EXPECT_LT(j["truth"]["normalized_rms"].get<double>(), 1.5) << j["truth"].dump();
  EXPECT_EQ(j["truth"]["count"].get<int>(), 48);
  EXPECT_TRUE(j["plausibility"]["nominal_residual"]["plausible"].get<bool>());
  EXPECT_TRUE(j["plausibility"]["pose_convention"].is_null());

  const fs::path out = dir / "never";
  const CommandResult lengths = run_hexapod("calibrate " + kDesign + " " + csv + " --targets " +
                                            survey + " --out " + out.string());
  EXPECT_EQ(lengths.status, 2);
  EXPECT_TRUE(Contains(lengths.err, csv + ":"));
  EXPECT_TRUE(Contains(lengths.err, ": column L1_rev (column "));
  EXPECT_TRUE(Contains(lengths.err, "readings in rev (revolutions), but the design " + kDesign));
  EXPECT_FALSE(fs::exists(out));
  const CommandResult frames = run_hexapod("calibrate " + design.string() + " " + csv +
                                           " --targets " + survey + " --fit-frames");
  EXPECT_EQ(frames.status, 2);
  EXPECT_TRUE(Contains(frames.err, "--fit-frames: " + csv + " sights targets"));

  // Configuration 2's hexapod measured, configuration 1's design given.
  const fs::path other = simulated("other", "--poses 60 --seed 4" + targets);
  const std::string config1 =
      std::string(HEXAPOD_SOURCE_DIR) + "/configs/decam-configuration-1.yaml";
  const CommandResult wrong =
      run_hexapod("calibrate " + config1 + " " + (other / "data.csv").string() + " --targets " +
                  (other / "targets.yaml").string());
  EXPECT_TRUE(Contains(wrong.out, "RMS at the poses the targets give")) << wrong.out;
  fs::remove_all(dir);
  fs::remove_all(other);
}

}  // namespace
}  // namespace hexapod::support::calibrate_targets_cli_test
