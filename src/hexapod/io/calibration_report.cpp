#include "hexapod/io/calibration_report.hpp"

#include <sstream>
#include <vector>

#include "hexapod/core/units.hpp"
#include "hexapod/io/format.hpp"
#include "hexapod/io/null_direction_text.hpp"

namespace hexapod::io {
namespace {

constexpr double kUm = units::kUm;

std::string um_text(double m) { return fixed(m / kUm, 2) + " um"; }
std::string arcsec_text(double rad) { return fixed(rad / units::kArcsec, 3) + " arcsec"; }

// A parameter's value in its unit: um for lengths, ppm for the gain.
std::string parameter_text(int p, double value) {
  if (p == kGain) return fixed(value * 1e6, 2) + " ppm";
  return um_text(value);
}

const char* loss_name(Loss loss) {
  switch (loss) {
    case Loss::kHuber:
      return "huber";
    case Loss::kCauchy:
      return "cauchy";
    case Loss::kNone:
      break;
  }
  return "none";
}

// "pose P7 (line 9), leg 3: residual 412.05 um, weight 0.243"
std::string down_weighted_text(const MetrologyData& data, const DownWeightedPose& d) {
  const MetrologyRow& row = data.rows[d.pose];
  return "pose " + row.pose_id + " (line " + std::to_string(row.line) + "), leg " +
         std::to_string(d.leg + 1) + ": residual " + um_text(d.residual) + ", weight " +
         fixed(d.weight, 3);
}

std::vector<std::string> down_weighted_lines(const MetrologyData& data, const CalibrationRun& run) {
  std::vector<std::string> lines;
  for (const DownWeightedPose& d : run.down_weighted) lines.push_back(down_weighted_text(data, d));
  return lines;
}

std::vector<std::string> undetermined_lines(const CalibrationRun& run) {
  std::vector<std::string> lines;
  for (const std::vector<NullDirection>& leg : run.undetermined)
    for (const std::string& line : undetermined_directions(leg)) lines.push_back(line);
  return lines;
}

// The fitted parameters' change from nominal, LegParameter order.
std::array<double, kLegParameters> parameter_changes(const Design& nominal,
                                                     const LegCalibration& leg, int i) {
  const Vec3<double> da = leg.a_base - nominal.geometry.a_base[i];
  const Vec3<double> db = leg.b_platform - nominal.geometry.b_platform[i];
  return {da[0],
          da[1],
          da[2],
          db[0],
          db[1],
          db[2],
          leg.offset - nominal.readings.offset[i],
          leg.gain - nominal.readings.gain[i]};
}

void residual_table(const CalibrationRun& run, std::ostream& out) {
  out << "leg  rms before    max before    rms after     max after  converged\n";
  for (int i = 0; i < kLegs; ++i) {
    const LegCalibration& leg = run.fit.legs[i];
    out << "  " << i + 1 << "  " << pad_left(um_text(leg.rms_before), 11) << "  "
        << pad_left(um_text(leg.max_before), 12) << "  " << pad_left(um_text(leg.rms_after), 11)
        << "  " << pad_left(um_text(leg.max_after), 12) << "  " << (leg.converged ? "yes" : "no")
        << "\n";
  }
  out << "all  " << pad_left(um_text(run.rms_before), 11) << "                "
      << pad_left(um_text(run.rms_after), 11) << "\n\n";
}

void change_lines(const Design& nominal, const CalibrationRun& run, std::ostream& out) {
  for (int i = 0; i < kLegs; ++i) {
    const LegCalibration& leg = run.fit.legs[i];
    const std::array<double, kLegParameters> change = parameter_changes(nominal, leg, i);
    out << "  leg " << i + 1 << ":";
    for (int p = 0; p < kLegParameters; ++p) {
      if (!leg.free[p]) continue;
      out << "  " << leg_parameter_name(p) << " " << parameter_text(p, change[p]) << " +- "
          << parameter_text(p, leg.sigma[p]);
    }
    out << "\n";
  }
  out << "\n";
}

std::string pose_error_text(const PoseErrorSummary& e) {
  return um_text(e.position_rms) + ", " + um_text(e.position_max) + "; " +
         arcsec_text(e.angle_rms) + ", " + arcsec_text(e.angle_max);
}

void validation_lines(const CalibrationValidation& v, const CalibrationContext& context,
                      std::ostream& out) {
  out << "validation on " << context.validation << " (" << v.poses << " poses):\n"
      << "leg  rms nominal   rms calibrated\n";
  for (int i = 0; i < kLegs; ++i)
    out << "  " << i + 1 << "  " << pad_left(um_text(v.nominal[i].rms), 11) << "  "
        << pad_left(um_text(v.calibrated[i].rms), 14) << "\n";
  out << "pose error at the focal plane through forward kinematics (rms, max):\n"
      << "  nominal model     " << pose_error_text(v.pose_nominal) << "\n"
      << "  calibrated model  " << pose_error_text(v.pose_calibrated) << "\n";
  if (v.pose_nominal.failed || v.pose_calibrated.failed)
    out << "  forward kinematics did not converge for " << v.pose_nominal.failed
        << " (nominal) and " << v.pose_calibrated.failed
        << " (calibrated) poses; they are left out\n";
  out << "\n";
}

nlohmann::json mm_triple(const Vec3<double>& v) {
  return {v[0] / units::kMm, v[1] / units::kMm, v[2] / units::kMm};
}

nlohmann::json pose_error_json(const PoseErrorSummary& e) {
  return {{"position_rms_um", e.position_rms / kUm},
          {"position_max_um", e.position_max / kUm},
          {"angle_rms_arcsec", e.angle_rms / units::kArcsec},
          {"angle_max_arcsec", e.angle_max / units::kArcsec},
          {"fk_failures", e.failed}};
}

}  // namespace

std::string calibration_text(const Design& nominal, const MetrologyData& data,
                             const CalibrationRun& run, const CalibrationContext& context) {
  std::ostringstream out;
  out << "hexapod calibrate: " << nominal.name << " (" << context.design_origin << ") from "
      << data.source << " (" << run.poses << " poses)\n"
      << provenance_text(context.provenance, "")
      << "model: |t + R b_i - a_i| = offset_i + gain_i reading_i; " << context.model << "; loss "
      << loss_name(context.loss) << (context.loss == Loss::kNone ? "" : " at " + context.loss_scale)
      << "\n\n";
  residual_table(run, out);
  out << "parameter changes from nominal (1 sigma a priori, for " << context.noise << " noise):\n";
  change_lines(nominal, run, out);
  const std::vector<std::string> outliers = down_weighted_lines(data, run);
  if (!outliers.empty()) {
    out << "down-weighted by the " << loss_name(context.loss) << " loss (weight < "
        << kOutlierWeight << "):\n";
    for (const std::string& s : outliers) out << "  " << s << "\n";
    out << "\n";
  }
  const std::vector<std::string> warnings = undetermined_lines(run);
  if (!warnings.empty()) {
    out << "WARNING: the data cannot determine every parameter (singular values below "
        << kIdentifiableRatio << " of the largest):\n";
    for (const std::string& s : warnings) out << "  " << s << "\n";
    out << "  add poses over a wider range, or priors (--joint-prior, --offset-prior), or hold "
           "parameters (--hold)\n\n";
  }
  if (run.validation) validation_lines(*run.validation, context, out);
  return out.str();
}

nlohmann::json calibration_json(const Design& nominal, const MetrologyData& data,
                                const CalibrationRun& run, const CalibrationContext& context) {
  nlohmann::json json;
  json["design"] = nominal.name;
  json["data"] = data.source;
  json["provenance"] = provenance_json(context.provenance);
  json["poses"] = run.poses;
  json["residual_rms_mm"] = {{"before", run.rms_before / units::kMm},
                             {"after", run.rms_after / units::kMm}};
  nlohmann::json base = nlohmann::json::array(), platform = nlohmann::json::array(),
                 offsets = nlohmann::json::array(), gains = nlohmann::json::array();
  nlohmann::json sigma_base = nlohmann::json::array(), sigma_platform = nlohmann::json::array(),
                 sigma_offsets = nlohmann::json::array(), sigma_gains = nlohmann::json::array();
  for (const LegCalibration& leg : run.fit.legs) {
    base.push_back(mm_triple(leg.a_base));
    platform.push_back(mm_triple(leg.b_platform));
    offsets.push_back(leg.offset / units::kMm);
    gains.push_back(leg.gain);
    sigma_base.push_back(mm_triple(Vec3<double>(leg.sigma[kAx], leg.sigma[kAy], leg.sigma[kAz])));
    sigma_platform.push_back(
        mm_triple(Vec3<double>(leg.sigma[kBx], leg.sigma[kBy], leg.sigma[kBz])));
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
  json["undetermined"] = undetermined_lines(run);
  json["outliers"] = down_weighted_lines(data, run);
  if (run.validation) {
    const CalibrationValidation& v = *run.validation;
    nlohmann::json legs = nlohmann::json::array();
    for (int i = 0; i < kLegs; ++i)
      legs.push_back({{"rms_nominal_mm", v.nominal[i].rms / units::kMm},
                      {"rms_calibrated_mm", v.calibrated[i].rms / units::kMm}});
    json["validation"] = {{"data", context.validation},
                          {"legs", legs},
                          {"pose_error",
                           {{"nominal", pose_error_json(v.pose_nominal)},
                            {"calibrated", pose_error_json(v.pose_calibrated)}}}};
  }
  return json;
}

}  // namespace hexapod::io
