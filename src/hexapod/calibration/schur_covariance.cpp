#include "hexapod/calibration/schur_covariance.hpp"

#include <Eigen/QR>
#include <Eigen/SVD>
#include <stdexcept>
#include <string>

namespace hexapod {
namespace {

// A pose block's R_k diagonal below this fraction of its largest: the block's columns are
// dependent (the pose is not determined by its own rows).
constexpr double kPoseRankTolerance = 1e-12;

// An orthonormal basis of null(C), globals x (globals - rows of C).
Eigen::MatrixXd constraint_null_space(const Eigen::MatrixXd& constraints, int globals) {
  if (constraints.rows() == 0) return Eigen::MatrixXd::Identity(globals, globals);
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(constraints.transpose());
  const Eigen::MatrixXd q = qr.householderQ();
  return q.rightCols(globals - constraints.rows());
}

}  // namespace

SchurCovariance schur_covariance(const Eigen::SparseMatrix<double, Eigen::RowMajor>& jacobian,
                                 int poses, const Eigen::MatrixXd& constraints) {
  const int pose_columns = kPoseBlock * poses;
  const int globals = static_cast<int>(jacobian.cols()) - pose_columns;
  if (globals < 1 || constraints.cols() != globals || constraints.rows() >= globals)
    throw std::invalid_argument(
        "schur_covariance: the constraints need one column per global parameter, and fewer rows");
  // The rows of each pose, and those of the globals alone.
  std::vector<std::vector<int>> pose_rows(poses);
  std::vector<int> global_rows;
  for (int r = 0; r < jacobian.rows(); ++r) {
    int pose = -1;
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(jacobian, r); it; ++it) {
      if (it.col() >= pose_columns) continue;
      const int p = static_cast<int>(it.col()) / kPoseBlock;
      if (pose >= 0 && p != pose)
        throw std::invalid_argument("schur_covariance: row " + std::to_string(r) +
                                    " touches two poses");
      pose = p;
    }
    (pose < 0 ? global_rows : pose_rows[pose]).push_back(r);
  }
  int reduced_rows = static_cast<int>(global_rows.size());
  for (const std::vector<int>& rows : pose_rows)
    reduced_rows += std::max(0, static_cast<int>(rows.size()) - kPoseBlock);
  Eigen::MatrixXd reduced = Eigen::MatrixXd::Zero(std::max(reduced_rows, globals), globals);

  SchurCovariance out;
  std::vector<Mat6<double>> r_inverse(poses);
  std::vector<Eigen::Matrix<double, 6, Eigen::Dynamic>> r_inverse_s(poses);
  int next = 0;
  for (int k = 0; k < poses; ++k) {
    const std::vector<int>& rows = pose_rows[k];
    const int n = static_cast<int>(rows.size());
    if (n < kPoseBlock)
      throw std::invalid_argument("schur_covariance: pose " + std::to_string(k) +
                                  " has fewer rows than unknowns");
    Eigen::MatrixXd own = Eigen::MatrixXd::Zero(n, kPoseBlock),
                    shared = Eigen::MatrixXd::Zero(n, globals);
    for (int m = 0; m < n; ++m)
      for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(jacobian, rows[m]); it;
           ++it) {
        if (it.col() < pose_columns)
          own(m, it.col() - kPoseBlock * k) = it.value();
        else
          shared(m, it.col() - pose_columns) = it.value();
      }
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(own);
    const Mat6<double> r = qr.matrixQR().topRows<kPoseBlock>().triangularView<Eigen::Upper>();
    const double largest = r.diagonal().cwiseAbs().maxCoeff();
    if (!(r.diagonal().cwiseAbs().minCoeff() > kPoseRankTolerance * largest))
      throw std::invalid_argument("schur_covariance: pose " + std::to_string(k) +
                                  " is not determined by its own rows");
    shared.applyOnTheLeft(qr.householderQ().transpose());
    r_inverse[k] = r.triangularView<Eigen::Upper>().solve(Mat6<double>::Identity());
    r_inverse_s[k] = r_inverse[k] * shared.topRows<kPoseBlock>();
    reduced.middleRows(next, n - kPoseBlock) = shared.bottomRows(n - kPoseBlock);
    next += n - kPoseBlock;
  }
  for (const int row : global_rows) {
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(jacobian, row); it; ++it)
      reduced(next, it.col() - pose_columns) = it.value();
    ++next;
  }

  const Eigen::HouseholderQR<Eigen::MatrixXd> reduced_qr(reduced);
  const Eigen::MatrixXd r_g = reduced_qr.matrixQR().topRows(globals).triangularView<Eigen::Upper>();
  const Eigen::MatrixXd z = constraint_null_space(constraints, globals);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(r_g * z, Eigen::ComputeThinV);
  const Eigen::VectorXd& singular_values = svd.singularValues();
  const Eigen::MatrixXd zv = z * svd.matrixV();
  const double largest = singular_values.size() > 0 ? singular_values[0] : 0;
  Eigen::VectorXd inverse_squares = Eigen::VectorXd::Zero(singular_values.size());
  std::vector<int> left_out;
  for (int j = 0; j < singular_values.size(); ++j) {
    const double s = singular_values[j];
    if (s > kSchurRankTolerance * largest)
      inverse_squares[j] = 1 / (s * s);
    else
      left_out.push_back(j);
  }
  out.globals = zv * inverse_squares.asDiagonal() * zv.transpose();
  out.undetermined.resize(globals, static_cast<int>(left_out.size()));
  for (std::size_t c = 0; c < left_out.size(); ++c) out.undetermined.col(c) = zv.col(left_out[c]);

  out.poses.resize(poses);
  out.pose_globals.resize(poses);
  for (int k = 0; k < poses; ++k) {
    out.pose_globals[k] = -r_inverse_s[k] * out.globals;
    out.poses[k] =
        r_inverse[k] * r_inverse[k].transpose() - out.pose_globals[k] * r_inverse_s[k].transpose();
  }
  return out;
}

}  // namespace hexapod
