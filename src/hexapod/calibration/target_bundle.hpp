// The bundle adjustment of laser-tracker metrology (calibration/target_measurement.hpp;
// docs/calibration.md, "Laser-tracker targets"):
//
// clang-format off
//   unknowns   T_k = tracker_T_platform_k per pose (a turn about the tracker axes, a translation),
//              the legs' a_i, b_i, offset_i, gain_i as in fit.hpp (held parameters, priors, the gain
//              held unless fit_gains, fitted as its ratio to the nominal gain), W =
//              base_T_tracker, the targets t_j unless surveyed
//   residuals  leg      sqrt(w_k) (|W T_k b_i - a_i| - o_i - g_i r_ik) / reading_sigma
//              target   sqrt(w_k) (T_k t_j - y_kj) / target_sigma               (3 per sighting)
//              base     sqrt(w_k) (W^-1 c_m - z_km) / target_sigma
//   solve      Levenberg-Marquardt, the pose blocks eliminated first (Schur), from target_start;
//              least squares, then, if a sighting's |residual| exceeds kTargetLossScale or the
//              options ask for a leg loss, again with a Cauchy loss on each sighting bending at
//              kTargetLossScale and the leg loss of the options (its scale by default
//              kLossScaleSpreads robust spreads of the least-squares leg residuals)
//   gauge      no base targets: a rigid motion G of the base frame (a_i -> G a_i, W -> G W) leaves
//              every residual as it is; the fitted a_i are moved onto the nominal ones,
//              G = rigid_fit(a_i -> a_i nominal), W with them. Targets estimated: the same in the
//              platform frame, H = rigid_fit(b_i -> b_i nominal) moves b_i, t_j and T_k H^-1.
//              With a joint prior the priors fix both, at the same place; no gauge remains.
//   covariance schur_covariance.hpp, the gauge fixed by the linearised rigid fits:
//              sum_i da_i = 0, sum_i a_i,nominal x da_i = 0 (and the same for b_i)
// clang-format on
//
// Tracker frame sigmas are of W's origin (m, base frame) and its turn about the base axes (rad);
// a pose's of its origin and turn in the base frame. SI units; poses, targets and legs 0-based.
#pragma once

#include <string>
#include <vector>

#include "hexapod/calibration/fit.hpp"
#include "hexapod/calibration/target_measurement.hpp"
#include "hexapod/core/design.hpp"

namespace hexapod {

// Where the robust stage's Cauchy loss on a target sighting bends, in target sigmas of its
// residual's length: a chi distribution of three degrees of freedom exceeds 5 with probability
// 1.5e-5, so clean data of a few thousand sightings rarely triggers the robust stage, while a
// target knocked off its nest by 10 sigmas is down-weighted to 0.2 or less.
inline constexpr double kTargetLossScale = 5;

struct TargetBundleOptions {
  CalibrationOptions legs;      // the leg model: gains, reading_sigma, priors, held, loss
  double target_sigma = 10e-6;  // m, 1 sigma of each coordinate of a sighting
};

// One target's sightings at the fit.
struct TargetResiduals {
  int seen = 0;
  double rms = 0, max = 0;       // m, of the residual's length (without weight or loss)
  int down_weighted = 0;         // sightings whose robust weight is below kOutlierWeight
  int first_down_weighted = -1;  // the first such pose, -1 for none
};

struct TrackedPose {
  Pose<double> base_T_platform;
  Vec6<double> sigma = Vec6<double>::Zero();  // origin x, y, z (m) and turn about x, y, z (rad)
};

struct TargetBundle {
  Calibration calibration;  // the legs as calibrate gives them (fit.hpp), without frames
  // e_ik at the nominal legs and the start's poses, [leg][pose], m.
  std::array<std::vector<double>, kLegs> residuals_before;
  Pose<double> base_T_tracker;
  Vec6<double> frame_sigma = Vec6<double>::Zero();  // origin (m), turn (rad)
  bool frame_from_base_targets = false;
  bool targets_estimated = false;
  std::vector<Vec3<double>> targets_platform;  // the survey's, or estimated
  std::vector<Vec3<double>> target_sigmas;     // per coordinate, m; zero when surveyed
  std::vector<TrackedPose> poses;
  std::vector<TargetResiduals> platform_residuals, base_residuals;
  // [pose][platform target]: the robust weight rho' of the sighting (1 without the robust stage
  // or where the target was not seen).
  std::vector<std::vector<double>> target_weights;
  bool robust = false;          // the robust stage ran
  int residual_rows = 0;        // data and prior rows
  int unknowns = 0, gauge = 0;  // free parameters, and the gauge's dimension among them
  // The sum of the squared residuals (in units of their noise) over the rows - unknowns + gauge,
  // both without the residuals the robust stage down-weights (below kOutlierWeight): near 1 when
  // the noise is as given. +infinity without redundancy.
  double variance_factor = 0;
  bool covariance_full_rank = true;
  bool converged = false;  // ceres reports convergence (every stage)
  std::string status;      // ceres's message for the last stage
};

// Throws std::invalid_argument (nothing fitted) for what check_calibration_input rejects, for
// measurements whose target counts differ or disagree with the survey, fewer than three platform
// targets (four when estimated) or three base targets, a pose seeing fewer than three targets, a
// target never seen, a coordinate that is not finite, a target_sigma that is not positive, and a
// held base (platform) joint coordinate when the gauge leaves the base (platform) frame free:
// without base targets (without a survey) and without a joint prior.
void check_target_bundle_input(const std::vector<TargetMeasurement>& data,
                               const TargetSurvey& survey, const TargetBundleOptions& options);

// nominal and its readings: the design, where the legs start. Throws as check_target_bundle_input
// and target_start do.
TargetBundle target_bundle(const Geometry<double>& nominal, const LegReadings& readings,
                           const std::vector<TargetMeasurement>& data, const TargetSurvey& survey,
                           const TargetBundleOptions& options);

}  // namespace hexapod
