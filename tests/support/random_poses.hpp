// Seeded random displacements for the core tests: poses in a box about a reference point, made
// with pose_about, so that kinematics and forward-kinematics tests draw from the same families.
#pragma once

#include <random>

#include "hexapod/core/geometry.hpp"
#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/rotation.hpp"

namespace hexapod::support {

// A pose displaced from the nominal pose by a translation uniform in [-max_translation,
// +max_translation]^3 (m) and a tip, tilt and twist uniform in [-max_angle, +max_angle]^3 (rad),
// both about the reference point p_platform.
inline Pose<double> random_pose_about(const Geometry<double>& g, const Vec3<double>& p_platform,
                                      double max_translation, double max_angle, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  // One draw per statement: the order in which a function's arguments are evaluated is
  // unspecified (GCC and clang differ), and the poses must not depend on the compiler.
  Vec3<double> dt;
  for (int k = 0; k < 3; ++k) dt[k] = max_translation * unit(rng);
  const double tx = max_angle * unit(rng);
  const double ty = max_angle * unit(rng);
  const double tz = max_angle * unit(rng);
  return pose_about(g, p_platform, dt, tip_tilt_twist(tx, ty, tz));
}

// The same geometry with its nominal pose replaced by `pose`, so that pose_about and
// displacement_about measure displacements from `pose` instead of from the design pose.
inline Geometry<double> with_nominal(const Geometry<double>& g, const Pose<double>& pose) {
  Geometry<double> moved = g;
  moved.base_T_platform_nominal = pose;
  return moved;
}

}  // namespace hexapod::support
