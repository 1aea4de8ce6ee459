#include "hexapod/calibration/frame_gauge.hpp"

#include <stdexcept>

#include "hexapod/core/rigid_fit.hpp"

namespace hexapod {
namespace {

// to_T_from of the six points, or the identity when they lie on a line (no hexapod does).
Pose<double> best_motion(const std::array<Vec3<double>, kLegs>& from,
                         const std::array<Vec3<double>, kLegs>& to) {
  const std::optional<Pose<double>> fit =
      rigid_fit(std::vector<Vec3<double>>(from.begin(), from.end()),
                std::vector<Vec3<double>>(to.begin(), to.end()));
  return fit ? *fit : Pose<double>{};
}

Vec3<double> centroid(const std::array<Vec3<double>, kLegs>& points) {
  Vec3<double> c = Vec3<double>::Zero();
  for (const Vec3<double>& p : points) c += p / kLegs;
  return c;
}

}  // namespace

void fix_gauge(const Geometry<double>& nominal, GaugeSides sides,
               std::array<Vec3<double>, kLegs>* a_base, std::array<Vec3<double>, kLegs>* b_platform,
               Pose<double>* base_T_metrology, Pose<double>* platform_T_measured) {
  if (sides.base) {
    const Pose<double> g = best_motion(*a_base, nominal.a_base);
    for (Vec3<double>& a : *a_base) a = g * a;
    *base_T_metrology = g * *base_T_metrology;
  }
  if (sides.platform) {
    const Pose<double> h = best_motion(*b_platform, nominal.b_platform);
    for (Vec3<double>& b : *b_platform) b = h * b;
    *platform_T_measured = h * *platform_T_measured;
  }
}

Eigen::MatrixXd gauge_constraints(const Geometry<double>& nominal, GaugeSides sides,
                                  const std::vector<std::array<int, 2>>& columns) {
  const int rows = 6 * (static_cast<int>(sides.base) + static_cast<int>(sides.platform));
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(rows, static_cast<int>(columns.size()));
  const Vec3<double> c_base = centroid(nominal.a_base), c_platform = centroid(nominal.b_platform);
  for (std::size_t col = 0; col < columns.size(); ++col) {
    const auto [leg, coordinate] = columns[col];
    if (leg < 0) continue;
    if (leg >= kLegs || coordinate < 0 || coordinate >= 6)
      throw std::invalid_argument("gauge_constraints: no joint coordinate " +
                                  std::to_string(coordinate) + " of leg " + std::to_string(leg));
    const bool base = coordinate < 3;
    if (base ? !sides.base : !sides.platform) continue;
    const int row = base || !sides.base ? 0 : 6;
    const int axis = coordinate % 3;
    const Vec3<double> arm = base ? Vec3<double>(nominal.a_base[leg] - c_base)
                                  : Vec3<double>(nominal.b_platform[leg] - c_platform);
    Vec3<double> unit = Vec3<double>::Zero();
    unit[axis] = 1;
    g(row + axis, static_cast<int>(col)) = 1;                         // sum of the shifts
    g.block<3, 1>(row + 3, static_cast<int>(col)) = arm.cross(unit);  // sum of the moments
  }
  return g;
}

}  // namespace hexapod
