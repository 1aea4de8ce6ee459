// Joint angles: how far each leg swings in its two joints (docs/math.md, "Range of motion and
// requirements").
//
// clang-format off
//   base       angle(f_i, n_a_i)         n_a_i fixed in the base frame
//   platform   angle(R^T f_i, n_b_i)     n_b_i fixed in the platform frame
//   axes       nominal leg:   n_a_i = f_i(nominal), n_b_i = R_0^T f_i(nominal) (zero at nominal)
//              plate normal:  n_a_i = z of the base frame, n_b_i = z of the platform frame
// clang-format on
//
// with f_i the leg direction (kinematics.hpp); each angle is atan2(|u x v|, u . v), accurate near
// zero. Angles in rad.
#pragma once

#include <array>
#include <cmath>

#include "hexapod/core/geometry.hpp"
#include "hexapod/core/pose_kinematics.hpp"

namespace hexapod {

enum class JointAxes { kNominalLeg, kPlateNormal };

template <typename T>
struct JointAxisSet {
  std::array<Vec3<T>, kLegs> base;      // n_a_i, unit, base frame
  std::array<Vec3<T>, kLegs> platform;  // n_b_i, unit, platform frame
};

template <typename T>
JointAxisSet<T> joint_axes(const Geometry<T>& g, JointAxes convention) {
  JointAxisSet<T> axes;
  const Pose<T>& nominal = g.base_T_platform_nominal;
  if (convention == JointAxes::kPlateNormal) {
    axes.base.fill(Vec3<T>::UnitZ());
    axes.platform.fill(Vec3<T>::UnitZ());
    return axes;
  }
  const PoseLegs<T> legs = pose_legs(g, nominal);
  for (int i = 0; i < kLegs; ++i) {
    axes.base[i] = legs.unit_base[i];
    axes.platform[i] = nominal.rotation.transpose() * legs.unit_base[i];
  }
  return axes;
}

// The angle between two nonzero vectors, rad in [0, pi].
template <typename T>
T angle_between(const Vec3<T>& u, const Vec3<T>& v) {
  using std::atan2;
  return atan2(u.cross(v).norm(), u.dot(v));
}

template <typename T>
struct JointAngles {
  Vec6<T> base;      // rad, per leg
  Vec6<T> platform;  // rad, per leg
};

// The angles for the legs at a pose (pose_kinematics.hpp) whose platform is turned by
// base_R_platform.
template <typename T>
JointAngles<T> joint_angles(const JointAxisSet<T>& axes, const PoseLegs<T>& legs,
                            const Mat3<T>& base_R_platform) {
  JointAngles<T> angles;
  for (int i = 0; i < kLegs; ++i) {
    const Vec3<T>& leg = legs.leg_base[i];
    angles.base[i] = angle_between<T>(leg, axes.base[i]);
    angles.platform[i] = angle_between<T>(base_R_platform.transpose() * leg, axes.platform[i]);
  }
  return angles;
}

template <typename T>
JointAngles<T> joint_angles(const Geometry<T>& g, const JointAxisSet<T>& axes,
                            const Pose<T>& base_T_platform) {
  return joint_angles(axes, pose_legs(g, base_T_platform), base_T_platform.rotation);
}

}  // namespace hexapod
