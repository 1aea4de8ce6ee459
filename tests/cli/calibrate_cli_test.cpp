// `hexapod calibrate` end to end, on data from `hexapod simulate-metrology`: data of an
// as-built configuration 2 over a generous range calibrates to the truth within its reported
// uncertainty, with the residual RMS at the injected noise, and on fresh poses the calibrated
// model's pose error is at noise level while the nominal model's is not; --json carries the keys
// other tools read; bad data and bad options exit 2 naming the place; --out writes a calibrated
// design that check accepts. What should not be believed is said: the poses' quaternion written
// in the wrong order is named, configuration 1's design on configuration 2's data draws the
// plausibility warnings, an unidentifiable calibration exits 1 (0 with --accept-undetermined)
// and its design.yaml says so; --truth gives normalized errors of order 1; a design without
// reference points gives the pose error at the platform frame's origin.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "hexapod/io/metrology_csv.hpp"
#include "hexapod/io/sha256.hpp"
#include "support/run_command.hpp"

namespace hexapod::support::calibrate_cli_test {
namespace {

namespace fs = std::filesystem;

const std::string kSource = HEXAPOD_SOURCE_DIR;
const std::string kDesign = kSource + "/configs/decam-configuration-2.yaml";
const std::string kConfiguration1 = kSource + "/configs/decam-configuration-1.yaml";

fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("hexapod-calibrate-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

// Simulated data: configuration 2 as built with 0.5 mm joint and 1 mm offset errors, 1 um
// reading noise, poses in +-20 mm and +-1 deg.
fs::path simulate(const std::string& name, int poses, int seed, const std::string& extra = "") {
  const fs::path dir = scratch(name);
  const CommandResult r =
      run_hexapod("simulate-metrology " + kDesign + " --poses " + std::to_string(poses) +
                  " --seed " + std::to_string(seed) + extra + " --out " + dir.string());
  EXPECT_EQ(r.status, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("poses of DECam configuration 2 as built (simulated)"), std::string::npos)
      << r.out;
  return dir;
}

TEST(CalibrateCli, RecoversTheTruthAndRemovesThePoseError) {
  // Fresh poses of the same as-built hexapod: the same seed, another pose seed.
  const fs::path fit = simulate("fit", 200, 11),
                 fresh = simulate("fresh", 50, 11, " --pose-seed 12");
  const CommandResult r = run_hexapod("calibrate " + kDesign + " " + (fit / "data.csv").string() +
                                      " --validate " + (fresh / "data.csv").string() + " --json");
  ASSERT_EQ(r.status, 0) << r.err << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  // The injected noise is 1 um: the residual RMS after matches it (within 10 %: 1200 residuals
  // less 42 parameters), and before it is the as-built error, ~mm.
  EXPECT_NEAR(j["residual_rms_mm"]["after"].get<double>(), 1e-3, 1e-4);
  EXPECT_GT(j["residual_rms_mm"]["before"].get<double>(), 0.1);
  ASSERT_EQ(j["base_joints_mm"].size(), 6u);
  ASSERT_EQ(j["base_joints_mm"][0].size(), 3u);
  ASSERT_EQ(j["platform_joints_mm"].size(), 6u);
  ASSERT_EQ(j["offsets_mm"].size(), 6u);
  ASSERT_EQ(j["sigma"]["base_joints_mm"].size(), 6u);
  ASSERT_EQ(j["sigma"]["offsets_mm"].size(), 6u);
  const double calibrated = j["validation"]["pose_error"]["calibrated"]["position_rms_um"];
  const double nominal = j["validation"]["pose_error"]["nominal"]["position_rms_um"];
  EXPECT_LT(calibrated, 20.0) << "at noise level: 1 um readings through the Jacobian";
  EXPECT_GT(nominal, 100 * calibrated);
  fs::remove_all(fit);
  fs::remove_all(fresh);
}

TEST(CalibrateCli, TextReportAndOutputDesign) {
  const fs::path fit = simulate("text", 120, 5);
  const fs::path out = scratch("out");
  const CommandResult r = run_hexapod("calibrate " + kDesign + " " + (fit / "data.csv").string() +
                                      " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err << r.out;
  for (const char* fragment : {"hexapod calibrate: DECam configuration 2", "rms before",
                               "parameter changes from nominal", "offset", " um"})
    EXPECT_NE(r.out.find(fragment), std::string::npos) << fragment << "\n" << r.out;
  // No value is "nan" (the file paths, which the header names, may hold those letters).
  std::string values = r.out;
  for (std::size_t at = values.find(kSource); at != std::string::npos; at = values.find(kSource))
    values.erase(at, kSource.size());
  EXPECT_EQ(values.find("nan"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "design.yaml"));
  EXPECT_TRUE(fs::exists(out / "calibrate.json"));
  EXPECT_NE(read_file(out / "report.md").find("rms before"), std::string::npos);
  const CommandResult analyze = run_hexapod("analyze " + (out / "design.yaml").string());
  EXPECT_EQ(analyze.status, 0) << analyze.err;
  fs::remove_all(fit);
  fs::remove_all(out);
}

// `data` (a simulate-metrology data.csv) rewritten with the orientation as a quaternion in the
// columns qw, qx, qy, qz: its components in the order w, x, y, z, or (wrongly) x, y, z, w.
fs::path as_quaternions(const fs::path& data, bool scalar_last) {
  const io::MetrologyData read = io::read_metrology_file(data.string());
  const fs::path out = data.parent_path() / (scalar_last ? "xyzw.csv" : "wxyz.csv");
  std::ofstream csv(out);
  csv.precision(17);
  csv << "pose_id,x_mm,y_mm,z_mm,qw,qx,qy,qz,L1_mm,L2_mm,L3_mm,L4_mm,L5_mm,L6_mm\n";
  for (const io::MetrologyRow& row : read.rows) {
    const Eigen::Quaterniond q(row.base_T_platform.rotation);
    const Eigen::Vector4d values = scalar_last ? Eigen::Vector4d(q.x(), q.y(), q.z(), q.w())
                                               : Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
    csv << row.pose_id;
    for (int k = 0; k < 3; ++k) csv << "," << row.base_T_platform.translation[k] * 1e3;
    for (int k = 0; k < 4; ++k) csv << "," << values[k];
    for (int i = 0; i < 6; ++i) csv << "," << row.readings[i] * 1e3;
    csv << "\n";
  }
  return out;
}

TEST(CalibrateCli, AQuaternionInTheWrongOrderIsNamed) {
  const fs::path sim = simulate("quaternion", 200, 11);
  const CommandResult right =
      run_hexapod("calibrate " + kDesign + " " + as_quaternions(sim / "data.csv", false).string());
  EXPECT_EQ(right.status, 0) << right.err;
  EXPECT_EQ(right.out.find("WARNING"), std::string::npos) << right.out;
  const CommandResult wrong =
      run_hexapod("calibrate " + kDesign + " " + as_quaternions(sim / "data.csv", true).string());
  // Every leg converges and the data determines every parameter, but the data was read wrongly:
  // the result is not to be believed, exit status 1.
  EXPECT_EQ(wrong.status, 1) << wrong.err;
  const std::size_t named = wrong.out.find(
      "WARNING: read as the quaternion written x, y, z, w in the columns qw, qx, qy, qz");
  EXPECT_NE(named, std::string::npos) << wrong.out;
  EXPECT_LT(named, wrong.out.find("leg-length residuals")) << "before the tables";
  EXPECT_NE(wrong.out.find("WARNING: the nominal model misses the data by "), std::string::npos);
  const CommandResult json = run_hexapod(
      "calibrate " + kDesign + " " + as_quaternions(sim / "data.csv", true).string() + " --json");
  const nlohmann::json j = nlohmann::json::parse(json.out);
  EXPECT_EQ(j["plausibility"]["pose_convention"]["given"], "quaternion_wxyz");
  EXPECT_EQ(j["plausibility"]["pose_convention"]["better"], "quaternion_xyzw");
  EXPECT_LT(
      j["plausibility"]["pose_convention"]["alternatives"][0]["residual_rms_mm"].get<double>(),
      0.1 * j["plausibility"]["nominal_residual"]["rms_mm"].get<double>());
  fs::remove_all(sim);
}

TEST(CalibrateCli, ConfigurationOnesDesignOnConfigurationTwosDataWarns) {
  const fs::path sim = simulate("wrong-design", 120, 5);
  const CommandResult r =
      run_hexapod("calibrate " + kConfiguration1 + " " + (sim / "data.csv").string() + " --json");
  EXPECT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_GT(j["plausibility"]["nominal_residual"]["rms_mm"].get<double>(), 100.0)
      << "the designs differ by about 280 mm";
  EXPECT_EQ(j["plausibility"]["nominal_residual"]["plausible"], false);
  EXPECT_GE(j["plausibility"]["changes"].size(), 30u) << "the joints move by about 100 mm";
  EXPECT_TRUE(j["plausibility"]["pose_convention"]["better"].is_null());
  ASSERT_EQ(j["warnings"].size(), 2u);
  EXPECT_NE(j["warnings"][0].get<std::string>().find("Is the design file the hexapod measured?"),
            std::string::npos);
  const CommandResult text =
      run_hexapod("calibrate " + kConfiguration1 + " " + (sim / "data.csv").string());
  EXPECT_LT(text.out.find("WARNING: the nominal model misses the data by"),
            text.out.find("leg-length residuals"));
  EXPECT_NE(text.out.find("parameters change by more than a machined hexapod can be off"),
            std::string::npos);
  fs::remove_all(sim);
}

TEST(CalibrateCli, AnUnidentifiableCalibrationExitsOneAndItsDesignSaysSo) {
  // A DECam-sized range: the offsets cannot be told from the joints along the legs.
  const fs::path sim = simulate("small", 40, 5, " --translation 1mm --rotation 0.1deg");
  const fs::path out = scratch("small-out");
  const std::string command = "calibrate " + kDesign + " " + (sim / "data.csv").string();
  const CommandResult r = run_hexapod(command + " --out " + out.string());
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_LT(r.out.find("WARNING: the data cannot determine every parameter:"),
            r.out.find("leg-length residuals"));
  const std::string design = read_file(out / "design.yaml");
  const std::string header = design.substr(0, design.find("\nname: "));
  EXPECT_NE(header.find("# This design should not be believed as it stands"), std::string::npos)
      << header;
  EXPECT_NE(header.find("# WARNING: the data cannot determine every parameter:"),
            std::string::npos);
  const CommandResult accepted = run_hexapod(command + " --accept-undetermined --json");
  EXPECT_EQ(accepted.status, 0) << accepted.err;
  EXPECT_EQ(nlohmann::json::parse(accepted.out)["accepted_undetermined"], true);
  // Priors determine every direction: nothing to accept.
  const CommandResult priors = run_hexapod(command + " --joint-prior 1mm --offset-prior 2mm");
  EXPECT_EQ(priors.status, 0) << priors.out;
  EXPECT_EQ(priors.out.find("cannot determine"), std::string::npos);
  fs::remove_all(sim);
  fs::remove_all(out);
}

TEST(CalibrateCli, TheTruthGivesNormalizedErrorsOfOrderOne) {
  const fs::path sim = simulate("truth", 200, 11);
  const fs::path truth = sim / "truth.yaml";
  const CommandResult r = run_hexapod("calibrate " + kDesign + " " + (sim / "data.csv").string() +
                                      " --truth " + truth.string() + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["truth"]["count"], 42);
  // 42 errors, correlated within each leg: their RMS in sigmas within a factor 2 of 1.
  EXPECT_GT(j["truth"]["normalized_rms"].get<double>(), 0.5);
  EXPECT_LT(j["truth"]["normalized_rms"].get<double>(), 2.0);
  EXPECT_LE(j["truth"]["beyond_3_sigma"].get<int>(), 1);
  const nlohmann::json& input = j["provenance"]["inputs"].back();
  EXPECT_EQ(input["role"], "truth");
  EXPECT_EQ(input["path"], truth.string());
  EXPECT_EQ(input["sha256"], io::sha256_hex(read_file(truth)));
  const CommandResult text = run_hexapod(
      "calibrate " + kDesign + " " + (sim / "data.csv").string() + " --truth " + truth.string());
  EXPECT_NE(text.out.find("normalized errors over 42 parameters: rms "), std::string::npos)
      << text.out;
  EXPECT_NE(text.out.find("\ntruth: " + truth.string() + " (sha256 "), std::string::npos);
  const CommandResult missing = run_hexapod(
      "calibrate " + kDesign + " " + (sim / "data.csv").string() + " --truth /nonexistent.yaml");
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("/nonexistent.yaml"), std::string::npos) << missing.err;
  // A truth whose readings count revolutions: its gains cannot be compared with the design's.
  const fs::path rev = sim / "rev-truth.yaml";
  std::ofstream(rev) << read_file(kDesign)
                     << "readings:\n  unit: rev\n  offset: 600 mm\n  gain: 75.69 mm/rev\n";
  const CommandResult units = run_hexapod("calibrate " + kDesign + " " +
                                          (sim / "data.csv").string() + " --truth " + rev.string());
  EXPECT_EQ(units.status, 2);
  EXPECT_NE(units.err.find(rev.string() + ": its readings count revolutions, the design's"),
            std::string::npos)
      << units.err;
  fs::remove_all(sim);
}

TEST(CalibrateCli, WithoutReferencePointsThePoseErrorIsAtThePlatformOrigin) {
  const fs::path fit = simulate("origin", 60, 3),
                 fresh = simulate("origin-fresh", 20, 3, " --pose-seed 4");
  std::string joints = read_file(kSource + "/configs/decam-configuration-2-joints.yaml");
  joints.erase(joints.find("  reference_points:"),
               joints.find("payload:") - joints.find("  reference_points:"));
  const fs::path design = fit / "no-references.yaml";
  std::ofstream(design) << joints;
  const CommandResult r =
      run_hexapod("calibrate " + design.string() + " " + (fit / "data.csv").string() +
                  " --validate " + (fresh / "data.csv").string());
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("pose error at the platform frame's origin through forward kinematics"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("focal plane"), std::string::npos);
  fs::remove_all(fit);
  fs::remove_all(fresh);
}

// A hexapod whose actuators report motor revolutions (75.69 mm/rev): simulate-metrology writes
// the readings in rev, calibrate --fit-gains recovers the drawn gains (their change relative to
// nominal in ppm, within the reported sigma), writes the calibrated design in rev; the same data
// against a design whose readings are lengths is bad input naming both files and the column.
TEST(CalibrateCli, ReadingsInRevolutionsRoundTrip) {
  const fs::path dir = scratch("rev");
  fs::create_directories(dir);
  const fs::path design = dir / "rev.yaml";
  std::ofstream(design) << read_file(kDesign)
                        << "readings:\n  unit: rev\n  offset: 600 mm\n  gain: 75.69 mm/rev\n";
  const fs::path sim = dir / "sim";
  const CommandResult simulated =
      run_hexapod("simulate-metrology " + design.string() +
                  " --poses 200 --seed 21 --gain-error 0.1% --json --out " + sim.string());
  ASSERT_EQ(simulated.status, 0) << simulated.err << simulated.out;
  const nlohmann::json truth = nlohmann::json::parse(simulated.out)["truth"];
  ASSERT_TRUE(truth.contains("reading_gains_mm_per_rev")) << truth.dump();
  const std::string data = (sim / "data.csv").string();
  EXPECT_NE(read_file(data).find(",L1_rev,L2_rev,"), std::string::npos);

  const CommandResult r =
      run_hexapod("calibrate " + design.string() + " " + data + " --fit-gains --json");
  ASSERT_EQ(r.status, 0) << r.err << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (int i = 0; i < 6; ++i) {
    const double truth_mm_per_rev = truth["reading_gains_mm_per_rev"][i];
    const double truth_ppm = (truth_mm_per_rev - 75.69) / 75.69 * 1e6;
    const double sigma_ppm = j["sigma"]["gains_ppm"][i];
    EXPECT_GT(sigma_ppm, 0);
    EXPECT_LT(sigma_ppm, 100) << "a gain error of 0.1 % is measured";
    // Within 4 sigma (1 in 16000 per leg), in ppm and in mm/rev.
    EXPECT_NEAR(j["gain_changes_ppm"][i].get<double>(), truth_ppm, 4 * sigma_ppm) << i + 1;
    EXPECT_NEAR(j["gains_mm_per_rev"][i].get<double>(), truth_mm_per_rev,
                4 * sigma_ppm * 1e-6 * 75.69);
  }
  EXPECT_NEAR(j["residual_rms_mm"]["after"].get<double>(), 1e-3, 1e-4) << "at the 1 um noise";

  const fs::path out = dir / "out";
  const CommandResult text = run_hexapod("calibrate " + design.string() + " " + data +
                                         " --fit-gains --out " + out.string());
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("    offset      gain\n"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("        mm       ppm\n"), std::string::npos) << text.out;
  EXPECT_NE(read_file(out / "design.yaml").find("unit: rev"), std::string::npos);
  const CommandResult check = run_hexapod("analyze " + (out / "design.yaml").string());
  EXPECT_EQ(check.status, 0) << check.err;

  const CommandResult mismatch =
      run_hexapod("calibrate " + kDesign + " " + data + " --out " + (dir / "never").string());
  EXPECT_EQ(mismatch.status, 2) << mismatch.out;
  EXPECT_EQ(mismatch.out, "");
  EXPECT_FALSE(fs::exists(dir / "never"));
  for (const std::string& part :
       {data + ":", "column L1_rev (column 8): readings in rev (revolutions), but the design " +
                        kDesign + " takes lengths (readings.unit mm)"})
    EXPECT_NE(mismatch.err.find(part), std::string::npos) << part << "\n" << mismatch.err;
  fs::remove_all(dir);
}

TEST(CalibrateCli, BadDataAndOptionsExitTwo) {
  const fs::path bad = fs::temp_directory_path() / "hexapod-calibrate-bad.csv";
  std::ofstream(bad) << "x_mm,y_mm,z_mm,rx_deg,ry_deg,rz_deg,L1_mm,L2_mm,L3_mm,L4_mm,L5_mm,L6_mm\n"
                     << "0,0,697,0,0,0,1,2,3,4,5,6\n"
                     << "0,0,697,0,0,zero,1,2,3,4,5,6\n";
  const CommandResult r = run_hexapod("calibrate " + kDesign + " " + bad.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(bad.string() + ":3"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("rz_deg"), std::string::npos) << r.err;
  // Two poses cannot determine seven parameters per leg.
  std::ofstream(bad) << "x_mm,y_mm,z_mm,rx_deg,ry_deg,rz_deg,L1_mm,L2_mm,L3_mm,L4_mm,L5_mm,L6_mm\n"
                     << "0,0,697,0,0,0,1,2,3,4,5,6\n"
                     << "1,0,697,0,0,0,1,2,3,4,5,6\n";
  const CommandResult few = run_hexapod("calibrate " + kDesign + " " + bad.string());
  EXPECT_EQ(few.status, 2) << few.out;
  EXPECT_NE(few.err.find(bad.string()), std::string::npos) << few.err;
  const CommandResult hold =
      run_hexapod("calibrate " + kDesign + " " + bad.string() + " --hold 7.offset");
  EXPECT_EQ(hold.status, 2);
  EXPECT_NE(hold.err.find("--hold 7.offset"), std::string::npos) << hold.err;
  for (const char* change : {"0mm", "-1mm", "5deg"}) {
    const CommandResult plausible =
        run_hexapod("calibrate " + kDesign + " " + bad.string() + " --plausible-change " + change);
    EXPECT_EQ(plausible.status, 2) << change;
    EXPECT_NE(plausible.err.find(std::string("--plausible-change ") + change), std::string::npos)
        << plausible.err;
  }
  fs::remove(bad);
}

}  // namespace
}  // namespace hexapod::support::calibrate_cli_test
