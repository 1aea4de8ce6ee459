// The naive baselines of the kinematics benchmarks (kinematics_bench, fk_sweep_bench): what a
// script would do.
//   central_difference_jacobian   dL/dx at a platform point by central differences of IK: for each
//                                 of the 6 axes, (L(x + h e_k) - L(x - h e_k)) / 2h, 12 IK calls;
//                                 rotations turn the platform about the point's current position
//   naive_forward_kinematics      Newton from a seed on L(x) = target with that Jacobian at the
//                                 platform origin, t <- t + dt, R <- exp(dtheta) R; no line search,
//                                 no singularity or assembly-mode test, and the same stopping rule
//                                 as forward_kinematics (every residual below 1e-13 of the longest
//                                 leg)
#pragma once

#include <Eigen/LU>
#include <array>

#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/rotation.hpp"

namespace hexapod::naive {

// Central-difference steps of the baselines: 1 um and 1 urad. Truncation error ~ h^2 / L ~ 1e-12,
// rounding ~ eps L / h ~ 1e-10 (relative to entries of order 1).
constexpr double kTranslationStep = 1e-6;  // m
constexpr double kRotationStep = 1e-6;     // rad
constexpr int kFkMaxIterations = 50;
constexpr double kFkRelativeTolerance = 1e-13;  // the same stopping rule as FkOptions

// The small rotations about the base x, y, z axes by +h and -h, built once.
struct SmallRotations {
  std::array<Mat3<double>, 3> plus, minus;
};
inline const SmallRotations& small_rotations() {
  static const SmallRotations r = [] {
    SmallRotations out;
    for (int k = 0; k < 3; ++k) {
      Vec3<double> v = Vec3<double>::Zero();
      v[k] = kRotationStep;
      out.plus[k] = rotation_from_vector<double>(v);
      out.minus[k] = rotation_from_vector<double>((-v).eval());
    }
    return out;
  }();
  return r;
}

// Baseline: the Jacobian at p_platform by central differences of IK, 12 leg_lengths calls.
// Translations move the platform; rotations turn it about the reference point's current position.
inline Mat6<double> central_difference_jacobian(const Geometry<double>& g, const Pose<double>& pose,
                                                const Vec3<double>& p_platform) {
  const SmallRotations& rot = small_rotations();
  const Vec3<double> p_base = pose * p_platform;
  Mat6<double> j;
  for (int k = 0; k < 3; ++k) {
    Pose<double> plus = pose, minus = pose;
    plus.translation[k] += kTranslationStep;
    minus.translation[k] -= kTranslationStep;
    j.col(k) = (leg_lengths(g, plus) - leg_lengths(g, minus)) / (2 * kTranslationStep);
  }
  for (int k = 0; k < 3; ++k) {
    Pose<double> plus, minus;
    plus.rotation = rot.plus[k] * pose.rotation;
    plus.translation = rot.plus[k] * (pose.translation - p_base) + p_base;
    minus.rotation = rot.minus[k] * pose.rotation;
    minus.translation = rot.minus[k] * (pose.translation - p_base) + p_base;
    j.col(3 + k) = (leg_lengths(g, plus) - leg_lengths(g, minus)) / (2 * kRotationStep);
  }
  return j;
}

struct NaiveFkResult {
  bool converged = false;
  Pose<double> pose;
  int iterations = 0;
};

// Baseline: plain Newton from the seed with the central-difference Jacobian at the platform
// origin, t <- t + dt, R <- exp(dtheta) R; no line search, no singularity or assembly-mode tests.
// Same stopping rule as forward_kinematics: every residual below 1e-13 of the longest leg.
inline NaiveFkResult naive_forward_kinematics(const Geometry<double>& g, const Vec6<double>& target,
                                              const Pose<double>& seed) {
  NaiveFkResult result;
  result.pose = seed;
  const double tolerance = kFkRelativeTolerance * target.maxCoeff();
  const Vec3<double> origin = Vec3<double>::Zero();
  for (result.iterations = 0; result.iterations <= kFkMaxIterations; ++result.iterations) {
    const Vec6<double> residual = target - leg_lengths(g, result.pose);
    if (residual.cwiseAbs().maxCoeff() <= tolerance) {
      result.converged = true;
      return result;
    }
    const Mat6<double> j = central_difference_jacobian(g, result.pose, origin);
    const Vec6<double> step = Eigen::PartialPivLU<Mat6<double>>(j).solve(residual);
    result.pose.rotation =
        rotation_from_vector<double>(step.tail<3>().eval()) * result.pose.rotation;
    result.pose.translation += step.head<3>();
  }
  return result;
}

}  // namespace hexapod::naive
