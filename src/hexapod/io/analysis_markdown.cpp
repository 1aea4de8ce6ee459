#include "hexapod/io/analysis_markdown.hpp"

#include <sstream>

#include "hexapod/core/units.hpp"
#include "hexapod/io/display_columns.hpp"
#include "hexapod/io/display_units.hpp"
#include "hexapod/io/elastic_report.hpp"
#include "hexapod/io/format.hpp"
#include "hexapod/io/markdown_table.hpp"
#include "hexapod/io/ring_loads_report.hpp"

namespace hexapod::io {
namespace {

const char* force_sense(bool compression) { return compression ? "compression" : "tension"; }

void matrix_table(std::ostream& out, const Mat6<double>& m, bool rows_are_legs) {
  std::vector<std::string> names = {rows_are_legs ? "leg" : "axis"};
  for (int j = 0; j < 6; ++j)
    names.push_back(rows_are_legs ? std::string(kAxisNames[j]) : "L" + std::to_string(j + 1));
  markdown_header(out, names);
  for (int i = 0; i < 6; ++i) {
    std::vector<std::string> cells = {rows_are_legs ? std::to_string(i + 1) : kAxisNames[i]};
    for (int j = 0; j < 6; ++j) cells.push_back(fixed(m(i, j), 4));
    markdown_row(out, cells);
  }
  out << "\n";
}

void plane_section(std::ostream& out, const Geometry<double>& g, const PlaneAnalysis& p,
                   const char* equations) {
  const double z = (g.base_T_platform_nominal * g.reference(p.plane)).z();
  out << "### At the " << reference_point_words(p.plane) << " (z = " << length_text(z) << "; note "
      << equations << ")\n\n"
      << "Jacobian: dL [um] per dx, dy, dz [um] and dtheta_x, dtheta_y, dtheta_z [arcsec].\n\n";
  matrix_table(out, p.jacobian, true);
  out << "Inverse: dx, dy, dz [um] and dtheta_x, dtheta_y, dtheta_z [arcsec] per dL [um].\n\n";
  matrix_table(out, p.inverse, false);
}

void resolution_table(std::ostream& out, const Analysis& a) {
  out << "## Resolution\n\n"
      << "The rms error sigma and the full error interval h of the motion per actuator step "
         "(note Eqs. 10-11, 14-15, 18-19).\n\n";
  markdown_header(out, {"axis", "motion plate sigma/sigma_L", "motion plate h/S_L",
                        "focal plane sigma/sigma_L", "focal plane h/S_L", "unit"});
  for (int k = 0; k < 6; ++k)
    markdown_row(
        out, {kAxisNames[k], fixed(a.motion_plate.sigma_per_sigma_L[k], 4),
              fixed(a.motion_plate.h_per_S_L[k], 4), fixed(a.focal_plane.sigma_per_sigma_L[k], 4),
              fixed(a.focal_plane.h_per_S_L[k], 4),
              k < 3 ? "um per um of leg" : "arcsec per um of leg"});
  out << "\n";
}

void analysis_forces_section(std::ostream& out, const ForceAnalysis& f) {
  out << "## Actuator forces\n\n"
      << "Actuator force per unit payload weight F/w (note Section 3; + = compression) over "
         "zenith angles theta "
      << fixed(degrees(f.range.theta_min), 1) << ".." << fixed(degrees(f.range.theta_max), 1)
      << " deg and rotations gamma " << fixed(degrees(f.range.gamma_min), 1) << ".."
      << fixed(degrees(f.range.gamma_max), 1) << " deg; the extremes are exact (closed form).\n\n";
  markdown_header(out,
                  {"leg", "zenith F/w", "max |F/w|", "sense", "at theta [deg]", "at gamma [deg]"});
  for (int i = 0; i < kLegs; ++i) {
    const LegForceExtremum& e = f.by_leg[i];
    markdown_row(out, {std::to_string(i + 1), fixed(f.zenith_per_weight[i], 4),
                       fixed(e.max_abs_per_weight, 4), force_sense(e.compression),
                       fixed(degrees(e.theta), 2), turn_degrees_text(e.gamma, 2)});
  }
  out << "\n";
}

void analysis_steps_section(std::ostream& out, const StepAnalysis& s, const std::string& source) {
  out << "## Allowed actuator step\n\n"
      << "At the " << reference_point_words(s.tolerances.plane)
      << " (note Section 4: S_L <= full tolerance width / (h/S_L)); tolerances: " << source
      << ".\n\n";
  if (s.limiting_axis < 0) {
    out << "No axis has a tolerance: no actuator step is required.\n\n";
    return;
  }
  std::vector<double> allowed;
  for (int k = 0; k < 6; ++k)
    if (s.tolerances.half_width[k]) allowed.push_back(*s.allowed_step[k]);
  const DisplayColumn step = length_column(allowed);
  markdown_header(
      out, {"axis", "tolerance", "h/S_L", "allowed step [" + std::string(step.unit.name) + "]"});
  for (int k = 0; k < 6; ++k)
    if (s.tolerances.half_width[k])
      markdown_row(out, {kAxisNames[k], "+-" + motion_text(k, *s.tolerances.half_width[k], 3),
                         fixed(s.h_per_S_L[k], 4), step.text(*s.allowed_step[k])});
  out << "\nAllowed actuator step: " << length_text(s.required_step, 3) << " at the nominal pose, "
      << reference_point_words(s.tolerances.plane) << " (set by " << kAxisNames[s.limiting_axis]
      << ").\n\n";
}

void deflection_table(std::ostream& out, const DeflectionAnalysis& d, bool with_zenith) {
  std::vector<std::string> names = {"axis", "unit"};
  if (with_zenith) names.push_back("zenith");
  for (const char* name : {"min", "max", "range", "max |dx|"}) names.push_back(name);
  if (with_zenith) names.push_back("from aligned");
  markdown_header(out, names);
  for (int k = 0; k < 6; ++k) {
    const AxisExtremes<double>& e = d.absolute[k];
    const double row[] = {d.zenith[k], e.min.value, e.max.value,
                          e.range,     e.max_abs,   d.from_alignment[k].max_abs};
    const DisplayColumn unit = motion_column(k, row, 4, 4);
    std::vector<std::string> cells = {kAxisNames[k], unit.unit.name};
    if (with_zenith) cells.push_back(unit.text(d.zenith[k]));
    for (const double v : {e.min.value, e.max.value, e.range, e.max_abs})
      cells.push_back(unit.text(v));
    if (with_zenith) cells.push_back(unit.text(d.from_alignment[k].max_abs));
    markdown_row(out, cells);
  }
  out << "\n";
}

void elastic_sections(std::ostream& out, const ElasticAnalysis& e) {
  if (e.compliances) {
    out << "## Leg stiffness\n\n"
        << "Note Section 5, Eq. 20: L/(E A), with the joints and the actuator in series.\n\n";
    markdown_header(out, {"leg", "c [um/kN]", "k [N/um]"});
    for (int i = 0; i < kLegs; ++i)
      markdown_row(out, {std::to_string(i + 1), fixed((*e.compliances)[i] / units::kUm * 1e3, 3),
                         fixed(1 / (*e.compliances)[i] * units::kUm, 1)});
    out << "\n";
  }
  if (e.gravity) {
    const DeflectionAnalysis& d = *e.gravity;
    out << "## Gravity deflection of the " << reference_point_words(d.plane) << "\n\n"
        << "Payload " << fixed(d.weight / units::kStandardGravity, 0)
        << " kg (note Section 5, Figure 8); exact extremes over the orientations. *From "
           "aligned*: the largest change from where the camera is aligned, theta = "
        << fixed(degrees(d.aligned_theta), 1)
        << " deg, gamma = " << turn_degrees_text(d.aligned_gamma, 1) << " deg.\n\n";
    deflection_table(out, d, true);
  }
  if (e.focus_move) {
    out << "## Focus move\n\n"
        << "The change of the deflection when the camera moves "
        << length_text(e.focus_move_distance) << " along its axis (note Section 5, Figure 9).\n\n";
    deflection_table(out, *e.focus_move, false);
  }
  if (e.modal) {
    const ModalAnalysis& m = *e.modal;
    out << "## Vibration modes\n\n"
        << "Note Appendix C: K v = omega^2 M v about the centre of mass. Inertia: "
        << inertia_source_text(m.inertia_source) << ".\n\n";
    markdown_header(out, {"mode", "frequency [Hz]", "shape (kinetic-energy shares)"});
    for (int j = 0; j < 6; ++j)
      markdown_row(out, {std::to_string(j + 1), fixed(m.modes.frequencies_hz[j], 2),
                         m.descriptions[j].name});
    out << "\n";
  }
  if (!e.missing.empty()) {
    out << "Not computed, the design does not give:";
    for (const std::string& item : e.missing) out << " " << item << ";";
    out << " (see docs/formats.md).\n\n";
  }
}

// The headline numbers.
void analysis_summary(std::ostream& out, const DesignAnalysis& r) {
  const StepAnalysis& s = r.nominal.steps;
  const ForceAnalysis& f = r.nominal.forces;
  const LegForceExtremum& worst = f.by_leg[f.worst_leg];
  out << "## Summary\n\n";
  if (s.limiting_axis >= 0)
    out << "- Allowed actuator step: **" << length_text(s.required_step, 3) << "** at the nominal "
        << "pose, " << reference_point_words(s.tolerances.plane) << ", set by "
        << kAxisNames[s.limiting_axis] << ".\n";
  out << "- Largest actuator force: **" << fixed(f.max_abs_per_weight, 4)
      << "** of the payload weight (leg " << f.worst_leg + 1 << ", "
      << force_sense(worst.compression) << ", theta = " << fixed(degrees(worst.theta), 2)
      << " deg, gamma = " << turn_degrees_text(worst.gamma, 2) << " deg).\n";
  if (r.elastic.gravity) {
    const DeflectionAnalysis& d = *r.elastic.gravity;
    int lateral = 0, tilt = 3;
    for (int k = 0; k < 3; ++k)
      if (d.from_alignment[k].max_abs > d.from_alignment[lateral].max_abs) lateral = k;
    for (int k = 3; k < 6; ++k)
      if (d.from_alignment[k].max_abs > d.from_alignment[tilt].max_abs) tilt = k;
    out << "- Largest gravity deflection of the " << reference_point_words(d.plane)
        << " from where the camera is aligned: " << length_text(d.from_alignment[lateral].max_abs)
        << " (" << kAxisNames[lateral] << ") and " << angle_text(d.from_alignment[tilt].max_abs)
        << " (" << kAxisNames[tilt] << ").\n";
  }
  if (r.elastic.modal)
    out << "- Lowest vibration mode: " << fixed(r.elastic.modal->modes.frequencies_hz[0], 2)
        << " Hz, " << r.elastic.modal->descriptions[0].name << ".\n";
  out << "\n";
}

}  // namespace

std::string analysis_markdown(const Design& design, const DesignAnalysis& r,
                              const AnalysisMarkdownContext& context,
                              const std::vector<ReportFigure>& figures) {
  const Analysis& a = r.nominal;
  std::ostringstream out;
  out << "# " << design.name << ": analysis\n\n"
      << "- Design: `" << context.design_origin << "`\n";
  if (!design.source.empty()) out << "- Source: " << design.source << "\n";
  out << "- Tolerances: " << context.tolerance_source << "\n\n"
      << provenance_markdown(context.provenance);
  analysis_summary(out, r);
  out << "## Leg lengths at the nominal pose\n\n";
  std::vector<std::string> legs = {"leg"}, lengths = {"L [mm]"};
  for (int i = 0; i < kLegs; ++i) {
    legs.push_back(std::to_string(i + 1));
    lengths.push_back(fixed(a.leg_lengths[i] / units::kMm, 4));
  }
  markdown_header(out, legs);
  markdown_row(out, lengths);
  out << "\n";
  resolution_table(out, a);
  out << "## Jacobians\n\n";
  plane_section(out, design.geometry, a.motion_plate, "Eqs. 8-9, 12-13");
  plane_section(out, design.geometry, a.focal_plane, "Eqs. 16-17");
  analysis_forces_section(out, a.forces);
  out << ring_loads_markdown(design, r.ring_loads);
  analysis_steps_section(out, a.steps, context.tolerance_source);
  elastic_sections(out, r.elastic);
  if (!figures.empty()) {
    out << "## Figures\n\n";
    for (const ReportFigure& f : figures) out << "![" << f.caption << "](" << f.file << ")\n\n";
  }
  return out.str();
}

}  // namespace hexapod::io
