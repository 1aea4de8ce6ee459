#include "hexapod/calibration/truth_comparison.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>
#include <vector>

#include "hexapod/calibration/calibration_run.hpp"
#include "hexapod/core/rigid_fit.hpp"

namespace hexapod {

TruthComparison compare_with_truth(const Calibration& fit, const Design& nominal,
                                   const Design& truth, bool a_priori) {
  TruthComparison out;
  // The truth's joints in the fit's gauge: where the fit moved its joints onto the nominal ones,
  // the truth's are moved the same way.
  const auto points = [](const std::array<Vec3<double>, kLegs>& p) {
    return std::vector<Vec3<double>>(p.begin(), p.end());
  };
  std::array<Vec3<double>, kLegs> a_truth = truth.geometry.a_base,
                                  b_truth = truth.geometry.b_platform;
  const auto gauge = [&](bool fixed, const std::array<Vec3<double>, kLegs>& on_nominal,
                         std::array<Vec3<double>, kLegs>* joints) {
    if (!fixed) return;
    const std::optional<Pose<double>> g = rigid_fit(points(*joints), points(on_nominal));
    if (!g) throw std::invalid_argument("compare_with_truth: the truth's joints are on one line");
    for (Vec3<double>& p : *joints) p = *g * p;
  };
  gauge(fit.base_gauge, nominal.geometry.a_base, &a_truth);
  gauge(fit.platform_gauge, nominal.geometry.b_platform, &b_truth);
  double sum2 = 0;
  for (int i = 0; i < kLegs; ++i) {
    const LegCalibration& leg = fit.legs[i];
    const Vec3<double> da = leg.a_base - a_truth[i];
    const Vec3<double> db = leg.b_platform - b_truth[i];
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
