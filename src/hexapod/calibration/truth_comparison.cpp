#include "hexapod/calibration/truth_comparison.hpp"

#include <cmath>

#include "hexapod/calibration/calibration_run.hpp"

namespace hexapod {

TruthComparison compare_with_truth(const Calibration& fit, const Design& nominal,
                                   const Design& truth, bool a_priori) {
  TruthComparison out;
  double sum2 = 0;
  for (int i = 0; i < kLegs; ++i) {
    const LegCalibration& leg = fit.legs[i];
    const Vec3<double> da = leg.a_base - truth.geometry.a_base[i];
    const Vec3<double> db = leg.b_platform - truth.geometry.b_platform[i];
    const std::array<double, kLegParameters> error = {
        da[0],
        da[1],
        da[2],
        db[0],
        db[1],
        db[2],
        leg.offset - truth.readings.offset[i],
        (leg.gain - truth.readings.gain[i]) / nominal.readings.gain[i]};
    for (int p = 0; p < kLegParameters; ++p) {
      if (!leg.free[p]) continue;
      TruthError e{i, p, error[p], std::nullopt};
      const double sigma = reported_sigma(leg, p, a_priori);
      if (sigma > 0 && std::isfinite(sigma)) {
        e.normalized = error[p] / sigma;
        sum2 += *e.normalized * *e.normalized;
        ++out.normalized_count;
        if (std::abs(*e.normalized) > kTruthSigmas) ++out.beyond;
        if (!out.largest || std::abs(*e.normalized) > std::abs(*out.largest->normalized))
          out.largest = e;
      }
      out.errors.push_back(e);
    }
  }
  if (out.normalized_count > 0) out.normalized_rms = std::sqrt(sum2 / out.normalized_count);
  return out;
}

}  // namespace hexapod
