// The ring parametrisation of the note (Eqs. 1-2, Tables 1-2, Figure 2; docs/math.md, "Frames and
// geometry").
//
// clang-format off
//   r0_i = (r cos(alpha_i + delta0), r sin(alpha_i + delta0), (A + A') / 2)    motion-ring joints
//   R0_i = (R cos(beta_i + delta0),  R sin(beta_i + delta0),  (A - A') / 2)    fixed-ring joints
//   motion plate at (0, 0, A); centre of mass at (0, 0, A + B); focal plane at (0, 0, A + B + C)
// clang-format on
//
// The platform frame has its origin at the motion-plate centre and is parallel to the base frame
// at the nominal pose, so b_i = (r cos, r sin, (A' - A) / 2) and the nominal pose is t = (0, 0, A).
// Lengths in m, angles in rad.
#pragma once

#include <array>
#include <cmath>

#include "hexapod/core/geometry.hpp"

namespace hexapod {

template <typename T>
struct RingParameters {
  T motion_radius;             // r
  T fixed_radius;              // R
  T plate_separation;          // A
  T joint_separation;          // A'
  std::array<T, kLegs> alpha;  // motion-ring joint angles
  std::array<T, kLegs> beta;   // fixed-ring joint angles
  T delta0;                    // rotation of all joints about z
  T cm_above_plate;            // B
  T focal_above_cm;            // C

  template <typename U>
  RingParameters<U> cast() const {
    RingParameters<U> out{
        U(motion_radius), U(fixed_radius),   U(plate_separation), U(joint_separation), {}, {},
        U(delta0),        U(cm_above_plate), U(focal_above_cm)};
    for (int i = 0; i < kLegs; ++i) {
      out.alpha[i] = U(alpha[i]);
      out.beta[i] = U(beta[i]);
    }
    return out;
  }
};

template <typename T>
Geometry<T> ring_geometry(const RingParameters<T>& p) {
  using std::cos;
  using std::sin;
  Geometry<T> g;
  const T z_motion = T(0.5) * (p.joint_separation - p.plate_separation);
  const T z_fixed = T(0.5) * (p.plate_separation - p.joint_separation);
  for (int i = 0; i < kLegs; ++i) {
    const T a = p.alpha[i] + p.delta0, b = p.beta[i] + p.delta0;
    g.b_platform[i] = Vec3<T>(p.motion_radius * cos(a), p.motion_radius * sin(a), z_motion);
    g.a_base[i] = Vec3<T>(p.fixed_radius * cos(b), p.fixed_radius * sin(b), z_fixed);
  }
  g.base_T_platform_nominal.rotation = Mat3<T>::Identity();
  g.base_T_platform_nominal.translation = Vec3<T>(T(0), T(0), p.plate_separation);
  g.reference_platform[0] = Vec3<T>::Zero();
  g.reference_platform[1] = Vec3<T>(T(0), T(0), p.cm_above_plate);
  g.reference_platform[2] = Vec3<T>(T(0), T(0), p.cm_above_plate + p.focal_above_cm);
  return g;
}

}  // namespace hexapod
