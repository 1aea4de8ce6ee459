#include "hexapod/io/analysis_report.hpp"

#include <cmath>
#include <sstream>
#include <vector>

#include "hexapod/core/units.hpp"
#include "hexapod/io/design_loader.hpp"
#include "hexapod/io/display_columns.hpp"
#include "hexapod/io/display_units.hpp"
#include "hexapod/io/format.hpp"
#include "hexapod/io/text_wrap.hpp"

namespace hexapod::io {
namespace {

using nlohmann::json;

// Tolerances and the required step with 3 significant digits: "+-25.0 um", "3.30 um".
constexpr int kStepDigits = 3;

constexpr const char* kJacobianUnits =
    "dL [um] per (dx, dy, dz [um], dtheta_x, dtheta_y, dtheta_z [arcsec]); rows legs 1..6";
constexpr const char* kInverseUnits =
    "(dx, dy, dz [um], dtheta_x, dtheta_y, dtheta_z [arcsec]) per dL [um]; columns legs 1..6";

json matrix_json(const Mat6<double>& m) {
  json rows = json::array();
  for (int i = 0; i < 6; ++i) {
    json row = json::array();
    for (int j = 0; j < 6; ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

json vector_json(const Vec6<double>& v, double scale = 1) {
  json out = json::array();
  for (int i = 0; i < 6; ++i) out.push_back(v[i] * scale);
  return out;
}

json plane_json(const Geometry<double>& g, const PlaneAnalysis& p) {
  const Vec3<double> point = g.base_T_platform_nominal * g.reference(p.plane);
  return {{"reference_point_mm",
           {point.x() / units::kMm, point.y() / units::kMm, point.z() / units::kMm}},
          {"jacobian_units", kJacobianUnits},
          {"jacobian", matrix_json(p.jacobian)},
          {"inverse_units", kInverseUnits},
          {"inverse", matrix_json(p.inverse)},
          {"sigma_per_sigma_L", vector_json(p.sigma_per_sigma_L)},
          {"h_per_S_L", vector_json(p.h_per_S_L)}};
}

const char* sense(bool compression) { return compression ? "compression" : "tension"; }

void print_matrix(std::ostream& out, const Mat6<double>& m, const char* row_label,
                  bool rows_are_legs) {
  out << "  " << pad_right(row_label, 8);
  for (int j = 0; j < 6; ++j)
    out << pad_left(
        rows_are_legs ? std::string(kAxisNames[j]) : std::string("L").append(std::to_string(j + 1)),
        9);
  out << '\n';
  for (int i = 0; i < 6; ++i) {
    out << "  " << pad_right(rows_are_legs ? std::to_string(i + 1) : kAxisNames[i], 8);
    for (int j = 0; j < 6; ++j) out << pad_left(fixed(m(i, j), 4), 9);
    out << '\n';
  }
}

void print_plane(std::ostream& out, const Geometry<double>& g, const PlaneAnalysis& p,
                 const char* jacobian_eqs, const char* inverse_eqs, const char* resolution_eqs) {
  const std::string name = std::string(reference_point_words(p.plane));
  const double z = (g.base_T_platform_nominal * g.reference(p.plane)).z();
  out << "\nJacobian at the " << name << " (z = " << length_text(z) << "; note " << jacobian_eqs
      << ")\n  dL [um] per dx, dy, dz [um] and dtheta_x, dtheta_y, dtheta_z [arcsec]\n";
  print_matrix(out, p.jacobian, "leg", true);
  out << "\nInverse at the " << name << " (note " << inverse_eqs
      << ")\n  dx, dy, dz [um] and dtheta_x, dtheta_y, dtheta_z [arcsec] per dL [um]\n";
  print_matrix(out, p.inverse, "axis", false);
  out << "\nResolution at the " << name << " (note " << resolution_eqs
      << ")\n  rms error sigma and full error interval h of the motion per actuator step\n"
      << "  " << pad_right("axis", 8) << pad_left("sigma/sigma_L", 15) << pad_left("h/S_L", 9)
      << "  unit\n";
  for (int k = 0; k < 6; ++k)
    out << "  " << pad_right(kAxisNames[k], 8) << pad_left(fixed(p.sigma_per_sigma_L[k], 4), 15)
        << pad_left(fixed(p.h_per_S_L[k], 4), 9) << "  "
        << (k < 3 ? "um per um of leg" : "arcsec per um of leg") << '\n';
}

}  // namespace

json analysis_json(const Design& design, const Analysis& a, const ReportContext& context) {
  const Geometry<double>& g = design.geometry;
  json forces_by_leg = json::array(), max_by_leg = json::array();
  for (int i = 0; i < kLegs; ++i) {
    const LegForceExtremum& e = a.forces.by_leg[i];
    max_by_leg.push_back(e.max_abs_per_weight);
    forces_by_leg.push_back({{"leg", i + 1},
                             {"max_abs_per_weight", e.max_abs_per_weight},
                             {"sense", sense(e.compression)},
                             {"theta_deg", degrees(e.theta)},
                             {"gamma_deg", turn_degrees(e.gamma)}});
  }
  const LegForceExtremum& worst = a.forces.by_leg[a.forces.worst_leg];
  json tolerances = json::object(), allowed = json::object();
  for (int k = 0; k < 6; ++k) {
    if (!a.steps.tolerances.half_width[k]) continue;
    const std::string unit = k < 3 ? "_um" : "_arcsec";
    tolerances[std::string(kAxisNames[k]) + unit] =
        motion_display(k, *a.steps.tolerances.half_width[k]);
    allowed[kAxisNames[k]] = *a.steps.allowed_step[k] / units::kUm;
  }
  return {
      {"design",
       {{"name", design.name}, {"source", design.source}, {"file", context.design_origin}}},
      {"provenance", provenance_json(context.provenance)},
      {"leg_lengths_mm", vector_json(a.leg_lengths, 1 / units::kMm)},
      {"planes",
       {{"motion_plate", plane_json(g, a.motion_plate)},
        {"focal_plane", plane_json(g, a.focal_plane)}}},
      {"forces",
       {{"convention", "F/w: actuator force per unit payload weight; positive = compression"},
        {"orientation_range_deg",
         {{"theta", {degrees(a.forces.range.theta_min), degrees(a.forces.range.theta_max)}},
          {"gamma", {degrees(a.forces.range.gamma_min), degrees(a.forces.range.gamma_max)}}}},
        {"zenith_per_weight", vector_json(a.forces.zenith_per_weight)},
        {"max_abs_per_weight", a.forces.max_abs_per_weight},
        {"max_abs_per_weight_by_leg", max_by_leg},
        {"worst",
         {{"leg", a.forces.worst_leg + 1},
          {"sense", sense(worst.compression)},
          {"theta_deg", degrees(worst.theta)},
          {"gamma_deg", turn_degrees(worst.gamma)}}},
        {"by_leg", forces_by_leg}}},
      {"steps",
       {{"plane", std::string(reference_point_name(a.steps.tolerances.plane))},
        {"tolerance_source", context.tolerance_source},
        {"tolerances_half_width", tolerances},
        {"allowed_um", allowed},
        // null when no axis has a tolerance
        {"required_um",
         a.steps.limiting_axis < 0 ? json(nullptr) : json(a.steps.required_step / units::kUm)},
        {"limiting_axis",
         a.steps.limiting_axis < 0 ? json(nullptr) : json(kAxisNames[a.steps.limiting_axis])}}},
  };
}

std::string analysis_text(const Design& design, const Analysis& a, const ReportContext& context) {
  const Geometry<double>& g = design.geometry;
  std::ostringstream out;
  out << "hexapod analyze: " << design.name << '\n' << provenance_text(context.provenance, "  ");
  if (!design.source.empty()) out << wrap_text("source: " + design.source, "  ", "    ");
  if (!design.reference_points_given) out << wrap_text(kDefaultReferencePointsNote, "  ", "    ");

  out << "\nLeg lengths at the nominal pose [mm]\n  " << pad_right("leg", 8);
  for (int i = 0; i < kLegs; ++i) out << pad_left(std::to_string(i + 1), 11);
  out << "\n  " << pad_right("L", 8);
  for (int i = 0; i < kLegs; ++i) out << pad_left(fixed(a.leg_lengths[i] / units::kMm, 4), 11);
  out << '\n';

  print_plane(out, g, a.motion_plate, "Eqs. 8, 12", "Eqs. 9, 13", "Eqs. 10-11, 14-15");
  print_plane(out, g, a.focal_plane, "Eq. 16", "Eq. 17", "Eqs. 18-19");

  const ForceAnalysis& f = a.forces;
  out << "\nActuator force per unit payload weight F/w (note Section 3; + = compression)\n"
      << wrap_text("orientations: zenith angle theta " + fixed(degrees(f.range.theta_min), 1) +
                       ".." + fixed(degrees(f.range.theta_max), 1) + " deg, rotation gamma " +
                       fixed(degrees(f.range.gamma_min), 1) + ".." +
                       fixed(degrees(f.range.gamma_max), 1) + " deg",
                   "  ", "    ")
      << "  (the extremes over them are exact, in closed form)\n  " << pad_right("leg", 16);
  for (int i = 0; i < kLegs; ++i) out << pad_left(std::to_string(i + 1), 12);
  out << "\n  " << pad_right("zenith F/w", 16);
  for (int i = 0; i < kLegs; ++i) out << pad_left(fixed(f.zenith_per_weight[i], 4), 12);
  out << "\n  " << pad_right("max |F/w|", 16);
  for (int i = 0; i < kLegs; ++i) out << pad_left(fixed(f.by_leg[i].max_abs_per_weight, 4), 12);
  out << "\n  " << pad_right("  sense", 16);
  for (int i = 0; i < kLegs; ++i) out << pad_left(sense(f.by_leg[i].compression), 12);
  out << "\n  " << pad_right("  at theta [deg]", 16);
  for (int i = 0; i < kLegs; ++i) out << pad_left(fixed(degrees(f.by_leg[i].theta), 2), 12);
  out << "\n  " << pad_right("  at gamma [deg]", 16);
  for (int i = 0; i < kLegs; ++i) out << pad_left(turn_degrees_text(f.by_leg[i].gamma, 2), 12);
  const LegForceExtremum& worst = f.by_leg[f.worst_leg];
  out << "\n  maximum |F/w| = " << fixed(f.max_abs_per_weight, 4) << " (leg " << f.worst_leg + 1
      << ", " << sense(worst.compression) << ", theta = " << fixed(degrees(worst.theta), 2)
      << " deg, gamma = " << turn_degrees_text(worst.gamma, 2) << " deg)\n";

  const StepAnalysis& s = a.steps;
  out << "\nAllowed actuator step S_L at the " << reference_point_words(s.tolerances.plane)
      << "\n  (note Section 4: S_L <= full tolerance width / (h/S_L))\n"
      << wrap_text("tolerances: " + context.tolerance_source, "  ", "    ");
  if (s.limiting_axis < 0) {
    out << "  no axis has a tolerance: no actuator step is required\n";
    return out.str();
  }
  std::vector<double> allowed;
  for (int k = 0; k < 6; ++k)
    if (s.tolerances.half_width[k]) allowed.push_back(*s.allowed_step[k]);
  const DisplayColumn step = length_column(allowed);
  out << "  " << pad_right("axis", 10) << pad_left("tolerance", 16) << pad_left("h/S_L", 9)
      << pad_left("allowed step [" + std::string(step.unit.name) + "]", 21) << '\n';
  for (int k = 0; k < 6; ++k) {
    if (!s.tolerances.half_width[k]) continue;
    out << "  " << pad_right(kAxisNames[k], 10)
        << pad_left("+-" + motion_text(k, *s.tolerances.half_width[k], kStepDigits), 16)
        << pad_left(fixed(s.h_per_S_L[k], 4), 9) << pad_left(step.text(*s.allowed_step[k]), 21)
        << '\n';
  }
  out << "  allowed actuator step: " << length_text(s.required_step, kStepDigits) << " at the "
      << "nominal pose, " << reference_point_words(s.tolerances.plane) << " (set by "
      << kAxisNames[s.limiting_axis] << ")\n";
  return out.str();
}

std::string tolerance_source_text(const Requirements& requirements, const std::string& origin) {
  if (!requirements.tolerances) return "none in " + origin;
  const Provenance& p = requirements.tolerances->provenance;
  return std::string(source_kind_name(p.kind)) + ", " + origin + ": " + p.basis;
}

}  // namespace hexapod::io
