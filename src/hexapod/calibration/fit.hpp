// Calibration of a built hexapod from metrology data (docs/calibration.md, "The model").
//
// clang-format off
//   model (leg i, pose k)  |T_k b_i - a_i| = o_i + gamma_i g0_i reading_ik                  (Eq. 6)
//                          T_k = M_k (the measured pose), or with frames B M_k P^-1:
//                          B = base_T_metrology, P = platform_T_measured
//   fit                    minimise sum_ik rho(e_ik^2) + sum_j ((p_j - nominal_j) / sigma_j)^2
//                          e_ik = sqrt(weight_k) (|T_k b_i - a_i| - o_i - gamma_i g0_i r_ik) / s
//   uncertainty            J N = U S V^T (the weighted residual Jacobian at the fit, free
//                          columns, N a basis of the gauge-fixed subspace; N = I without frames)
//                          covariance = N V S^-2 V^T N^T,   variance_factor = 2 cost / (rows - free)
//   gauge (frames)         a rigid motion of every a_i is one of B (and of every b_i one of P):
//                          after the solve the joints are moved back onto the nominal ones by
//                          rigid_fit and B, P with them; N spans sum_i da_i = 0,
//                          sum_i (a_i - c) x da_i = 0 (c the nominal centroid), the same for b_i
// clang-format on
//
// p_i = (a_x, a_y, a_z, b_x, b_y, b_z, offset, gain); the gain is fitted as gamma_i, the ratio to
// its nominal g0_i, so its sigma and prior are relative. s the reading_sigma (the gain held
// unless fit_gains). Without frames one ceres::Problem per leg; with frames one problem, the leg
// blocks eliminated by Schur complement onto the two 6-parameter frame blocks (translation m,
// rotation vector rad). rho the identity, Huber or Cauchy bending at e = loss_scale / s (by default
// kLossScaleSpreads robust spreads of the least-squares residuals), a robust fit started from the
// plain one. A near-null direction is a right singular vector below kIdentifiableRatio of the
// largest (calibration/null_direction.hpp classifies them). SI units (m; a reading in its unit,
// the gain in m per reading unit). Legs are 0..5 here, 1..6 in messages.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "hexapod/calibration/measurement.hpp"
#include "hexapod/core/geometry.hpp"
#include "hexapod/core/types.hpp"

namespace hexapod {

inline constexpr int kLegParameters = 8;
// Indices into a leg's parameter vector.
enum LegParameter { kAx = 0, kAy, kAz, kBx, kBy, kBz, kOffset, kGain };
// "a_x", "a_y", "a_z", "b_x", "b_y", "b_z", "offset", "gain".
const char* leg_parameter_name(int parameter);

// A right singular vector counts as near-null below this fraction of the largest singular value:
// its combination is determined 1e5 times worse than the best one. For configuration 2 (200
// poses, 1 um noise) over +-20 mm, +-1 deg the smallest ratio is ~8e-5 (the offset against the
// joints along the leg, offset sigma ~0.3 mm: poor but measured); over +-1 mm, +-0.1 deg it is
// ~5e-7 (sigmas of tens of mm: not measured at all).
inline constexpr double kIdentifiableRatio = 1e-5;

enum class Loss { kNone, kHuber, kCauchy };

// The robust spread of residuals: 1.4826 median |e|, the standard deviation for normal errors.
inline constexpr double kMadToSigma = 1.4826;
// kMadToSigma times the median of `magnitudes` (|e| sqrt(weight), m); @pre not empty.
double robust_spread_of(std::vector<double> magnitudes);
// The default loss scale, in robust spreads of the least-squares residuals: a loss bending there
// leaves normal noise at full weight and down-weights a residual of twice that below 1/2.
inline constexpr double kLossScaleSpreads = 2.5;
// A fit stopped at the iteration limit counts as converged when its last step moved the
// parameters by less than this fraction of the smallest (scaled) sigma.
inline constexpr double kConvergedStepSigmas = 1e-3;

// How a fit ended: ceres converged; it stopped at the iteration limit but its last step was below
// kConvergedStepSigmas of the smallest sigma; it stopped at the limit still moving; ceres failed.
enum class FitStop { kConverged, kConvergedAtLimit, kIterationLimit, kFailure };

struct CalibrationOptions {
  bool fit_gains = false;  // false: every gain held at nominal
  // m, the 1-sigma noise of one leg-length residual at weight 1 (tracker and encoder together):
  // the scale of the a priori covariance and of the data against the priors.
  double reading_sigma = 1e-6;
  Loss loss = Loss::kNone;
  // m: the residual size where the robust loss bends; unset: kLossScaleSpreads robust spreads of
  // the least-squares residuals (weighted, in m at weight 1).
  std::optional<double> loss_scale;
  // Fit the metrology frame in the base frame and the measured frame in the platform frame.
  bool fit_frames = false;
  // Priors: residual (p - nominal) / sigma for every free parameter of the kind; 0 = no prior.
  double joint_prior_sigma = 0;   // m, each coordinate of a_i and b_i (manufacturing tolerance)
  double offset_prior_sigma = 0;  // m
  double gain_prior_sigma = 0;    // relative to the nominal gain
  // Per leg, indexed by LegParameter: held at nominal (the gains are also held unless fit_gains).
  std::array<std::array<bool, kLegParameters>, kLegs> held{};
  int max_iterations = 200;  // per problem and stage
};

// What a leg's Jacobian J says about its parameters (the a priori part of the uncertainty).
struct LegUncertainty {
  std::array<bool, kLegParameters> free{};  // the parameters fitted (not held)
  int free_parameters = 0;
  // Indexed by LegParameter, zero for a held parameter: a priori 1-sigma (m; the gain relative).
  std::array<double, kLegParameters> sigma{};
  Eigen::Matrix<double, kLegParameters, kLegParameters> covariance =
      Eigen::Matrix<double, kLegParameters, kLegParameters>::Zero();  // a priori, zero rows held
  // Of J (the free columns, SI parameters, residuals in units of reading_sigma), descending.
  Eigen::VectorXd singular_values;
  // Columns: 8-vectors (held rows zero), unit length, the largest component positive; the right
  // singular vectors with singular value < kIdentifiableRatio * largest, smallest first.
  Eigen::MatrixXd null_directions = Eigen::MatrixXd(kLegParameters, 0);
  // The covariance is V S^-2 V^T over every direction; false when a singular value is zero to
  // rounding (below 1e-12 of the largest), and the covariance ignores those directions.
  bool covariance_full_rank = true;
};

// The uncertainty from J: rows the residuals in units of reading_sigma (data rows and prior rows,
// see calibrate), columns the free parameters of `free` in LegParameter order (SI units). Throws
// std::invalid_argument unless J has one column per free parameter (at least one) and at least
// as many rows.
LegUncertainty leg_uncertainty(const Eigen::MatrixXd& jacobian,
                               const std::array<bool, kLegParameters>& free);

struct LegCalibration : LegUncertainty {
  Vec3<double> a_base = Vec3<double>::Zero();      // m, base frame
  Vec3<double> b_platform = Vec3<double>::Zero();  // m, platform frame
  double offset = 0;                               // m
  double gain = 1;                                 // m per reading unit
  // sigma * sqrt(the calibration's variance_factor), indexed by LegParameter.
  std::array<double, kLegParameters> sigma_scaled{};
  // This leg's own: sum of its weighted squared residuals in units of reading_sigma (data and
  // prior rows) / (its rows - its free parameters); +infinity without more rows than parameters.
  double variance_factor = 0;
  // m, e_ik without weight, loss or reading_sigma: the model length minus offset plus gain times
  // the reading, over the poses, at the nominal parameters (before) and at the fit (after).
  double rms_before = 0, rms_after = 0, max_before = 0, max_after = 0;
  std::vector<double> residuals_after;  // m, per pose
  // Per pose, rho'(e^2) at the fit: 1 where the loss does not down-weight the pose (always 1
  // without a loss), towards 0 for outliers.
  std::vector<double> robust_weights;
  // How the fit of this leg (with frames: of the one problem) ended, the worst over its stages.
  FitStop stop = FitStop::kConverged;
  bool converged = false;  // stop is kConverged or kConvergedAtLimit
  std::string status;      // ceres's message for the stage that decided `stop`
  int iterations = 0;      // of that stage
  double last_step = 0;    // the norm of its last successful step (m, the gain as a ratio)
};

// A frame the fit estimates, as a pose (base_T_metrology or platform_T_measured).
struct FrameEstimate {
  Pose<double> pose;
  // 1 sigma of the translation (m, x y z) and of small rotations about x, y, z (rad): a priori,
  // and scaled by the calibration's variance factor.
  Vec6<double> sigma = Vec6<double>::Zero(), sigma_scaled = Vec6<double>::Zero();
};

struct FrameFit {
  FrameEstimate metrology;  // base_T_metrology: the frame the poses are measured in
  FrameEstimate measured;   // platform_T_measured: the frame whose pose is measured
};

// The blocks of a near-null direction that spans several legs or the frames.
inline constexpr int kMetrologyFrameBlock = kLegs, kMeasuredFrameBlock = kLegs + 1;
struct CoupledComponent {
  int block = 0;      // a leg 0..5, kMetrologyFrameBlock or kMeasuredFrameBlock
  int parameter = 0;  // LegParameter, or 0..5 (x, y, z, rx, ry, rz) of a frame
  double value = 0;   // the component of the unit direction
};

struct Calibration {
  std::array<LegCalibration, kLegs> legs;
  Geometry<double> geometry;  // the nominal with the fitted joints (pose and reference points kept)
  std::array<double, kLegs> offsets, gains;
  std::optional<FrameFit> frames;  // with fit_frames
  // The sides whose frame the data leaves free (the gauge: fitted frames, or for laser-tracker
  // data a tracker frame without base targets and estimated targets) and that the fit fixed by
  // moving the joints onto the nominal ones (frame_gauge.hpp): their joints are in the frame of
  // the nominal joints' best fit. With frames, a side with a held joint coordinate is fixed by it
  // instead.
  bool base_gauge = false, platform_gauge = false;
  // 2 cost / (rows - free parameters) over every leg (and frame): the a-posteriori variance of a
  // residual at weight 1 in units of reading_sigma^2; +infinity without more rows than parameters.
  double variance_factor = 0;
  int residual_rows = 0, free_parameters = 0;
  // m: 1.4826 median |e| of the least-squares residuals (at weight 1), all legs and poses.
  double robust_spread = 0;
  double loss_scale = 0;  // m, the loss's scale as used (0 without a loss)
  bool loss_scale_from_data = false;
  // Near-null directions (frames only) that no single leg carries 0.9 of: components with a share
  // of at least 0.05, largest first.
  std::vector<std::vector<CoupledComponent>> coupled_null_directions;
  bool converged = false;  // every leg's fit converged
};

// The measured pose in the base frame: B M P^-1 with the fitted frames, M without.
Pose<double> measured_in_base(const Measurement& m, const FrameFit* frames);

// "x", "y", "z", "rx", "ry", "rz": a frame parameter's name.
const char* frame_parameter_name(int parameter);

// Which of leg `leg`'s (0-based) parameters the options fit: not held, and the gain only with
// fit_gains.
std::array<bool, kLegParameters> free_parameters(const CalibrationOptions& options, int leg);

// The prior's sigma of a parameter (LegParameter) under the options: 0 for none.
double calibration_prior_sigma(const CalibrationOptions& options, int parameter);

// Throws std::invalid_argument as calibrate does for bad data or options (below).
void check_calibration_input(const std::vector<Measurement>& data,
                             const CalibrationOptions& options);

// nominal: the design's geometry and its per-leg offsets (m) and gains (m per reading unit; offset
// 0 and gain 1 when the design has none: then readings are lengths); the fit starts there (the
// frames at the identity). A leg with every
// parameter held is not fitted (no singular values, variance_factor 0). Throws
// std::invalid_argument (nothing fitted) when the data is empty, when a leg has more free
// parameters than there are poses, for a weight that is not positive and finite or a pose or
// reading that is not finite, for a negative prior sigma, a reading_sigma (or, with a loss, a
// loss_scale) that is not positive, or max_iterations < 1.
Calibration calibrate(const Geometry<double>& nominal,
                      const std::array<double, kLegs>& nominal_offsets,
                      const std::array<double, kLegs>& nominal_gains,
                      const std::vector<Measurement>& data, const CalibrationOptions& options);

}  // namespace hexapod
