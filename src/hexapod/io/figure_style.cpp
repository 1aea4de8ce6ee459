#include "hexapod/io/figure_style.hpp"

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

std::string named(const FigureDesign& design) {
  return "Design: " + design.name + " (" + design.origin + ")";
}

}  // namespace hexapod::io
