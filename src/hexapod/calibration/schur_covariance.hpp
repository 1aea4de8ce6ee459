// The covariance of a least-squares problem whose unknowns are pose blocks (six columns each, no
// residual row touching two of them) and global parameters, through the Schur complement of the
// poses in square-root form (so the conditioning is not squared), with a gauge fixed by linear
// constraints C x_g = 0 on the globals:
//
// clang-format off
//   J = [J_p | J_g], rows of pose k (touching its columns) and rows of the globals alone
//   per pose: QR of J_kp   Q_k^T [J_kp  J_kg] = [R_k  S_k; 0  G_k]
//   reduced: [G_1; ...; G_n; J_0g] = Q R_g      (R_g^T R_g = D - sum_k B_k^T A_k^-1 B_k, the Schur
//                                               complement of the normal equations' pose blocks)
//   gauge: Z an orthonormal basis of null(C),   R_g Z = U diag(s) V^T
//   globals   Q_g  = Z V diag(s)^-2 V^T Z^T     (s > kSchurRankTolerance s_max; the others left out)
//   pose k    Q_k  = R_k^-1 R_k^-T + R_k^-1 S_k Q_g S_k^T R_k^-T,    Q_kg = -R_k^-1 S_k Q_g
// clang-format on
//
// Q_g is the covariance of the solution that satisfies the constraints (the top-left block of
// the inverse of [J^T J  C^T; C  0]), never formed as a dense inverse of the whole system. The
// Jacobian's rows are in units of their noise (unit variance): the result is the a priori
// covariance.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

#include "hexapod/core/types.hpp"

namespace hexapod {

inline constexpr int kPoseBlock = 6;

// A singular value of the gauge-fixed reduced system below this fraction of the largest is zero
// to rounding (as calibration/fit.cpp's rank tolerance): its direction is left out.
inline constexpr double kSchurRankTolerance = 1e-12;

struct SchurCovariance {
  Eigen::MatrixXd globals;                                             // Q_g, globals x globals
  std::vector<Mat6<double>> poses;                                     // Q_k
  std::vector<Eigen::Matrix<double, 6, Eigen::Dynamic>> pose_globals;  // Q_kg
  // Columns over the globals: the unit directions Z v_j left out (s_j at or below the tolerance).
  Eigen::MatrixXd undetermined;
  bool full_rank() const { return undetermined.cols() == 0; }
};

// `jacobian`: columns 6k..6k+5 the pose blocks (k < poses), then the globals; `constraints` has
// one column per global (zero rows: no gauge). Throws std::invalid_argument when a row touches two
// poses, a pose block's own columns do not have full rank, or the constraints' width is not the
// number of globals.
SchurCovariance schur_covariance(const Eigen::SparseMatrix<double, Eigen::RowMajor>& jacobian,
                                 int poses, const Eigen::MatrixXd& constraints);

}  // namespace hexapod
