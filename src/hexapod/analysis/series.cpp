#include "hexapod/analysis/series.hpp"

#include <cmath>

#include "hexapod/core/units.hpp"

namespace hexapod {

std::vector<double> note_series_thetas() {
  return {0.0, 30 * units::kDeg, 45 * units::kDeg, 60 * units::kDeg, 90 * units::kDeg};
}

std::vector<ForceSeriesPoint> force_series(const ForceAnalysis& forces,
                                           const std::vector<double>& thetas, double gamma_step) {
  const int steps = static_cast<int>(std::lround(2 * units::kPi / gamma_step));
  std::vector<ForceSeriesPoint> series;
  series.reserve(thetas.size() * (steps + 1));
  for (const double theta : thetas) {
    for (int k = 0; k <= steps; ++k) {
      const double gamma = k * gamma_step;
      series.push_back(
          {theta, gamma,
           forces_per_weight<double>(forces.vectors, gravity_direction(theta, gamma))});
    }
  }
  return series;
}

std::vector<ResolutionSeriesPoint> resolution_series(const Geometry<double>& geometry,
                                                     ReferencePoint plane, double delta0_step) {
  const int steps = static_cast<int>(std::lround(2 * units::kPi / delta0_step));
  std::vector<ResolutionSeriesPoint> series;
  series.reserve(steps);
  for (int k = 0; k < steps; ++k) {
    const double delta0 = k * delta0_step;
    const PlaneAnalysis a = analyze_plane(rotated_about_base_z(geometry, delta0), plane);
    series.push_back({delta0, a.h_per_S_L, a.sigma_per_sigma_L});
  }
  return series;
}

}  // namespace hexapod
