#include "hexapod/io/figure_style.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "hexapod/core/units.hpp"

namespace hexapod::io {

std::string theta_label(double theta_rad) {
  return "θ = " + std::to_string(std::lround(theta_rad / units::kDeg)) + "°";
}

Panel full_turn_panel(std::string title, std::string x_label, std::string y_label,
                      double tic_step_deg) {
  constexpr double kFullTurn_deg = 360;
  Panel panel;
  panel.title = std::move(title);
  panel.x_label = std::move(x_label);
  panel.y_label = std::move(y_label);
  panel.x_range = std::array<double, 2>{0, kFullTurn_deg};
  for (double tic = 0; tic <= kFullTurn_deg; tic += tic_step_deg) panel.x_tics.push_back(tic);
  return panel;
}

std::vector<double> round_tics(double lo, double hi, int max_count) {
  const double rough = (hi - lo) / std::max(max_count - 1, 1);
  const double decade = std::pow(10.0, std::floor(std::log10(rough)));
  double step = 10 * decade;
  for (const double factor : {1.0, 2.0, 5.0})
    if (factor * decade >= rough) {
      step = factor * decade;
      break;
    }
  std::vector<double> tics;
  for (double k = std::ceil(lo / step); k * step <= hi; ++k) tics.push_back(k * step);
  return tics;
}

std::string named(const FigureDesign& design) {
  return "Design: " + design.name + " (" + design.origin + ")";
}

}  // namespace hexapod::io
