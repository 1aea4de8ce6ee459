// `hexapod calibrate --fit-frames` end to end, on data simulate-metrology writes in an
// instrument's frames (--metrology-frame, --measured-frame): the fitted frames are the simulated
// ones, and the joints the as-built ones, in the fit's gauge, within five of their reported
// sigmas (with an RMS in sigmas near 1); the residuals and the validation pose error are at the
// noise; the nominal residual through the fitted frames is plausible. The same data without
// --fit-frames: the joints absorb the frames (the residuals are the same), the nominal residual
// and the joints' changes draw the plausibility warnings, which name --fit-frames, and the exit
// status stays 0 (an implausible residual is a warning). Readings in motor revolutions with the
// gains fitted: the frames and joints agree as well, and the gains' changes in ppm are the drawn
// ones within five sigmas.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hexapod/core/rigid_fit.hpp"
#include "hexapod/core/rotation.hpp"
#include "hexapod/core/units.hpp"
#include "hexapod/io/design_loader.hpp"
#include "support/run_command.hpp"

namespace hexapod::support::calibrate_frames_cli_test {
namespace {

namespace fs = std::filesystem;

const std::string kSource = HEXAPOD_SOURCE_DIR;
const std::string kDesign = kSource + "/configs/decam-configuration-2.yaml";
const std::string kRevDesign = kSource + "/configs/decam-configuration-2-rev.yaml";

// A tracker set up 30 mm off and turned by half a degree; a target nest 100 mm above the motion
// plate, turned by 90 deg about the platform's z.
const std::string kFrames =
    " --metrology-frame '12 mm, -5 mm, 30 mm, 0.2 deg, -0.1 deg, 0.5 deg'"
    " --measured-frame '0 mm, 0 mm, 100 mm, 0 deg, 0 deg, 90 deg'";

// The fit agrees with the truth when every fitted frame and joint coordinate is within kSigmas
// of its reported sigma and their RMS in sigmas is below kRmsSigmas. If the sigmas are right,
// each error over its sigma is N(0, 1): |z| > 5 has probability 5.7e-7 (3e-5 over the 48
// coordinates); the mean of the 48 z^2 is chi-square over 48 and exceeds 1.5^2 with probability
// 1.6e-6 for independent errors, 4e-4 were the correlations within a leg to halve the degrees of
// freedom. The as-built truth not carried into the fit's gauge misses the second bound (an RMS
// of 1.8 on these data, every error still below 4 sigmas).
constexpr double kSigmas = 5, kRmsSigmas = 1.5;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() /
                       ("hexapod-calibrate-frames-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

// simulate-metrology of `design` in the frames, its --json (the truth) parsed.
nlohmann::json simulate(const std::string& design, const fs::path& dir, const std::string& extra) {
  const CommandResult r = run_hexapod("simulate-metrology " + design + kFrames + extra +
                                      " --json --out " + dir.string());
  EXPECT_EQ(r.status, 0) << r.err << r.out;
  return nlohmann::json::parse(r.out);
}

// A frame from the JSON: position_mm (or translation_mm) and rotation_deg, R = Rx Ry Rz.
Pose<double> frame_from_json(const nlohmann::json& frame, const char* position_key) {
  const nlohmann::json& t = frame[position_key];
  const nlohmann::json& r = frame["rotation_deg"];
  return {tip_tilt_twist(r[0].get<double>() * units::kDeg, r[1].get<double>() * units::kDeg,
                         r[2].get<double>() * units::kDeg),
          Vec3<double>(t[0].get<double>(), t[1].get<double>(), t[2].get<double>()) * units::kMm};
}

std::vector<Vec3<double>> points(const std::array<Vec3<double>, kLegs>& p) {
  return {p.begin(), p.end()};
}

// The simulated frames in the fit's gauge (docs/calibration.md, "The gauge"): the leg lengths
// cannot tell the base frame from a rigid motion of every base joint, so the fit moves its base
// joints onto the nominal ones by their best rigid motion and the metrology frame with them (the
// platform side the same way). The true frames in that gauge are the simulated ones carried by
// the as-built joints' best rigid motion onto the nominal joints: some tenths of a millimetre and
// of a milliradian for 0.5 mm joint errors, which no leg-length data can see.
struct GaugedTruth {
  Pose<double> base_T_metrology, platform_T_measured;
  std::array<Vec3<double>, kLegs> a_base, b_platform;  // the as-built joints carried along
};

GaugedTruth gauged_truth(const nlohmann::json& simulated, const fs::path& truth_yaml,
                         const std::string& nominal_design) {
  const Design truth = io::load_design_file(truth_yaml.string());
  const Design nominal = io::load_design_file(nominal_design);
  const Pose<double> g = *rigid_fit(points(truth.geometry.a_base), points(nominal.geometry.a_base));
  const Pose<double> h =
      *rigid_fit(points(truth.geometry.b_platform), points(nominal.geometry.b_platform));
  const nlohmann::json& frames = simulated["truth"]["frames"];
  GaugedTruth out{g * frame_from_json(frames["base_T_metrology"], "position_mm"),
                  h * frame_from_json(frames["platform_T_measured"], "position_mm"),
                  {},
                  {}};
  for (int i = 0; i < kLegs; ++i) {
    out.a_base[i] = g * truth.geometry.a_base[i];
    out.b_platform[i] = h * truth.geometry.b_platform[i];
  }
  return out;
}

// Each of the fitted frames' twelve coordinates minus the truth, over its reported sigma: the
// translation's per axis, the rotation's as the small rotation R_fit R_truth^T about x, y, z.
std::vector<double> frame_errors_in_sigmas(const nlohmann::json& fitted, const GaugedTruth& truth) {
  std::vector<double> errors;
  for (const auto& [key, true_frame] : {std::pair{"base", truth.base_T_metrology},
                                        std::pair{"platform", truth.platform_T_measured}}) {
    const nlohmann::json& f = fitted[key];
    const Pose<double> fit = frame_from_json(f, "translation_mm");
    const Vec3<double> dt = fit.translation - true_frame.translation;
    const Eigen::AngleAxisd turn(Mat3<double>(fit.rotation * true_frame.rotation.transpose()));
    const Vec3<double> dr = turn.angle() * turn.axis();
    for (int j = 0; j < 3; ++j)
      errors.push_back(dt[j] / (f["sigma"]["translation_mm"][j].get<double>() * units::kMm));
    for (int j = 0; j < 3; ++j)
      errors.push_back(dr[j] / (f["sigma"]["rotation_deg"][j].get<double>() * units::kDeg));
  }
  return errors;
}

// The fitted joints minus the truth's, over their reported sigmas, x y z of each leg's a_i then
// b_i.
std::vector<double> joint_errors_in_sigmas(const nlohmann::json& calibration,
                                           const GaugedTruth& truth) {
  std::vector<double> errors;
  for (const auto& [key, joints] : {std::pair{"base_joints_mm", &truth.a_base},
                                    std::pair{"platform_joints_mm", &truth.b_platform}})
    for (int i = 0; i < kLegs; ++i)
      for (int a = 0; a < 3; ++a)
        errors.push_back((calibration[key][i][a].get<double>() - (*joints)[i][a] / units::kMm) /
                         calibration["sigma"][key][i][a].get<double>());
  return errors;
}

void expect_the_gauged_truth(const nlohmann::json& calibration, const GaugedTruth& truth) {
  ASSERT_TRUE(calibration["frames"].is_object()) << calibration["frames"].dump();
  std::vector<double> errors = frame_errors_in_sigmas(calibration["frames"], truth);
  const std::vector<double> joints = joint_errors_in_sigmas(calibration, truth);
  errors.insert(errors.end(), joints.begin(), joints.end());
  ASSERT_EQ(errors.size(), 48u);
  const char* frames[] = {"base_T_metrology", "platform_T_measured"};
  const char* sides[] = {"base joint", "platform joint"};
  double sum2 = 0;
  for (std::size_t k = 0; k < errors.size(); ++k) {
    sum2 += errors[k] * errors[k];
    if (k < 12)
      EXPECT_LT(std::abs(errors[k]), kSigmas) << frames[k / 6] << " coordinate " << k % 6;
    else
      EXPECT_LT(std::abs(errors[k]), kSigmas)
          << sides[(k - 12) / 18] << " of leg " << (k - 12) % 18 / 3 + 1 << ", axis " << k % 3;
  }
  EXPECT_LT(std::sqrt(sum2 / errors.size()), kRmsSigmas);
}

// Configuration 2 as built (0.5 mm joint and 1 mm offset errors, 1 um reading noise), 100 poses
// in +-20 mm and +-1 deg measured in the instrument's frames, and 50 fresh poses of the same
// hexapod (another pose seed) to validate on.
struct FramedData {
  fs::path dir;
  nlohmann::json simulated;
  std::string fit, fresh;
};

FramedData framed_data(const std::string& name, const std::string& design,
                       const std::string& extra = "") {
  FramedData d{scratch(name), {}, {}, {}};
  d.simulated = simulate(design, d.dir / "fit", " --poses 100 --seed 11" + extra);
  simulate(design, d.dir / "fresh", " --poses 50 --seed 11 --pose-seed 12" + extra);
  d.fit = (d.dir / "fit" / "data.csv").string();
  d.fresh = (d.dir / "fresh" / "data.csv").string();
  return d;
}

TEST(CalibrateFramesCli, TheFramesAreFoundWithinTheirSigmas) {
  const FramedData d = framed_data("fit", kDesign);
  const fs::path truth_file = d.dir / "fit" / "truth.yaml";
  const CommandResult r =
      run_hexapod("calibrate " + kDesign + " " + d.fit + " --fit-frames --validate " + d.fresh +
                  " --truth " + truth_file.string() + " --json");
  ASSERT_EQ(r.status, 0) << r.err << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const GaugedTruth truth = gauged_truth(d.simulated, truth_file, kDesign);
  expect_the_gauged_truth(j, truth);
  // --truth moves the truth's joints into the fit's gauge itself: its 42 normalized errors have
  // an RMS of 1 +- 0.11 (1.5 is over 4 standard deviations out; the truth as written, a rigid
  // motion away on each side, gives about 2).
  EXPECT_EQ(j["truth"]["count"].get<int>(), 42);
  EXPECT_LT(j["truth"]["normalized_rms"].get<double>(), 1.5) << j["truth"].dump();
  // The sigmas are those of a measurement, not a bound that holds anything: under a millimetre
  // and a milliradian (the frames follow the fitted joints, uncertain by tenths of a millimetre
  // over this range).
  for (const char* key : {"base", "platform"})
    for (int a = 0; a < 3; ++a) {
      EXPECT_LT(j["frames"][key]["sigma"]["translation_mm"][a].get<double>(), 1.0) << key;
      EXPECT_LT(j["frames"][key]["sigma"]["rotation_deg"][a].get<double>(), 1e-3 / units::kDeg)
          << key;
    }
  // The injected noise is 1 um: the residual RMS after is within 10 % of it (600 residuals, 42
  // parameters determined: the 54 less the gauge's 12), and the variance factor near 1.
  EXPECT_NEAR(j["residual_rms_mm"]["after"].get<double>(), 1e-3, 1e-4);
  EXPECT_NEAR(j["noise"]["variance_factor"].get<double>(), 1.0, 0.25);
  // As read, the poses are of a frame turned by 90 deg, measured from one 30 mm off the base
  // frame: the nominal model misses them by hundreds of mm; through the fitted frames by the
  // as-built errors (about a millimetre).
  const nlohmann::json& residual = j["plausibility"]["nominal_residual"];
  EXPECT_GT(residual["as_read_rms_mm"].get<double>(), 10.0);
  EXPECT_LT(residual["rms_mm"].get<double>(), 5.0);
  EXPECT_TRUE(residual["plausible"].get<bool>());
  EXPECT_TRUE(j["plausibility"]["changes"].empty()) << j["plausibility"]["changes"].dump();
  EXPECT_TRUE(j["warnings"].empty()) << j["warnings"].dump();
  // On fresh poses, through the fitted frames, the calibrated model's pose error at the focal
  // plane is at the noise (1 um readings through the Jacobian: a few um); the nominal model's,
  // which takes the poses as read, is the frames' offset.
  const nlohmann::json& pose_error = j["validation"]["pose_error"];
  EXPECT_LT(pose_error["calibrated"]["position_rms_um"].get<double>(), 10.0);
  EXPECT_LT(pose_error["calibrated"]["angle_rms_arcsec"].get<double>(), 2.0);
  EXPECT_GT(pose_error["nominal"]["position_rms_um"].get<double>(),
            1000 * pose_error["calibrated"]["position_rms_um"].get<double>());
  EXPECT_NEAR(j["validation"]["residual_rms_mm"]["calibrated"].get<double>(), 1e-3, 2e-4);
  fs::remove_all(d.dir);
}

TEST(CalibrateFramesCli, WithoutFitFramesTheJointsAbsorbTheFramesAndThatIsImplausible) {
  const FramedData d = framed_data("absorbed", kDesign);
  const std::string command = "calibrate " + kDesign + " " + d.fit + " --validate " + d.fresh;
  const CommandResult r = run_hexapod(command + " --json");
  // An implausible residual or change is a warning, not a result to disbelieve: every leg
  // converges, the data determines every parameter and no pose convention fits ten times better.
  EXPECT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["frames"].is_null());
  const nlohmann::json& residual = j["plausibility"]["nominal_residual"];
  EXPECT_GT(residual["rms_mm"].get<double>(), 10.0) << "the frames' offsets";
  EXPECT_EQ(residual["rms_mm"], residual["as_read_rms_mm"]) << "no frames to read it through";
  EXPECT_FALSE(residual["plausible"].get<bool>());
  EXPECT_TRUE(j["plausibility"]["pose_convention"]["better"].is_null());
  // The joints absorb the frames exactly: the residuals are at the noise still, on the fitted
  // data and on the fresh poses measured in the same frames, but the joints move by tens to
  // hundreds of mm.
  EXPECT_NEAR(j["residual_rms_mm"]["after"].get<double>(), 1e-3, 1e-4);
  EXPECT_NEAR(j["validation"]["residual_rms_mm"]["calibrated"].get<double>(), 1e-3, 2e-4);
  double largest_mm = 0;
  for (const nlohmann::json& change : j["plausibility"]["changes"]) {
    EXPECT_EQ(change["unit"], "mm");
    largest_mm = std::max(largest_mm, std::abs(change["change"].get<double>()));
  }
  EXPECT_GT(largest_mm, 20.0) << j["plausibility"]["changes"].dump();
  ASSERT_EQ(j["warnings"].size(), 2u) << j["warnings"].dump();
  EXPECT_NE(j["warnings"][0].get<std::string>().find(
                "Is the metrology frame the base frame (--fit-frames fits it)?"),
            std::string::npos)
      << j["warnings"][0];
  EXPECT_NE(
      j["warnings"][1].get<std::string>().find("by more than a machined hexapod can be off (5 mm"),
      std::string::npos)
      << j["warnings"][1];
  // The text says it before its tables.
  const CommandResult text = run_hexapod(command);
  EXPECT_EQ(text.status, 0);
  const std::size_t warning = text.out.find("WARNING: the nominal model misses the data by ");
  ASSERT_NE(warning, std::string::npos) << text.out;
  EXPECT_LT(warning, text.out.find("leg-length residuals"));
  EXPECT_EQ(text.out.find("frames (fitted with the legs"), std::string::npos);
  fs::remove_all(d.dir);
}

// The frames with readings in motor revolutions (configs/decam-configuration-2-rev.yaml,
// 75.69 mm/rev) and gain errors of 0.1 %, fitted with --fit-gains.
TEST(CalibrateFramesCli, ReadingsInRevolutionsWithTheGainsFitted) {
  const FramedData d = framed_data("rev", kRevDesign, " --gain-error 0.1%");
  ASSERT_NE(read_file(d.fit).find(",L1_rev,L2_rev,"), std::string::npos);
  const CommandResult r =
      run_hexapod("calibrate " + kRevDesign + " " + d.fit +
                  " --fit-frames --fit-gains --validate " + d.fresh + " --json");
  ASSERT_EQ(r.status, 0) << r.err << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  expect_the_gauged_truth(j, gauged_truth(d.simulated, d.dir / "fit" / "truth.yaml", kRevDesign));
  const Design nominal = io::load_design_file(kRevDesign);
  ASSERT_EQ(nominal.readings.unit, ReadingUnit::kRevolution);
  for (int i = 0; i < kLegs; ++i) {
    const double nominal_mm_per_rev = nominal.readings.gain[i] / units::kMm;
    const double truth_mm_per_rev = d.simulated["truth"]["reading_gains_mm_per_rev"][i];
    const double truth_ppm = (truth_mm_per_rev - nominal_mm_per_rev) / nominal_mm_per_rev * 1e6;
    const double sigma_ppm = j["sigma"]["gains_ppm"][i];
    EXPECT_GT(sigma_ppm, 0);
    EXPECT_LT(sigma_ppm, 100) << "a gain error of 0.1 % is measured";
    EXPECT_NEAR(j["gain_changes_ppm"][i].get<double>(), truth_ppm, kSigmas * sigma_ppm) << i + 1;
    EXPECT_NEAR(j["gains_mm_per_rev"][i].get<double>(), truth_mm_per_rev,
                kSigmas * sigma_ppm * 1e-6 * nominal_mm_per_rev)
        << i + 1;
  }
  EXPECT_NEAR(j["residual_rms_mm"]["after"].get<double>(), 1e-3, 1e-4) << "at the 1 um noise";
  EXPECT_LT(j["validation"]["pose_error"]["calibrated"]["position_rms_um"].get<double>(), 10.0);
  EXPECT_TRUE(j["warnings"].empty()) << j["warnings"].dump();
  fs::remove_all(d.dir);
}

}  // namespace
}  // namespace hexapod::support::calibrate_frames_cli_test
