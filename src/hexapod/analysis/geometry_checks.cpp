#include "hexapod/analysis/geometry_checks.hpp"

#include <Eigen/SVD>
#include <cmath>
#include <sstream>
#include <string>

#include "hexapod/analysis/errors.hpp"
#include "hexapod/core/kinematics.hpp"

namespace hexapod {
namespace {

const char* const kAxisNames[6] = {"x", "y", "z", "theta_x", "theta_y", "theta_z"};

// The geometry's length scale: the largest joint distance from the base origin.
double length_scale(const Geometry<double>& g) {
  double scale = 0;
  for (int i = 0; i < kLegs; ++i) {
    scale = std::max(scale, g.a_base[i].stableNorm());  // stable: no overflow of huge values
    scale = std::max(scale, g.r0_base(i).stableNorm());
  }
  return scale;
}

Mat6<double> scaled_nominal_jacobian(const Geometry<double>& g) {
  const Vec6<double> lengths = leg_lengths(g, g.base_T_platform_nominal);
  Mat6<double> j = length_jacobian(g, g.base_T_platform_nominal, Vec3<double>::Zero().eval());
  j.rightCols<3>() /= lengths.maxCoeff();
  return j;
}

// "theta_z" or "x 0.71 + theta_y -0.71": the components of a unit motion that matter.
std::string describe_motion(const Vec6<double>& v) {
  std::ostringstream out;
  out.precision(2);
  out << std::fixed;
  bool first = true;
  for (int k = 0; k < 6; ++k) {
    if (std::abs(v[k]) < 0.1) continue;
    if (!first) out << " + ";
    out << kAxisNames[k] << ' ' << v[k];
    first = false;
  }
  return out.str();
}

}  // namespace

double jacobian_rcond(const Geometry<double>& g) {
  const Eigen::JacobiSVD<Mat6<double>> svd(scaled_nominal_jacobian(g));
  const Vec6<double> s = svd.singularValues();
  return s[0] > 0 ? s[5] / s[0] : 0.0;
}

void check_geometry(const Geometry<double>& g) {
  for (int i = 0; i < kLegs; ++i) {
    if (!g.a_base[i].allFinite() || !g.b_platform[i].allFinite())
      throw DesignError("leg " + std::to_string(i + 1) +
                        " has a joint coordinate that is not finite");
  }
  if (!g.base_T_platform_nominal.rotation.allFinite() ||
      !g.base_T_platform_nominal.translation.allFinite())
    throw DesignError("the nominal platform pose is not finite");
  const double scale = length_scale(g);
  if (!(scale > 0)) throw DesignError("every joint is at the origin");
  const double eps = 1e-9 * scale;
  for (int i = 0; i < kLegs; ++i) {
    if ((g.r0_base(i) - g.a_base[i]).norm() < eps)
      throw DesignError("leg " + std::to_string(i + 1) +
                        " has zero length: its two joints coincide at the nominal pose");
  }
  for (int i = 0; i < kLegs; ++i) {
    for (int j = i + 1; j < kLegs; ++j) {
      if ((g.a_base[i] - g.a_base[j]).norm() < eps && (g.r0_base(i) - g.r0_base(j)).norm() < eps)
        throw DesignError("legs " + std::to_string(i + 1) + " and " + std::to_string(j + 1) +
                          " join the same two joints (coincident joints): the hexapod has only "
                          "five independent legs");
    }
  }
  const Mat6<double> jacobian = scaled_nominal_jacobian(g);
  if (!leg_lengths(g, g.base_T_platform_nominal).allFinite() || !jacobian.allFinite()) {
    std::ostringstream out;
    out << "the geometry is too large to compute with in double precision (a joint is " << scale
        << " m from the base origin)";
    throw DesignError(out.str());
  }
  const Eigen::JacobiSVD<Mat6<double>> svd(jacobian, Eigen::ComputeFullV);
  const Vec6<double> s = svd.singularValues();
  if (!(s[5] > kSingularRcond * s[0])) {
    std::ostringstream out;
    out << "the leg-length Jacobian is singular at the nominal pose (reciprocal condition number "
        << s[5] / s[0] << "): the legs do not resist the motion "
        << describe_motion(svd.matrixV().col(5));
    throw DesignError(out.str());
  }
}

}  // namespace hexapod
