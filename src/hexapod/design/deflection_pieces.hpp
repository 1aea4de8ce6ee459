// The pieces of the deflection groups at the nominal pose (term_families.hpp), from the gravity
// deflection matrix V (dx = V g) or the focus-move matrix V(moved) - V, and a reference
// direction g_ref (the alignment orientation, or zero for an absolute deflection); w(c) is the
// worst of c . (g - g_ref) over the orientations (core/deflection_worst.hpp):
//
// clang-format off
//   the measure, weighted axes    w_k w(V_k), w_k w(-V_k) per weighted axis k: the worst is
//                                 max_k w_k |dx_k|
//   the measure, a pair (a, b)    w(cos phi V_a + sin phi V_b) for phi every 10 deg, and at the
//                                 worst phi: the worst is the pair's worst length
//   deflection, correction        w(V_k) / limit_k, w(-V_k) / limit_k per limited axis (<= 1)
//   focus move                    the same for the focus-move matrix, g_ref = 0
// clang-format on
//
// The sampled directions are lower bounds on the worst and keep the epigraph smooth where the
// worst direction jumps; the last piece is the worst itself. Values in m or rad (the limits'
// units cancel).
#pragma once

#include <vector>

#include "hexapod/core/deflection.hpp"
#include "hexapod/core/deflection_worst.hpp"
#include "hexapod/core/scalar_value.hpp"
#include "hexapod/design/pose_terms.hpp"

namespace hexapod {

namespace detail {

// The axes of a pair measure: (x, y) or (theta_x, theta_y).
inline std::array<int, 2> pair_axes(DeflectionAxes axes) {
  return axes == DeflectionAxes::kTilt ? std::array<int, 2>{3, 4} : std::array<int, 2>{0, 1};
}

template <typename T>
Vec3<T> row_of(const DeflectionMatrix<T>& m, int k) {
  return m.row(k).transpose();
}

// w(V_k) and w(-V_k): the worst of axis k on its positive and its negative side.
template <typename T>
std::array<T, 2> axis_worsts(const DeflectionMatrix<T>& m, int k, const Vec3<double>& g_ref,
                             const TermSetup& s) {
  const Vec3<T> row = row_of(m, k);
  return {worst_along_from<T>(row, s.orientations, g_ref, !s.exact),
          worst_along_from<T>((-row).eval(), s.orientations, g_ref, !s.exact)};
}

template <typename T>
void measure_pieces(const DeflectionMatrix<T>& m, const Vec3<double>& g_ref, const TermSetup& s,
                    std::vector<T>* out) {
  const bool smooth = !s.exact;
  const DeflectionMeasure& measure = s.measure;
  if (measure.axes == DeflectionAxes::kWeighted) {
    for (int k = 0; k < 6; ++k) {
      if (measure.weights[k] == 0) continue;
      for (const T& worst : axis_worsts(m, k, g_ref, s))
        out->push_back(T(measure.weights[k]) * worst);
    }
    return;
  }
  const std::array<int, 2> axes = pair_axes(measure.axes);
  const Vec3<T> a = row_of(m, axes[0]), b = row_of(m, axes[1]);
  for (int j = 0; j < kPairSamples; ++j)
    out->push_back(worst_along_from<T>(pair_direction<T>(a, b, j * kPairSampleStep), s.orientations,
                                       g_ref, smooth));
  Vec3<double> a_value, b_value;
  for (int i = 0; i < 3; ++i) a_value[i] = value_of(a[i]), b_value[i] = value_of(b[i]);
  const double phi = worst_of_pair(a_value, b_value, s.orientations, g_ref).phi;
  out->push_back(worst_along_from<T>(pair_direction<T>(a, b, phi), s.orientations, g_ref, smooth));
}

template <typename T>
void limit_pieces(const DeflectionMatrix<T>& m, const Vec3<double>& g_ref, const AxisValues& limit,
                  const TermSetup& s, std::vector<T>* out) {
  for (int k = 0; k < 6; ++k) {
    if (!limit[k]) continue;
    for (const T& worst : axis_worsts(m, k, g_ref, s)) out->push_back(worst / T(*limit[k]));
  }
}

}  // namespace detail

template <typename T>
bool max_deflection_pieces(PoseTerms<T>& pose, std::vector<T>* out) {
  const DeflectionMatrix<T>* v = pose.deflection();
  if (!v) return false;
  const TermSetup& s = pose.setup;
  detail::measure_pieces(*v, s.measure.absolute ? Vec3<double>::Zero() : s.aligned_gravity, s, out);
  return true;
}

template <typename T>
bool focus_move_change_pieces(PoseTerms<T>& pose, std::vector<T>* out) {
  const DeflectionMatrix<T>* m = pose.focus_move_deflection();
  if (!m) return false;
  detail::measure_pieces(*m, Vec3<double>::Zero(), pose.setup, out);
  return true;
}

// The deflection and the correction constraints (one requirement block, corrected or not).
template <typename T>
bool deflection_limit_pieces(PoseTerms<T>& pose, std::vector<T>* out) {
  const DeflectionMatrix<T>* v = pose.deflection();
  if (!v) return false;
  const TermSetup& s = pose.setup;
  detail::limit_pieces(*v, s.aligned_gravity, s.deflection_limit, s, out);
  return true;
}

template <typename T>
bool focus_move_pieces(PoseTerms<T>& pose, std::vector<T>* out) {
  const DeflectionMatrix<T>* m = pose.focus_move_deflection();
  if (!m) return false;
  detail::limit_pieces(*m, Vec3<double>::Zero(), pose.setup.focus_limit, pose.setup, out);
  return true;
}

}  // namespace hexapod
