// Each group's pieces at one pose (the formulas of design_terms.hpp), appended to `out`; false
// where the model is undefined there. The entries of term_families.hpp point here.
#pragma once

#include <array>
#include <cmath>
#include <optional>
#include <vector>

#include "hexapod/core/pencil_eigenvalues.hpp"
#include "hexapod/core/resolution.hpp"
#include "hexapod/core/scalar_value.hpp"
#include "hexapod/core/segment_distance.hpp"
#include "hexapod/design/pose_terms.hpp"

namespace hexapod {

template <typename T>
bool force_per_weight_pieces(PoseTerms<T>& pose, std::vector<T>* out) {
  const Vec6<T>* worst = pose.worst_forces();
  if (!worst) return false;
  for (int i = 0; i < kLegs; ++i) out->push_back((*worst)[i]);
  return true;
}

// The allowed actuator step 2 W_a / (h_a / S_L) (core/resolution.hpp), m.
template <typename T>
bool allowed_step_pieces(PoseTerms<T>& pose, std::vector<T>* out) {
  const Vec6<T>* h = pose.sensitivities();
  if (!h) return false;
  for (int a = 0; a < 6; ++a) {
    if (!pose.setup.half_width[a]) continue;
    out->push_back(allowed_actuator_step(*pose.setup.half_width[a], (*h)[a]));
  }
  return true;
}

template <typename T>
bool frequency_pieces(PoseTerms<T>& pose, std::vector<T>* out) {
  const Vec6<T>* f = pose.frequencies();
  if (!f) return false;
  for (int m = 0; m < 6; ++m) out->push_back((*f)[m]);
  return true;
}

// Delta L_i / max_i and Delta L_i / min_i: relative limits are the changes themselves, absolute
// ones less the nominal length.
template <typename T>
bool stroke_use_pieces(PoseTerms<T>& pose, std::vector<T>* out) {
  const std::optional<StrokeRequirement>& stroke = pose.setup.stroke;
  if (!stroke) return true;
  const Vec6<T>& nominal = pose.design.nominal.lengths;
  for (int i = 0; i < kLegs; ++i) {
    const double lo = stroke->min[i], hi = stroke->max[i];
    const T change = pose.kinematics.legs.lengths[i] - nominal[i];
    const T up = stroke->relative_to_nominal ? T(hi) : T(hi) - nominal[i];
    const T down = stroke->relative_to_nominal ? T(lo) : T(lo) - nominal[i];
    out->push_back(change / up);
    out->push_back(change / down);
  }
  return true;
}

// || sum_i f_i f_i^T / 2 - I ||_F^2.
template <typename T>
bool isotropy_defect_pieces(PoseTerms<T>& pose, std::vector<T>* out) {
  Mat3<T> gram = Mat3<T>::Zero();
  for (const Vec3<T>& f : pose.kinematics.legs.unit_base) gram += f * f.transpose();
  const Mat3<T> defect = gram * T(0.5) - Mat3<T>::Identity();
  out->push_back(defect.squaredNorm());
  return true;
}

// S_L h_a / (2 W_a) <= 1.
template <typename T>
bool resolution_pieces(PoseTerms<T>& pose, std::vector<T>* out) {
  const Vec6<T>* h = pose.sensitivities();
  if (!h) return false;
  for (int a = 0; a < 6; ++a) {
    if (!pose.setup.half_width[a]) continue;
    const double width = 2 * *pose.setup.half_width[a];
    out->push_back(T(pose.setup.step) * (*h)[a] / T(width));
  }
  return true;
}

// w |F_i / w| / rating <= 1.
template <typename T>
bool load_pieces(PoseTerms<T>& pose, std::vector<T>* out) {
  const Vec6<T>* worst = pose.worst_forces();
  if (!worst) return false;
  for (int i = 0; i < kLegs; ++i)
    out->push_back(T(pose.setup.weight) * (*worst)[i] / T(pose.setup.load_rating));
  return true;
}

// Delta L_i / s (relative limits) or L_i / s (absolute), s = max_i - min_i.
template <typename T>
bool stroke_pieces(PoseTerms<T>& pose, std::vector<T>* out) {
  const std::optional<StrokeRequirement>& stroke = pose.setup.stroke;
  if (!stroke) return true;
  const Vec6<T>& lengths = pose.kinematics.legs.lengths;
  for (int i = 0; i < kLegs; ++i) {
    const double lo = stroke->min[i], hi = stroke->max[i];
    const T change = lengths[i] - pose.design.nominal.lengths[i];
    out->push_back((stroke->relative_to_nominal ? change : lengths[i]) / T(hi - lo));
  }
  return true;
}

// (1 - cos angle) / (1 - cos cone) <= 1 at the base and the platform joint of each leg.
template <typename T>
bool joint_angle_pieces(PoseTerms<T>& pose, std::vector<T>* out) {
  const T one_minus_cone = T(1 - std::cos(pose.setup.cone_half_angle));
  const JointAxisSet<T>& axes = pose.design.axes;
  const Mat3<T>& base_R_platform = pose.kinematics.base_T_platform.rotation;
  for (int i = 0; i < kLegs; ++i) {
    const Vec3<T>& f = pose.kinematics.legs.unit_base[i];
    const T cos_base = f.dot(axes.base[i]);
    const T cos_platform = (base_R_platform.transpose() * f).dot(axes.platform[i]);
    out->push_back((T(1) - cos_base) / one_minus_cone);
    out->push_back((T(1) - cos_platform) / one_minus_cone);
  }
  return true;
}

// (segment distance - (d_i + d_k) / 2) / d_mean for the 15 pairs.
template <typename T>
bool clearance_pieces(PoseTerms<T>& pose, std::vector<T>* out) {
  const std::array<double, kLegs>& diameter = pose.setup.leg_diameter;
  double mean_diameter = 0;
  for (double d : diameter) mean_diameter += d / kLegs;
  const Geometry<T>& g = pose.design.geometry;
  const std::array<Vec3<T>, kLegs>& r = pose.kinematics.legs.joint_base;
  for (int i = 0; i < kLegs; ++i) {
    for (int m = i + 1; m < kLegs; ++m) {
      const T gap = segment_distance<T>(g.a_base[i], r[i], g.a_base[m], r[m]) -
                    T((diameter[i] + diameter[m]) / 2);
      out->push_back(gap / T(mean_diameter));
    }
  }
  return true;
}

// kappa_2 / max <= 1.
template <typename T>
bool conditioning_pieces(PoseTerms<T>& pose, std::vector<T>* out) {
  const T* kappa = pose.condition();
  if (!kappa) return false;
  out->push_back(*kappa / T(pose.setup.max_condition));
  return true;
}

// kappa_2 itself (the metric).
template <typename T>
bool condition_number_pieces(PoseTerms<T>& pose, std::vector<T>* out) {
  const T* kappa = pose.condition();
  if (!kappa) return false;
  out->push_back(*kappa);
  return true;
}

// f_k / f_min >= 1.
template <typename T>
bool first_mode_pieces(PoseTerms<T>& pose, std::vector<T>* out) {
  const Vec6<T>* f = pose.frequencies();
  if (!f) return false;
  for (int m = 0; m < 6; ++m) out->push_back((*f)[m] / T(pose.setup.min_frequency));
  return true;
}

// h_a / S_L = sum_j |(J_p^-1)_aj| for all six axes (note Eq. 11), m/m or rad/m.
template <typename T>
bool h_per_step_pieces(PoseTerms<T>& pose, std::vector<T>* out) {
  const Vec6<T>* h = pose.sensitivities();
  if (!h) return false;
  for (int a = 0; a < 6; ++a) out->push_back((*h)[a]);
  return true;
}

// sigma_a / sigma_L = sqrt(sum_j (J_p^-1)_aj^2) for all six axes (note Eq. 10), m/m or rad/m.
template <typename T>
bool sigma_per_step_pieces(PoseTerms<T>& pose, std::vector<T>* out) {
  const Mat6<T>* inverse = pose.inverse_p();
  if (!inverse) return false;
  for (int a = 0; a < 6; ++a) out->push_back(inverse->row(a).norm());
  return true;
}

// (f_{k+1} - f_k) / f_k for the five adjacent pairs.
template <typename T>
bool mode_spacing_pieces(PoseTerms<T>& pose, std::vector<T>* out) {
  const Vec6<T>* f = pose.frequencies();
  if (!f) return false;
  for (int m = 0; m + 1 < 6; ++m) out->push_back(((*f)[m + 1] - (*f)[m]) / (*f)[m]);
  return true;
}

// L_i, m.
template <typename T>
bool leg_length_pieces(PoseTerms<T>& pose, std::vector<T>* out) {
  for (int i = 0; i < kLegs; ++i) out->push_back(pose.kinematics.legs.lengths[i]);
  return true;
}

}  // namespace hexapod
