// Forward kinematics: the pose that gives six measured leg lengths (the note leaves it out;
// docs/math.md, "Forward kinematics").
//
// clang-format off
//   Newton   J(pose) [dt; dtheta] = L_target - L(pose),   t <- t + dt,   R <- exp(dtheta) R
// clang-format on
//
// about the platform origin, from the nominal pose or a given seed, with a backtracking line
// search on the residual. It stops with a failure status, never a pose, when the lengths are not
// positive and finite, the Jacobian is singular, the residual stops falling, the iteration cap is
// reached, or the pose it reaches is in another assembly mode (the sign of det J differs from the
// nominal pose's: the mirror-image solution). Lengths in m.
#pragma once

#include <Eigen/LU>
#include <cmath>

#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/rotation.hpp"

namespace hexapod {

enum class FkStatus {
  kConverged,
  kInvalidLengths,
  kSingular,
  kNoProgress,
  kIterationLimit,
  kOtherAssemblyMode
};

struct FkOptions {
  int max_iterations = 50;
  // Converged when every leg's residual is below this fraction of the longest leg. 1e-13 of a
  // 0.7 m leg is 7e-14 m: a few hundred times double rounding, a thousandth of a nanometre.
  double relative_tolerance = 1e-13;
  // Below this reciprocal condition number (of the Jacobian with its rotation columns divided by
  // the longest leg, so both halves are dimensionless) the Jacobian at the solution counts as
  // singular. Inside the Newton loop the cheaper ratio of the smallest to the largest LU pivot is
  // held to the same bound (a pivot ratio bounds the condition number from below).
  double min_rcond = 1e-12;
  int max_halvings = 30;
};

template <typename T>
struct FkResult {
  FkStatus status = FkStatus::kIterationLimit;
  Pose<T> pose;  // meaningful only when status == kConverged
  int iterations = 0;
  T max_residual = T(0);  // m
};

namespace detail {
template <typename T>
T max_abs(const Vec6<T>& v) {
  return v.cwiseAbs().maxCoeff();
}
// The Jacobian at the platform origin with its rotation columns made dimensionless.
template <typename T>
Mat6<T> scaled_jacobian(const Geometry<T>& g, const Pose<T>& pose, const T& scale) {
  Mat6<T> j = length_jacobian(g, pose, Vec3<T>::Zero().eval());
  j.template rightCols<3>() /= scale;
  return j;
}
}  // namespace detail

template <typename T>
FkResult<T> forward_kinematics(const Geometry<T>& g, const Vec6<T>& target_lengths,
                               const Pose<T>& seed, const FkOptions& options = {}) {
  using std::isfinite;
  FkResult<T> result;
  for (int i = 0; i < kLegs; ++i) {
    if (!isfinite(target_lengths[i]) || !(target_lengths[i] > T(0))) {
      result.status = FkStatus::kInvalidLengths;
      return result;
    }
  }
  const T scale = target_lengths.maxCoeff();
  const T tolerance = T(options.relative_tolerance) * scale;
  const bool nominal_sign =
      detail::scaled_jacobian(g, g.base_T_platform_nominal, scale).determinant() > T(0);

  Pose<T> pose = seed;
  Vec6<T> residual = target_lengths - leg_lengths(g, pose);
  T residual_norm = residual.norm();
  for (result.iterations = 0;; ++result.iterations) {
    result.max_residual = detail::max_abs(residual);
    if (!isfinite(result.max_residual)) {
      result.status = FkStatus::kNoProgress;
      return result;
    }
    if (result.max_residual <= tolerance) break;
    if (result.iterations == options.max_iterations) {
      result.status = FkStatus::kIterationLimit;
      return result;
    }
    const Eigen::PartialPivLU<Mat6<T>> lu(detail::scaled_jacobian(g, pose, scale));
    const Vec6<T> pivots = lu.matrixLU().diagonal().cwiseAbs();
    if (!(pivots.minCoeff() > T(options.min_rcond) * pivots.maxCoeff())) {
      result.status = FkStatus::kSingular;
      return result;
    }
    Vec6<T> step = lu.solve(residual);
    step.template tail<3>() /= scale;
    // Backtracking: accept the first fraction of the Newton step that lowers the residual.
    bool improved = false;
    for (int halving = 0; halving <= options.max_halvings; ++halving) {
      Pose<T> trial;
      trial.rotation = rotation_from_vector<T>(step.template tail<3>()) * pose.rotation;
      trial.translation = pose.translation + step.template head<3>();
      const Vec6<T> trial_residual = target_lengths - leg_lengths(g, trial);
      const T trial_norm = trial_residual.norm();
      if (trial_norm < residual_norm) {
        pose = trial;
        residual = trial_residual;
        residual_norm = trial_norm;
        improved = true;
        break;
      }
      step *= T(0.5);
    }
    if (!improved) {
      result.max_residual = detail::max_abs(residual);
      result.status = FkStatus::kNoProgress;
      return result;
    }
  }
  const Eigen::PartialPivLU<Mat6<T>> lu(detail::scaled_jacobian(g, pose, scale));
  if (!(lu.rcond() > T(options.min_rcond))) {
    result.status = FkStatus::kSingular;
    return result;
  }
  if ((lu.determinant() > T(0)) != nominal_sign) {
    result.status = FkStatus::kOtherAssemblyMode;
    return result;
  }
  result.status = FkStatus::kConverged;
  result.pose = pose;
  return result;
}

inline const char* fk_status_message(FkStatus status) {
  switch (status) {
    case FkStatus::kConverged:
      return "converged";
    case FkStatus::kInvalidLengths:
      return "every leg length must be positive and finite";
    case FkStatus::kSingular:
      return "the Jacobian became singular on the way: no unique pose near the seed";
    case FkStatus::kNoProgress:
      return "no pose near the seed has these leg lengths (the residual stopped decreasing)";
    case FkStatus::kIterationLimit:
      return "did not converge within the iteration limit";
    case FkStatus::kOtherAssemblyMode:
      return "the only pose found is in another assembly mode (mirror image of the design)";
  }
  return "unknown";
}

}  // namespace hexapod
