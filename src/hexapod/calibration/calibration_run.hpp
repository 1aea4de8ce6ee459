// `hexapod calibrate` from the data to its result: the fit of calibration/fit.hpp, the poses
// the robust loss down-weights, the near-null directions classified (null_direction.hpp) and,
// on validation data the fit did not see, the nominal model against the calibrated one:
//
//   e_ik      = |t_k + R_k b_i - a_i| - o_i - g_i reading_ik           leg-length residual, m
//   position  = |T_fk p - T_k p|                                       m, p the focal-plane point
//   angle     = angle of R_fk R_k^T                                    rad
//
// with T_k = (R_k, t_k) the measured pose and T_fk the pose forward kinematics gives for the
// lengths o_i + g_i reading_ik, started at T_k (core/forward_kinematics.hpp). SI units; legs and
// poses 0-based.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "hexapod/calibration/fit.hpp"
#include "hexapod/calibration/measurement.hpp"
#include "hexapod/calibration/null_direction.hpp"
#include "hexapod/core/design.hpp"

namespace hexapod {

// A pose whose robust weight rho' at the fit is below this is reported as down-weighted.
inline constexpr double kOutlierWeight = 0.5;

struct ResidualSummary {
  double rms = 0, max = 0;  // m, of |e_ik| over the poses
};

struct PoseErrorSummary {
  double position_rms = 0, position_max = 0;  // m, at the focal plane
  double angle_rms = 0, angle_max = 0;        // rad
  int failed = 0;                             // poses left out: forward kinematics did not converge
};

struct DownWeightedPose {
  int pose = 0, leg = 0;
  double residual = 0;  // m, e_ik at the fit
  double weight = 0;    // rho'(e^2) < kOutlierWeight
};

struct CalibrationValidation {
  int poses = 0;                                           // measurements validated on
  std::array<ResidualSummary, kLegs> nominal, calibrated;  // per leg
  PoseErrorSummary pose_nominal, pose_calibrated;
};

struct CalibrationRun {
  Calibration fit;
  int poses = 0;  // measurements fitted
  // e_ik at the nominal parameters, [leg][pose] (the fit's are fit.legs[i].residuals_after).
  std::array<std::vector<double>, kLegs> residuals_before;
  // sqrt(mean over the legs of rms_i^2), m: all legs' residual RMS before and after.
  double rms_before = 0, rms_after = 0;
  std::vector<DownWeightedPose> down_weighted;  // by pose, then leg
  std::array<std::vector<NullDirection>, kLegs> undetermined;
  std::optional<CalibrationValidation> validation;
  bool converged = false;  // every leg's fit converged
};

// Summaries of e_ik over `data` for leg `leg` under offset o and gain g.
ResidualSummary leg_residuals(const Geometry<double>& geometry, double offset, double gain, int leg,
                              const std::vector<Measurement>& data);

// The pose errors of forward kinematics from each measurement's readings under a model.
PoseErrorSummary pose_errors(const Geometry<double>& geometry,
                             const std::array<double, kLegs>& offsets,
                             const std::array<double, kLegs>& gains,
                             const std::vector<Measurement>& data);

// The run of a fit of `nominal` (calibrate(), or the target bundle of target_bundle.hpp) given
// its residuals before, [leg][pose] (at least one pose): the summaries, the down-weighted poses,
// the undetermined directions classified, and the validation on `validation` when given.
CalibrationRun calibration_run(const Design& nominal, const Calibration& fit,
                               const std::array<std::vector<double>, kLegs>& residuals_before,
                               const std::optional<std::vector<Measurement>>& validation);

// Fits `nominal` (its geometry and readings, where the fit starts) to `data`; validates on
// `validation` when given.
// @throws std::invalid_argument as calibrate() does (check_calibration_input).
CalibrationRun run_calibration(const Design& nominal, const std::vector<Measurement>& data,
                               const CalibrationOptions& options,
                               const std::optional<std::vector<Measurement>>& validation);

}  // namespace hexapod
