#include "hexapod/calibration/plausibility.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "hexapod/core/kinematics.hpp"

namespace hexapod {

double nominal_residual_rms(const Design& nominal, const std::vector<Measurement>& data) {
  if (data.empty()) throw std::invalid_argument("nominal_residual_rms: no measurements");
  const Geometry<double>& g = nominal.geometry;
  double sum2 = 0;
  for (const Measurement& m : data) {
    for (int i = 0; i < kLegs; ++i) {
      const double e = leg_length(m.base_T_platform, g.a_base[i], g.b_platform[i]) -
                       nominal.readings.offset[i] - nominal.readings.gain[i] * m.readings[i];
      sum2 += e * e;
    }
  }
  return std::sqrt(sum2 / (static_cast<double>(data.size()) * kLegs));
}

Plausibility assess_plausibility(const Design& nominal, const Calibration& fit,
                                 const std::vector<Measurement>& data, double change_bound,
                                 const std::vector<std::vector<Measurement>>& alternatives) {
  if (!(change_bound > 0) || !std::isfinite(change_bound))
    throw std::invalid_argument("assess_plausibility: the change bound must be positive (m)");
  const Geometry<double>& g = nominal.geometry;
  Plausibility out;
  out.change_bound = change_bound;
  const Vec6<double> lengths = leg_lengths(g, g.base_T_platform_nominal);
  for (int i = 0; i < kLegs; ++i)
    out.length_bound[i] = std::min(change_bound, kRelativeLengthBound * lengths[i]);
  out.residual_bound = *std::min_element(out.length_bound.begin(), out.length_bound.end());
  out.as_read_rms = nominal_residual_rms(nominal, data);
  out.residual_rms = out.as_read_rms;
  if (fit.frames) {
    std::vector<Measurement> in_base = data;
    for (Measurement& m : in_base) m.base_T_platform = measured_in_base(m, &*fit.frames);
    out.residual_rms = nominal_residual_rms(nominal, in_base);
  }
  out.residual_implausible = out.residual_rms > out.residual_bound;

  for (int i = 0; i < kLegs; ++i) {
    const LegCalibration& leg = fit.legs[i];
    const std::array<double, kLegParameters> change = leg_parameter_changes(nominal, leg, i);
    for (int p = 0; p < kLegParameters; ++p) {
      const double bound = p == kGain ? out.gain_bound : out.length_bound[i];
      if (leg.free[p] && !(std::abs(change[p]) <= bound))
        out.changes.push_back({i, p, change[p], bound});
    }
  }

  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < alternatives.size(); ++k) {
    if (alternatives[k].empty())
      throw std::invalid_argument("assess_plausibility: an alternative reading has no poses");
    out.alternative_rms.push_back(nominal_residual_rms(nominal, alternatives[k]));
    if (out.alternative_rms[k] < best) {
      best = out.alternative_rms[k];
      if (best < kConventionRatio * out.as_read_rms) out.better_alternative = static_cast<int>(k);
    }
  }
  return out;
}

std::array<double, kLegParameters> leg_parameter_changes(const Design& nominal,
                                                         const LegCalibration& fitted, int leg) {
  const Vec3<double> da = fitted.a_base - nominal.geometry.a_base[leg];
  const Vec3<double> db = fitted.b_platform - nominal.geometry.b_platform[leg];
  const double g0 = nominal.readings.gain[leg];
  return {da[0],
          da[1],
          da[2],
          db[0],
          db[1],
          db[2],
          fitted.offset - nominal.readings.offset[leg],
          (fitted.gain - g0) / g0};
}

}  // namespace hexapod
