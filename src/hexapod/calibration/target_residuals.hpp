// The residuals of the target bundle (calibration/target_bundle.hpp) with their analytic
// Jacobians. A rigid motion is a block p = (w, t) beside a rotation R0 kept outside it:
//
// clang-format off
//   R = exp(w) R0 (w a turn about the axes of the frame the motion maps into), x -> R x + t
//   d(exp(w) y)/dw = -[exp(w) y]x J(w),   J(w) = I + (1 - cos th)/th^2 [w]x + (th - sin th)/th^3 [w]x^2
//   leg      r = s (|W T b - a| - o - g reading)              blocks W, T, leg (a, b, o, g)
//   target   r = s (T t - y)                                  blocks T (t surveyed), or T, t
//   base     r = s (W^-1 c - z)                               block W
// clang-format on
//
// J(w) is the left Jacobian of the rotation group (th = |w|; its series below th = 1e-4). Each
// evaluate() follows ceres::CostFunction::Evaluate: `parameters[b]` the blocks in the order above,
// `jacobians` null or per block null or row-major residuals x block size. SI units.
#pragma once

#include "hexapod/core/types.hpp"

namespace hexapod {

// exp(w) R0 for a block's w (its first three entries).
Mat3<double> block_rotation(const double* block, const Mat3<double>& r0);

// J(w) above.
Mat3<double> rotation_left_jacobian(const Vec3<double>& w);

struct LegTerm {
  const Mat3<double>* frame_r0;
  const Mat3<double>* pose_r0;
  double reading, scale;  // the reading (m); sqrt(weight) / reading_sigma
  bool evaluate(const double* const* parameters, double* residual, double** jacobians) const;
};

struct SurveyedTargetTerm {
  const Mat3<double>* pose_r0;
  Vec3<double> target_platform, measured_tracker;
  double scale;  // sqrt(weight) / target_sigma
  bool evaluate(const double* const* parameters, double* residuals, double** jacobians) const;
};

struct EstimatedTargetTerm {
  const Mat3<double>* pose_r0;
  Vec3<double> measured_tracker;
  double scale;
  bool evaluate(const double* const* parameters, double* residuals, double** jacobians) const;
};

struct BaseTargetTerm {
  const Mat3<double>* frame_r0;
  Vec3<double> target_base, measured_tracker;
  double scale;
  bool evaluate(const double* const* parameters, double* residuals, double** jacobians) const;
};

}  // namespace hexapod
