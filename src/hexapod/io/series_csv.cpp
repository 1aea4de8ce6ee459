#include "hexapod/io/series_csv.hpp"

#include <cstdio>
#include <sstream>

#include "hexapod/core/units.hpp"
#include "hexapod/io/elastic_report.hpp"
#include "hexapod/io/format.hpp"

namespace hexapod::io {
namespace {

// Ten significant digits: far finer than any plotted or tabulated figure needs.
constexpr int kSeriesDigits = 10;

void provenance_header(std::ostringstream& out, const Design& design,
                       const RunProvenance& provenance, const char* what) {
  out << "# " << what << '\n' << "# design name: " << design.name << '\n';
  for (const std::string& line : provenance_comment_lines(provenance)) out << "# " << line << '\n';
}

}  // namespace

std::string force_series_csv(const Design& design, const RunProvenance& provenance,
                             const std::vector<ForceSeriesPoint>& series) {
  std::ostringstream out;
  provenance_header(out, design, provenance,
                    "actuator force per unit payload weight F/w over the telescope orientation "
                    "(note Figures 3-6); positive = compression; gravity g = (sin theta cos gamma, "
                    "-sin theta sin gamma, -cos theta) in the hexapod frame");
  out << "theta_deg,gamma_deg";
  for (int i = 1; i <= kLegs; ++i) out << ",F" << i << "_per_w";
  out << '\n';
  for (const ForceSeriesPoint& p : series) {
    out << significant(p.theta / units::kDeg, kSeriesDigits) << ','
        << significant(p.gamma / units::kDeg, kSeriesDigits);
    for (int i = 0; i < kLegs; ++i) out << ',' << significant(p.per_weight[i], kSeriesDigits);
    out << '\n';
  }
  return out.str();
}

std::string resolution_series_csv(const Design& design, const RunProvenance& provenance,
                                  ReferencePoint plane,
                                  const std::vector<ResolutionSeriesPoint>& series) {
  std::ostringstream out;
  const std::string what = "h_i/S_L and sigma_i/sigma_L at the " +
                           std::string(reference_point_name(plane)) +
                           " as the joints turn about z by delta0 (note Figure 7); um per um of "
                           "leg for x, y, z and arcsec per um for rotations";
  provenance_header(out, design, provenance, what.c_str());
  out << "delta0_deg";
  for (const char* axis : {"x", "y", "z", "theta_x", "theta_y", "theta_z"})
    out << ",h_" << axis << "_per_S_L";
  for (const char* axis : {"x", "y", "z", "theta_x", "theta_y", "theta_z"})
    out << ",sigma_" << axis << "_per_sigma_L";
  out << '\n';
  for (const ResolutionSeriesPoint& p : series) {
    out << significant(p.delta0 / units::kDeg, kSeriesDigits);
    for (int k = 0; k < 6; ++k) out << ',' << significant(p.h_per_S_L[k], kSeriesDigits);
    for (int k = 0; k < 6; ++k) out << ',' << significant(p.sigma_per_sigma_L[k], kSeriesDigits);
    out << '\n';
  }
  return out.str();
}

std::string deflection_series_csv(const Design& design, const RunProvenance& provenance,
                                  const std::string& what,
                                  const std::vector<DeflectionSeriesPoint>& series) {
  std::ostringstream out;
  provenance_header(out, design, provenance, what.c_str());
  out << "theta_deg,gamma_deg,dx_um,dy_um,dz_um,dtheta_x_arcsec,dtheta_y_arcsec,dtheta_z_arcsec\n";
  for (const DeflectionSeriesPoint& p : series) {
    out << significant(p.theta / units::kDeg, kSeriesDigits) << ','
        << significant(p.gamma / units::kDeg, kSeriesDigits);
    for (int k = 0; k < 6; ++k)
      out << ',' << significant(p.dx[k] / (k < 3 ? units::kUm : units::kArcsec), kSeriesDigits);
    out << '\n';
  }
  return out.str();
}

std::string modes_csv(const Design& design, const RunProvenance& provenance,
                      const ModalAnalysis& modal) {
  std::ostringstream out;
  const std::string what =
      "vibration modes K v = omega^2 M v about the centre of mass (note Appendix C); shares of "
      "the kinetic energy per coordinate; vector in m and rad, mass-normalized; inertia " +
      inertia_source_text(modal.inertia_source);
  provenance_header(out, design, provenance, what.c_str());
  out << "mode,frequency_hz,name";
  for (const char* axis : {"x", "y", "z", "theta_x", "theta_y", "theta_z"})
    out << ",share_" << axis;
  for (const char* axis : {"x_m", "y_m", "z_m", "theta_x_rad", "theta_y_rad", "theta_z_rad"})
    out << ",v_" << axis;
  out << '\n';
  for (int j = 0; j < 6; ++j) {
    out << j + 1 << ',' << significant(modal.modes.frequencies_hz[j], kSeriesDigits) << ",\""
        << modal.descriptions[j].name << '"';
    for (int k = 0; k < 6; ++k)
      out << ',' << significant(modal.descriptions[j].energy_share[k], kSeriesDigits);
    for (int k = 0; k < 6; ++k)
      out << ',' << significant(modal.modes.shapes_p(k, j), kSeriesDigits);
    out << '\n';
  }
  return out.str();
}

}  // namespace hexapod::io
