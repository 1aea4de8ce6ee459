// The per-pose kernel: the legs, the Jacobians at a point p and at the centre of mass c, J_cm's
// inverse and J_p's from it, and the forces under gravity (note Eqs. 5-9, 12, 16, 37-44).
//
// clang-format off
//   platform joints   r_i = R b_i + t                           base frame, m
//   legs              L_i = r_i - a_i,  L_i = |L_i|,  f_i = L_i / L_i
//   Jacobian at p     dL = J_p [dt; dtheta],  row i = [f_i^T, ((r_i - p) x f_i)^T]
//   from c to p       J_p = J_cm T,  T = [I, -skew(c - p); 0, I]   (modal.hpp's point_to_cm_transform)
//                     J_p^-1 = T^-1 J_cm^-1,  T^-1 = [I, skew(c - p); 0, I]
//   forces            F / w = U^T g,  U = -(J_cm^-1) rows x, y, z   (statics.hpp), F > 0 compression
// clang-format on
//
// J_cm is factorised once (partial-pivot LU); J_p^-1 follows from it by the shift, so one LU
// serves both points. A pose is unreachable when a leg has no length (L_i = 0 or not finite: its
// f_i and Jacobian rows are set to zero, never NaN) or when J_cm^-1 has an entry that is not finite
// (J_cm singular); `status` says which, and the inverses are then NaN.
// Templated on the scalar (double, ceres::Jet: decisions on value parts only). SI units.
#pragma once

#include <Eigen/LU>
#include <array>
#include <cmath>
#include <limits>

#include "hexapod/core/geometry.hpp"
#include "hexapod/core/rotation.hpp"
#include "hexapod/core/scalar_value.hpp"
#include "hexapod/core/statics.hpp"
#include "hexapod/core/types.hpp"

namespace hexapod {

enum class PoseStatus {
  kReachable,
  kDegenerateLeg,     // a leg of zero or non-finite length
  kSingularJacobian,  // J_cm^-1 not finite
};

// The legs at one pose, base frame.
template <typename T>
struct PoseLegs {
  std::array<Vec3<T>, kLegs> joint_base;  // r_i = R b_i + t, m
  std::array<Vec3<T>, kLegs> leg_base;    // L_i = r_i - a_i, m
  std::array<Vec3<T>, kLegs> unit_base;   // f_i = L_i / L_i; zero for a degenerate leg
  Vec6<T> lengths;                        // L_i, m
  bool all_legs_have_length = true;       // every L_i > 0 and finite
};

// @returns the legs of `g` at `base_T_platform`.
template <typename T>
PoseLegs<T> pose_legs(const Geometry<T>& g, const Pose<T>& base_T_platform) {
  using std::isfinite;
  PoseLegs<T> legs;
  for (int i = 0; i < kLegs; ++i) {
    legs.joint_base[i] = base_T_platform * g.b_platform[i];
    legs.leg_base[i] = legs.joint_base[i] - g.a_base[i];
    legs.lengths[i] = legs.leg_base[i].norm();
    const double length = value_of(legs.lengths[i]);
    if (length > 0 && isfinite(length)) {
      legs.unit_base[i] = legs.leg_base[i] / legs.lengths[i];
    } else {
      legs.unit_base[i].setZero();
      legs.all_legs_have_length = false;
    }
  }
  return legs;
}

// @returns J at the point p_base (base frame): row i = [f_i^T, ((r_i - p) x f_i)^T]; dL / dt is
// dimensionless, dL / dtheta in m/rad.
template <typename T>
Mat6<T> jacobian_at(const PoseLegs<T>& legs, const Vec3<T>& p_base) {
  Mat6<T> jacobian;
  for (int i = 0; i < kLegs; ++i) {
    const Vec3<T>& f = legs.unit_base[i];
    jacobian.template block<1, 3>(i, 0) = f.transpose();
    jacobian.template block<1, 3>(i, 3) = (legs.joint_base[i] - p_base).cross(f).transpose();
  }
  return jacobian;
}

template <typename T>
struct PoseKinematics {
  Pose<T> base_T_platform;
  Vec3<T> p_base;   // the point of interest, base frame
  Vec3<T> cm_base;  // the centre of mass, base frame
  PoseLegs<T> legs;
  Mat6<T> jacobian_p, jacobian_cm;
  // Set by invert_jacobians: NaN unless it succeeded.
  Mat6<T> inverse_cm, inverse_p;
  PoseStatus status = PoseStatus::kReachable;

  bool reachable() const { return status == PoseStatus::kReachable; }
  // U = -(J_cm^-1) rows x, y, z: column i is u_i with F_i / w = u_i . g.  @pre inverted, reachable.
  Eigen::Matrix<T, 3, 6> force_vectors() const { return force_per_weight_vectors(inverse_cm); }
  // F / w for the unit gravity direction g (base frame).  @pre inverted, reachable.
  Vec6<T> forces_per_weight(const Vec3<T>& gravity) const {
    return hexapod::forces_per_weight(force_vectors(), gravity);
  }
};

// @returns the legs and J_p, J_cm at `base_T_platform`, p given in the platform frame; status
// kDegenerateLeg when a leg has no length.
template <typename T>
PoseKinematics<T> pose_kinematics(const Geometry<T>& g, const Pose<T>& base_T_platform,
                                  const Vec3<T>& p_platform) {
  PoseKinematics<T> k;
  k.base_T_platform = base_T_platform;
  k.p_base = base_T_platform * p_platform;
  k.cm_base = base_T_platform * g.reference(ReferencePoint::kCentreOfMass);
  k.legs = pose_legs(g, base_T_platform);
  k.jacobian_p = jacobian_at(k.legs, k.p_base);
  k.jacobian_cm = jacobian_at(k.legs, k.cm_base);
  if (!k.legs.all_legs_have_length) k.status = PoseStatus::kDegenerateLeg;
  return k;
}

// Fills J_cm^-1 (one LU) and J_p^-1 = T^-1 J_cm^-1. @returns k->reachable(): false, with status
// kSingularJacobian, when J_cm^-1 has an entry that is not finite, or at once for a pose already
// unreachable; both inverses are then NaN, so that a caller that does not look cannot take them
// for numbers.
template <typename T>
bool invert_jacobians(PoseKinematics<T>* k) {
  using std::isfinite;
  const auto fail = [&](PoseStatus status) {
    k->status = status;
    k->inverse_cm.setConstant(T(std::numeric_limits<double>::quiet_NaN()));
    k->inverse_p = k->inverse_cm;
    return false;
  };
  if (!k->reachable()) return fail(k->status);
  k->inverse_cm = k->jacobian_cm.partialPivLu().inverse();
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b)
      if (!isfinite(value_of(k->inverse_cm(a, b)))) return fail(PoseStatus::kSingularJacobian);
  k->inverse_p = k->inverse_cm;
  k->inverse_p.template topRows<3>() +=
      skew(Vec3<T>(k->cm_base - k->p_base)) * k->inverse_cm.template bottomRows<3>();
  return true;
}

}  // namespace hexapod
