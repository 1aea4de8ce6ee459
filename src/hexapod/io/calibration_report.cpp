#include "hexapod/io/calibration_report.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "hexapod/core/units.hpp"
#include "hexapod/io/display_columns.hpp"
#include "hexapod/io/display_units.hpp"
#include "hexapod/io/figure_style.hpp"
#include "hexapod/io/format.hpp"
#include "hexapod/io/null_direction_text.hpp"
#include "hexapod/io/reading_units.hpp"
#include "hexapod/io/text_wrap.hpp"
#include "hexapod/io/truth_report.hpp"

namespace hexapod::io {
namespace {

constexpr double kUm = units::kUm;
constexpr double kPpm = 1e-6;

constexpr int kResidualWidth = 18;   // the residual table's columns: "  rms before [um]"
constexpr int kParameterWidth = 10;  // the parameter tables' columns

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

// "the residuals are 236x the stated 1 um noise (variance factor 5.57e+04): sigmas scaled by it"
std::string noise_text(const CalibrationRun& run, const CalibrationContext& context) {
  const double vf = run.fit.variance_factor;
  if (!std::isfinite(vf))
    return "noise: the variance factor is n/a (no more residuals than parameters): sigmas are "
           "for the stated " +
           context.noise;
  return "noise: the residuals are " + significant(std::sqrt(vf), 3) + "x the stated " +
         context.noise + " (variance factor " + significant(vf, 3) + "): " +
         (context.a_priori_sigmas ? "sigmas are for the stated noise (--a-priori-sigmas)"
                                  : "sigmas scaled by it");
}

// "loss huber at 590.1 um (2.5 robust spreads of the least-squares residuals, 236.0 um)"
std::string loss_text(const CalibrationRun& run, const CalibrationContext& context) {
  if (context.loss == Loss::kNone) return "loss none";
  const std::string at =
      std::string("loss ") + loss_name(context.loss) + " at " + length_text(run.fit.loss_scale);
  if (!run.fit.loss_scale_from_data) return at;
  return at + " (" + significant(kLossScaleSpreads, 3) +
         " robust spreads of the least-squares residuals, " + length_text(run.fit.robust_spread) +
         ")";
}

// "pose P7 (line 9), leg 3: residual 412.05 um, weight 0.243"
std::string down_weighted_text(const MetrologyData& data, const DownWeightedPose& d) {
  const MetrologyRow& row = data.rows[d.pose];
  return "pose " + row.pose_id + " (line " + std::to_string(row.line) + "), leg " +
         std::to_string(d.leg + 1) + ": residual " + length_text(d.residual) + ", weight " +
         fixed(d.weight, 3);
}

std::vector<std::string> down_weighted_lines(const MetrologyData& data, const CalibrationRun& run) {
  std::vector<std::string> lines;
  for (const DownWeightedPose& d : run.down_weighted) lines.push_back(down_weighted_text(data, d));
  return lines;
}

// "metrology frame z 0.71, leg 2 offset -0.70": a coupled direction's components.
std::string coupled_components(const std::vector<CoupledComponent>& components) {
  std::string text;
  for (const CoupledComponent& c : components) {
    if (!text.empty()) text += ", ";
    if (c.block < kLegs)
      text += "leg " + std::to_string(c.block + 1) + " " + leg_parameter_name(c.parameter);
    else
      text += std::string(c.block == kMetrologyFrameBlock ? "metrology" : "measured") + " frame " +
              frame_parameter_name(c.parameter);
    text += ' ';
    text += fixed(c.value, 2);
  }
  return text;
}

std::vector<std::string> undetermined_lines(const CalibrationRun& run) {
  std::vector<std::string> lines;
  for (const std::vector<NullDirection>& leg : run.undetermined)
    for (const std::string& line : undetermined_directions(leg)) lines.push_back(line);
  for (const std::vector<CoupledComponent>& d : run.fit.coupled_null_directions)
    lines.push_back("the frames and the legs cannot be told apart with these poses (direction: " +
                    coupled_components(d) + ")");
  return lines;
}

// The residual table, a column per statistic (each in the unit its values read well in); a leg
// whose fit stopped short is named below it.
void residual_table(const CalibrationRun& run, std::ostream& out) {
  std::array<std::vector<double>, 4> columns;
  for (const LegCalibration& leg : run.fit.legs) {
    columns[0].push_back(leg.rms_before);
    columns[1].push_back(leg.max_before);
    columns[2].push_back(leg.rms_after);
    columns[3].push_back(leg.max_after);
  }
  columns[0].push_back(run.rms_before);
  columns[2].push_back(run.rms_after);
  std::array<DisplayColumn, 4> unit;
  for (int c = 0; c < 4; ++c) unit[c] = length_column(columns[c]);
  const char* names[] = {"rms before", "max before", "rms after", "max after"};
  out << "leg-length residuals (measured minus model):\nleg";
  for (int c = 0; c < 4; ++c)
    out << pad_left(std::string(names[c]) + " [" + unit[c].unit.name + "]", kResidualWidth);
  out << "\n";
  for (int i = 0; i < kLegs; ++i) {
    out << "  " << i + 1;
    for (int c = 0; c < 4; ++c) out << pad_left(unit[c].text(columns[c][i]), kResidualWidth);
    out << "\n";
  }
  out << "all" << pad_left(unit[0].text(run.rms_before), kResidualWidth)
      << std::string(kResidualWidth, ' ') << pad_left(unit[2].text(run.rms_after), kResidualWidth)
      << "\n";
  for (int i = 0; i < kLegs; ++i)
    if (!run.fit.legs[i].converged)
      out << wrap_text("leg " + std::to_string(i + 1) + ": the fit did not converge (" +
                           fit_stop_text(run.fit.legs[i]) + "); its values are not reliable",
                       "  ", "    ");
  out << "\n";
}

// The free parameters' changes from nominal and their 1 sigma, two tables with the same columns:
// one unit per parameter (um or mm; ppm or % of the nominal gain for the gain), "held" where a
// leg holds it.
void change_tables(const Design& nominal, const CalibrationRun& run,
                   const CalibrationContext& context, std::ostream& out) {
  std::vector<int> parameters;
  for (int p = 0; p < kLegParameters; ++p) {
    bool free = false;
    for (const LegCalibration& leg : run.fit.legs) free = free || leg.free[p];
    if (free) parameters.push_back(p);
  }
  std::array<std::array<double, kLegParameters>, kLegs> change;
  for (int i = 0; i < kLegs; ++i) change[i] = leg_parameter_changes(nominal, run.fit.legs[i], i);
  std::vector<DisplayColumn> unit;
  for (const int p : parameters) {
    std::vector<double> values;
    for (int i = 0; i < kLegs; ++i) {
      values.push_back(change[i][p]);
      values.push_back(reported_sigma(run.fit.legs[i], p, context));
    }
    unit.push_back(p == kGain ? ratio_column(values) : length_column(values));
  }
  const auto header = [&] {
    out << "leg ";
    for (const int p : parameters) out << pad_left(leg_parameter_name(p), kParameterWidth);
    out << "\n    ";
    for (const DisplayColumn& u : unit) out << pad_left(u.unit.name, kParameterWidth);
    out << "\n";
  };
  const auto rows = [&](const auto& value) {
    for (int i = 0; i < kLegs; ++i) {
      const LegCalibration& leg = run.fit.legs[i];
      out << "  " << i + 1 << " ";
      for (std::size_t c = 0; c < parameters.size(); ++c)
        out << pad_left(leg.free[parameters[c]] ? unit[c].text(value(i, parameters[c])) : "held",
                        kParameterWidth);
      out << "\n";
    }
  };
  out << "parameter changes from nominal:\n";
  header();
  rows([&](int i, int p) { return change[i][p]; });
  const bool scaled = !context.a_priori_sigmas && std::isfinite(run.fit.variance_factor);
  out << "\n"
      << wrap_text(scaled
                       ? "their 1 sigma uncertainties (scaled by the residuals, " +
                             significant(std::sqrt(run.fit.variance_factor), 3) + "x the stated " +
                             context.noise + " noise):"
                       : "their 1 sigma uncertainties (a priori, for " + context.noise + " noise):",
                   "", "  ");
  header();
  rows([&](int i, int p) { return reported_sigma(run.fit.legs[i], p, context); });
  if (std::find(parameters.begin(), parameters.end(), kGain) != parameters.end())
    out << wrap_text("gain: relative to the nominal gain, (gain - nominal) / nominal", "", "  ");
  out << "\n";
}

// The two fitted frames and their 1 sigma: translation x y z, rotation Rx Ry Rz (the design's
// platform_pose convention); the values in one unit per kind, the sigmas in their own (with the
// unit in each cell: a frame's offset reads in mm, its uncertainty in um).
void frame_table(const Calibration& fit, const CalibrationContext& context, std::ostream& out) {
  constexpr int kCell = 13;  // 22 + 6 x 13 = 100 columns
  const FrameFit& frames = *fit.frames;
  const std::array<const FrameEstimate*, 2> fitted = {&frames.metrology, &frames.measured};
  const char* names[] = {"metrology in base", "measured in platform"};
  std::array<Vec6<double>, 2> value, sigma;
  std::vector<double> lengths, angles, length_sigmas, angle_sigmas;
  for (int f = 0; f < 2; ++f) {
    value[f] << fitted[f]->pose.translation, tip_tilt_twist_angles(fitted[f]->pose.rotation);
    sigma[f] = context.a_priori_sigmas ? fitted[f]->sigma : fitted[f]->sigma_scaled;
    for (int j = 0; j < 6; ++j) (j < 3 ? lengths : angles).push_back(value[f][j]);
    for (int j = 0; j < 6; ++j) (j < 3 ? length_sigmas : angle_sigmas).push_back(sigma[f][j]);
  }
  const DisplayColumn length = length_column(lengths), angle = angle_column(angles);
  const DisplayColumn length_sigma = length_column(length_sigmas),
                      angle_sigma = angle_column(angle_sigmas);
  out << "frames (fitted with the legs; the joints above are in the design's frames):\n"
      << std::string(22, ' ');
  for (int j = 0; j < 6; ++j)
    out << pad_left(
        std::string(frame_parameter_name(j)) + " [" + (j < 3 ? length : angle).unit.name + "]",
        kCell);
  out << "\n";
  for (int f = 0; f < 2; ++f) {
    out << "  " << pad_right(names[f], 20);
    for (int j = 0; j < 6; ++j) out << pad_left((j < 3 ? length : angle).text(value[f][j]), kCell);
    out << "\n  " << pad_right("  1 sigma", 20);
    for (int j = 0; j < 6; ++j) {
      const DisplayColumn& c = j < 3 ? length_sigma : angle_sigma;
      out << pad_left(c.text(sigma[f][j]) + " " + c.unit.name, kCell);
    }
    out << "\n";
  }
  if (!fit.base_gauge || !fit.platform_gauge)
    out << wrap_text("held joint coordinates fix the " +
                         std::string(!fit.base_gauge && !fit.platform_gauge ? "base and platform"
                                     : !fit.base_gauge                      ? "base"
                                                                            : "platform") +
                         " side's frame instead of the gauge",
                     "  ", "    ");
  out << "\n";
}

nlohmann::json frame_json(const FrameEstimate& f, const CalibrationContext& context) {
  const Vec3<double> angles = tip_tilt_twist_angles(f.pose.rotation);
  const Vec6<double>& sigma = context.a_priori_sigmas ? f.sigma : f.sigma_scaled;
  nlohmann::json t = nlohmann::json::array(), r = nlohmann::json::array(),
                 st = nlohmann::json::array(), sr = nlohmann::json::array();
  for (int j = 0; j < 3; ++j) {
    t.push_back(f.pose.translation[j] / units::kMm);
    r.push_back(angles[j] / units::kDeg);
    st.push_back(sigma[j] / units::kMm);
    sr.push_back(sigma[3 + j] / units::kDeg);
  }
  return {{"translation_mm", t},
          {"rotation_deg", r},
          {"sigma", {{"translation_mm", st}, {"rotation_deg", sr}}}};
}

const char* fit_stop_key(FitStop stop) {
  switch (stop) {
    case FitStop::kConvergedAtLimit:
      return "converged at the iteration limit";
    case FitStop::kIterationLimit:
      return "iteration limit";
    case FitStop::kFailure:
      return "failure";
    case FitStop::kConverged:
      break;
  }
  return "converged";
}

nlohmann::json legs_json(const CalibrationRun& run) {
  nlohmann::json legs = nlohmann::json::array();
  for (int i = 0; i < kLegs; ++i) {
    const LegCalibration& leg = run.fit.legs[i];
    const std::string reason = fit_stop_text(leg);
    legs.push_back({{"leg", i + 1},
                    {"converged", leg.converged},
                    {"stop", fit_stop_key(leg.stop)},
                    {"reason", reason.empty() ? nlohmann::json() : nlohmann::json(reason)},
                    {"iterations", leg.iterations},
                    {"variance_factor", std::isfinite(leg.variance_factor)
                                            ? nlohmann::json(leg.variance_factor)
                                            : nlohmann::json()},
                    {"rms_before_mm", leg.rms_before / units::kMm},
                    {"rms_after_mm", leg.rms_after / units::kMm},
                    {"max_before_mm", leg.max_before / units::kMm},
                    {"max_after_mm", leg.max_after / units::kMm}});
  }
  return legs;
}

// "n/a" for a pose error forward kinematics could not give.
std::string optional_text(const std::optional<double>& value, std::string (*text)(double, int)) {
  return value ? text(*value, 4) : "n/a";
}

// The validation residuals, per leg and over all legs: RMS and max of each model, a column each
// in the unit its values read well in.
void validation_residual_table(const CalibrationValidation& v, std::ostream& out) {
  std::array<std::vector<double>, 4> columns;
  for (int i = 0; i <= kLegs; ++i) {
    const ResidualSummary& n = i < kLegs ? v.nominal[i] : v.all_nominal;
    const ResidualSummary& c = i < kLegs ? v.calibrated[i] : v.all_calibrated;
    columns[0].push_back(n.rms);
    columns[1].push_back(n.max);
    columns[2].push_back(c.rms);
    columns[3].push_back(c.max);
  }
  const char* names[] = {"rms nominal", "max nominal", "rms calibrated", "max calibrated"};
  constexpr int kWidths[] = {20, 20, 22, 22};
  std::array<DisplayColumn, 4> unit;
  out << "leg";
  for (int c = 0; c < 4; ++c) {
    unit[c] = length_column(columns[c]);
    out << pad_left(std::string(names[c]) + " [" + unit[c].unit.name + "]", kWidths[c]);
  }
  out << "\n";
  for (int i = 0; i <= kLegs; ++i) {
    out << (i < kLegs ? "  " + std::to_string(i + 1) : std::string("all"));
    for (int c = 0; c < 4; ++c) out << pad_left(unit[c].text(columns[c][i]), kWidths[c]);
    out << "\n";
  }
}

void validation_lines(const Design& nominal, const CalibrationValidation& v,
                      const CalibrationContext& context, std::ostream& out) {
  out << wrap_text(
      "validation on " + context.validation + " (" + std::to_string(v.poses) + " poses):", "",
      "  ");
  validation_residual_table(v, out);
  // Each model's column in the units its own errors read well in: they differ a thousandfold.
  const PoseErrorSummary& n = v.pose_nominal;
  const PoseErrorSummary& c = v.pose_calibrated;
  out << (nominal.reference_points_given
              ? std::string("pose error at the focal plane through forward kinematics:\n")
              : wrap_text("pose error at the platform frame's origin through forward kinematics "
                          "(the design gives no reference points):",
                          "", "  "))
      << "  " << pad_right("", 14) << pad_left("nominal", 16) << pad_left("calibrated", 16) << "\n";
  const auto row = [&](const char* name, const std::string& a, const std::string& b) {
    out << "  " << pad_right(name, 14) << pad_left(a, 16) << pad_left(b, 16) << "\n";
  };
  row("position rms", optional_text(n.position_rms, length_text),
      optional_text(c.position_rms, length_text));
  row("position max", optional_text(n.position_max, length_text),
      optional_text(c.position_max, length_text));
  row("angle rms", optional_text(n.angle_rms, angle_text), optional_text(c.angle_rms, angle_text));
  row("angle max", optional_text(n.angle_max, angle_text), optional_text(c.angle_max, angle_text));
  if (n.failed || c.failed) {
    const bool none = n.failed == v.poses || c.failed == v.poses;
    out << wrap_text("forward kinematics did not converge for " + std::to_string(n.failed) +
                         " (nominal) and " + std::to_string(c.failed) + " (calibrated) of the " +
                         std::to_string(v.poses) + " poses; they are left out" +
                         (none ? " (n/a: it converged at none)" : ""),
                     "  ", "    ");
  }
  out << "\n";
}

nlohmann::json mm_triple(const Vec3<double>& v) {
  return {v[0] / units::kMm, v[1] / units::kMm, v[2] / units::kMm};
}

// In `unit`, null for none.
nlohmann::json optional_in(const std::optional<double>& si, double unit) {
  return si ? nlohmann::json(*si / unit) : nlohmann::json(nullptr);
}

nlohmann::json pose_error_json(const PoseErrorSummary& e) {
  return {{"position_rms_um", optional_in(e.position_rms, kUm)},
          {"position_max_um", optional_in(e.position_max, kUm)},
          {"angle_rms_arcsec", optional_in(e.angle_rms, units::kArcsec)},
          {"angle_max_arcsec", optional_in(e.angle_max, units::kArcsec)},
          {"fk_failures", e.failed}};
}

}  // namespace

double reported_sigma(const LegCalibration& leg, int parameter, const CalibrationContext& context) {
  return hexapod::reported_sigma(leg, parameter, context.a_priori_sigmas);
}

std::string fit_stop_text(const LegCalibration& leg) {
  switch (leg.stop) {
    case FitStop::kConverged:
      return "";
    case FitStop::kConvergedAtLimit:
      return "stopped at the iteration limit after " + std::to_string(leg.iterations) +
             " iterations, its last step " + length_text(leg.last_step) + " below " +
             significant(kConvergedStepSigmas, 3) + " of the smallest sigma: counted as converged";
    case FitStop::kIterationLimit:
      return "stopped at the iteration limit after " + std::to_string(leg.iterations) +
             " iterations, still moving (last step " + length_text(leg.last_step) +
             "); raise --max-iterations, or with a robust loss a larger --loss-scale";
    case FitStop::kFailure:
      return "the solver failed: " + leg.status;
  }
  return "";
}

std::vector<CalibrationWarning> calibration_report_warnings(const MetrologyData& data,
                                                            const CalibrationRun& run,
                                                            const CalibrationContext& context) {
  return calibration_warnings(data, run, undetermined_lines(run), context.plausible_change,
                              context.accept_undetermined);
}

std::string calibration_text(const Design& nominal, const MetrologyData& data,
                             const CalibrationRun& run, const CalibrationContext& context) {
  std::ostringstream out;
  out << wrap_text("hexapod calibrate: " + nominal.name + " from " + data.source + " (" +
                       std::to_string(run.poses) + " poses)",
                   "", "  ")
      << provenance_text(context.provenance, "")
      << wrap_text("model: |t + R b_i - a_i| = offset_i + gain_i reading_i" +
                       std::string(run.fit.frames ? " (t, R the measured pose in the fitted frames)"
                                                  : "") +
                       "; " + context.model + "; " + loss_text(run, context),
                   "", "  ")
      << wrap_text(noise_text(run, context), "", "  ") << "\n";
  for (const CalibrationWarning& w : calibration_report_warnings(data, run, context))
    out << warning_text(w, kTerminalWidth) << "\n";
  residual_table(run, out);
  change_tables(nominal, run, context, out);
  if (run.fit.frames) frame_table(run.fit, context, out);
  if (run.truth) out << truth_text(run.fit, *run.truth, context.truth) << "\n";
  const std::vector<std::string> outliers = down_weighted_lines(data, run);
  if (!outliers.empty()) {
    out << "down-weighted by the " << loss_name(context.loss) << " loss (weight < "
        << kOutlierWeight << "):\n";
    for (const std::string& s : outliers) out << wrap_text(s, "  ", "    ");
    out << "\n";
  }
  if (run.validation) validation_lines(nominal, *run.validation, context, out);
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
  const double vf = run.fit.variance_factor;
  json["noise"] = {
      {"stated", context.noise},
      {"variance_factor", std::isfinite(vf) ? nlohmann::json(vf) : nlohmann::json()},
      {"residual_over_noise", std::isfinite(vf) ? nlohmann::json(std::sqrt(vf)) : nlohmann::json()},
      {"sigmas", context.a_priori_sigmas || !std::isfinite(vf) ? "a priori" : "scaled"}};
  json["loss"] = {
      {"name", loss_name(context.loss)},
      {"scale_mm", context.loss == Loss::kNone ? nlohmann::json()
                                               : nlohmann::json(run.fit.loss_scale / units::kMm)},
      {"scale_from_data", context.loss != Loss::kNone && run.fit.loss_scale_from_data},
      {"robust_spread_mm", run.fit.robust_spread / units::kMm}};
  json["converged"] = run.converged;
  json["legs"] = legs_json(run);
  json["frames"] = run.fit.frames
                       ? nlohmann::json{{"base", frame_json(run.fit.frames->metrology, context)},
                                        {"platform", frame_json(run.fit.frames->measured, context)}}
                       : nlohmann::json();
  nlohmann::json base = nlohmann::json::array(), platform = nlohmann::json::array(),
                 offsets = nlohmann::json::array(), gains = nlohmann::json::array(),
                 gain_changes = nlohmann::json::array();
  nlohmann::json sigma_base = nlohmann::json::array(), sigma_platform = nlohmann::json::array(),
                 sigma_offsets = nlohmann::json::array(), sigma_gains = nlohmann::json::array();
  const ReadingUnit reading = nominal.readings.unit;
  for (int i = 0; i < kLegs; ++i) {
    const LegCalibration& leg = run.fit.legs[i];
    base.push_back(mm_triple(leg.a_base));
    platform.push_back(mm_triple(leg.b_platform));
    offsets.push_back(leg.offset / units::kMm);
    gains.push_back(leg.gain / gain_unit(reading).si_per_unit);
    gain_changes.push_back(leg_parameter_changes(nominal, leg, i)[kGain] / kPpm);
    const auto sigma = [&](int p) { return reported_sigma(leg, p, context); };
    sigma_base.push_back(mm_triple(Vec3<double>(sigma(kAx), sigma(kAy), sigma(kAz))));
    sigma_platform.push_back(mm_triple(Vec3<double>(sigma(kBx), sigma(kBy), sigma(kBz))));
    sigma_offsets.push_back(sigma(kOffset) / units::kMm);
    sigma_gains.push_back(sigma(kGain) / kPpm);
  }
  json["base_joints_mm"] = base;
  json["platform_joints_mm"] = platform;
  json["offsets_mm"] = offsets;
  json[gains_key("gains", reading)] = gains;
  json["gain_changes_ppm"] = gain_changes;
  json["sigma"] = {{"base_joints_mm", sigma_base},
                   {"platform_joints_mm", sigma_platform},
                   {"offsets_mm", sigma_offsets},
                   {"gains_ppm", sigma_gains}};
  nlohmann::json warnings = nlohmann::json::array();
  for (const CalibrationWarning& w : calibration_report_warnings(data, run, context))
    warnings.push_back(warning_line(w));
  json["warnings"] = warnings;
  json["plausibility"] = plausibility_json(data, run.plausibility);
  json["accepted_undetermined"] = context.accept_undetermined && has_undetermined(run);
  json["undetermined"] = undetermined_lines(run);
  json["outliers"] = down_weighted_lines(data, run);
  if (run.truth) json["truth"] = truth_json(*run.truth, context.truth);
  if (run.validation) {
    const CalibrationValidation& v = *run.validation;
    nlohmann::json legs = nlohmann::json::array();
    for (int i = 0; i < kLegs; ++i)
      legs.push_back({{"rms_nominal_mm", v.nominal[i].rms / units::kMm},
                      {"max_nominal_mm", v.nominal[i].max / units::kMm},
                      {"rms_calibrated_mm", v.calibrated[i].rms / units::kMm},
                      {"max_calibrated_mm", v.calibrated[i].max / units::kMm}});
    json["validation"] = {{"data", context.validation},
                          {"residual_rms_mm",
                           {{"nominal", v.all_nominal.rms / units::kMm},
                            {"calibrated", v.all_calibrated.rms / units::kMm}}},
                          {"residual_max_mm",
                           {{"nominal", v.all_nominal.max / units::kMm},
                            {"calibrated", v.all_calibrated.max / units::kMm}}},
                          {"legs", legs},
                          {"pose_error",
                           {{"nominal", pose_error_json(v.pose_nominal)},
                            {"calibrated", pose_error_json(v.pose_calibrated)}}}};
  }
  return json;
}

}  // namespace hexapod::io
