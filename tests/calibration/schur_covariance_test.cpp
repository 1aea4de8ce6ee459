// Verifies calibration/schur_covariance.hpp against the dense computation on small random
// problems of the bundle's structure (rows of one pose and the globals, rows of the globals
// alone): without a gauge against (J^T J)^-1, with one against the top-left block of the inverse
// of [J^T J C^T; C 0]; an extra undetermined direction is found and left out; bad structure is
// refused.
#include "hexapod/calibration/schur_covariance.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>
#include <stdexcept>
#include <vector>

namespace hexapod::schur_covariance_test {
namespace {

// The problems below are conditioned to ~1e3 (random Gaussian blocks, twice as many rows as
// columns); the dense inverse of the normal equations then errs by ~1e-16 * 1e6 = 1e-10 of the
// largest entry, the square-root Schur form by less: 1e-8 of the largest entry leaves a margin of
// a hundred.
constexpr double kDenseAgreement = 1e-8;

constexpr int kPoses = 7, kGlobals = 9, kRowsPerPose = 12, kGlobalRows = 4;

struct Problem {
  Eigen::MatrixXd dense;  // the Jacobian
  Eigen::SparseMatrix<double, Eigen::RowMajor> sparse;
};

// Rows of each pose touch its six columns and every global; then rows of the globals alone.
// `project` (columns over the globals, orthonormal) is removed from every row: the directions it
// spans are then undetermined.
Problem random_problem(std::mt19937& rng, const Eigen::MatrixXd& project) {
  std::normal_distribution<double> normal(0, 1);
  const int columns = kPoseBlock * kPoses + kGlobals;
  Problem p;
  p.dense = Eigen::MatrixXd::Zero(kPoses * kRowsPerPose + kGlobalRows, columns);
  for (int k = 0; k < kPoses; ++k)
    for (int r = 0; r < kRowsPerPose; ++r) {
      const int row = k * kRowsPerPose + r;
      for (int c = 0; c < kPoseBlock; ++c) p.dense(row, kPoseBlock * k + c) = normal(rng);
      for (int g = 0; g < kGlobals; ++g) p.dense(row, kPoseBlock * kPoses + g) = normal(rng);
    }
  for (int r = 0; r < kGlobalRows; ++r)
    for (int g = 0; g < kGlobals; ++g)
      p.dense(kPoses * kRowsPerPose + r, kPoseBlock * kPoses + g) = normal(rng);
  if (project.cols() > 0) {
    Eigen::MatrixXd globals = p.dense.rightCols(kGlobals);
    globals -= globals * project * project.transpose();
    p.dense.rightCols(kGlobals) = globals;
  }
  p.sparse = p.dense.sparseView();
  return p;
}

// The dense reference: the top-left block of the inverse of the bordered normal equations (the
// constraints padded with zeros over the poses).
Eigen::MatrixXd dense_covariance(const Eigen::MatrixXd& j, const Eigen::MatrixXd& constraints) {
  const int n = static_cast<int>(j.cols()), c = static_cast<int>(constraints.rows());
  Eigen::MatrixXd bordered = Eigen::MatrixXd::Zero(n + c, n + c);
  bordered.topLeftCorner(n, n) = j.transpose() * j;
  bordered.block(n, n - kGlobals, c, kGlobals) = constraints;
  bordered.block(n - kGlobals, n, kGlobals, c) = constraints.transpose();
  return bordered.inverse().topLeftCorner(n, n);
}

void expect_equal(const SchurCovariance& schur, const Eigen::MatrixXd& dense) {
  const double scale = dense.cwiseAbs().maxCoeff();
  const int g0 = kPoseBlock * kPoses;
  EXPECT_LT((schur.globals - dense.bottomRightCorner(kGlobals, kGlobals)).cwiseAbs().maxCoeff(),
            kDenseAgreement * scale);
  for (int k = 0; k < kPoses; ++k) {
    EXPECT_LT(
        (schur.poses[k] - dense.block<6, 6>(kPoseBlock * k, kPoseBlock * k)).cwiseAbs().maxCoeff(),
        kDenseAgreement * scale)
        << k;
    EXPECT_LT((schur.pose_globals[k] - dense.block(kPoseBlock * k, g0, 6, kGlobals))
                  .cwiseAbs()
                  .maxCoeff(),
              kDenseAgreement * scale)
        << k;
  }
}

TEST(SchurCovariance, WithoutAGaugeItIsTheInverseOfTheNormalEquations) {
  std::mt19937 rng(5);
  const Problem p = random_problem(rng, Eigen::MatrixXd(kGlobals, 0));
  const SchurCovariance schur = schur_covariance(p.sparse, kPoses, Eigen::MatrixXd(0, kGlobals));
  EXPECT_TRUE(schur.full_rank());
  expect_equal(schur, (p.dense.transpose() * p.dense).inverse());
}

TEST(SchurCovariance, AGaugeIsFixedByItsConstraints) {
  std::mt19937 rng(6);
  // Two undetermined directions of the globals (a gauge), fixed by two constraints that are not
  // orthogonal to them.
  const Eigen::MatrixXd gauge =
      Eigen::MatrixXd::Random(kGlobals, 2).householderQr().householderQ() *
      Eigen::MatrixXd::Identity(kGlobals, 2);
  const Problem p = random_problem(rng, gauge);
  const Eigen::MatrixXd constraints = Eigen::MatrixXd::Random(2, kGlobals);
  const SchurCovariance schur = schur_covariance(p.sparse, kPoses, constraints);
  EXPECT_TRUE(schur.full_rank());
  expect_equal(schur, dense_covariance(p.dense, constraints));
  // The solution it describes satisfies the constraints: C Q_g = 0.
  EXPECT_LT((constraints * schur.globals).cwiseAbs().maxCoeff(),
            kDenseAgreement * schur.globals.cwiseAbs().maxCoeff());
}

TEST(SchurCovariance, AnUndeterminedDirectionIsFoundAndLeftOut) {
  std::mt19937 rng(7);
  Eigen::VectorXd direction = Eigen::VectorXd::Zero(kGlobals);
  direction << 0, 0, 0.6, 0, 0.8, 0, 0, 0, 0;
  const Problem p = random_problem(rng, direction);
  const SchurCovariance schur = schur_covariance(p.sparse, kPoses, Eigen::MatrixXd(0, kGlobals));
  ASSERT_FALSE(schur.full_rank());
  ASSERT_EQ(schur.undetermined.cols(), 1);
  EXPECT_NEAR(std::abs(schur.undetermined.col(0).dot(direction)), 1, 1e-9);
  EXPECT_LT((schur.globals * direction).norm(), 1e-9 * schur.globals.norm());
}

TEST(SchurCovariance, RefusesRowsAcrossPosesAndBadConstraints) {
  Eigen::MatrixXd j = Eigen::MatrixXd::Identity(2 * kPoseBlock + 2, 2 * kPoseBlock + 2);
  j(0, kPoseBlock) = 1;  // row 0 touches poses 0 and 1
  EXPECT_THROW(schur_covariance(j.sparseView(), 2, Eigen::MatrixXd(0, 2)), std::invalid_argument);
  const Eigen::MatrixXd ok = Eigen::MatrixXd::Identity(2 * kPoseBlock + 2, 2 * kPoseBlock + 2);
  EXPECT_THROW(schur_covariance(ok.sparseView(), 2, Eigen::MatrixXd(0, 3)), std::invalid_argument);
  EXPECT_THROW(schur_covariance(ok.sparseView(), 2, Eigen::MatrixXd(2, 2)), std::invalid_argument);
  // A pose its own rows do not determine.
  Eigen::MatrixXd weak = ok;
  weak(3, 3) = 0;
  EXPECT_THROW(schur_covariance(weak.sparseView(), 2, Eigen::MatrixXd(0, 2)),
               std::invalid_argument);
}

}  // namespace
}  // namespace hexapod::schur_covariance_test
