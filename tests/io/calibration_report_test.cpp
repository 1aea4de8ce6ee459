// Tests of io/calibration_report.hpp on a calibration of simulated metrology of configuration 2
// with a gross reading error, a robust loss and validation data: the text's header, tables,
// down-weighted poses and validation (per leg and over all legs) in order; the JSON in mm, um and
// arcsec; n/a and null for a pose error that cannot be computed; the warnings (an implausible
// residual and changes from configuration 1's design, a better pose convention, undetermined
// directions) before the tables; the truth comparison; the residual figure of
// io/calibration_figures.hpp (points against the extension, histograms).
#include "hexapod/io/calibration_report.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "hexapod/calibration/simulated_metrology.hpp"
#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/rotation.hpp"
#include "hexapod/core/units.hpp"
#include "hexapod/io/builtin_inputs.hpp"
#include "hexapod/io/calibration_figures.hpp"
#include "hexapod/io/design_loader.hpp"
#include "support/text_lines.hpp"

namespace hexapod::io::calibration_report_test {
namespace {

using support::find_line;
using support::line_wider_than;
using support::lines_of;

using units::kMm;
using units::kUm;

constexpr int kOutlierPose = 17, kOutlierLeg = 2;

struct Fixture {
  Design nominal = load_design_text(kDefaultDesignText, "built-in", {});
  MetrologyData data;
  CalibrationRun run;
  CalibrationContext context{
      "built-in default", "free: joints, offsets; noise 1 um", "1 um", Loss::kHuber, "10 um",
      "fresh.csv"};
};

std::vector<Measurement> simulate(const Design& design, int poses, std::uint64_t pose_seed) {
  SimulationOptions o;
  o.poses = poses;
  o.seed = 3;
  o.pose_seed = pose_seed;
  return simulate_metrology(design, o).measurements;
}

const Fixture& fixture() {
  static const Fixture f = [] {
    Fixture f;
    std::vector<Measurement> measured = simulate(f.nominal, 60, 3);
    measured[kOutlierPose].readings[kOutlierLeg] += 1 * kMm;
    f.data = metrology_data("data.csv", measured, f.nominal.readings);
    CalibrationOptions options;
    options.loss = Loss::kHuber;
    options.loss_scale = 10 * kUm;
    f.run = run_calibration(f.nominal, measured, options, simulate(f.nominal, 30, 4));
    return f;
  }();
  return f;
}

// The text with its wrapped lines joined: a phrase reads whole wherever the lines break.
std::string unwrapped(const std::string& text) {
  std::string out;
  for (std::size_t k = 0; k < text.size(); ++k) {
    if (text[k] == '\n' && k + 1 < text.size() && text[k + 1] == ' ') {
      out += ' ';
      while (k + 1 < text.size() && text[k + 1] == ' ') ++k;
    } else {
      out += text[k];
    }
  }
  return out;
}

TEST(CalibrationReport, TextHasTheSectionsInOrder) {
  const Fixture& f = fixture();
  const std::string text = calibration_text(f.nominal, f.data, f.run, f.context);
  const std::vector<std::string> lines = lines_of(text);
  ASSERT_GT(lines.size(), 20u);
  EXPECT_EQ(line_wider_than(text, 100), "");
  EXPECT_EQ(lines[0], "hexapod calibrate: " + f.nominal.name + " from data.csv (60 poses)");
  // The model line continues on an indented one.
  EXPECT_EQ(lines[1],
            "model: |t + R b_i - a_i| = offset_i + gain_i reading_i; free: joints, offsets; noise "
            "1 um; loss");
  EXPECT_EQ(lines[2], "  huber at 10.00 um");
  EXPECT_EQ(lines[3].rfind("noise: the residuals are ", 0), 0u) << lines[3];
  EXPECT_NE(lines[3].find("x the stated 1 um (variance factor "), std::string::npos) << lines[3];
  const int table = find_line(lines, "leg   rms before [");
  const int all = find_line(lines, "all  ");
  const int changes = find_line(lines, "parameter changes from nominal:");
  const int sigmas = find_line(lines, "their 1 sigma uncertainties (scaled by the residuals, ");
  const int down = find_line(lines, "down-weighted by the huber loss (weight < 0.5):");
  const int validation = find_line(lines, "validation on fresh.csv (30 poses):");
  const int pose = find_line(lines, "pose error at the focal plane");
  EXPECT_EQ(table, 6);
  EXPECT_EQ(all, table + 7);
  EXPECT_EQ(changes, all + 2);
  EXPECT_EQ(sigmas, changes + 10);
  EXPECT_LT(sigmas, down);
  EXPECT_LT(down, validation);
  EXPECT_EQ(pose, validation + 9) << "a row per leg and one for all";
  // Residuals: the as-built errors make the before columns mm, the fit brings the rms to um;
  // the 1 mm gross error the robust loss leaves keeps the max after in mm.
  EXPECT_EQ(lines[table],
            "leg   rms before [mm]   max before [mm]    rms after [um]    max after [mm]");
  EXPECT_EQ(lines[changes + 1],
            "leg        a_x       a_y       a_z       b_x       b_y       b_z    offset")
      << "the gains are held: no column";
  for (int i = 0; i < kLegs; ++i) {
    EXPECT_EQ(lines[table + 1 + i].rfind("  " + std::to_string(i + 1) + "  ", 0), 0u);
    EXPECT_EQ(lines[changes + 3 + i].rfind("  " + std::to_string(i + 1) + " ", 0), 0u)
        << lines[changes + 3 + i];
    EXPECT_EQ(lines[sigmas + 3 + i].rfind("  " + std::to_string(i + 1) + " ", 0), 0u)
        << lines[sigmas + 3 + i];
  }
  EXPECT_EQ(lines[changes + 2], lines[sigmas + 2]) << "one unit per parameter for both tables";
  EXPECT_NE(text.find("  pose P18 (line 0), leg 3: residual "), std::string::npos) << text;
  EXPECT_EQ(text.find("WARNING"), std::string::npos);
  EXPECT_EQ(text.find("converged"), std::string::npos) << "every leg converged: no solver words";
  EXPECT_EQ(lines[pose + 1].find_first_not_of(' '), lines[pose + 1].find("nominal"));
  // The validation residuals: RMS and max of both models, per leg and over all legs.
  EXPECT_EQ(lines[validation + 1],
            "leg    rms nominal [mm]    max nominal [mm]   rms calibrated [um]   max calibrated "
            "[um]");
  EXPECT_EQ(lines[validation + 8].rfind("all ", 0), 0u) << lines[validation + 8];
  EXPECT_EQ(lines[pose], "pose error at the focal plane through forward kinematics:");
  EXPECT_EQ(text.substr(text.size() - 2), "\n\n");
}

TEST(CalibrationReport, WithoutALossOrValidationThoseSectionsAreLeftOut) {
  const Fixture& f = fixture();
  CalibrationRun run = f.run;
  run.validation.reset();
  run.down_weighted.clear();
  CalibrationContext context = f.context;
  context.loss = Loss::kNone;
  context.validation.clear();
  const std::string text = calibration_text(f.nominal, f.data, run, context);
  EXPECT_NE(text.find("noise 1 um; loss none\nnoise: "), std::string::npos) << text;
  EXPECT_EQ(text.find("down-weighted"), std::string::npos);
  EXPECT_EQ(text.find("validation"), std::string::npos);
  EXPECT_FALSE(calibration_json(f.nominal, f.data, run, context).contains("validation"));
}

TEST(CalibrationReport, SigmasAreScaledByTheResidualsUnlessAPrioriIsAsked) {
  const Fixture& f = fixture();
  const LegCalibration& leg = f.run.fit.legs[1];
  const double vf = f.run.fit.variance_factor;
  ASSERT_TRUE(std::isfinite(vf));
  nlohmann::json j = calibration_json(f.nominal, f.data, f.run, f.context);
  EXPECT_EQ(j.at("noise").at("sigmas"), "scaled");
  EXPECT_DOUBLE_EQ(j.at("noise").at("variance_factor").get<double>(), vf);
  EXPECT_DOUBLE_EQ(j.at("sigma").at("offsets_mm")[1].get<double>(),
                   leg.sigma[kOffset] * std::sqrt(vf) / kMm);
  CalibrationContext a_priori = f.context;
  a_priori.a_priori_sigmas = true;
  j = calibration_json(f.nominal, f.data, f.run, a_priori);
  EXPECT_EQ(j.at("noise").at("sigmas"), "a priori");
  EXPECT_DOUBLE_EQ(j.at("sigma").at("offsets_mm")[1].get<double>(), leg.sigma[kOffset] / kMm);
  EXPECT_NE(calibration_text(f.nominal, f.data, f.run, a_priori)
                .find("their 1 sigma uncertainties (a priori, for 1 um noise):"),
            std::string::npos);
  // Every leg says whether it converged and, if not, why.
  ASSERT_EQ(j.at("legs").size(), 6u);
  EXPECT_EQ(j.at("legs")[0].at("converged"), true);
  EXPECT_TRUE(j.at("legs")[0].at("reason").is_null());
  CalibrationRun stopped = f.run;
  stopped.fit.legs[2].stop = FitStop::kIterationLimit;
  stopped.fit.legs[2].converged = false;
  stopped.fit.legs[2].iterations = 200;
  stopped.fit.legs[2].last_step = 3e-6;
  j = calibration_json(f.nominal, f.data, stopped, f.context);
  EXPECT_EQ(j.at("legs")[2].at("converged"), false);
  EXPECT_EQ(j.at("legs")[2].at("stop"), "iteration limit");
  EXPECT_NE(j.at("legs")[2].at("reason").get<std::string>().find(
                "stopped at the iteration limit after 200 iterations, still moving (last step "
                "3.000 um)"),
            std::string::npos)
      << j.at("legs")[2].at("reason");
  EXPECT_NE(calibration_text(f.nominal, f.data, stopped, f.context)
                .find("leg 3: the fit did not converge (stopped at the iteration limit"),
            std::string::npos);
  EXPECT_TRUE(j.at("frames").is_null());
}

TEST(CalibrationReport, JsonHasTheFitInMillimetres) {
  const Fixture& f = fixture();
  const nlohmann::json j = calibration_json(f.nominal, f.data, f.run, f.context);
  EXPECT_EQ(j.at("design"), f.nominal.name);
  EXPECT_EQ(j.at("data"), "data.csv");
  EXPECT_EQ(j.at("poses"), 60);
  EXPECT_EQ(j.at("residual_rms_mm").at("after").get<double>(), f.run.rms_after / kMm);
  ASSERT_EQ(j.at("base_joints_mm").size(), 6u);
  EXPECT_EQ(j.at("base_joints_mm")[4][2].get<double>(), f.run.fit.legs[4].a_base[2] / kMm);
  EXPECT_EQ(j.at("offsets_mm")[1].get<double>(), f.run.fit.offsets[1] / kMm);
  EXPECT_EQ(j.at("sigma").at("gains_ppm")[0].get<double>(), 0.0) << "held";
  EXPECT_EQ(j.at("gains")[0].get<double>(), 1.0) << "held at nominal, a bare number";
  EXPECT_EQ(j.at("gain_changes_ppm")[0].get<double>(), 0.0);
  EXPECT_TRUE(j.at("undetermined").empty());
  ASSERT_EQ(j.at("outliers").size(), f.run.down_weighted.size());
  EXPECT_EQ(j.at("validation").at("data"), "fresh.csv");
  EXPECT_EQ(j.at("validation").at("legs").size(), 6u);
  const nlohmann::json& calibrated = j.at("validation").at("pose_error").at("calibrated");
  EXPECT_EQ(calibrated.at("position_rms_um").get<double>(),
            *f.run.validation->pose_calibrated.position_rms / kUm);
  EXPECT_EQ(calibrated.at("fk_failures"), 0);
  const CalibrationValidation& v = *f.run.validation;
  const nlohmann::json& validation = j.at("validation");
  EXPECT_EQ(validation.at("residual_rms_mm").at("nominal").get<double>(), v.all_nominal.rms / kMm);
  EXPECT_EQ(validation.at("residual_rms_mm").at("calibrated").get<double>(),
            v.all_calibrated.rms / kMm);
  EXPECT_EQ(validation.at("residual_max_mm").at("nominal").get<double>(), v.all_nominal.max / kMm);
  EXPECT_EQ(validation.at("residual_max_mm").at("calibrated").get<double>(),
            v.all_calibrated.max / kMm);
  EXPECT_EQ(validation.at("legs")[3].at("max_calibrated_mm").get<double>(),
            v.calibrated[3].max / kMm);
  EXPECT_EQ(validation.at("legs")[3].at("max_nominal_mm").get<double>(), v.nominal[3].max / kMm);
  // Nothing implausible about configuration 2 calibrated from its own data.
  EXPECT_TRUE(j.at("warnings").empty());
  EXPECT_EQ(j.at("accepted_undetermined"), false);
  const nlohmann::json& plausibility = j.at("plausibility");
  EXPECT_EQ(plausibility.at("change_bound_mm").get<double>(), 5.0);
  EXPECT_EQ(plausibility.at("nominal_residual").at("plausible"), true);
  EXPECT_TRUE(plausibility.at("changes").empty());
  EXPECT_EQ(plausibility.at("pose_convention").at("given"), "angles_xyz");
  EXPECT_TRUE(plausibility.at("pose_convention").at("better").is_null());
  EXPECT_FALSE(j.contains("truth"));
}

TEST(CalibrationReport, APoseErrorForwardKinematicsCannotGiveIsNotApplicable) {
  const Fixture& f = fixture();
  CalibrationRun run = f.run;
  run.validation->pose_nominal = PoseErrorSummary{};
  run.validation->pose_nominal.failed = run.validation->poses;
  const std::string text = calibration_text(f.nominal, f.data, run, f.context);
  const std::vector<std::string> lines = lines_of(text);
  const int pose = find_line(lines, "pose error at the focal plane");
  ASSERT_GE(pose, 0);
  for (int k = 2; k <= 5; ++k) {
    EXPECT_NE(lines[pose + k].find(" n/a "), std::string::npos) << lines[pose + k];
    EXPECT_EQ(lines[pose + k].find(" 0 "), std::string::npos) << lines[pose + k];
  }
  EXPECT_NE(text.find("forward kinematics did not converge for 30 (nominal) and 0 (calibrated) "
                      "of the 30 poses"),
            std::string::npos)
      << text;
  const nlohmann::json j = calibration_json(f.nominal, f.data, run, f.context);
  const nlohmann::json& nominal = j.at("validation").at("pose_error").at("nominal");
  for (const char* key :
       {"position_rms_um", "position_max_um", "angle_rms_arcsec", "angle_max_arcsec"})
    EXPECT_TRUE(nominal.at(key).is_null()) << key;
  EXPECT_EQ(nominal.at("fk_failures"), 30);
}

TEST(CalibrationReport, WithoutReferencePointsThePoseErrorIsAtThePlatformOrigin) {
  const Fixture& f = fixture();
  Design nominal = f.nominal;
  nominal.reference_points_given = false;
  const std::string text = calibration_text(nominal, f.data, f.run, f.context);
  EXPECT_EQ(text.find("at the focal plane"), std::string::npos);
  EXPECT_NE(unwrapped(text).find("pose error at the platform frame's origin through forward "
                                 "kinematics (the design gives no reference points):"),
            std::string::npos)
      << text;
  EXPECT_EQ(line_wider_than(text, 100), "");
}

// Configuration 2's data calibrated from configuration 1's design: every warning of plausibility,
// before the tables.
TEST(CalibrationReport, ImplausibleResultsAreWarnedOfBeforeTheTables) {
  const Fixture& f = fixture();
  const Design wrong =
      load_design_file(std::string(HEXAPOD_SOURCE_DIR) + "/configs/decam-configuration-1.yaml");
  const std::vector<Measurement> measured = metrology_measurements(f.data);
  const CalibrationRun run = run_calibration(
      wrong, measured, {}, std::nullopt, {kDefaultChangeBound, alternative_measurements(f.data)});
  const std::string text = calibration_text(wrong, f.data, run, f.context);
  const std::vector<std::string> lines = lines_of(text);
  EXPECT_EQ(line_wider_than(text, 100), "");
  const int residual = find_line(lines, "WARNING: the nominal model misses the data by ");
  const int changes = find_line(lines, "WARNING: 3");
  const int table = find_line(lines, "leg-length residuals");
  ASSERT_GE(residual, 0) << text;
  ASSERT_GE(changes, 0) << text;
  EXPECT_LT(residual, changes);
  EXPECT_LT(changes, table);
  for (const char* cause :
       {"Is the design file the hexapod measured?", "--fit-frames", "documented convention",
        "the other pose conventions fit no better:", "R = Rz(rz) Ry(ry) Rx(rx)",
        "parameters change by more than a "
        "machined hexapod can be off (5 mm",
        "  leg 1: a_x +"})
    EXPECT_NE(text.find(cause), std::string::npos) << cause << "\n" << text;
  const nlohmann::json j = calibration_json(wrong, f.data, run, f.context);
  EXPECT_EQ(j.at("warnings").size(), 2u);
  EXPECT_EQ(j.at("plausibility").at("nominal_residual").at("plausible"), false);
  EXPECT_EQ(j.at("plausibility").at("changes").size(), run.plausibility.changes.size());
  const nlohmann::json& first = j.at("plausibility").at("changes")[0];
  EXPECT_EQ(first.at("leg"), run.plausibility.changes[0].leg + 1);
  EXPECT_EQ(first.at("unit"), "mm");
  EXPECT_EQ(first.at("change").get<double>(), run.plausibility.changes[0].change / kMm);
  EXPECT_EQ(j.at("plausibility").at("pose_convention").at("alternatives").size(), 3u);
}

TEST(CalibrationReport, TheBetterConventionIsNamed) {
  const Fixture& f = fixture();
  // As built as designed, the data written as R^T: read as documented it misses by millimetres,
  // the passive reading fits to the noise.
  SimulationOptions o;
  o.poses = 40;
  o.joint_error = 0;
  o.offset_error = 0;
  MetrologyData passive = metrology_data(
      "passive.csv", simulate_metrology(f.nominal, o).measurements, f.nominal.readings);
  for (MetrologyRow& row : passive.rows) {
    row.base_T_platform.rotation.transposeInPlace();
    row.orientation_values.head<3>() = tip_tilt_twist_angles(row.base_T_platform.rotation);
  }
  const CalibrationRun run =
      run_calibration(f.nominal, metrology_measurements(passive), {}, std::nullopt,
                      {kDefaultChangeBound, alternative_measurements(passive)});
  ASSERT_TRUE(run.plausibility.better_alternative);
  const std::string text = calibration_text(f.nominal, passive, run, f.context);
  EXPECT_NE(unwrapped(text).find("WARNING: read as R = (Rx(rx) Ry(ry) Rz(rz))^T (the passive "
                                 "rotation), the orientation columns fit the nominal model to "),
            std::string::npos)
      << text;
  EXPECT_EQ(calibration_json(f.nominal, passive, run, f.context)
                .at("plausibility")
                .at("pose_convention")
                .at("better"),
            "angles_xyz_passive");
}

TEST(CalibrationReport, UndeterminedDirectionsAreWarnedOfFirstAndSayTheExitStatus) {
  const Fixture& f = fixture();
  SimulationOptions o;
  o.poses = 40;
  o.translation_range = 1 * kMm;
  o.rotation_range = 0.1 * units::kDeg;
  const std::vector<Measurement> small = simulate_metrology(f.nominal, o).measurements;
  const MetrologyData data = metrology_data("small.csv", small, f.nominal.readings);
  const CalibrationRun run = run_calibration(f.nominal, small, {}, std::nullopt);
  ASSERT_TRUE(has_undetermined(run));
  CalibrationContext context = f.context;
  const std::string text = calibration_text(f.nominal, data, run, context);
  const std::vector<std::string> lines = lines_of(text);
  const int warning = find_line(lines, "WARNING: the data cannot determine every parameter:");
  ASSERT_GE(warning, 0) << text;
  EXPECT_LT(warning, find_line(lines, "leg-length residuals"));
  EXPECT_NE(unwrapped(text).find("exit status 1 (--accept-undetermined accepts them)"),
            std::string::npos)
      << text;
  EXPECT_EQ(calibration_json(f.nominal, data, run, context).at("accepted_undetermined"), false);
  context.accept_undetermined = true;
  EXPECT_NE(unwrapped(calibration_text(f.nominal, data, run, context))
                .find("accepted with --accept-undetermined"),
            std::string::npos);
  EXPECT_EQ(calibration_json(f.nominal, data, run, context).at("accepted_undetermined"), true);
}

TEST(CalibrationReport, TheTruthComparisonHasTablesAndASummary) {
  const Fixture& f = fixture();
  SimulationOptions o;
  o.poses = 60;
  o.seed = 3;
  o.pose_seed = 3;
  const SimulatedMetrology sim = simulate_metrology(f.nominal, o);
  CalibrationChecks checks;
  checks.truth = f.nominal;
  checks.truth->geometry = sim.truth;
  checks.truth->readings = sim.truth_readings;
  const CalibrationRun run = run_calibration(f.nominal, sim.measurements, {}, std::nullopt, checks);
  CalibrationContext context = f.context;
  context.truth = "truth.yaml";
  const std::string text = calibration_text(f.nominal, f.data, run, context);
  const std::vector<std::string> lines = lines_of(text);
  EXPECT_EQ(line_wider_than(text, 100), "");
  const int errors = find_line(lines, "against the truth truth.yaml: fitted minus truth");
  const int sigmas = find_line(lines, "the same in units of the reported 1 sigma:");
  const int summary = find_line(lines, "normalized errors over 42 parameters: rms ");
  ASSERT_GE(errors, 0) << text;
  EXPECT_EQ(sigmas, errors + 10);
  EXPECT_EQ(summary, sigmas + 9);
  EXPECT_GT(errors, find_line(lines, "their 1 sigma uncertainties"));
  EXPECT_EQ(lines[sigmas + 2].find_first_not_of(' '), lines[sigmas + 2].find("sigma"));
  const nlohmann::json j = calibration_json(f.nominal, f.data, run, context).at("truth");
  EXPECT_EQ(j.at("file"), "truth.yaml");
  EXPECT_EQ(j.at("count"), 42);
  ASSERT_EQ(j.at("parameters").size(), 42u);
  EXPECT_EQ(j.at("parameters")[0].at("unit"), "mm");
  EXPECT_EQ(j.at("parameters")[0].at("error").get<double>(), run.truth->errors[0].error / kMm);
  EXPECT_EQ(j.at("normalized_rms").get<double>(), *run.truth->normalized_rms);
  EXPECT_EQ(j.at("beyond_3_sigma"), run.truth->beyond);
  EXPECT_EQ(j.at("largest").at("leg"), run.truth->largest->leg + 1);
}

// A design whose readings are motor revolutions (75.69 mm/rev), simulated with 0.2 % gain errors
// and fitted with its gains: the gain column is the change relative to the nominal gain, in ppm,
// and the JSON gives the gains in mm/rev and their changes and sigmas in ppm.
TEST(CalibrationReport, GainsAreShownRelativeToTheNominalGain) {
  const Design rev = load_design_text(std::string(kDefaultDesignText) +
                                          "readings:\n  unit: rev\n  offset: 600 mm\n"
                                          "  gain: 75.69 mm/rev\n",
                                      "rev.yaml", {});
  SimulationOptions o;
  o.poses = 60;
  o.seed = 5;
  o.gain_error = 2e-3;
  const SimulatedMetrology sim = simulate_metrology(rev, o);
  CalibrationOptions options;
  options.fit_gains = true;
  const CalibrationRun run = run_calibration(rev, sim.measurements, options, std::nullopt);
  const MetrologyData data = metrology_data("rev.csv", sim.measurements, rev.readings);
  CalibrationContext context = fixture().context;
  context.loss = Loss::kNone;
  context.validation.clear();
  const std::string text = calibration_text(rev, data, run, context);
  EXPECT_EQ(line_wider_than(text, 100), "");
  const std::vector<std::string> lines = lines_of(text);
  const int changes = find_line(lines, "parameter changes from nominal:");
  ASSERT_GE(changes, 0) << text;
  EXPECT_EQ(lines[changes + 1].substr(lines[changes + 1].size() - 10), "      gain");
  EXPECT_EQ(lines[changes + 2].substr(lines[changes + 2].size() - 10), "       ppm");
  EXPECT_NE(find_line(lines, "gain: relative to the nominal gain, (gain - nominal) / nominal"), -1)
      << text;
  const nlohmann::json j = calibration_json(rev, data, run, context);
  EXPECT_FALSE(j.contains("gains"));
  for (int i = 0; i < kLegs; ++i) {
    const double g = run.fit.legs[i].gain, g0 = rev.readings.gain[i];
    EXPECT_DOUBLE_EQ(j.at("gains_mm_per_rev")[i].get<double>(), g / 1e-3);
    const double change_ppm = j.at("gain_changes_ppm")[i].get<double>();
    const double sigma_ppm = j.at("sigma").at("gains_ppm")[i].get<double>();
    EXPECT_DOUBLE_EQ(change_ppm, (g - g0) / g0 * 1e6);
    // The fit gives the gain's sigma relative to the nominal (the gain is fitted as its ratio).
    EXPECT_DOUBLE_EQ(sigma_ppm, reported_sigma(run.fit.legs[i], kGain, context) * 1e6);
    // The fit finds the drawn gain within its uncertainty (4 sigma: 1 in 16000 per leg).
    const double truth_ppm = (sim.truth_readings.gain[i] - g0) / g0 * 1e6;
    EXPECT_NEAR(change_ppm, truth_ppm, 4 * sigma_ppm) << "leg " << i + 1;
    // The table's row shows the same change, to the column's digits.
    const std::string row = lines[changes + 3 + i];
    EXPECT_NEAR(std::stod(row.substr(row.size() - 10)), change_ppm, 0.5) << row;
  }
}

TEST(CalibrationReport, FigureShowsEveryLegsResidualsAgainstItsExtensionAndTheirHistograms) {
  const Fixture& f = fixture();
  const Figure figure = calibration_residual_figure(f.nominal, f.data, f.run, f.context);
  EXPECT_EQ(figure.file_stem, "residuals");
  ASSERT_EQ(figure.panels.size(), 4u);
  // Top: the nominal and the calibrated model, a point per pose and leg, against the extension.
  for (int p = 0; p < 2; ++p) {
    const Panel& panel = figure.panels[p];
    EXPECT_EQ(panel.x_label, "leg extension from nominal (mm)");
    EXPECT_EQ(panel.y_label, "residual (μm)");
    ASSERT_EQ(panel.curves.size(), 6u);
    for (const Curve& c : panel.curves) {
      EXPECT_EQ(c.style, CurveStyle::kPoints) << c.label;
      EXPECT_EQ(c.x.size(), 60u);
    }
  }
  EXPECT_EQ(figure.panels[0].curves[2].y[5], f.run.residuals_before[2][5] / kUm);
  EXPECT_EQ(figure.panels[1].curves[2].y[5], f.run.fit.legs[2].residuals_after[5] / kUm);
  // The extension of leg 3 at pose 6: the nominal model's length minus the nominal length.
  const Vec6<double> nominal_lengths =
      leg_lengths(f.nominal.geometry, f.nominal.geometry.base_T_platform_nominal);
  const double length =
      f.nominal.readings.offset[2] + f.nominal.readings.gain[2] * f.data.rows[5].readings[2];
  EXPECT_NEAR(figure.panels[0].curves[2].x[5], (length - nominal_lengths[2]) / kMm, 1e-9);
  // Bottom: histograms that count every residual once.
  for (int p = 2; p < 4; ++p) {
    ASSERT_EQ(figure.panels[p].curves.size(), 1u);
    const Curve& bars = figure.panels[p].curves[0];
    EXPECT_EQ(bars.style, CurveStyle::kBars);
    double count = 0;
    for (const double n : bars.y) count += n;
    EXPECT_EQ(count, 6 * 60);
  }
  const std::string script = gnuplot_script(figure, "set terminal svg", "out.svg");
  EXPECT_EQ(script.find("with lines"), std::string::npos) << "nothing is joined";
  EXPECT_EQ(script.find("with linespoints"), std::string::npos);
  EXPECT_NE(script.find("with points"), std::string::npos);
  EXPECT_NE(script.find("with boxes"), std::string::npos);
  EXPECT_EQ(
      figure.footnote.rfind("Design: " + f.nominal.name + " (built-in default), data data.csv", 0),
      0u);
}

TEST(CalibrationFigures, HistogramCountsEachValueInItsBin) {
  const Curve bars = histogram_curve({0, 0.5, 1, 1, 3.9, 4}, 4, "h", "#000000");
  EXPECT_EQ(bars.x, (std::vector<double>{0.5, 1.5, 2.5, 3.5}));
  EXPECT_EQ(bars.y, (std::vector<double>{2, 2, 0, 2})) << "the top edge belongs to the last bin";
  EXPECT_EQ(histogram_bins(1200), 12);
  const Curve one = histogram_curve({2, 2}, 5, "h", "#000000");
  EXPECT_EQ(one.x, (std::vector<double>{2}));
  EXPECT_EQ(one.y, (std::vector<double>{2}));
}

}  // namespace
}  // namespace hexapod::io::calibration_report_test
