// The eigenvalues of a symmetric-definite pencil (A, B), A v = lambda B v, for any scalar type,
// with exact first derivatives (the eigenfrequencies K v = omega^2 M v of core/modal.hpp, and the
// condition number of J^T J with B = I; docs/optimization.md, "Nonsmooth worst cases"):
//
//   v_k from the values (Eigen's generalized solver, double),
//   lambda_k = (v_k^T A v_k) / (v_k^T B v_k), evaluated in T.
//
// A simple eigenvalue gets its exact derivative (Hellmann-Feynman); each member of a cluster of
// eigenvalues within `cluster` of each other (relative to the largest |lambda|) gets the mean of
// the cluster's quotients.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>

#include "hexapod/core/scalar_value.hpp"
#include "hexapod/core/types.hpp"

namespace hexapod {

// The relative width of a cluster: far below any modelling error, far above rounding (~1e-15);
// a clustered eigenvalue's value moves by at most this much.
inline constexpr double kEigenvalueCluster = 1e-9;

// Ascending eigenvalues into *lambda; false when B is not positive definite or the solver fails.
template <typename T>
bool pencil_eigenvalues(const Mat6<T>& a, const Mat6<T>& b, Vec6<T>* lambda,
                        double cluster = kEigenvalueCluster) {
  Mat6<double> a_value, b_value;
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 6; ++c) {
      a_value(r, c) = value_of(a(r, c));
      b_value(r, c) = value_of(b(r, c));
    }
  }
  // The generalized solver factors B without reporting a non-positive pivot: test it first.
  if (Eigen::LLT<Mat6<double>>(b_value).info() != Eigen::Success) return false;
  const Eigen::GeneralizedSelfAdjointEigenSolver<Mat6<double>> solver(a_value, b_value);
  if (solver.info() != Eigen::Success) return false;
  const Vec6<double> values = solver.eigenvalues();
  if (!values.allFinite()) return false;
  Vec6<T> quotient;
  for (int k = 0; k < 6; ++k) {
    const Vec6<T> v = solver.eigenvectors().col(k).template cast<T>();
    quotient[k] = v.dot(a * v) / v.dot(b * v);
  }
  const double scale = values.cwiseAbs().maxCoeff();
  for (int first = 0; first < 6;) {
    int last = first;
    while (last + 1 < 6 && values[last + 1] - values[first] <= cluster * scale) ++last;
    T mean = quotient[first];
    for (int k = first + 1; k <= last; ++k) mean += quotient[k];
    mean /= T(last - first + 1);
    for (int k = first; k <= last; ++k) (*lambda)[k] = mean;
    first = last + 1;
  }
  return true;
}

}  // namespace hexapod
