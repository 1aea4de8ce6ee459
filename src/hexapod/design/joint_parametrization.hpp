// The design vector of an explicit-joint hexapod: its joint coordinates and nominal platform
// position as values, laid over the design they come from (whose reference points and nominal
// rotation stay as they are), templated on the scalar so that ceres::Jet carries exact
// derivatives through every metric.
//
// clang-format off
//   joints (39 values)            base_joints[i].x|y|z (base frame), platform_joints[i].x|y|z
//                                 (platform frame), i = 1..6, then
//                                 platform_pose.translation.x|y|z (base frame)
//   symmetric_joints (13 values)  base_joints[1..2].x|y|z, platform_joints[1..2].x|y|z and
//                                 platform_pose.translation.z; legs 3-4 and 5-6 are legs 1-2 turned
//                                 about the base z axis by the design's pair turn (+-120 deg) and
//                                 twice it; the nominal x, y stay as the design gives them
// clang-format on
// Values are SI (m); names are the design file's keys.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "hexapod/core/design.hpp"
#include "hexapod/core/geometry.hpp"
#include "hexapod/core/units.hpp"

namespace hexapod {

// What the joint values are laid over: the design's geometry and, for the symmetric form, the
// turn about the base z axis that takes legs 1-2 to legs 3-4 (rad, +-2 pi / 3).
struct JointBasis {
  Geometry<double> geometry;
  double pair_turn = 0;
};

inline constexpr int kJointValues = 2 * 3 * kLegs + 3;
inline constexpr int kSymmetricJointValues = 2 * 3 * 2 + 1;
// m: a joint table given to the micrometre (as builders' flexure tables are) is symmetric to
// within the rounding of its turned coordinates, about 1.4 um; a real asymmetry is far larger.
inline constexpr double kJointSymmetryTolerance = 5e-6;

// The variable names of the joint forms, in value order.
inline std::vector<std::string> joint_variable_names(bool symmetric) {
  std::vector<std::string> names;
  const int legs = symmetric ? 2 : kLegs;
  for (const char* side : {"base_joints", "platform_joints"})
    for (int i = 1; i <= legs; ++i)
      for (const char* axis : {"x", "y", "z"})
        names.push_back(std::string(side) + "[" + std::to_string(i) + "]." + axis);
  if (!symmetric)
    for (const char* axis : {"x", "y"})
      names.push_back(std::string("platform_pose.translation.") + axis);
  names.push_back("platform_pose.translation.z");
  return names;
}

namespace detail {

template <typename T>
Vec3<T> turned_about_z(const Vec3<T>& p, double angle) {
  const T c = T(std::cos(angle)), s = T(std::sin(angle));
  return Vec3<T>(c * p.x() - s * p.y(), s * p.x() + c * p.y(), p.z());
}

}  // namespace detail

// The geometry at joint values (joint_variable_names order).
template <typename T>
Geometry<T> joint_geometry(const JointBasis& basis, bool symmetric, const std::vector<T>& values) {
  const std::size_t expected = symmetric ? kSymmetricJointValues : kJointValues;
  if (values.size() != expected)
    throw std::invalid_argument("joint_geometry: wrong number of values");
  Geometry<T> g;
  g.base_T_platform_nominal = basis.geometry.base_T_platform_nominal.template cast<T>();
  for (int k = 0; k < kReferencePoints; ++k)
    g.reference_platform[k] = basis.geometry.reference_platform[k].template cast<T>();
  const auto point = [&](std::size_t at) {
    return Vec3<T>(values[at], values[at + 1], values[at + 2]);
  };
  if (!symmetric) {
    for (int i = 0; i < kLegs; ++i) {
      g.a_base[i] = point(3 * i);
      g.b_platform[i] = point(3 * (kLegs + i));
    }
    g.base_T_platform_nominal.translation = point(6 * kLegs);
    return g;
  }
  for (int i = 0; i < 2; ++i) {
    const Vec3<T> a = point(3 * i), b = point(3 * (2 + i));
    for (int k = 0; k < 3; ++k) {
      g.a_base[2 * k + i] = detail::turned_about_z(a, k * basis.pair_turn);
      g.b_platform[2 * k + i] = detail::turned_about_z(b, k * basis.pair_turn);
    }
  }
  g.base_T_platform_nominal.translation.z() = values[12];
  return g;
}

// The basis of a design for the joint forms. For the symmetric form the pair turn is the angle
// from leg 1's base joint to leg 3's, which must be +-120 deg, and every joint of legs 3-6 must be
// its leg 1-2 joint turned within kJointSymmetryTolerance; throws std::invalid_argument naming the
// first joint that breaks it.
inline JointBasis joint_basis(const Design& design, bool symmetric) {
  JointBasis basis{design.geometry, 0};
  if (!symmetric) return basis;
  const Geometry<double>& g = design.geometry;
  const double third = 2 * units::kPi / 3;
  const double turn =
      std::atan2(g.a_base[2].y(), g.a_base[2].x()) - std::atan2(g.a_base[0].y(), g.a_base[0].x());
  basis.pair_turn = std::remainder(turn, 2 * units::kPi) > 0 ? third : -third;
  for (int k = 1; k < 3; ++k)
    for (int i = 0; i < 2; ++i) {
      const int leg = 2 * k + i;
      const auto check = [&](const Vec3<double>& given, const Vec3<double>& from,
                             const char* side) {
        if ((detail::turned_about_z(from, k * basis.pair_turn) - given).norm() >
            kJointSymmetryTolerance)
          throw std::invalid_argument(std::string(side) + "[" + std::to_string(leg + 1) +
                                      "] is not " + side + "[" + std::to_string(i + 1) +
                                      "] turned by " + std::to_string(120 * k) +
                                      " deg about the base z axis (to 5 um): the design is not "
                                      "three-fold symmetric");
      };
      check(g.a_base[leg], g.a_base[i], "base_joints");
      check(g.b_platform[leg], g.b_platform[i], "platform_joints");
    }
  return basis;
}

// The values of a design (joint_variable_names order).
inline std::vector<double> joint_values(const Design& design, bool symmetric) {
  const Geometry<double>& g = design.geometry;
  const int legs = symmetric ? 2 : kLegs;
  std::vector<double> v;
  for (const auto* side : {&g.a_base, &g.b_platform})
    for (int i = 0; i < legs; ++i) v.insert(v.end(), (*side)[i].data(), (*side)[i].data() + 3);
  const Vec3<double>& t = g.base_T_platform_nominal.translation;
  if (symmetric)
    v.push_back(t.z());
  else
    v.insert(v.end(), {t.x(), t.y(), t.z()});
  return v;
}

}  // namespace hexapod
