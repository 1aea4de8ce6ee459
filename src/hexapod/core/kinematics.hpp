// Inverse kinematics and the leg-length Jacobian (note Eqs. 3-6, 8, 12, 16; docs/math.md,
// "Leg lengths and the Jacobian").
//
// clang-format off
//   pose about a point p (Eq. 3)   r_i = Rot (r0_i - p0) + p0 + dt,   p0 the nominal position of p
//   leg (Eqs. 5-6)                 l_i = R b_i + t - a_i,   L_i = |l_i|,   f_i = l_i / L_i
//   Jacobian at p                  dL = J [dt; dtheta],   row i = [f_i^T, ((r_i - p) x f_i)^T]
// clang-format on
//
// dtheta is a small rotation about p in the base frame (tip, tilt, twist, Eq. 36); J is analytic
// (the note builds it by finite motions), its rows those of the per-pose kernel
// (pose_kinematics.hpp), which also gives J_cm^-1, J_p^-1 and the forces. Lengths in m, angles in
// rad.
#pragma once

#include <Eigen/Geometry>
#include <cmath>

#include "hexapod/core/geometry.hpp"
#include "hexapod/core/pose_kinematics.hpp"
#include "hexapod/core/rotation.hpp"

namespace hexapod {

// Eq. 3: the platform pose after a translation dt and rotation `rot` about the reference point
// p_platform (given in the platform frame; it sits at p0 = nominal * p_platform).
template <typename T>
Pose<T> pose_about(const Geometry<T>& g, const Vec3<T>& p_platform, const Vec3<T>& dt,
                   const Mat3<T>& rot) {
  const Pose<T>& nominal = g.base_T_platform_nominal;
  const Vec3<T> p0 = nominal * p_platform;
  Pose<T> pose;
  pose.rotation = rot * nominal.rotation;
  pose.translation = rot * (nominal.translation - p0) + p0 + dt;
  return pose;
}

// pose_about for a displacement d = [dt; theta_x, theta_y, theta_z] of the reference point, the
// rotation Rot = tip_tilt_twist (rotation.hpp): the poses of a range of motion.
template <typename T>
Pose<T> displaced_pose(const Geometry<T>& g, const Vec3<T>& p_platform, const Vec6<T>& d) {
  return pose_about(g, p_platform, Vec3<T>(d.template head<3>()), tip_tilt_twist(d[3], d[4], d[5]));
}

// The inverse of pose_about: the translation of the reference point and the rotation about it.
template <typename T>
void displacement_about(const Geometry<T>& g, const Vec3<T>& p_platform, const Pose<T>& pose,
                        Vec3<T>* dt, Mat3<T>* rot) {
  const Pose<T>& nominal = g.base_T_platform_nominal;
  *dt = pose * p_platform - nominal * p_platform;
  *rot = pose.rotation * nominal.rotation.transpose();
}

// Eq. 5: leg vectors from the fixed to the motion joint, base frame.
template <typename T>
std::array<Vec3<T>, kLegs> leg_vectors(const Geometry<T>& g, const Pose<T>& base_T_platform) {
  std::array<Vec3<T>, kLegs> legs;
  for (int i = 0; i < kLegs; ++i) legs[i] = base_T_platform * g.b_platform[i] - g.a_base[i];
  return legs;
}

// Eq. 6 for one leg: |R b_platform + t - a_base|. The joints are arguments, not a Geometry, so that
// they can be the unknowns (calibration fits them leg by leg); the pose may then stay in plain
// numbers (P = double, T = ceres::Jet: the measured pose carries no derivatives, so R b costs 9
// Jet-by-double products instead of 9 Jet-by-Jet ones).
template <typename P, typename T>
T leg_length(const Pose<P>& base_T_platform, const Vec3<T>& a_base, const Vec3<T>& b_platform) {
  const Vec3<T> leg = base_T_platform.rotation * b_platform + base_T_platform.translation - a_base;
  return leg.norm();
}

// Eq. 6 (inverse kinematics): the six leg lengths.
template <typename T>
Vec6<T> leg_lengths(const Geometry<T>& g, const Pose<T>& base_T_platform) {
  Vec6<T> lengths;
  for (int i = 0; i < kLegs; ++i)
    lengths[i] = leg_length(base_T_platform, g.a_base[i], g.b_platform[i]);
  return lengths;
}

// The analytic Jacobian dL = J [dt; dtheta] at the reference point p_platform for the given pose
// (its rows are pose_kinematics.hpp's jacobian_at).
template <typename T>
Mat6<T> length_jacobian(const Geometry<T>& g, const Pose<T>& base_T_platform,
                        const Vec3<T>& p_platform) {
  return jacobian_at(pose_legs(g, base_T_platform), Vec3<T>(base_T_platform * p_platform));
}

// The Jacobian at the nominal pose, the one the note tabulates.
template <typename T>
Mat6<T> nominal_jacobian(const Geometry<T>& g, ReferencePoint p) {
  return length_jacobian(g, g.base_T_platform_nominal, g.reference(p));
}

}  // namespace hexapod
