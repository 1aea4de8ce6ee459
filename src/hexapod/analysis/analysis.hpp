// The nominal analysis of a design, as the note does it (Sections 3 and 4) and `hexapod analyze`
// prints it:
//   leg lengths (Eq. 6); at the motion plate and the focal plane the Jacobian J (Eqs. 8, 12, 16)
//   and its inverse (Eqs. 9, 13, 17) in the note's units, sigma_i / sigma_L and h_i / S_L
//   (Eqs. 10-11, 14-15, 18-19); the allowed actuator step per axis W_i / (h_i / S_L) for a
//   tolerance set (Section 4, after Eq. 19); F/w at the zenith (Eq. 44) and the exact maximum
//   |F/w| per leg over the orientation range (statics.hpp).
// Internal values are SI; the Jacobian tables are in the note's units (um/um, um/arcsec).
#pragma once

#include <array>
#include <optional>

#include "hexapod/core/geometry.hpp"
#include "hexapod/core/statics.hpp"

namespace hexapod {

enum Axis { kX = 0, kY, kZ, kThetaX, kThetaY, kThetaZ };
inline constexpr const char* kAxisNames[6] = {"x", "y", "z", "theta_x", "theta_y", "theta_z"};

// Positioning tolerances +-half_width per axis (m for x, y, z; rad for rotations) at a plane;
// an axis without a value has no requirement.
struct Tolerances {
  ReferencePoint plane = ReferencePoint::kFocalPlane;
  std::array<std::optional<double>, 6> half_width;
};

// The RFI tolerances the note quotes (Section 4): x = y = +-25 um, z = +-5 um,
// theta_x = theta_y = +-1 arcsec, at the focal plane; theta_z unspecified.
Tolerances note_rfi_tolerances();

struct PlaneAnalysis {
  ReferencePoint plane;
  Mat6<double> jacobian;  // dL [um] per (dx [um], dtheta [arcsec])
  Mat6<double> inverse;   // (dx [um], dtheta [arcsec]) per dL [um]
  Vec6<double> sigma_per_sigma_L;
  Vec6<double> h_per_S_L;
};

struct LegForceExtremum {
  double max_abs_per_weight;  // |F/w|
  bool compression;           // the sign of F at the extreme (positive F = compression)
  double theta;               // rad
  double gamma;               // rad
};

struct ForceAnalysis {
  OrientationRange range;
  Eigen::Matrix<double, 3, 6> vectors;  // u_i with F_i / w = u_i . g
  Vec6<double> zenith_per_weight;
  std::array<LegForceExtremum, kLegs> by_leg;
  int worst_leg;  // 0-based
  double max_abs_per_weight;
};

struct StepAnalysis {
  Tolerances tolerances;
  Vec6<double> h_per_S_L;                             // at the tolerance plane
  std::array<std::optional<double>, 6> allowed_step;  // m of leg length, per axis with a tolerance
  double required_step;                               // the smallest allowed step, m
  int limiting_axis;
};

struct Analysis {
  Vec6<double> leg_lengths;  // m
  PlaneAnalysis motion_plate;
  PlaneAnalysis focal_plane;
  ForceAnalysis forces;
  StepAnalysis steps;
};

struct AnalysisOptions {
  Tolerances tolerances = note_rfi_tolerances();
  OrientationRange orientations;  // the note's Section 3: theta 0..90 deg, gamma 0..360 deg
};

// The plane analysis at a reference point, nominal pose. Throws DesignError if J is singular.
PlaneAnalysis analyze_plane(const Geometry<double>& geometry, ReferencePoint plane);

ForceAnalysis analyze_forces(const Geometry<double>& geometry, const OrientationRange& range);

StepAnalysis analyze_steps(const PlaneAnalysis& plane, const Tolerances& tolerances);

// Throws DesignError when the geometry is singular or any result is not finite.
Analysis analyze(const Geometry<double>& geometry, const AnalysisOptions& options = {});

}  // namespace hexapod
