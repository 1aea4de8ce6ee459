#include "hexapod/calibration/calibration_run.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "hexapod/core/forward_kinematics.hpp"
#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/leg_readings.hpp"

namespace hexapod {
namespace {

// e_ik, m.
double length_residual(const Geometry<double>& g, double offset, double gain, int leg,
                       const Measurement& m) {
  return leg_length(m.base_T_platform, g.a_base[leg], g.b_platform[leg]) - offset -
         gain * m.readings[leg];
}

}  // namespace

ResidualSummary leg_residuals(const Geometry<double>& g, double offset, double gain, int leg,
                              const std::vector<Measurement>& data) {
  ResidualSummary r;
  for (const Measurement& m : data) {
    const double e = length_residual(g, offset, gain, leg, m);
    r.rms += e * e;
    r.max = std::max(r.max, std::abs(e));
  }
  r.rms = std::sqrt(r.rms / static_cast<double>(data.size()));
  return r;
}

PoseErrorSummary pose_errors(const Geometry<double>& g, const std::array<double, kLegs>& offsets,
                             const std::array<double, kLegs>& gains,
                             const std::vector<Measurement>& data) {
  PoseErrorSummary e;
  int n = 0;
  double position2 = 0, angle2 = 0, position_max = 0, angle_max = 0;
  const Vec3<double> p = g.reference(ReferencePoint::kFocalPlane);
  for (const Measurement& m : data) {
    const FkResult<double> fk = forward_kinematics(
        g, leg_lengths_from_readings(LegReadings{offsets, gains}, m.readings), m.base_T_platform);
    if (fk.status != FkStatus::kConverged) {
      ++e.failed;
      continue;
    }
    const double dp = (fk.pose * p - m.base_T_platform * p).norm();
    const Eigen::AngleAxisd turn(
        Mat3<double>(fk.pose.rotation * m.base_T_platform.rotation.transpose()));
    const double da = std::abs(turn.angle());
    position2 += dp * dp;
    angle2 += da * da;
    position_max = std::max(position_max, dp);
    angle_max = std::max(angle_max, da);
    ++n;
  }
  if (n > 0) {
    e.position_rms = std::sqrt(position2 / n);
    e.angle_rms = std::sqrt(angle2 / n);
    e.position_max = position_max;
    e.angle_max = angle_max;
  }
  return e;
}

double reported_sigma(const LegCalibration& leg, int parameter, bool a_priori) {
  return a_priori || !std::isfinite(leg.sigma_scaled[parameter]) ? leg.sigma[parameter]
                                                                 : leg.sigma_scaled[parameter];
}

bool has_undetermined(const CalibrationRun& run) {
  return !run.fit.coupled_null_directions.empty() ||
         std::any_of(run.undetermined.begin(), run.undetermined.end(),
                     [](const std::vector<NullDirection>& leg) { return !leg.empty(); });
}

CalibrationRun calibration_run(const Design& nominal, const Calibration& fit,
                               const std::array<std::vector<double>, kLegs>& residuals_before,
                               const std::optional<std::vector<Measurement>>& validation) {
  const Geometry<double>& g = nominal.geometry;
  const LegReadings& readings = nominal.readings;
  CalibrationRun run;
  run.fit = fit;
  run.poses = static_cast<int>(residuals_before[0].size());
  run.residuals_before = residuals_before;
  double before2 = 0, after2 = 0;
  run.converged = run.fit.converged;
  for (int i = 0; i < kLegs; ++i) {
    const LegCalibration& leg = run.fit.legs[i];
    before2 += leg.rms_before * leg.rms_before;
    after2 += leg.rms_after * leg.rms_after;
    run.undetermined[i] = classify_null_directions(i, leg, g);
  }
  run.rms_before = std::sqrt(before2 / kLegs);
  run.rms_after = std::sqrt(after2 / kLegs);
  for (int n = 0; n < run.poses; ++n)
    for (int i = 0; i < kLegs; ++i)
      if (run.fit.legs[i].robust_weights[n] < kOutlierWeight)
        run.down_weighted.push_back(
            {n, i, run.fit.legs[i].residuals_after[n], run.fit.legs[i].robust_weights[n]});
  if (validation) {
    // The calibrated model sees the validation poses through the fitted frames.
    std::vector<Measurement> in_base = *validation;
    if (run.fit.frames)
      for (Measurement& m : in_base) m.base_T_platform = measured_in_base(m, &*run.fit.frames);
    CalibrationValidation v;
    v.poses = static_cast<int>(validation->size());
    double nominal2 = 0, calibrated2 = 0;
    for (int i = 0; i < kLegs; ++i) {
      v.nominal[i] = leg_residuals(g, readings.offset[i], readings.gain[i], i, *validation);
      v.calibrated[i] =
          leg_residuals(run.fit.geometry, run.fit.offsets[i], run.fit.gains[i], i, in_base);
      nominal2 += v.nominal[i].rms * v.nominal[i].rms;
      calibrated2 += v.calibrated[i].rms * v.calibrated[i].rms;
      v.all_nominal.max = std::max(v.all_nominal.max, v.nominal[i].max);
      v.all_calibrated.max = std::max(v.all_calibrated.max, v.calibrated[i].max);
    }
    v.all_nominal.rms = std::sqrt(nominal2 / kLegs);
    v.all_calibrated.rms = std::sqrt(calibrated2 / kLegs);
    v.pose_nominal = pose_errors(g, readings.offset, readings.gain, *validation);
    v.pose_calibrated = pose_errors(run.fit.geometry, run.fit.offsets, run.fit.gains, in_base);
    run.validation = v;
  }
  return run;
}

void check_calibration_run(const Design& nominal, const std::vector<Measurement>& data,
                           const CalibrationChecks& checks, CalibrationRun* run) {
  run->plausibility =
      assess_plausibility(nominal, run->fit, data, checks.change_bound, checks.alternatives);
  if (checks.truth)
    run->truth = compare_with_truth(run->fit, nominal, *checks.truth, checks.a_priori_sigmas);
}

CalibrationRun run_calibration(const Design& nominal, const std::vector<Measurement>& data,
                               const CalibrationOptions& options,
                               const std::optional<std::vector<Measurement>>& validation,
                               const CalibrationChecks& checks) {
  const Geometry<double>& g = nominal.geometry;
  const LegReadings& readings = nominal.readings;
  const Calibration fit = calibrate(g, readings.offset, readings.gain, data, options);
  std::array<std::vector<double>, kLegs> residuals_before;
  for (int i = 0; i < kLegs; ++i)
    for (const Measurement& m : data)
      residuals_before[i].push_back(length_residual(g, readings.offset[i], readings.gain[i], i, m));
  CalibrationRun run = calibration_run(nominal, fit, residuals_before, validation);
  check_calibration_run(nominal, data, checks, &run);
  return run;
}

}  // namespace hexapod
