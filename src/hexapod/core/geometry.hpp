// The joint geometry of a hexapod, the form every computation takes (docs/math.md, "Frames and
// geometry").
//
// clang-format off
//   a_base[i]        fixed-ring joint of leg i, base frame                   (note R0_i, Eq. 2)
//   b_platform[i]    motion-ring joint of leg i, platform frame
//   base_T_platform  the platform pose: x_base = R x_platform + t            (nominal: r0_i, Eq. 1)
//   reference points motion plate, centre of mass, focal plane; platform frame
// clang-format on
//
// The base frame: origin at the centre of the fixed ring, x-y in the fixed plate, z towards the
// camera. Leg i joins r_i = R b_i + t to a_i. Lengths in m. cast<U>() converts the scalar (to
// ceres::Jet for automatic differentiation, as Sophus' cast does).
#pragma once

#include <array>
#include <string_view>

#include "hexapod/core/rotation.hpp"
#include "hexapod/core/types.hpp"

namespace hexapod {

template <typename T>
struct Pose {
  Mat3<T> rotation = Mat3<T>::Identity();
  Vec3<T> translation = Vec3<T>::Zero();

  Vec3<T> operator*(const Vec3<T>& x_platform) const { return rotation * x_platform + translation; }
  // Composition: (a_T_b * b_T_c) maps c coordinates to a.
  Pose operator*(const Pose& b_T_c) const {
    return {rotation * b_T_c.rotation, rotation * b_T_c.translation + translation};
  }
  // b_T_a for a_T_b.
  Pose inverse() const {
    const Mat3<T> r_inv = rotation.transpose();
    return {r_inv, -(r_inv * translation)};
  }

  template <typename U>
  Pose<U> cast() const {
    return {rotation.template cast<U>(), translation.template cast<U>()};
  }
};

enum class ReferencePoint { kMotionPlate = 0, kCentreOfMass = 1, kFocalPlane = 2 };
inline constexpr int kReferencePoints = 3;

// The names used in files, options and reports.
constexpr std::string_view reference_point_name(ReferencePoint p) {
  switch (p) {
    case ReferencePoint::kMotionPlate:
      return "motion_plate";
    case ReferencePoint::kCentreOfMass:
      return "centre_of_mass";
    case ReferencePoint::kFocalPlane:
      return "focal_plane";
  }
  return "";
}

// The same in words, for reports: "motion plate", "centre of mass", "focal plane".
constexpr std::string_view reference_point_words(ReferencePoint p) {
  switch (p) {
    case ReferencePoint::kMotionPlate:
      return "motion plate";
    case ReferencePoint::kCentreOfMass:
      return "centre of mass";
    case ReferencePoint::kFocalPlane:
      return "focal plane";
  }
  return "";
}

template <typename T>
struct Geometry {
  std::array<Vec3<T>, kLegs> a_base;
  std::array<Vec3<T>, kLegs> b_platform;
  Pose<T> base_T_platform_nominal;
  std::array<Vec3<T>, kReferencePoints> reference_platform;

  const Vec3<T>& reference(ReferencePoint p) const {
    return reference_platform[static_cast<int>(p)];
  }
  // The motion-ring joints at the nominal pose, base frame (note r0_i).
  Vec3<T> r0_base(int leg) const { return base_T_platform_nominal * b_platform[leg]; }

  template <typename U>
  Geometry<U> cast() const {
    Geometry<U> out;
    for (int i = 0; i < kLegs; ++i) {
      out.a_base[i] = a_base[i].template cast<U>();
      out.b_platform[i] = b_platform[i].template cast<U>();
    }
    out.base_T_platform_nominal = base_T_platform_nominal.template cast<U>();
    for (int p = 0; p < kReferencePoints; ++p)
      out.reference_platform[p] = reference_platform[p].template cast<U>();
    return out;
  }
};

// The whole design turned by `angle` about the base z axis while the frame stays: every joint and
// reference point moves with it. For a ring design this is a change of delta0 (note Eqs. 1-2).
template <typename T>
Geometry<T> rotated_about_base_z(const Geometry<T>& g, const T& angle) {
  const Mat3<T> turn = rot_z(angle);
  Geometry<T> out = g;
  for (int i = 0; i < kLegs; ++i) out.a_base[i] = turn * g.a_base[i];
  out.base_T_platform_nominal.rotation = turn * g.base_T_platform_nominal.rotation;
  out.base_T_platform_nominal.translation = turn * g.base_T_platform_nominal.translation;
  return out;
}

// The mean distance of the platform joints from a point of the platform frame: the length that
// turns rotations into lengths when the Jacobian's columns are compared (its conditioning).
template <typename T>
T mean_joint_distance(const Geometry<T>& g, const Vec3<T>& p_platform) {
  T sum = T(0);
  for (int i = 0; i < kLegs; ++i) sum += (g.b_platform[i] - p_platform).norm();
  return sum / T(kLegs);
}

}  // namespace hexapod
