// The note's plotted series, as data:
//   F/w over gamma in [0, 360] deg for a set of zenith angles theta (Figures 3, 4, 5, 6);
//   h_i / S_L at a plane over delta0 in [0, 360) deg (Figure 7), the joints turned about z.
// Angles in rad.
#pragma once

#include <vector>

#include "hexapod/analysis/analysis.hpp"

namespace hexapod {

struct ForceSeriesPoint {
  double theta;
  double gamma;
  Vec6<double> per_weight;  // F_i / w, positive = compression
};

// The note's zenith angles for Figures 3-6 and 8-9: 0, 30, 45, 60, 90 deg.
std::vector<double> note_series_thetas();

// Every theta, gamma = 0, step, ..., 360 deg (inclusive).
std::vector<ForceSeriesPoint> force_series(const ForceAnalysis& forces,
                                           const std::vector<double>& thetas, double gamma_step);

struct ResolutionSeriesPoint {
  double delta0;
  Vec6<double> h_per_S_L;
  Vec6<double> sigma_per_sigma_L;
};

// delta0 = 0, step, ..., < 360 deg.
std::vector<ResolutionSeriesPoint> resolution_series(const Geometry<double>& geometry,
                                                     ReferencePoint plane, double delta0_step);

}  // namespace hexapod
