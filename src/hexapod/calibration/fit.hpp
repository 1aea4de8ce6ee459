// Calibration of a built hexapod from metrology data (docs/calibration.md, "The model").
//
// clang-format off
//   model (leg i, pose k)  |t_k + R_k b_i - a_i| = o_i + g_i reading_ik                 (Eq. 6)
//   fit, leg by leg        minimise sum_k rho(e_ik^2) + sum_j ((p_ij - nominal_ij) / sigma_j)^2
//                          e_ik = sqrt(weight_k) (|t_k + R_k b_i - a_i| - o_i - g_i reading_ik) / s
//   uncertainty            J = U S V^T (the weighted residual Jacobian at the fit, free columns)
//                          covariance = V S^-2 V^T,   variance_factor = 2 cost / (rows - free)
// clang-format on
//
// p_i = (a_x, a_y, a_z, b_x, b_y, b_z, offset, gain), j over the free parameters, s the
// reading_sigma (the gain held at nominal unless fit_gains); one ceres::Problem per leg
// (Levenberg-Marquardt, dense QR), rho the identity, Huber or Cauchy bending at
// e = loss_scale / s, a robust fit started from the plain one. A near-null direction is a right
// singular vector below kIdentifiableRatio of the largest (calibration/null_direction.hpp
// classifies them). SI units (m; the gain unitless). Legs
// are 0..5 here, 1..6 in messages.
#pragma once

#include <Eigen/Core>
#include <array>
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

struct CalibrationOptions {
  bool fit_gains = false;  // false: every gain held at nominal
  // m, the 1-sigma noise of one leg-length residual at weight 1 (tracker and encoder together):
  // the scale of the a priori covariance and of the data against the priors.
  double reading_sigma = 1e-6;
  Loss loss = Loss::kNone;
  double loss_scale = 1e-4;  // m: the residual size where the robust loss bends
  // Priors: residual (p - nominal) / sigma for every free parameter of the kind; 0 = no prior.
  double joint_prior_sigma = 0;   // m, each coordinate of a_i and b_i (manufacturing tolerance)
  double offset_prior_sigma = 0;  // m
  double gain_prior_sigma = 0;    // unitless
  // Per leg, indexed by LegParameter: held at nominal (the gains are also held unless fit_gains).
  std::array<std::array<bool, kLegParameters>, kLegs> held{};
  int max_iterations = 100;  // per leg and stage
};

// What a leg's Jacobian J says about its parameters (the a priori part of the uncertainty).
struct LegUncertainty {
  std::array<bool, kLegParameters> free{};  // the parameters fitted (not held)
  int free_parameters = 0;
  // Indexed by LegParameter, zero for a held parameter: a priori 1-sigma (m or unitless).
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
  double gain = 1;                                 // unitless
  // sigma * sqrt(variance_factor), indexed by LegParameter.
  std::array<double, kLegParameters> sigma_scaled{};
  // (2 cost / (residuals - free parameters)); +infinity when there are no more residuals
  // (data and prior rows) than free parameters.
  double variance_factor = 0;
  // m, e_ik without weight, loss or reading_sigma: the model length minus offset plus gain times
  // the reading, over the poses, at the nominal parameters (before) and at the fit (after).
  double rms_before = 0, rms_after = 0, max_before = 0, max_after = 0;
  std::vector<double> residuals_after;  // m, per pose
  // Per pose, rho'(e^2) at the fit: 1 where the loss does not down-weight the pose (always 1
  // without a loss), towards 0 for outliers.
  std::vector<double> robust_weights;
  bool converged = false;  // ceres reports convergence (every stage)
  std::string status;      // ceres's message for the last stage
};

struct Calibration {
  std::array<LegCalibration, kLegs> legs;
  Geometry<double> geometry;  // the nominal with the fitted joints (pose and reference points kept)
  std::array<double, kLegs> offsets, gains;
};

// Which of leg `leg`'s (0-based) parameters the options fit: not held, and the gain only with
// fit_gains.
std::array<bool, kLegParameters> free_parameters(const CalibrationOptions& options, int leg);

// The prior's sigma of a parameter (LegParameter) under the options: 0 for none.
double calibration_prior_sigma(const CalibrationOptions& options, int parameter);

// Throws std::invalid_argument as calibrate does for bad data or options (below).
void check_calibration_input(const std::vector<Measurement>& data,
                             const CalibrationOptions& options);

// nominal: the design's geometry and its per-leg offsets (m) and gains (offset 0 and gain 1 when
// the design has none: then readings are lengths); the fit starts there. A leg with every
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
