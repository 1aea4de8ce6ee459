// The 2-norm condition number of a 6x6 matrix J, kappa_2 = sigma_max / sigma_min =
// sqrt(lambda_max / lambda_min) of A = J^T J (docs/math.md, "Condition number bound"): exactly, or
// as the certified upper bound sqrt(U / L), U >= lambda_max and L <= lambda_min from Cauchy
// interlacing on the extreme 2x2 blocks of A in the eigenbasis V of a nearby pose, each proved by
// a Cholesky factorisation. The bound is within ~slack of kappa_2 and +infinity when a proof
// fails. A smallest eigenvalue not positive in working precision (kSingularGramRatio) counts as
// singular: +infinity. double only (a certified number, not differentiated).
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "hexapod/core/types.hpp"

namespace hexapod {

inline constexpr double kConditionBoundSlack = 1e-3;
// "Not positive in working precision": a smallest eigenvalue of A at most this fraction of the
// largest lies within the rounding of forming A and solving it (~n eps lambda_max, n = 6), so
// kappa_2 above 1e7 counts as singular. (An exactly singular J gives lambda_min ~ +-1e-17
// lambda_max, which a test against 0 alone would report as kappa_2 ~ 1e8.)
inline constexpr double kSingularGramRatio = 1e-14;

namespace detail {

// The eigenvalues of the symmetric 2x2 [a b; b c], lower and upper.
inline void symmetric_2x2_eigenvalues(double a, double b, double c, double* lo, double* hi) {
  const double mean = (a + c) / 2, half = std::hypot((a - c) / 2, b);
  *lo = mean - half;
  *hi = mean + half;
}

}  // namespace detail

// An upper bound of kappa_2 (the value returned is >= kappa_2, see above); +infinity when no bound
// is proved.
inline double condition_upper_bound(const Mat6<double>& j, const Mat6<double>& basis,
                                    double slack = kConditionBoundSlack) {
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  const Mat6<double> gram = j.transpose() * j;
  const auto block = [&](int first, double* lo, double* hi) {
    const Vec6<double> u = basis.col(first), v = basis.col(first + 1);
    const Vec6<double> gu = gram * u, gv = gram * v;
    detail::symmetric_2x2_eigenvalues(u.dot(gu), u.dot(gv), v.dot(gv), lo, hi);
  };
  double low_lo, low_hi, high_lo, high_hi;
  block(0, &low_lo, &low_hi);
  block(4, &high_lo, &high_hi);
  const double upper = high_hi * (1 + slack), lower = low_lo * (1 - slack);
  if (!(lower > kSingularGramRatio * upper) || !std::isfinite(upper)) return kInfinity;
  const Mat6<double> identity = Mat6<double>::Identity();
  if (Eigen::LLT<Mat6<double>>(identity * upper - gram).info() != Eigen::Success) return kInfinity;
  if (Eigen::LLT<Mat6<double>>(gram - identity * lower).info() != Eigen::Success) return kInfinity;
  return std::sqrt(upper / lower);
}

// kappa_2 exactly (to rounding); +infinity when the smallest eigenvalue is not positive in
// working precision (see kSingularGramRatio).
inline double condition_number(const Mat6<double>& j, const Mat6<double>& basis) {
  const Mat6<double> gram = basis.transpose() * (j.transpose() * j) * basis;
  const Eigen::SelfAdjointEigenSolver<Mat6<double>> eigen(gram, Eigen::EigenvaluesOnly);
  const double lambda_min = eigen.eigenvalues()[0], lambda_max = eigen.eigenvalues()[5];
  if (!(lambda_min > kSingularGramRatio * lambda_max))
    return std::numeric_limits<double>::infinity();
  return std::sqrt(lambda_max / lambda_min);
}

// The eigenvectors of J^T J, ascending: the basis for nearby matrices.
inline Mat6<double> gram_eigenvectors(const Mat6<double>& j) {
  const Mat6<double> gram = j.transpose() * j;
  return Eigen::SelfAdjointEigenSolver<Mat6<double>>(gram).eigenvectors();
}

}  // namespace hexapod
