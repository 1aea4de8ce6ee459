#include "hexapod/io/calibration_warnings.hpp"

#include <algorithm>
#include <cmath>

#include "hexapod/core/units.hpp"
#include "hexapod/io/display_units.hpp"
#include "hexapod/io/format.hpp"
#include "hexapod/io/orientation_conventions.hpp"
#include "hexapod/io/text_wrap.hpp"

namespace hexapod::io {
namespace {

// "+102.1 mm", "-0.4871 mm"; a gain's relative change "+1.520 %".
std::string implausible_change_text(const ImplausibleChange& c) {
  const std::string sign = c.change > 0 ? "+" : "";
  if (c.parameter == kGain) return sign + significant(c.change * 100, 4) + " %";
  return sign + length_text(c.change);
}

// "5 mm", "4.25 mm": a bound without trailing zeros.
std::string bound_text(double m) {
  const DisplayUnit unit = length_unit_for(m);
  return significant(m / unit.si_per_unit, 4) + " " + unit.name;
}

bool bounds_differ(const Plausibility& p) {
  return std::any_of(p.length_bound.begin(), p.length_bound.end(),
                     [&](double b) { return b != p.change_bound; });
}

// "leg 1: a_x +102.1 mm, a_y -71.50 mm, ..." for each leg with an implausible change.
std::vector<std::string> change_lines(const Plausibility& p) {
  std::vector<std::string> lines;
  for (int i = 0; i < kLegs; ++i) {
    std::string line;
    for (const ImplausibleChange& c : p.changes) {
      if (c.leg != i) continue;
      line += (line.empty() ? "leg " + std::to_string(i + 1) + ": " : ", ") +
              leg_parameter_name(c.parameter) + " " + implausible_change_text(c);
    }
    if (line.empty()) continue;
    if (bounds_differ(p)) line += " (bound " + bound_text(p.length_bound[i]) + ")";
    lines.push_back(line);
  }
  return lines;
}

// The alternatives' residuals: "R = Rz(rz) Ry(ry) Rx(rx) (...): 281.2 mm".
std::vector<std::string> alternative_lines(const MetrologyData& data, const Plausibility& p) {
  const std::vector<OrientationConvention> conventions =
      alternative_conventions(data.orientation_form);
  std::vector<std::string> lines;
  for (std::size_t k = 0; k < p.alternative_rms.size() && k < conventions.size(); ++k)
    lines.push_back(convention_text(conventions[k]) + ": " + length_text(p.alternative_rms[k]) +
                    " RMS");
  return lines;
}

}  // namespace

std::vector<CalibrationWarning> calibration_warnings(const MetrologyData& data,
                                                     const CalibrationRun& run,
                                                     const std::vector<std::string>& undetermined,
                                                     const std::string& change_bound,
                                                     bool accepted) {
  const Plausibility& p = run.plausibility;
  std::vector<CalibrationWarning> out;
  const std::string documented = convention_text(documented_convention(data.orientation_form));
  if (p.residual_implausible && data.poses_from_targets) {
    CalibrationWarning w;
    w.what = "the nominal model misses the data by " + length_text(p.residual_rms) +
             " RMS at the poses the targets give, more than a machined hexapod can be off (" +
             bound_text(p.residual_bound) +
             "). Is the design file the hexapod measured? Are the readings those of the legs "
             "L1 to L6 of the design, in its unit?";
    out.push_back(w);
  } else if (p.residual_implausible) {
    CalibrationWarning w;
    w.what = "the nominal model misses the data by " + length_text(p.residual_rms) +
             (run.fit.frames ? " RMS through the fitted frames" : " RMS") +
             ", more than a machined hexapod can be off (" + bound_text(p.residual_bound) +
             "). Is the design file the hexapod measured? " +
             (run.fit.frames ? std::string()
                             : std::string("Is the metrology frame the base frame (--fit-frames "
                                           "fits it)? ")) +
             "Are the poses in the documented convention, " + documented +
             " (docs/formats.md, \"Metrology data (CSV)\")?";
    if (!p.better_alternative) {
      w.items.push_back("the other pose conventions fit no better:");
      for (const std::string& line : alternative_lines(data, p)) w.items.push_back("  " + line);
    }
    out.push_back(w);
  }
  if (p.better_alternative) {
    const int k = *p.better_alternative;
    const OrientationConvention c = alternative_conventions(data.orientation_form)[k];
    CalibrationWarning w;
    w.what = "read as " + convention_text(c) +
             ", the orientation columns fit the nominal model to " +
             length_text(p.alternative_rms[k]) + " RMS, against " + length_text(p.residual_rms) +
             " as documented: the file is probably written that way (a reading is named when it "
             "fits ten times better)";
    w.advice = "rewrite the orientation columns in the documented convention, and calibrate again";
    out.push_back(w);
  }
  if (has_undetermined(run)) {
    CalibrationWarning w;
    w.what = "the data cannot determine every parameter:";
    w.items = undetermined;
    w.advice =
        "along these directions the values are the noise's, not measured: add poses over a "
        "wider range, or priors (--joint-prior, --offset-prior), or hold parameters (--hold)" +
        std::string(accepted ? "; accepted with --accept-undetermined"
                             : "; exit status 1 (--accept-undetermined accepts them)");
    out.push_back(w);
  }
  if (!p.changes.empty()) {
    CalibrationWarning w;
    w.what = std::to_string(p.changes.size()) +
             (p.changes.size() == 1 ? " parameter changes" : " parameters change") +
             " by more than a machined hexapod can be off (" + change_bound +
             " for a joint coordinate or an offset, or 1 % of the leg's nominal length if "
             "smaller; 1 % for a gain; --plausible-change sets the length):";
    w.items = change_lines(p);
    w.advice = has_undetermined(run)
                   ? "changes this large come from the directions the data cannot determine "
                     "(above), or say the nominal design is not the hexapod measured, or the "
                     "data is read wrong"
                   : "a change this large says the nominal design is not the hexapod measured, "
                     "or the data is read wrong";
    out.push_back(w);
  }
  return out;
}

std::string warning_text(const CalibrationWarning& warning, int width) {
  std::string text = wrap_text("WARNING: " + warning.what, "", "  ", width);
  for (const std::string& item : warning.items) {
    const std::size_t indent = item.find_first_not_of(' ');
    const std::string lead(indent == std::string::npos ? 0 : indent, ' ');
    text += wrap_text(item.substr(lead.size()), "  " + lead, "    " + lead, width);
  }
  if (!warning.advice.empty()) text += wrap_text(warning.advice, "  ", "    ", width);
  return text;
}

std::string warning_line(const CalibrationWarning& warning) {
  std::string line = "WARNING: " + warning.what;
  for (const std::string& item : warning.items) line.append(" ").append(trim(item));
  if (!warning.advice.empty()) line.append(" ").append(warning.advice);
  return line;
}

nlohmann::json plausibility_json(const MetrologyData& data, const Plausibility& p) {
  nlohmann::json bounds = nlohmann::json::array(), changes = nlohmann::json::array(),
                 alternatives = nlohmann::json::array();
  for (const double b : p.length_bound) bounds.push_back(b / units::kMm);
  for (const ImplausibleChange& c : p.changes) {
    const bool gain = c.parameter == kGain;
    changes.push_back({{"leg", c.leg + 1},
                       {"parameter", leg_parameter_name(c.parameter)},
                       {"change", gain ? c.change : c.change / units::kMm},
                       {"bound", gain ? c.bound : c.bound / units::kMm},
                       {"unit", gain ? "relative" : "mm"}});
  }
  const std::vector<OrientationConvention> conventions =
      alternative_conventions(data.orientation_form);
  for (std::size_t k = 0; k < p.alternative_rms.size() && k < conventions.size(); ++k)
    alternatives.push_back({{"convention", convention_name(conventions[k])},
                            {"residual_rms_mm", p.alternative_rms[k] / units::kMm}});
  nlohmann::json convention = nullptr;  // none for poses found from sighted targets
  if (!data.poses_from_targets)
    convention = {
        {"given", convention_name(documented_convention(data.orientation_form))},
        {"alternatives", alternatives},
        {"better", p.better_alternative
                       ? nlohmann::json(convention_name(conventions[*p.better_alternative]))
                       : nlohmann::json(nullptr)}};
  return {{"change_bound_mm", p.change_bound / units::kMm},
          {"length_bound_mm", bounds},
          {"gain_bound", p.gain_bound},
          {"nominal_residual",
           {{"rms_mm", p.residual_rms / units::kMm},
            {"as_read_rms_mm", p.as_read_rms / units::kMm},
            {"bound_mm", p.residual_bound / units::kMm},
            {"plausible", !p.residual_implausible}}},
          {"changes", changes},
          {"pose_convention", convention}};
}

}  // namespace hexapod::io
