// What the kinematics tests measure poses and Jacobians with: the distance between two poses
// (translation, and the rotation angle of a R_a R_b^T) and the central-difference Jacobian of
// leg_lengths about a reference point, the independent derivation the analytic one is held to.
#pragma once

#include <algorithm>
#include <cmath>

#include "hexapod/core/geometry.hpp"
#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/rotation.hpp"
#include "support/random_poses.hpp"

namespace hexapod::support {

inline double translation_error(const Pose<double>& a, const Pose<double>& b) {
  return (a.translation - b.translation).norm();
}

// The angle of a.rotation * b.rotation^T, from its antisymmetric part (exact for small angles).
inline double rotation_error(const Pose<double>& a, const Pose<double>& b) {
  const Mat3<double> d = a.rotation * b.rotation.transpose();
  const Vec3<double> sine_axis(d(2, 1) - d(1, 2), d(0, 2) - d(2, 0), d(1, 0) - d(0, 1));
  return std::asin(std::min(1.0, 0.5 * sine_axis.norm()));
}

// Central differences of leg_lengths at `pose`, with translation steps of the reference point and
// rotation steps rotation_from_vector(h e_k) about it, both applied through pose_about.
inline Mat6<double> central_difference_jacobian(const Geometry<double>& g, const Pose<double>& pose,
                                                const Vec3<double>& p_platform, double h) {
  const Geometry<double> at = with_nominal(g, pose);
  const Mat3<double> identity = Mat3<double>::Identity();
  const Vec3<double> zero = Vec3<double>::Zero();
  Mat6<double> jacobian;
  for (int k = 0; k < 3; ++k) {
    const Vec3<double> step = h * Vec3<double>::Unit(k);
    jacobian.col(k) = (leg_lengths(at, pose_about(at, p_platform, step, identity)) -
                       leg_lengths(at, pose_about(at, p_platform, (-step).eval(), identity))) /
                      (2 * h);
    jacobian.col(3 + k) =
        (leg_lengths(at, pose_about(at, p_platform, zero, rotation_from_vector(step))) -
         leg_lengths(at, pose_about(at, p_platform, zero, rotation_from_vector((-step).eval())))) /
        (2 * h);
  }
  return jacobian;
}

}  // namespace hexapod::support
