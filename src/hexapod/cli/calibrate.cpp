// hexapod calibrate DESIGN DATA.csv: the built hexapod's joints, reading offsets (and gains) from
// metrology data (calibration/fit.hpp): residual RMS and max per leg before and after, every
// parameter's change with its 1-sigma, the rows a robust loss down-weights, the directions the
// data cannot determine in words; with --validate OTHER.csv the leg-length residuals and the pose
// error through forward kinematics, nominal model against calibrated, on other data. --json for
// machines; --out DIR writes the calibrated design (explicit joints with its readings block,
// loadable by analyze and check), calibrate.txt, calibrate.json, report.md and the residual
// figure.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "hexapod/calibration/fit.hpp"
#include "hexapod/cli/calibration_options.hpp"
#include "hexapod/cli/commands.hpp"
#include "hexapod/cli/design_options.hpp"
#include "hexapod/core/forward_kinematics.hpp"
#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/rotation.hpp"
#include "hexapod/core/units.hpp"
#include "hexapod/io/builtin_inputs.hpp"
#include "hexapod/io/design_writer.hpp"
#include "hexapod/io/figure_style.hpp"
#include "hexapod/io/format.hpp"
#include "hexapod/io/input_error.hpp"
#include "hexapod/io/metrology_csv.hpp"
#include "hexapod/io/output_dir.hpp"
#include "hexapod/io/plot.hpp"
#include "hexapod/io/quantity.hpp"
#include "hexapod/io/yaml_document.hpp"

namespace hexapod::cli {
namespace {

struct CalibrateOptions {
  std::string design;
  std::string data;
  std::string validate;
  CalibrationModelOptions model;
  std::string loss = "none";
  std::string loss_scale = "100 um";
  bool json = false;
  OutputOptions output;
};

constexpr double kUm = units::kUm;
// A pose whose robust weight is below this is reported as down-weighted (an outlier).
constexpr double kOutlierWeight = 0.5;

std::vector<Measurement> measurements_of(const io::MetrologyData& data) {
  std::vector<Measurement> m;
  for (const io::MetrologyRow& row : data.rows)
    m.push_back({row.base_T_platform, row.readings, row.weight});
  return m;
}

struct PoseErrors {
  double position_rms = 0, position_max = 0;  // m, at the focal plane
  double angle_rms = 0, angle_max = 0;        // rad
  int failed = 0;                             // forward kinematics did not converge
};

// The pose forward kinematics gives for each validation row's readings under a model, against
// the measured pose: the focal-plane point's displacement and the rotation angle between them.
PoseErrors pose_errors(const Geometry<double>& g, const std::array<double, kLegs>& offsets,
                       const std::array<double, kLegs>& gains,
                       const std::vector<Measurement>& data) {
  PoseErrors e;
  int n = 0;
  const Vec3<double> p = g.reference(ReferencePoint::kFocalPlane);
  for (const Measurement& m : data) {
    Vec6<double> lengths;
    for (int i = 0; i < kLegs; ++i) lengths[i] = offsets[i] + gains[i] * m.readings[i];
    const FkResult<double> fk = forward_kinematics(g, lengths, m.base_T_platform);
    if (fk.status != FkStatus::kConverged) {
      ++e.failed;
      continue;
    }
    const double dp = (fk.pose * p - m.base_T_platform * p).norm();
    const Eigen::AngleAxisd turn(
        Mat3<double>(fk.pose.rotation * m.base_T_platform.rotation.transpose()));
    const double da = std::abs(turn.angle());
    e.position_rms += dp * dp;
    e.angle_rms += da * da;
    e.position_max = std::max(e.position_max, dp);
    e.angle_max = std::max(e.angle_max, da);
    ++n;
  }
  if (n > 0) {
    e.position_rms = std::sqrt(e.position_rms / n);
    e.angle_rms = std::sqrt(e.angle_rms / n);
  }
  return e;
}

struct LegResiduals {
  double rms = 0, max = 0;  // m
};

// The model's residual of one leg at one measurement, m: length minus offset plus gain * reading.
double model_residual(const Geometry<double>& g, double offset, double gain, int leg,
                      const Measurement& m) {
  return leg_length(m.base_T_platform, g.a_base[leg], g.b_platform[leg]) - offset -
         gain * m.readings[leg];
}

LegResiduals residuals(const Geometry<double>& g, double offset, double gain, int leg,
                       const std::vector<Measurement>& data) {
  LegResiduals r;
  for (const Measurement& m : data) {
    const double e = model_residual(g, offset, gain, leg, m);
    r.rms += e * e;
    r.max = std::max(r.max, std::abs(e));
  }
  r.rms = std::sqrt(r.rms / static_cast<double>(data.size()));
  return r;
}

std::string um(double m, int decimals = 2) { return io::fixed(m / kUm, decimals) + " um"; }
std::string arcsec(double rad) { return io::fixed(rad / units::kArcsec, 3) + " arcsec"; }

// The parameter's value change in its unit: um for lengths, ppm for the gain.
std::string change_text(int p, double change) {
  if (p == kGain) return io::fixed(change * 1e6, 2) + " ppm";
  return um(change);
}

int run_calibrate(const CalibrateOptions& o) {
  const LoadedDesign loaded = load_design({o.design, {}});
  const Design& design = loaded.design;
  CalibrationOptions options = calibration_options(o.model);  // the options first, then the data
  if (o.loss == "none") {
    options.loss = Loss::kNone;
  } else if (o.loss == "huber") {
    options.loss = Loss::kHuber;
  } else if (o.loss == "cauchy") {
    options.loss = Loss::kCauchy;
  } else {
    throw io::InputError("--loss " + o.loss + ": expected none, huber or cauchy");
  }
  options.loss_scale =
      option_quantity("--loss-scale", o.loss_scale, static_cast<int>(io::Dimension::kLength));
  const io::MetrologyData data = io::read_metrology_file(o.data);
  const std::vector<Measurement> measured = measurements_of(data);

  Calibration c;
  try {
    c = calibrate(design.geometry, design.readings.offset, design.readings.gain, measured, options);
  } catch (const std::invalid_argument& e) {
    throw io::InputError(o.data + ": " + e.what());
  }

  nlohmann::json json;
  std::ostringstream out;
  out << "hexapod calibrate: " << design.name << " (" << loaded.origin << ") from " << o.data
      << " (" << measured.size() << " poses)\n"
      << "model: |t + R b_i - a_i| = offset_i + gain_i reading_i; "
      << calibration_model_text(o.model) << "; loss " << o.loss
      << (o.loss == "none" ? "" : " at " + o.loss_scale) << "\n\n";
  out << "leg  rms before    max before    rms after     max after  converged\n";
  double before2 = 0, after2 = 0;
  for (int i = 0; i < kLegs; ++i) {
    const LegCalibration& leg = c.legs[i];
    out << "  " << i + 1 << "  " << io::pad_left(um(leg.rms_before), 11) << "  "
        << io::pad_left(um(leg.max_before), 12) << "  " << io::pad_left(um(leg.rms_after), 11)
        << "  " << io::pad_left(um(leg.max_after), 12) << "  " << (leg.converged ? "yes" : "no")
        << "\n";
    before2 += leg.rms_before * leg.rms_before;
    after2 += leg.rms_after * leg.rms_after;
  }
  const double rms_before = std::sqrt(before2 / kLegs), rms_after = std::sqrt(after2 / kLegs);
  out << "all  " << io::pad_left(um(rms_before), 11) << "                "
      << io::pad_left(um(rms_after), 11) << "\n\n";

  out << "parameter changes from nominal (1 sigma a priori, for " << o.model.noise << " noise):\n";
  std::vector<std::string> warnings;
  for (int i = 0; i < kLegs; ++i) {
    const LegCalibration& leg = c.legs[i];
    std::ostringstream line;
    line << "  leg " << i + 1 << ":";
    const Vec3<double> da = leg.a_base - design.geometry.a_base[i];
    const Vec3<double> db = leg.b_platform - design.geometry.b_platform[i];
    const double change[kLegParameters] = {da[0],
                                           da[1],
                                           da[2],
                                           db[0],
                                           db[1],
                                           db[2],
                                           leg.offset - design.readings.offset[i],
                                           leg.gain - design.readings.gain[i]};
    for (int p = 0; p < kLegParameters; ++p) {
      if (!leg.free[p]) continue;
      line << "  " << leg_parameter_name(p) << " " << change_text(p, change[p]) << " +- "
           << change_text(p, leg.sigma[p]);
    }
    out << line.str() << "\n";
    for (const std::string& d : undetermined_directions(i, leg, design.geometry))
      warnings.push_back(d);
  }
  out << "\n";
  std::vector<std::string> outliers;
  for (std::size_t n = 0; n < data.rows.size(); ++n)
    for (int i = 0; i < kLegs; ++i)
      if (c.legs[i].robust_weights[n] < kOutlierWeight)
        outliers.push_back("pose " + data.rows[n].pose_id + " (line " +
                           std::to_string(data.rows[n].line) + "), leg " + std::to_string(i + 1) +
                           ": residual " + um(c.legs[i].residuals_after[n]) + ", weight " +
                           io::fixed(c.legs[i].robust_weights[n], 3));
  if (!outliers.empty()) {
    out << "down-weighted by the " << o.loss << " loss (weight < " << kOutlierWeight << "):\n";
    for (const std::string& s : outliers) out << "  " << s << "\n";
    out << "\n";
  }
  if (!warnings.empty()) {
    out << "WARNING: the data cannot determine every parameter (singular values below "
        << kIdentifiableRatio << " of the largest):\n";
    for (const std::string& s : warnings) out << "  " << s << "\n";
    out << "  add poses over a wider range, or priors (--joint-prior, --offset-prior), or hold "
           "parameters (--hold)\n\n";
  }

  json["design"] = design.name;
  json["data"] = o.data;
  json["poses"] = measured.size();
  json["residual_rms_mm"] = {{"before", rms_before / units::kMm},
                             {"after", rms_after / units::kMm}};
  nlohmann::json base = nlohmann::json::array(), platform = nlohmann::json::array(),
                 offsets = nlohmann::json::array(), gains = nlohmann::json::array();
  nlohmann::json sigma_base = nlohmann::json::array(), sigma_platform = nlohmann::json::array(),
                 sigma_offsets = nlohmann::json::array(), sigma_gains = nlohmann::json::array();
  for (int i = 0; i < kLegs; ++i) {
    const LegCalibration& leg = c.legs[i];
    base.push_back(
        {leg.a_base[0] / units::kMm, leg.a_base[1] / units::kMm, leg.a_base[2] / units::kMm});
    platform.push_back({leg.b_platform[0] / units::kMm, leg.b_platform[1] / units::kMm,
                        leg.b_platform[2] / units::kMm});
    offsets.push_back(leg.offset / units::kMm);
    gains.push_back(leg.gain);
    sigma_base.push_back(
        {leg.sigma[kAx] / units::kMm, leg.sigma[kAy] / units::kMm, leg.sigma[kAz] / units::kMm});
    sigma_platform.push_back(
        {leg.sigma[kBx] / units::kMm, leg.sigma[kBy] / units::kMm, leg.sigma[kBz] / units::kMm});
    sigma_offsets.push_back(leg.sigma[kOffset] / units::kMm);
    sigma_gains.push_back(leg.sigma[kGain]);
  }
  json["base_joints_mm"] = base;
  json["platform_joints_mm"] = platform;
  json["offsets_mm"] = offsets;
  json["gains"] = gains;
  json["sigma"] = {{"base_joints_mm", sigma_base},
                   {"platform_joints_mm", sigma_platform},
                   {"offsets_mm", sigma_offsets},
                   {"gains", sigma_gains}};
  json["undetermined"] = warnings;
  json["outliers"] = outliers;

  if (!o.validate.empty()) {
    const io::MetrologyData other = io::read_metrology_file(o.validate);
    const std::vector<Measurement> check = measurements_of(other);
    out << "validation on " << o.validate << " (" << check.size() << " poses):\n"
        << "leg  rms nominal   rms calibrated\n";
    nlohmann::json legs = nlohmann::json::array();
    for (int i = 0; i < kLegs; ++i) {
      const LegResiduals n =
          residuals(design.geometry, design.readings.offset[i], design.readings.gain[i], i, check);
      const LegResiduals k = residuals(c.geometry, c.offsets[i], c.gains[i], i, check);
      out << "  " << i + 1 << "  " << io::pad_left(um(n.rms), 11) << "  "
          << io::pad_left(um(k.rms), 14) << "\n";
      legs.push_back(
          {{"rms_nominal_mm", n.rms / units::kMm}, {"rms_calibrated_mm", k.rms / units::kMm}});
    }
    const PoseErrors en =
        pose_errors(design.geometry, design.readings.offset, design.readings.gain, check);
    const PoseErrors ec = pose_errors(c.geometry, c.offsets, c.gains, check);
    out << "pose error at the focal plane through forward kinematics (rms, max):\n"
        << "  nominal model     " << um(en.position_rms) << ", " << um(en.position_max) << "; "
        << arcsec(en.angle_rms) << ", " << arcsec(en.angle_max) << "\n"
        << "  calibrated model  " << um(ec.position_rms) << ", " << um(ec.position_max) << "; "
        << arcsec(ec.angle_rms) << ", " << arcsec(ec.angle_max) << "\n";
    if (en.failed || ec.failed)
      out << "  forward kinematics did not converge for " << en.failed << " (nominal) and "
          << ec.failed << " (calibrated) poses; they are left out\n";
    const auto pose_json = [](const PoseErrors& e) {
      return nlohmann::json{{"position_rms_um", e.position_rms / kUm},
                            {"position_max_um", e.position_max / kUm},
                            {"angle_rms_arcsec", e.angle_rms / units::kArcsec},
                            {"angle_max_arcsec", e.angle_max / units::kArcsec},
                            {"fk_failures", e.failed}};
    };
    json["validation"] = {
        {"data", o.validate},
        {"legs", legs},
        {"pose_error", {{"nominal", pose_json(en)}, {"calibrated", pose_json(ec)}}}};
    out << "\n";
  }

  const std::string text = out.str();
  const std::string json_text = json.dump(2) + "\n";
  if (!o.output.dir.empty()) {
    io::OutputDirectory dir(o.output.dir, o.output.force);
    const std::string start_text =
        o.design.empty() ? std::string(io::kDefaultDesignText) : io::read_file_text(o.design);
    LegReadings readings;
    readings.offset = c.offsets;
    readings.gain = c.gains;
    dir.write("design.yaml",
              io::joints_design_yaml(start_text, design.name + " as calibrated",
                                     "hexapod calibrate " + o.data, c.geometry, readings,
                                     {"Calibrated by hexapod calibrate from " + o.data + " (" +
                                          std::to_string(measured.size()) + " poses)",
                                      "starting from the design " + loaded.origin}));
    dir.write("calibrate.txt", text);
    dir.write("calibrate.json", json_text);
    const bool figures = io::gnuplot_available();
    dir.write("report.md", "# " + design.name + " calibrated from " + o.data + "\n\n```\n" + text +
                               "```\n" +
                               (figures ? "\n![Leg-length residuals before and after the "
                                          "calibration](residuals.png)\n"
                                        : ""));
    if (figures) {
      io::Panel before{
          "Leg-length residuals, nominal model", "pose", "residual (um)", {}, {}, {}, {}};
      io::Panel after{
          "Leg-length residuals, calibrated model", "pose", "residual (um)", {}, {}, {}, {}};
      const char* colors[kLegs] = {io::kBlue,    io::kRed,       io::kGreen,
                                   io::kMagenta, io::kLightBlue, io::kBlack};
      for (int i = 0; i < kLegs; ++i) {
        io::Curve b{"leg " + std::to_string(i + 1), colors[i], {}, {}, true};
        io::Curve a = b;
        for (std::size_t n = 0; n < measured.size(); ++n) {
          const Measurement& m = measured[n];
          b.x.push_back(static_cast<double>(n + 1));
          b.y.push_back(model_residual(design.geometry, design.readings.offset[i],
                                       design.readings.gain[i], i, m) /
                        kUm);
          a.x.push_back(static_cast<double>(n + 1));
          a.y.push_back(c.legs[i].residuals_after[n] / kUm);
        }
        before.curves.push_back(b);
        after.curves.push_back(a);
      }
      io::render_figure(io::Figure{"residuals",
                                   "Calibration residuals",
                                   2,
                                   {before, after},
                                   design.name + " (" + loaded.origin + "), data " + o.data},
                        dir.staging_path());
    }
    dir.commit();
    std::cerr << "hexapod: wrote " << o.output.dir << "/\n";
  }
  std::cout << (o.json ? json_text : text);
  bool converged = true;
  for (const LegCalibration& leg : c.legs) converged = converged && leg.converged;
  return converged ? 0 : 1;
}

}  // namespace

void setup_calibrate(CLI::App& app, Command* command) {
  auto options = std::make_shared<CalibrateOptions>();
  CLI::App* sub = app.add_subcommand(
      "calibrate",
      "Estimate a built hexapod's joints and reading offsets (and gains) from metrology data "
      "(CSV: measured poses and leg readings), with uncertainties, the directions the data "
      "cannot see, outliers and, on validation data, the pose error removed. Exit status 0 when "
      "every leg's fit converged, 1 otherwise, 2 on bad input.\nExample: hexapod calibrate "
      "configs/decam-configuration-2.yaml results/sim/data.csv --validate results/sim2/data.csv");
  sub->add_option("design", options->design, "the nominal design (YAML)")->required();
  sub->add_option("data", options->data, "metrology data (CSV)")->required();
  sub->add_option("--validate", options->validate, "other metrology data to validate on (CSV)");
  add_calibration_model_options(*sub, options->model);
  sub->add_option("--loss", options->loss, "none, huber or cauchy")->capture_default_str();
  sub->add_option("--loss-scale", options->loss_scale, "where the robust loss bends")
      ->capture_default_str();
  sub->add_flag("--json", options->json, "print the result as JSON");
  add_output_options(*sub, options->output,
                     "design.yaml (calibrated, explicit joints), calibrate.txt, calibrate.json, "
                     "report.md and the residual figure");
  sub->callback([options, command] { *command = [options] { return run_calibrate(*options); }; });
}

}  // namespace hexapod::cli
