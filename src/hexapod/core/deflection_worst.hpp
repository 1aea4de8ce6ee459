// The worst of a deflection dx = V g (deflection.hpp) over an orientation range, measured from a
// reference direction g_ref (the alignment orientation; zero for the absolute deflection):
//
// clang-format off
//   along a direction c (a combination of V's rows)   w(c) = max over the range of c . (g - g_ref),
//                                                     the closed form of statics.hpp
//   the length of a pair of axes (a, b)               max over the range of |(dx_a, dx_b) - ref|
//                                                     = max over phi of w(cos phi V_a + sin phi V_b)
// clang-format on
//
// since |v| = max over phi of (cos phi, sin phi) . v and the two maxima commute. The pair's worst
// phi is found by sampling every kPairSampleStep and a golden-section search about the best
// sample (golden_section.hpp; w is smooth and has one peak there). At that phi the gradient of the
// pair's worst with respect to anything V depends on is w's own (the envelope theorem), so an
// optimizer evaluates w at the phi found here. Units: those of V (m or rad per unit g).
#pragma once

#include <cmath>

#include "hexapod/core/golden_section.hpp"
#include "hexapod/core/statics.hpp"
#include "hexapod/core/types.hpp"
#include "hexapod/core/units.hpp"

namespace hexapod {

inline constexpr int kPairSamples = 36;  // phi every 10 deg
inline constexpr double kPairSampleStep = 2 * units::kPi / kPairSamples;
// m or rad per unit g: |c_xy| inside the full-rotation closed form is smoothed as
// sqrt(|c_xy|^2 + eps^2) when asked, so that its gradient stays finite where c is vertical (the z
// row of a three-fold symmetric design); V is of order 1e-6 to 1e-3, so the change is below
// 1e-6 of it.
inline constexpr double kDeflectionSmoothing = 1e-12;

// w(c) without the reference: max over the range of c . g. With `smooth` and every rotation, the
// smoothed closed form (for gradients); else the exact one `check` uses.
template <typename T>
T worst_along(const Vec3<T>& c, const OrientationRange& range, bool smooth) {
  if (smooth && range.full_rotation()) {
    using std::sqrt;
    const T s =
        sqrt(c.x() * c.x() + c.y() * c.y() + T(kDeflectionSmoothing * kDeflectionSmoothing));
    return max_over_zenith_cap<T>(-c.z(), s, ZenithCap(range));
  }
  return max_over_orientations<T>(c, range).value;
}

// w(c) = max over the range of c . (g - g_ref).
template <typename T>
T worst_along_from(const Vec3<T>& c, const OrientationRange& range, const Vec3<double>& g_ref,
                   bool smooth) {
  return worst_along<T>(c, range, smooth) - c.dot(g_ref.cast<T>());
}

// cos phi a + sin phi b.
template <typename T>
Vec3<T> pair_direction(const Vec3<T>& a, const Vec3<T>& b, double phi) {
  return (T(std::cos(phi)) * a + T(std::sin(phi)) * b).eval();
}

// The worst length of the pair (a . (g - g_ref), b . (g - g_ref)) over the range, and the phi
// where w(cos phi a + sin phi b) reaches it.
struct PairWorst {
  double value;
  double phi;  // rad
};

inline PairWorst worst_of_pair(const Vec3<double>& a, const Vec3<double>& b,
                               const OrientationRange& range, const Vec3<double>& g_ref) {
  const auto w = [&](double phi) {
    return worst_along_from<double>(pair_direction<double>(a, b, phi), range, g_ref, false);
  };
  PairWorst best{w(0), 0};
  for (int j = 1; j < kPairSamples; ++j) {
    const double phi = j * kPairSampleStep, value = w(phi);
    if (value > best.value) best = {value, phi};
  }
  // The peak lies within a sample step of the best sample.
  const IntervalPeak peak =
      golden_section_max(w, best.phi - kPairSampleStep, best.phi + kPairSampleStep);
  const double phi = peak.x, value = peak.value;
  if (value > best.value) best = {value, phi};
  return best;
}

}  // namespace hexapod
