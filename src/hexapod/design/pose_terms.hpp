// What the term families evaluate on (term_pieces.hpp): the design at its values, and at each pose
// the per-pose kernel (core/pose_kinematics.hpp) with the quantities that two groups share,
// computed once on first use:
//   h_a        sum_j |(J_p^-1)_aj| per axis a, m/m or rad/m (allowed step, resolution, h_per_S_L)
//   |F_i / w|  the worst over the orientations per leg (force per weight, load)
//   f_k        the eigenfrequencies, Hz (frequency, first mode)
//   V          the gravity deflection matrix at the plane, dx = V g (max deflection, deflection,
//              correction), and the focus-move matrix V(moved) - V (focus-move change, focus move)
//   kappa_2    of J_p diag(I, I / l) (conditioning, the metric and the constraint)
// and J_p^-1 itself (sigma_per_sigma_L of every axis).
// |x| inside h_a is smoothed as sqrt(x^2 + eps^2), eps = kAbsSmoothing, unless the setup is exact.
#pragma once

#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

#include "hexapod/core/compliance.hpp"
#include "hexapod/core/deflection.hpp"
#include "hexapod/core/geometry.hpp"
#include "hexapod/core/joint_angles.hpp"
#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/modal.hpp"
#include "hexapod/core/pencil_eigenvalues.hpp"
#include "hexapod/core/pose_kinematics.hpp"
#include "hexapod/core/ring_geometry.hpp"
#include "hexapod/core/scalar_value.hpp"
#include "hexapod/core/statics.hpp"
#include "hexapod/core/units.hpp"
#include "hexapod/design/parametrization.hpp"
#include "hexapod/design/term_setup.hpp"

namespace hexapod {

// m/m or rad/m: the entries of J^-1 are of order 1 to 10, so the smoothing changes h by < 1e-4 of
// itself at most, while keeping its gradient continuous.
inline constexpr double kAbsSmoothing = 1e-5;

namespace detail {

template <typename T>
T smooth_abs(const T& x) {
  using std::sqrt;
  return sqrt(x * x + T(kAbsSmoothing * kAbsSmoothing));
}

template <typename T>
T abs_value(const T& x) {
  return x < T(0) ? T(-x) : x;
}

template <typename T>
LegCompliance<T> cast_leg(const LegCompliance<double>& leg) {
  return {T(leg.modulus), T(leg.area), T(leg.axial_stiffness), T(leg.joint_compliance),
          T(leg.actuator_compliance)};
}

template <typename T>
std::array<LegCompliance<T>, kLegs> cast_legs(
    const std::array<LegCompliance<double>, kLegs>& legs) {
  std::array<LegCompliance<T>, kLegs> cast;
  for (int i = 0; i < kLegs; ++i) cast[i] = cast_leg<T>(legs[i]);
  return cast;
}

template <typename T>
bool all_finite(const DeflectionMatrix<T>& v) {
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 3; ++b)
      if (!std::isfinite(value_of(v(a, b)))) return false;
  return true;
}

}  // namespace detail

// The design at its values: what every pose shares.
template <typename T>
struct TermDesign {
  TermDesign(const TermSetup& s, const std::vector<T>& values)
      : geometry(design_geometry(s.basis, values)),
        p_platform(geometry.reference(s.plane)),
        nominal(pose_legs(geometry, geometry.base_T_platform_nominal)),
        axes(joint_axes(geometry, s.joint_axes)),
        condition_length(s.condition_length ? T(*s.condition_length)
                                            : mean_joint_distance(geometry, p_platform)),
        cap(s.orientations) {}

  Geometry<T> geometry;
  Vec3<T> p_platform;  // the plane's point, platform frame
  PoseLegs<T> nominal;
  JointAxisSet<T> axes;
  T condition_length;  // m: the rotation columns of J_p are divided by it (conditioning)
  ZenithCap cap;
};

// One pose of the setup (index 0: the nominal pose).
template <typename T>
class PoseTerms {
 public:
  PoseTerms(const TermSetup& s, const TermDesign<T>& d, std::size_t index)
      : setup(s),
        design(d),
        nominal(index == 0),
        kinematics(pose_kinematics(
            d.geometry,
            displaced_pose(d.geometry, d.p_platform, Vec6<T>(s.displacements[index].cast<T>())),
            d.p_platform)) {}

  const TermSetup& setup;
  const TermDesign<T>& design;
  const bool nominal;
  PoseKinematics<T> kinematics;

  // h_a / S_L = sum_j |(J_p^-1)_aj| for every axis (resolution, allowed step and h_per_S_L take
  // the axes they need); null where J_cm is singular.
  const Vec6<T>* sensitivities() {
    if (!sensitivities_ && inverted()) {
      Vec6<T> h = Vec6<T>::Zero();
      const Mat6<T>& inverse_p = kinematics.inverse_p;
      for (int a = 0; a < 6; ++a)
        for (int j = 0; j < 6; ++j)
          h[a] += setup.exact ? detail::abs_value(inverse_p(a, j))
                              : detail::smooth_abs(inverse_p(a, j));
      sensitivities_ = h;
    }
    return sensitivities_ ? &*sensitivities_ : nullptr;
  }

  // J_p^-1, the pose change at the plane per leg-length change; null where J_cm is singular.
  const Mat6<T>* inverse_p() { return inverted() ? &kinematics.inverse_p : nullptr; }

  // The worst |F_i / w| over the orientations per leg; null where J_cm is singular.
  const Vec6<T>* worst_forces() {
    if (!worst_forces_ && inverted()) {
      const Eigen::Matrix<T, 3, 6> u = kinematics.force_vectors();
      const OrientationRange& range = setup.orientations;
      Vec6<T> worst;
      for (int i = 0; i < kLegs; ++i) {
        const Vec3<T> u_i = u.col(i);
        worst[i] = range.full_rotation()
                       ? max_abs_over_full_rotation<T>(u_i, design.cap)
                       : detail::abs_value(max_abs_over_orientations<T>(u_i, range).value);
      }
      worst_forces_ = worst;
    }
    return worst_forces_ ? &*worst_forces_ : nullptr;
  }

  // V = -w D_p diag(c) U^T (core/deflection.hpp) at this pose; null where J_cm is singular.
  const DeflectionMatrix<T>* deflection() {
    if (!deflection_ && inverted()) {
      const Vec6<T> compliances =
          leg_compliances(detail::cast_legs<T>(setup.legs), kinematics.legs.lengths);
      // D_p from J_p's own LU, as the analysis computes it.
      deflection_ = deflection_matrix<T>(kinematics.jacobian_p.inverse(), compliances,
                                         kinematics.force_vectors(), T(setup.weight));
    }
    return deflection_ ? &*deflection_ : nullptr;
  }

  // V at the pose moved by the focus distance along the camera axis, less V here (the nominal
  // pose); null where either is undefined.
  const DeflectionMatrix<T>* focus_move_deflection() {
    if (!focus_move_tried_) {
      focus_move_tried_ = true;
      const DeflectionMatrix<T>* here = deflection();
      if (!here) return nullptr;
      const Geometry<T>& g = design.geometry;
      const DeflectionMatrix<T> moved =
          deflection_matrix_at<T>(g, focus_moved_pose(g, setup.plane, T(setup.focus_distance)),
                                  detail::cast_legs<T>(setup.legs), setup.plane, T(setup.weight));
      if (detail::all_finite(moved)) focus_move_deflection_ = (moved - *here).eval();
    }
    return focus_move_deflection_ ? &*focus_move_deflection_ : nullptr;
  }

  // kappa_2(J_p diag(I, I / l)), from the eigenvalues of the Gram matrix; null where it is
  // singular.
  const T* condition() {
    if (!condition_tried_) {
      condition_tried_ = true;
      using std::sqrt;
      Mat6<T> j_h = kinematics.jacobian_p;
      j_h.template rightCols<3>() /= design.condition_length;
      Vec6<T> lambda;
      if (pencil_eigenvalues<T>(Mat6<T>(j_h.transpose() * j_h), Mat6<T>::Identity(), &lambda) &&
          value_of(lambda[0]) > 0)
        condition_ = sqrt(lambda[5] / lambda[0]);
    }
    return condition_ ? &*condition_ : nullptr;
  }

  // f_k = sqrt(lambda_k) / (2 pi), K_cm v = lambda M_cm v, k_i = 1 / c_i(L_i), ascending; null
  // where K_cm or M_cm is not positive definite.
  const Vec6<T>* frequencies() {
    if (!frequencies_tried_) {
      frequencies_tried_ = true;
      const Vec6<T> stiffness =
          leg_compliances(detail::cast_legs<T>(setup.legs), kinematics.legs.lengths).cwiseInverse();
      const Mat6<T> k_cm = stiffness_matrix<T>(kinematics.jacobian_cm, stiffness);
      Mat6<T> m_cm = Mat6<T>::Zero();
      m_cm.template topLeftCorner<3, 3>() = Mat3<T>::Identity() * T(setup.mass);
      m_cm.template bottomRightCorner<3, 3>() = setup.inertia_cm.template cast<T>();
      Vec6<T> lambda;
      if (!pencil_eigenvalues<T>(k_cm, m_cm, &lambda)) return nullptr;
      Vec6<T> f;
      for (int m = 0; m < 6; ++m) {
        using std::sqrt;
        if (!(value_of(lambda[m]) > 0)) return nullptr;
        f[m] = sqrt(lambda[m]) / T(2 * units::kPi);
      }
      frequencies_ = f;
    }
    return frequencies_ ? &*frequencies_ : nullptr;
  }

 private:
  bool inverted() {
    if (!inverted_) inverted_ = invert_jacobians(&kinematics);
    return *inverted_;
  }

  std::optional<bool> inverted_;
  std::optional<Vec6<T>> sensitivities_, worst_forces_, frequencies_;
  std::optional<DeflectionMatrix<T>> deflection_, focus_move_deflection_;
  std::optional<T> condition_;
  bool frequencies_tried_ = false, focus_move_tried_ = false, condition_tried_ = false;
};

}  // namespace hexapod
