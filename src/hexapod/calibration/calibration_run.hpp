// `hexapod calibrate` from the data to its result: the fit of calibration/fit.hpp, the poses
// the robust loss down-weights, the near-null directions classified (null_direction.hpp), the
// plausibility of the nominal residual and of the changes (plausibility.hpp), the fit against a
// known truth (truth_comparison.hpp) and, on validation data the fit did not see, the nominal
// model against the calibrated one:
//
//   e_ik      = |t_k + R_k b_i - a_i| - o_i - g_i reading_ik           leg-length residual, m
//   position  = |T_fk p - T_k p|                                       m, p the focal-plane point
//   angle     = angle of R_fk R_k^T                                    rad
//
// with T_k = (R_k, t_k) the measured pose and T_fk the pose forward kinematics gives for the
// lengths o_i + g_i reading_ik, started at T_k (core/forward_kinematics.hpp); with fitted frames
// T_k is the measured pose through them (measured_in_base) for the calibrated model; p is the
// platform frame's origin when the design gives no reference points
// (Design::reference_points_given: the focal plane then defaults to it). Over all legs the
// residual RMS is sqrt(mean_i rms_i^2) and the maximum max_i max_i. SI units; legs and poses
// 0-based.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "hexapod/calibration/fit.hpp"
#include "hexapod/calibration/measurement.hpp"
#include "hexapod/calibration/null_direction.hpp"
#include "hexapod/calibration/plausibility.hpp"
#include "hexapod/calibration/truth_comparison.hpp"
#include "hexapod/core/design.hpp"

namespace hexapod {

// A pose whose robust weight rho' at the fit is below this is reported as down-weighted.
inline constexpr double kOutlierWeight = 0.5;

struct ResidualSummary {
  double rms = 0, max = 0;  // m, of |e_ik| over the poses
};

// Over the poses forward kinematics converged at; none when it converged at no pose.
struct PoseErrorSummary {
  std::optional<double> position_rms, position_max;  // m, at the focal plane
  std::optional<double> angle_rms, angle_max;        // rad
  int failed = 0;  // poses left out: forward kinematics did not converge
};

struct DownWeightedPose {
  int pose = 0, leg = 0;
  double residual = 0;  // m, e_ik at the fit
  double weight = 0;    // rho'(e^2) < kOutlierWeight
};

struct CalibrationValidation {
  int poses = 0;                                           // measurements validated on
  std::array<ResidualSummary, kLegs> nominal, calibrated;  // per leg
  ResidualSummary all_nominal, all_calibrated;             // over all legs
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
  Plausibility plausibility;
  std::optional<TruthComparison> truth;  // with CalibrationChecks::truth
  bool converged = false;                // every leg's fit converged
};

// What run_calibration checks the fit against besides the data.
struct CalibrationChecks {
  double change_bound = kDefaultChangeBound;  // m: plausibility.hpp's change_bound
  // The data read under other pose conventions (io/orientation_conventions.hpp lists them), each
  // the same poses and readings as the data: plausibility.alternative_rms in this order.
  std::vector<std::vector<Measurement>> alternatives;
  std::optional<Design> truth{};  // the as-built design to compare the fit with (truth_comparison)
  bool a_priori_sigmas = false;   // the truth comparison's sigmas: see reported_sigma
};

// The 1 sigma of a parameter (LegParameter; the gain's relative to its nominal) the report shows
// and the truth comparison divides by: the a priori sigma when `a_priori` (or when the scaled one
// is not finite), else the one scaled by the variance factor.
double reported_sigma(const LegCalibration& leg, int parameter, bool a_priori);

// True when the data cannot determine some direction: a leg's (run.undetermined) or, with fitted
// frames, one across the legs and the frames (fit.coupled_null_directions).
bool has_undetermined(const CalibrationRun& run);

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
// the undetermined directions classified, and the validation on `validation` when given; not
// yet checked (check_calibration_run).
CalibrationRun calibration_run(const Design& nominal, const Calibration& fit,
                               const std::array<std::vector<double>, kLegs>& residuals_before,
                               const std::optional<std::vector<Measurement>>& validation);

// The run's plausibility against `data` (the poses as measured: assess_plausibility) and, with
// checks.truth, its errors against the truth. @throws std::invalid_argument as
// assess_plausibility does.
void check_calibration_run(const Design& nominal, const std::vector<Measurement>& data,
                           const CalibrationChecks& checks, CalibrationRun* run);

// Fits `nominal` (its geometry and readings, where the fit starts) to `data`; validates on
// `validation` when given; assesses the plausibility under `checks`.
// @throws std::invalid_argument as calibrate() does (check_calibration_input), and as
// assess_plausibility does.
CalibrationRun run_calibration(const Design& nominal, const std::vector<Measurement>& data,
                               const CalibrationOptions& options,
                               const std::optional<std::vector<Measurement>>& validation,
                               const CalibrationChecks& checks = {});

}  // namespace hexapod
