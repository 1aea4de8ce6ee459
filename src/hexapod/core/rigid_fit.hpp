// The rigid motion that best maps one set of points onto another (Kabsch; Horn's closed form):
//
//   to_T_from = argmin over rotations R and translations t of  sum_k w_k |R from_k + t - to_k|^2
//
// centroids c_f, c_t (weighted), H = sum_k w_k (from_k - c_f)(to_k - c_t)^T = U S V^T,
// R = V diag(1, 1, det(V U^T)) U^T (a rotation, never a reflection), t = c_t - R c_f.
// Needs at least three points not on one line (else nullopt: the turn about the line is free).
// Any units; the weights positive.
#pragma once

#include <Eigen/SVD>
#include <optional>
#include <vector>

#include "hexapod/core/geometry.hpp"

namespace hexapod {

// Points on one line to within this fraction of their spread count as collinear: the second
// singular value of the centred cloud against the first.
inline constexpr double kCollinearRatio = 1e-9;

inline std::optional<Pose<double>> rigid_fit(const std::vector<Vec3<double>>& from,
                                             const std::vector<Vec3<double>>& to,
                                             const std::vector<double>& weights = {}) {
  const std::size_t n = from.size();
  if (n < 3 || to.size() != n || (!weights.empty() && weights.size() != n)) return std::nullopt;
  const auto weight = [&](std::size_t k) { return weights.empty() ? 1.0 : weights[k]; };
  double total = 0;
  Vec3<double> centre_from = Vec3<double>::Zero(), centre_to = Vec3<double>::Zero();
  for (std::size_t k = 0; k < n; ++k) {
    total += weight(k);
    centre_from += weight(k) * from[k];
    centre_to += weight(k) * to[k];
  }
  if (!(total > 0)) return std::nullopt;
  centre_from /= total;
  centre_to /= total;
  Mat3<double> h = Mat3<double>::Zero(), spread = Mat3<double>::Zero();
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3<double> f = from[k] - centre_from;
    h += weight(k) * f * (to[k] - centre_to).transpose();
    spread += weight(k) * f * f.transpose();
  }
  const Eigen::JacobiSVD<Mat3<double>> cloud(spread);
  if (!(cloud.singularValues()[1] > kCollinearRatio * cloud.singularValues()[0]))
    return std::nullopt;
  const Eigen::JacobiSVD<Mat3<double>> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Mat3<double>& u = svd.matrixU();
  const Mat3<double>& v = svd.matrixV();
  Mat3<double> d = Mat3<double>::Identity();
  d(2, 2) = (v * u.transpose()).determinant() < 0 ? -1 : 1;
  Pose<double> to_T_from;
  to_T_from.rotation = v * d * u.transpose();
  to_T_from.translation = centre_to - to_T_from.rotation * centre_from;
  return to_T_from;
}

}  // namespace hexapod
