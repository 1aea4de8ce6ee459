// The optimizer's terms: every metric and constraint of a
// design problem as a vector of smooth pieces of the design values, templated on the scalar so
// that ceres::Jet carries exact gradients through the closed forms. The worst piece is the metric
// (max or min, problem_spec.hpp); the solver sees the pieces, an epigraph variable or a bound on
// each (design_nlp.hpp), so no max or min is ever differentiated.
//
// Poses: the nominal pose and the corners of the required box about the plane's point p,
// pose = Rot (r0 - p) + p + dt, Rot = Rx Ry Rz (range_of_motion.hpp). At each pose, with the leg
// directions f_i and J_p, J_cm the Jacobians at p and the centre of mass (kinematics.hpp):
//
//   force per weight  |F_i / w| = max over orientations |u_i . g|, U = -(J_cm^-1) rows x, y, z
//                     (statics.hpp, closed form; nominal pose)
//   allowed step      2 W_a / h_a, h_a = sum_j |(J_p^-1)_aj| (note Eq. 11) per toleranced axis a
//   resolution        S_L h_a / (2 W_a) <= 1
//   load              w |F_i / w| / rating <= 1
//   stroke            Delta L_i / s in [min_i, max_i] / s (s = max_i - min_i; relative to the
//                     current design's nominal lengths, or absolute lengths)
//   stroke use        Delta L_i / max_i and Delta L_i / min_i (non-nominal poses)
//   joint angle       (1 - cos angle) / (1 - cos cone) <= 1, cos angle = f_i . n (joint_angles.hpp)
//   clearance         (segment distance - (d_i + d_k) / 2) / d_mean >= gap / d_mean, 15 pairs
//   conditioning      kappa_2(J_p diag(I, I / l)) / max <= 1, l = the mean joint distance unless
//                     given, from the eigenvalues of the Gram matrix (pencil_eigenvalues.hpp)
//   first mode        f_k = sqrt(lambda_k) / (2 pi), K_cm v = lambda M_cm v, k_i = 1 / c_i(L_i)
//                     (modal.hpp, compliance.hpp; nominal pose); f_k / f_min >= 1
//   isotropy defect   || sum_i f_i f_i^T / 2 - I ||_F^2 (nominal pose)
//
// |x| inside h_a is smoothed as sqrt(x^2 + eps^2), eps = kAbsSmoothing: it overestimates h_a by at
// most 6 eps (m/m or rad/m), so a smoothed resolution constraint that holds implies the exact one,
// and the allowed step it reports is low by at most that fraction; the closed-form maximum over
// orientations is piecewise smooth (it switches branch where the worst orientation moves from
// the interior of the range to an end) and is differentiated piece by piece. The final design is
// always re-evaluated with the exact metrics (analysis/check.hpp).
#pragma once

#include <array>
#include <cmath>
#include <optional>
#include <vector>

#include "hexapod/analysis/requirements.hpp"
#include "hexapod/core/compliance.hpp"
#include "hexapod/core/geometry.hpp"
#include "hexapod/core/joint_angles.hpp"
#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/pencil_eigenvalues.hpp"
#include "hexapod/core/pose_kinematics.hpp"
#include "hexapod/core/ring_geometry.hpp"
#include "hexapod/core/rotation.hpp"
#include "hexapod/core/scalar_value.hpp"
#include "hexapod/core/segment_distance.hpp"
#include "hexapod/core/statics.hpp"
#include "hexapod/core/units.hpp"
#include "hexapod/design/parametrization.hpp"

namespace hexapod {

// m/m or rad/m: the entries of J^-1 are of order 1 to 10, so the smoothing changes h by < 1e-4 of
// itself at most, while keeping its gradient continuous.
inline constexpr double kAbsSmoothing = 1e-5;

// The groups of pieces, in the order of TermPieces::groups.
enum class TermGroup {
  kForcePerWeight,  // metric max_force_per_weight, 6
  kAllowedStep,     // metric allowed_step, m, toleranced axes x poses
  kFrequency,       // metric first_mode, Hz, 6
  kStrokeUse,       // metric stroke_use, 12 per non-nominal pose
  kIsotropyDefect,  // metric isotropy_defect, 1
  kResolution,      // constraint, toleranced axes x poses
  kLoad,            // constraint, 6 per pose
  kStroke,          // constraint, 6 per pose
  kJointAngle,      // constraint, 12 per pose
  kClearance,       // constraint, 15 per pose
  kConditioning,    // constraint, 1 per pose
  kFirstMode,       // constraint, 6
};
inline constexpr int kTermGroups = 12;

// What stays fixed while the design values change: the parametrisation and the requirements'
// numbers (SI). A group is computed only when `wanted`.
struct TermSetup {
  Parametrization parametrization = Parametrization::kSymmetric;
  ReferencePoint plane = ReferencePoint::kFocalPlane;
  OrientationRange orientations;
  std::vector<Vec6<double>> displacements;  // the nominal pose (zero) first, then the corners
  std::array<bool, kTermGroups> wanted{};
  AxisValues half_width;                    // tolerances (allowed step, resolution)
  double step = 0;                          // S_L, m (resolution)
  double weight = 0;                        // payload weight, N (load)
  double load_rating = 0;                   // N
  std::optional<StrokeRequirement> stroke;  // stroke, stroke use
  double cone_half_angle = 0;               // rad
  JointAxes joint_axes = JointAxes::kNominalLeg;
  std::array<double, kLegs> leg_diameter{};  // m (clearance)
  double min_gap = 0;                        // m
  double max_condition = 0;
  std::optional<double> condition_length;          // m; unset: the mean joint distance
  double mass = 0;                                 // kg (frequencies)
  Mat3<double> inertia_cm = Mat3<double>::Zero();  // kg m^2, base frame
  std::array<LegCompliance<double>, kLegs> legs{};
  double min_frequency = 0;  // Hz
  bool exact = false;        // |x| exactly (re-evaluation), not smoothed (optimization)
};

template <typename T>
struct TermPieces {
  std::array<std::vector<T>, kTermGroups> groups;
  std::vector<T>& operator[](TermGroup g) { return groups[static_cast<int>(g)]; }
  const std::vector<T>& operator[](TermGroup g) const { return groups[static_cast<int>(g)]; }
};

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

}  // namespace detail

// The pieces of every wanted group for the design values (design_variables order, SI). False, with
// *out unspecified, where the model is undefined: a singular Jacobian, a zero-length leg, a mass
// or stiffness matrix that is not positive definite.
template <typename T>
bool evaluate_terms(const TermSetup& s, const std::vector<T>& values, TermPieces<T>* out) {
  using std::cos;
  using std::sqrt;
  const auto wanted = [&](TermGroup g) { return s.wanted[static_cast<int>(g)]; };
  for (std::vector<T>& group : out->groups) group.clear();

  const Geometry<T> g = ring_geometry(rings_from_values(s.parametrization, values));
  const Vec3<T> p_platform = g.reference(s.plane);
  const Vec6<T> nominal_lengths = leg_lengths(g, g.base_T_platform_nominal);
  for (int i = 0; i < kLegs; ++i)
    if (!(value_of(nominal_lengths[i]) > 0)) return false;
  const JointAxisSet<T> axes = joint_axes(g, s.joint_axes);
  const T condition_length =
      s.condition_length ? T(*s.condition_length) : mean_joint_distance(g, p_platform);
  const ZenithCap cap(s.orientations);
  const bool need_inverse = wanted(TermGroup::kForcePerWeight) || wanted(TermGroup::kAllowedStep) ||
                            wanted(TermGroup::kResolution) || wanted(TermGroup::kLoad);

  for (std::size_t k = 0; k < s.displacements.size(); ++k) {
    const Vec6<double>& d = s.displacements[k];
    const bool nominal = k == 0;
    PoseKinematics<T> kin =
        pose_kinematics(g, displaced_pose(g, p_platform, Vec6<T>(d.cast<T>())), p_platform);
    if (!kin.reachable()) return false;
    const Pose<T>& pose = kin.base_T_platform;
    const std::array<Vec3<T>, kLegs>& r = kin.legs.joint_base;
    const std::array<Vec3<T>, kLegs>& f = kin.legs.unit_base;
    const Vec6<T>& lengths = kin.legs.lengths;
    const Mat6<T>& j_p = kin.jacobian_p;
    const Mat6<T>& j_cm = kin.jacobian_cm;

    if (need_inverse) {
      if (!invert_jacobians(&kin)) return false;
      const Mat6<T>& inverse_p = kin.inverse_p;
      for (int a = 0; a < 6; ++a) {
        if (!s.half_width[a]) continue;
        T h = T(0);
        for (int j = 0; j < 6; ++j)
          h += s.exact ? detail::abs_value(inverse_p(a, j)) : detail::smooth_abs(inverse_p(a, j));
        const double width = 2 * *s.half_width[a];
        if (wanted(TermGroup::kAllowedStep))
          (*out)[TermGroup::kAllowedStep].push_back(T(width) / h);
        if (wanted(TermGroup::kResolution))
          (*out)[TermGroup::kResolution].push_back(T(s.step) * h / T(width));
      }
      if (wanted(TermGroup::kLoad) || (nominal && wanted(TermGroup::kForcePerWeight))) {
        const Eigen::Matrix<T, 3, 6> u = kin.force_vectors();
        for (int i = 0; i < kLegs; ++i) {
          const Vec3<T> u_i = u.col(i);
          const T worst =
              s.orientations.full_rotation()
                  ? max_abs_over_full_rotation<T>(u_i, cap)
                  : detail::abs_value(max_abs_over_orientations<T>(u_i, s.orientations).value);
          if (nominal && wanted(TermGroup::kForcePerWeight))
            (*out)[TermGroup::kForcePerWeight].push_back(worst);
          if (wanted(TermGroup::kLoad))
            (*out)[TermGroup::kLoad].push_back(T(s.weight) * worst / T(s.load_rating));
        }
      }
    }

    if (s.stroke && (wanted(TermGroup::kStroke) || wanted(TermGroup::kStrokeUse))) {
      for (int i = 0; i < kLegs; ++i) {
        const double lo = s.stroke->min[i], hi = s.stroke->max[i];
        const T change = lengths[i] - nominal_lengths[i];
        if (wanted(TermGroup::kStroke))
          (*out)[TermGroup::kStroke].push_back(
              (s.stroke->relative_to_nominal ? change : lengths[i]) / T(hi - lo));
        if (wanted(TermGroup::kStrokeUse) && !nominal) {
          // Relative limits are the changes themselves; absolute ones less the nominal length.
          const T up = s.stroke->relative_to_nominal ? T(hi) : T(hi) - nominal_lengths[i];
          const T down = s.stroke->relative_to_nominal ? T(lo) : T(lo) - nominal_lengths[i];
          (*out)[TermGroup::kStrokeUse].push_back(change / up);
          (*out)[TermGroup::kStrokeUse].push_back(change / down);
        }
      }
    }

    if (wanted(TermGroup::kJointAngle)) {
      const T one_minus_cone = T(1 - std::cos(s.cone_half_angle));
      for (int i = 0; i < kLegs; ++i) {
        const T cos_base = f[i].dot(axes.base[i]);
        const T cos_platform = (pose.rotation.transpose() * f[i]).dot(axes.platform[i]);
        (*out)[TermGroup::kJointAngle].push_back((T(1) - cos_base) / one_minus_cone);
        (*out)[TermGroup::kJointAngle].push_back((T(1) - cos_platform) / one_minus_cone);
      }
    }

    if (wanted(TermGroup::kClearance)) {
      double mean_diameter = 0;
      for (double dia : s.leg_diameter) mean_diameter += dia / kLegs;
      for (int i = 0; i < kLegs; ++i) {
        for (int m = i + 1; m < kLegs; ++m) {
          const T gap = segment_distance<T>(g.a_base[i], r[i], g.a_base[m], r[m]) -
                        T((s.leg_diameter[i] + s.leg_diameter[m]) / 2);
          (*out)[TermGroup::kClearance].push_back(gap / T(mean_diameter));
        }
      }
    }

    if (wanted(TermGroup::kConditioning)) {
      Mat6<T> j_h = j_p;
      j_h.template rightCols<3>() /= condition_length;
      Vec6<T> lambda;
      if (!pencil_eigenvalues<T>(Mat6<T>(j_h.transpose() * j_h), Mat6<T>::Identity(), &lambda))
        return false;
      if (!(value_of(lambda[0]) > 0)) return false;
      (*out)[TermGroup::kConditioning].push_back(sqrt(lambda[5] / lambda[0]) / T(s.max_condition));
    }

    if (!nominal) continue;
    if (wanted(TermGroup::kFrequency) || wanted(TermGroup::kFirstMode)) {
      Vec6<T> stiffness;
      for (int i = 0; i < kLegs; ++i)
        stiffness[i] = T(1) / leg_compliance(detail::cast_leg<T>(s.legs[i]), lengths[i]);
      const Mat6<T> k_cm = j_cm.transpose() * stiffness.asDiagonal() * j_cm;
      Mat6<T> m_cm = Mat6<T>::Zero();
      m_cm.template topLeftCorner<3, 3>() = Mat3<T>::Identity() * T(s.mass);
      m_cm.template bottomRightCorner<3, 3>() = s.inertia_cm.template cast<T>();
      Vec6<T> lambda;
      if (!pencil_eigenvalues<T>(k_cm, m_cm, &lambda)) return false;
      for (int m = 0; m < 6; ++m) {
        if (!(value_of(lambda[m]) > 0)) return false;
        const T frequency = sqrt(lambda[m]) / T(2 * units::kPi);
        if (wanted(TermGroup::kFrequency)) (*out)[TermGroup::kFrequency].push_back(frequency);
        if (wanted(TermGroup::kFirstMode))
          (*out)[TermGroup::kFirstMode].push_back(frequency / T(s.min_frequency));
      }
    }
    if (wanted(TermGroup::kIsotropyDefect)) {
      Mat3<T> gram = Mat3<T>::Zero();
      for (int i = 0; i < kLegs; ++i) gram += f[i] * f[i].transpose();
      const Mat3<T> defect = gram * T(0.5) - Mat3<T>::Identity();
      (*out)[TermGroup::kIsotropyDefect].push_back(defect.squaredNorm());
    }
  }
  return true;
}

// Instantiated once for double, in design_terms.cpp (and for Jets in design_terms_jet.cpp): the
// template is heavy, and every other translation unit links to those.
extern template bool evaluate_terms<double>(const TermSetup&, const std::vector<double>&,
                                            TermPieces<double>*);

}  // namespace hexapod
