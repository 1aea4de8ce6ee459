#include "hexapod/analysis/analysis.hpp"

#include <Eigen/LU>
#include <cmath>
#include <string>

#include "hexapod/analysis/errors.hpp"
#include "hexapod/analysis/geometry_checks.hpp"
#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/resolution.hpp"
#include "hexapod/core/units.hpp"

namespace hexapod {
namespace {

// Inverts J, or throws when it is singular. rcond is LU's estimate of the reciprocal condition
// number of J in SI with its rotation columns divided by `scale` (the longest leg), so that both
// halves of J are dimensionless and the threshold means the same for every design size.
Mat6<double> checked_inverse(const Mat6<double>& jacobian_si, double scale, const char* where) {
  Mat6<double> scaled = jacobian_si;
  scaled.rightCols<3>() /= scale;
  const Eigen::PartialPivLU<Mat6<double>> lu(scaled);
  if (!(lu.rcond() > kSingularRcond))
    throw DesignError(std::string("the leg-length Jacobian at the ") + where +
                      " is singular (reciprocal condition number " + std::to_string(lu.rcond()) +
                      ")");
  Mat6<double> inverse = lu.inverse();
  inverse.bottomRows<3>() /= scale;
  return inverse;
}

}  // namespace

Tolerances note_rfi_tolerances() {
  Tolerances t;
  t.plane = ReferencePoint::kFocalPlane;
  t.half_width[kX] = 25 * units::kUm;
  t.half_width[kY] = 25 * units::kUm;
  t.half_width[kZ] = 5 * units::kUm;
  t.half_width[kThetaX] = 1 * units::kArcsec;
  t.half_width[kThetaY] = 1 * units::kArcsec;
  return t;
}

PlaneAnalysis analyze_plane(const Geometry<double>& g, ReferencePoint plane) {
  const Mat6<double> jacobian_si = nominal_jacobian(g, plane);
  const double scale = leg_lengths(g, g.base_T_platform_nominal).maxCoeff();
  const std::string where(reference_point_words(plane));
  const Mat6<double> inverse_si = checked_inverse(jacobian_si, scale, where.c_str());
  PlaneAnalysis a;
  a.plane = plane;
  a.jacobian = jacobian_in_note_units(jacobian_si);
  // (J D)^-1 = D^-1 J^-1 with D = diag(1, 1, 1, k, k, k): the rotation rows divide by k.
  a.inverse = inverse_si;
  a.inverse.bottomRows<3>() /= kUmPerArcsecPerM;
  a.sigma_per_sigma_L = sigma_per_sigma_L(a.inverse);
  a.h_per_S_L = h_per_S_L(a.inverse);
  return a;
}

ForceAnalysis analyze_forces(const Geometry<double>& g, const OrientationRange& range) {
  const double scale = leg_lengths(g, g.base_T_platform_nominal).maxCoeff();
  const Mat6<double> inverse_cm =
      checked_inverse(nominal_jacobian(g, ReferencePoint::kCentreOfMass), scale, "centre of mass");
  ForceAnalysis f;
  f.range = range;
  f.vectors = force_per_weight_vectors(inverse_cm);
  f.zenith_per_weight = forces_per_weight<double>(f.vectors, gravity_direction(0.0, 0.0));
  f.worst_leg = 0;
  f.max_abs_per_weight = -1;
  for (int i = 0; i < kLegs; ++i) {
    const OrientationExtremum<double> e =
        max_abs_over_orientations<double>(f.vectors.col(i), range);
    f.by_leg[i] = {std::abs(e.value), e.value >= 0, e.theta, e.gamma};
    // Symmetric designs load several legs equally: name the lowest-numbered of those that tie
    // to rounding (1e-12 of the payload weight).
    if (f.by_leg[i].max_abs_per_weight > f.max_abs_per_weight + 1e-12) {
      f.max_abs_per_weight = f.by_leg[i].max_abs_per_weight;
      f.worst_leg = i;
    }
  }
  return f;
}

StepAnalysis analyze_steps(const PlaneAnalysis& plane, const Tolerances& tolerances) {
  StepAnalysis s;
  s.tolerances = tolerances;
  s.h_per_S_L = plane.h_per_S_L;
  s.required_step = INFINITY;
  s.limiting_axis = -1;
  for (int k = 0; k < 6; ++k) {
    if (!tolerances.half_width[k]) continue;
    // h_k / S_L from the note's units (um or arcsec per um of S_L) to SI.
    const double unit = k < 3 ? units::kUm : units::kArcsec;
    const double step =
        allowed_actuator_step(*tolerances.half_width[k], plane.h_per_S_L[k] * unit / units::kUm);
    s.allowed_step[k] = step;
    if (step < s.required_step) {
      s.required_step = step;
      s.limiting_axis = k;
    }
  }
  return s;
}

Analysis analyze(const Geometry<double>& g, const AnalysisOptions& options) {
  Analysis a;
  a.leg_lengths = leg_lengths(g, g.base_T_platform_nominal);
  a.motion_plate = analyze_plane(g, ReferencePoint::kMotionPlate);
  a.focal_plane = analyze_plane(g, ReferencePoint::kFocalPlane);
  a.forces = analyze_forces(g, options.orientations);
  const PlaneAnalysis& tolerance_plane = options.tolerances.plane == ReferencePoint::kMotionPlate
                                             ? a.motion_plate
                                         : options.tolerances.plane == ReferencePoint::kFocalPlane
                                             ? a.focal_plane
                                             : analyze_plane(g, options.tolerances.plane);
  a.steps = analyze_steps(tolerance_plane, options.tolerances);
  const bool finite = a.leg_lengths.allFinite() && a.motion_plate.inverse.allFinite() &&
                      a.focal_plane.inverse.allFinite() && a.forces.vectors.allFinite() &&
                      std::isfinite(a.forces.max_abs_per_weight);
  if (!finite) throw DesignError("the analysis produced a value that is not finite");
  return a;
}

}  // namespace hexapod
