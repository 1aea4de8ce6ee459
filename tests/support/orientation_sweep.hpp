// A fine sweep of u . g over an orientation range, the independent check of the closed-form
// extremes in statics.hpp and deflection.hpp (tests only).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "hexapod/core/statics.hpp"
#include "hexapod/core/units.hpp"

namespace hexapod::support {

inline OrientationRange make_range(double theta_min_deg, double theta_max_deg, double gamma_min_deg,
                                   double gamma_max_deg) {
  OrientationRange range;
  range.theta_min = theta_min_deg * units::kDeg;
  range.theta_max = theta_max_deg * units::kDeg;
  range.gamma_min = gamma_min_deg * units::kDeg;
  range.gamma_max = gamma_max_deg * units::kDeg;
  return range;
}

inline std::vector<double> grid(double lo, double hi, double step) {
  const int n = std::max(1, static_cast<int>(std::ceil((hi - lo) / step)));
  std::vector<double> points(n + 1);
  for (int k = 0; k <= n; ++k) points[k] = lo + (hi - lo) * k / n;
  return points;
}

// A product grid theta_k x gamma_l over a range (ends included), with its sines and cosines.
//
// max_over(u) is the maximum of u . g over the grid. With
//   u . g = p cos(theta) + sin(theta) s(gamma)
// and sin(theta_k) >= 0 for theta in [0, pi], that maximum is exactly
//   max_k [p cos(theta_k) + sin(theta_k) max_l s(gamma_l)],
// the number a brute-force double loop gives (checked below), in O(n_theta + n_gamma).
class Sweep {
 public:
  Sweep(const OrientationRange& range, double step) {
    for (const double theta : grid(range.theta_min, range.theta_max, step)) {
      cos_theta_.push_back(std::cos(theta));
      sin_theta_.push_back(std::sin(theta));
    }
    for (const double gamma : grid(range.gamma_min, range.gamma_max, step)) {
      cos_gamma_.push_back(std::cos(gamma));
      sin_gamma_.push_back(std::sin(gamma));
    }
  }

  double max_over(const Vec3<double>& u) const {
    double s_max = -std::numeric_limits<double>::infinity();
    for (size_t l = 0; l < cos_gamma_.size(); ++l)
      s_max = std::max(s_max, u.x() * cos_gamma_[l] - u.y() * sin_gamma_[l]);
    double best = -std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < cos_theta_.size(); ++k)
      best = std::max(best, -u.z() * cos_theta_[k] + sin_theta_[k] * s_max);
    return best;
  }
  double min_over(const Vec3<double>& u) const { return -max_over((-u).eval()); }

  // Every grid direction as a column, for the brute-force check.
  Eigen::Matrix3Xd directions() const {
    Eigen::Matrix3Xd g(3, cos_theta_.size() * cos_gamma_.size());
    int column = 0;
    for (size_t k = 0; k < cos_theta_.size(); ++k)
      for (size_t l = 0; l < cos_gamma_.size(); ++l)
        g.col(column++) << sin_theta_[k] * cos_gamma_[l], -sin_theta_[k] * sin_gamma_[l],
            -cos_theta_[k];
    return g;
  }

 private:
  std::vector<double> cos_theta_, sin_theta_, cos_gamma_, sin_gamma_;
};

}  // namespace hexapod::support
