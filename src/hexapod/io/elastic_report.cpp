#include "hexapod/io/elastic_report.hpp"

#include <cmath>
#include <sstream>

#include "hexapod/analysis/analysis.hpp"
#include "hexapod/core/units.hpp"
#include "hexapod/io/display_columns.hpp"
#include "hexapod/io/display_units.hpp"
#include "hexapod/io/format.hpp"
#include "hexapod/io/text_wrap.hpp"

namespace hexapod::io {
namespace {

using nlohmann::json;

constexpr const char* kNeglected =
    "leg mass and transverse leg vibration, plate flexibility, the geometric stiffness of the "
    "preload (each leg is a massless axial spring, note Appendix C)";

json per_axis(const std::array<AxisExtremes<double>, 6>& e, double AxisExtremes<double>::*field) {
  json out = json::array();
  for (int k = 0; k < 6; ++k) out.push_back(motion_display(k, e[k].*field));
  return out;
}

json deflection_json(const DeflectionAnalysis& d) {
  json zenith = json::array(), max = json::array(), min = json::array(), where = json::array();
  for (int k = 0; k < 6; ++k) {
    zenith.push_back(motion_display(k, d.zenith[k]));
    max.push_back(motion_display(k, d.absolute[k].max.value));
    min.push_back(motion_display(k, d.absolute[k].min.value));
    where.push_back(
        {{"axis", kAxisNames[k]},
         {"max_at_deg", {degrees(d.absolute[k].max.theta), turn_degrees(d.absolute[k].max.gamma)}},
         {"min_at_deg",
          {degrees(d.absolute[k].min.theta), turn_degrees(d.absolute[k].min.gamma)}}});
  }
  return {{"plane", std::string(reference_point_name(d.plane))},
          {"weight_N", d.weight},
          {"units", "um for x, y, z; arcsec for theta_x, theta_y, theta_z"},
          {"zenith", zenith},
          {"max", max},
          {"min", min},
          {"range", per_axis(d.absolute, &AxisExtremes<double>::range)},
          {"max_abs", per_axis(d.absolute, &AxisExtremes<double>::max_abs)},
          {"aligned_at_deg", {degrees(d.aligned_theta), turn_degrees(d.aligned_gamma)}},
          {"max_abs_from_alignment", per_axis(d.from_alignment, &AxisExtremes<double>::max_abs)},
          {"extremes_at", where}};
}

// Deflections to 0.1 nm and 0.0001 arcsec at the finest: below that is rounding noise.
constexpr int kDeflectionMaxDecimals = 4;

// One row of a deflection table, in the unit its largest value reads well in ("x [mm]").
void print_extremes(std::ostream& out, const DeflectionAnalysis& d, bool with_zenith) {
  out << "  " << pad_right("axis", 18);
  if (with_zenith) out << pad_left("zenith", 10);
  out << pad_left("min", 10) << pad_left("max", 10) << pad_left("range", 10)
      << pad_left("max |dx|", 10);
  if (with_zenith) out << pad_left("from aligned", 14);
  out << '\n';
  for (int k = 0; k < 6; ++k) {
    const AxisExtremes<double>& e = d.absolute[k];
    const double row[] = {d.zenith[k], e.min.value, e.max.value,
                          e.range,     e.max_abs,   d.from_alignment[k].max_abs};
    const DisplayColumn unit = motion_column(k, row, 4, kDeflectionMaxDecimals);
    out << "  " << pad_right(std::string(kAxisNames[k]) + " [" + unit.unit.name + "]", 18);
    if (with_zenith) out << pad_left(unit.text(d.zenith[k]), 10);
    out << pad_left(unit.text(e.min.value), 10) << pad_left(unit.text(e.max.value), 10)
        << pad_left(unit.text(e.range), 10) << pad_left(unit.text(e.max_abs), 10);
    if (with_zenith) out << pad_left(unit.text(d.from_alignment[k].max_abs), 14);
    out << '\n';
  }
}

}  // namespace

void add_elastic_json(const ElasticAnalysis& e, json& report) {
  if (!e.missing.empty()) report["elastic_missing"] = e.missing;
  if (e.compliances) {
    json compliance = json::array(), stiffness = json::array();
    for (int i = 0; i < kLegs; ++i) {
      compliance.push_back((*e.compliances)[i] / units::kUm * 1e3);
      stiffness.push_back(1 / (*e.compliances)[i] * units::kUm);
    }
    json one_step = json::array();
    for (int i = 0; i < kLegs; ++i) one_step.push_back((*e.one_step_forces)[i]);
    report["legs"] = {{"compliance_um_per_kN", compliance},
                      {"stiffness_N_per_um", stiffness},
                      {"actuator_step_um", e.actuator_step / units::kUm},
                      {"one_step_force_N", one_step}};
  }
  if (e.gravity) report["deflection"] = deflection_json(*e.gravity);
  if (e.focus_move) {
    report["focus_move"] = deflection_json(*e.focus_move);
    report["focus_move"]["distance_mm"] = e.focus_move_distance / units::kMm;
  }
  if (e.modal) {
    const ModalAnalysis& m = *e.modal;
    json frequencies = json::array(), shapes = json::array();
    for (int j = 0; j < 6; ++j) {
      frequencies.push_back(m.modes.frequencies_hz[j]);
      json share = json::object(), vector = json::array();
      for (int k = 0; k < 6; ++k) {
        share[kAxisNames[k]] = m.descriptions[j].energy_share[k];
        vector.push_back(m.modes.shapes_p(k, j));
      }
      shapes.push_back({{"mode", j + 1},
                        {"frequency_hz", m.modes.frequencies_hz[j]},
                        {"name", m.descriptions[j].name},
                        {"energy_share", share},
                        {"vector_cm", vector}});
    }
    report["modes"] = {{"frequencies_hz", frequencies},
                       {"shapes", shapes},
                       {"about", "centre_of_mass"},
                       {"vector_units", "m and rad, mass-normalized (v^T M v = 1)"},
                       {"inertia_source", inertia_source_text(m.inertia_source)},
                       {"neglected", kNeglected}};
  }
}

std::string elastic_text(const ElasticAnalysis& e) {
  std::ostringstream out;
  if (e.compliances) {
    out << "\nLeg stiffness (note Section 5, Eq. 20: L/(E A), with joints and actuator in "
           "series)\n  "
        << pad_right("leg", 16);
    for (int i = 0; i < kLegs; ++i) out << pad_left(std::to_string(i + 1), 10);
    out << "\n  " << pad_right("c [um/kN]", 16);
    for (int i = 0; i < kLegs; ++i)
      out << pad_left(fixed((*e.compliances)[i] / units::kUm * 1e3, 3), 10);
    out << "\n  " << pad_right("k [N/um]", 16);
    for (int i = 0; i < kLegs; ++i)
      out << pad_left(fixed(1 / (*e.compliances)[i] * units::kUm, 1), 10);
    out << "\n  " << pad_right("k S_L [N]", 16);
    for (int i = 0; i < kLegs; ++i) out << pad_left(fixed((*e.one_step_forces)[i], 0), 10);
    out << "\n  k S_L: the force of one actuator step (S_L = "
        << significant(e.actuator_step / units::kUm, 4)
        << " um) on a leg's joints while the others hold;\n  the joints must break away below it "
           "for one step to move the platform (Section 4)\n";
  }
  if (e.gravity) {
    const DeflectionAnalysis& d = *e.gravity;
    out << "\nGravity deflection of the " << reference_point_words(d.plane) << ", payload "
        << fixed(d.weight / units::kStandardGravity, 0)
        << " kg\n  (note Section 5, Figure 8; exact extremes over the orientations)\n";
    print_extremes(out, d, true);
    out << "  from aligned: the largest change from where the camera is aligned,\n  at theta = "
        << fixed(degrees(d.aligned_theta), 1)
        << " deg, gamma = " << turn_degrees_text(d.aligned_gamma, 1) << " deg\n";
  }
  if (e.focus_move) {
    out << "\nFocus move of " << length_text(e.focus_move_distance)
        << " along the camera axis: change of the deflection\n  (note Section 5, Figure 9)\n";
    print_extremes(out, *e.focus_move, false);
  }
  if (e.modal) {
    const ModalAnalysis& m = *e.modal;
    out << "\nVibration modes (note Appendix C: K v = omega^2 M v about the centre of mass)\n"
        << wrap_text("inertia: " + inertia_source_text(m.inertia_source), "  ", "    ") << "  "
        << pad_right("mode", 6) << pad_left("frequency [Hz]", 15)
        << "   shape (kinetic-energy shares)\n";
    for (int j = 0; j < 6; ++j)
      out << "  " << pad_right(std::to_string(j + 1), 6)
          << pad_left(fixed(m.modes.frequencies_hz[j], 2), 15) << "   " << m.descriptions[j].name
          << '\n';
    out << wrap_text(std::string("neglected: ") + kNeglected, "  ", "    ");
  }
  if (!e.missing.empty()) {
    std::string missing = "Not computed, the design does not give:";
    for (const std::string& item : e.missing) missing += " " + item + ";";
    out << '\n' << wrap_text(missing + " (see docs/formats.md)", "", "  ");
  }
  return out.str();
}

std::string inertia_source_text(const InertiaSource& source) {
  if (!source.cylinder) return "given";
  std::ostringstream text;
  text << "estimated as a solid cylinder of diameter " << 2 * (*source.cylinder)[0]
       << " m and length " << (*source.cylinder)[1] << " m about the camera axis";
  return text.str();
}

}  // namespace hexapod::io
