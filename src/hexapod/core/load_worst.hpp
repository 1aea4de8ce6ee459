// The worst magnitude of a vector linear in gravity, f = W g (W 3x3; a force per unit weight, or
// a moment), over an orientation range (statics.hpp: g(theta, gamma) = R^T (0, 0, -1)):
//
// clang-format off
//   |W g|^2 = g^T Q g,  Q = W^T W,  on the part of the unit sphere the range covers
//   interior critical points   the eigenvectors of Q inside the range, value their eigenvalue
//   circles theta = const      a trigonometric polynomial of degree 2 in gamma: sampled every
//                              kLoadSampleStep, each sampled local maximum refined by golden section
//   meridians gamma = const    (without the full rotation) great-circle arcs, g = sin(theta) a +
//                              cos(theta) b: |W g|^2 = c0 + c1 cos(2 theta) + c2 sin(2 theta), exact
// clang-format on
//
// A maximum on the sphere's closed region is at one of these; the largest is returned with where
// it is reached (rad). When the top eigenvalue is repeated the eigenvectors chosen may miss the
// region while their span meets it; a great circle through the region then crosses its boundary,
// where the same value is found. On a theta circle every sample not below its neighbours is
// refined, so each of its (at most two) peaks is found unless two lie within one sample step.
#pragma once

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "hexapod/core/golden_section.hpp"
#include "hexapod/core/statics.hpp"
#include "hexapod/core/types.hpp"
#include "hexapod/core/units.hpp"

namespace hexapod {

inline constexpr double kLoadSampleStep = 5 * units::kPi / 180;

struct LoadWorst {
  double magnitude;  // max |W g|
  double theta;      // rad
  double gamma;      // rad
};

// The gamma of a direction shifted into [gamma_min, gamma_min + 2 pi), or nothing when it lies
// outside the range.
inline bool gamma_in_range(double gamma, const OrientationRange& range, double* shifted) {
  const double turn = 2 * units::kPi;
  double offset = std::fmod(gamma - range.gamma_min, turn);
  if (offset < 0) offset += turn;
  *shifted = range.gamma_min + offset;
  return range.full_rotation() || offset <= range.gamma_max - range.gamma_min;
}

inline LoadWorst max_norm_over_orientations(const Mat3<double>& w, const OrientationRange& range) {
  const Mat3<double> q = w.transpose() * w;
  const auto squared = [&](double theta, double gamma) {
    const Vec3<double> g = gravity_direction(theta, gamma);
    return g.dot(q * g);
  };
  double best_squared = -1;
  LoadWorst best{0, range.theta_min, range.gamma_min};
  const auto consider = [&](double theta, double gamma) {
    const double value = squared(theta, gamma);
    if (value > best_squared) {
      best_squared = value;
      best = {std::sqrt(std::max(value, 0.0)), theta, gamma};
    }
  };
  consider(range.theta_min, range.gamma_min);  // where a zero map is reported
  // The eigenvectors of Q (both signs) that lie inside the range.
  const Eigen::SelfAdjointEigenSolver<Mat3<double>> eigen(q);
  for (int k = 0; k < 3; ++k)
    for (const double sign : {1.0, -1.0}) {
      const Vec3<double> v = sign * eigen.eigenvectors().col(k);
      const double theta = std::acos(std::clamp(-v.z(), -1.0, 1.0));
      double gamma;
      if (theta >= range.theta_min && theta <= range.theta_max &&
          gamma_in_range(std::atan2(-v.y(), v.x()), range, &gamma))
        consider(theta, gamma);
    }
  // The circles theta = theta_min and theta_max: samples, then each sampled local maximum refined.
  const double span = std::min(range.gamma_max - range.gamma_min, 2 * units::kPi);
  const int samples = std::max(2, static_cast<int>(std::ceil(span / kLoadSampleStep)));
  const double step = span / samples;
  for (const double theta : {range.theta_min, range.theta_max}) {
    const auto along = [&](double gamma) { return squared(theta, gamma); };
    for (int j = 0; j <= samples; ++j) {
      const double gamma = range.gamma_min + j * step;
      consider(theta, gamma);
      const double here = along(gamma);
      if (here < along(gamma - step) || here < along(gamma + step)) continue;
      double lo = gamma - step, hi = gamma + step;
      if (!range.full_rotation())
        lo = std::max(lo, range.gamma_min), hi = std::min(hi, range.gamma_max);
      double peak;
      gamma_in_range(golden_section_max(along, lo, hi).x, range, &peak);  // wrapped into the turn
      consider(theta, peak);
    }
  }
  // The meridians gamma = gamma_min and gamma_max, exactly.
  if (!range.full_rotation())
    for (const double gamma : {range.gamma_min, range.gamma_max}) {
      const Vec3<double> a(std::cos(gamma), -std::sin(gamma), 0), b(0, 0, -1);
      const double c1 = (b.dot(q * b) - a.dot(q * a)) / 2, c2 = a.dot(q * b);
      const double peak = std::atan2(c2, c1) / 2;
      for (const double theta : {peak - units::kPi, peak, peak + units::kPi})
        if (theta >= range.theta_min && theta <= range.theta_max) consider(theta, gamma);
    }
  return best;
}

}  // namespace hexapod
