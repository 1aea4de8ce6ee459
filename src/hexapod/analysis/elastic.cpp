#include "hexapod/analysis/elastic.hpp"

#include <cmath>

#include "hexapod/analysis/errors.hpp"
#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/units.hpp"

namespace hexapod {
namespace {

DeflectionAnalysis deflection_analysis(const DeflectionMatrix<double>& v, ReferencePoint plane,
                                       double weight, const ElasticOptions& options) {
  const OrientationRange& range = options.orientations;
  DeflectionAnalysis d;
  d.plane = plane;
  d.weight = weight;
  d.matrix = v;
  d.zenith = v * gravity_direction(0.0, 0.0);
  d.absolute = deflection_extremes(v, range);
  d.aligned_theta = options.aligned_theta;
  d.aligned_gamma = options.aligned_gamma;
  d.from_alignment = shifted_extremes(
      d.absolute, v, gravity_direction(options.aligned_theta, options.aligned_gamma));
  return d;
}

}  // namespace

std::optional<std::pair<Mat3<double>, InertiaSource>> payload_inertia(const Design& design) {
  const Payload& p = design.payload;
  const Mat3<double>& rotation = design.geometry.base_T_platform_nominal.rotation;
  if (p.inertia_cm) return {{rotation * *p.inertia_cm * rotation.transpose(), InertiaSource{}}};
  if (p.cylinder && p.mass)
    return {{solid_cylinder_inertia(*p.mass, (*p.cylinder)[0], (*p.cylinder)[1], rotation),
             InertiaSource{p.cylinder}}};
  return std::nullopt;
}

ElasticAnalysis analyze_elastic(const Design& design, const ElasticOptions& options) {
  const Geometry<double>& g = design.geometry;
  ElasticAnalysis e;
  if (!design.legs) e.missing.push_back("legs (modulus and section, or axial_stiffness)");
  if (!design.payload.mass) e.missing.push_back("payload.mass");
  const std::optional<std::pair<Mat3<double>, InertiaSource>> inertia = payload_inertia(design);
  if (!inertia) e.missing.push_back("payload.inertia or payload.cylinder");
  if (!design.legs) return e;

  const std::array<LegCompliance<double>, kLegs>& legs = *design.legs;
  e.compliances = leg_compliances(legs, leg_lengths(g, g.base_T_platform_nominal));
  e.actuator_step = options.actuator_step;
  e.one_step_forces = (options.actuator_step * e.compliances->cwiseInverse()).eval();
  if (!design.payload.mass) return e;

  const double weight = *design.payload.mass * units::kStandardGravity;
  e.gravity = deflection_analysis(
      deflection_matrix_at(g, g.base_T_platform_nominal, legs, options.plane, weight),
      options.plane, weight, options);
  e.focus_move_distance = options.focus_move;
  e.focus_move = deflection_analysis(
      focus_move_deflection_matrix(g, legs, options.plane, weight, options.focus_move),
      options.plane, weight, options);
  if (!inertia) return e;

  ModalAnalysis m;
  m.inertia_cm = inertia->first;
  m.inertia_source = inertia->second;
  const Vec3<double> r_cm = g.base_T_platform_nominal * g.reference(ReferencePoint::kCentreOfMass);
  m.stiffness_cm = stiffness_matrix<double>(nominal_jacobian(g, ReferencePoint::kCentreOfMass),
                                            e.compliances->cwiseInverse());
  m.modes = vibration_modes(m.stiffness_cm,
                            mass_matrix_at(*design.payload.mass, m.inertia_cm, r_cm, r_cm));
  if (m.modes.status != ModalStatus::kOk)
    throw DesignError(std::string("vibration modes: ") + modal_status_message(m.modes.status));
  for (int j = 0; j < 6; ++j)
    m.descriptions[j] =
        describe_mode(m.modes.shapes_p.col(j), *design.payload.mass, m.inertia_cm, r_cm, r_cm);
  e.modal = m;
  const bool finite = e.gravity->matrix.allFinite() && e.focus_move->matrix.allFinite() &&
                      m.modes.frequencies_hz.allFinite();
  if (!finite) throw DesignError("the elastic analysis produced a value that is not finite");
  return e;
}

std::vector<DeflectionSeriesPoint> deflection_series(const DeflectionMatrix<double>& matrix,
                                                     const std::vector<double>& thetas,
                                                     double gamma_step) {
  const int steps = static_cast<int>(std::lround(2 * units::kPi / gamma_step));
  std::vector<DeflectionSeriesPoint> series;
  series.reserve(thetas.size() * (steps + 1));
  for (const double theta : thetas) {
    for (int k = 0; k <= steps; ++k) {
      const double gamma = k * gamma_step;
      series.push_back({theta, gamma, matrix * gravity_direction(theta, gamma)});
    }
  }
  return series;
}

}  // namespace hexapod
