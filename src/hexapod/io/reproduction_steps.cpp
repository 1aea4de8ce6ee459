#include "hexapod/io/reproduction_steps.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "hexapod/analysis/note_values.hpp"
#include "hexapod/analysis/step_rounding_statistics.hpp"
#include "hexapod/analysis/whole_steps.hpp"
#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/units.hpp"
#include "hexapod/io/format.hpp"

namespace hexapod::io {
namespace {

// The note prints the changes with two decimals, from Eq. 8's three (times 10): rounding of
// 0.005 um in each, so ours must be within 0.01 um of every one.
constexpr double kChangeTolerance = 0.01;  // um
// Lengths computed about two reference points for the same translation agree to rounding (1e-16
// m on a 1 m leg); 1 pm is far from both that and any difference of geometry.
constexpr double kSamePoint = 1e-12;  // m

LegLengthsForDisplacement example_move(const Design& design, ReferencePoint about) {
  return leg_lengths_for_displacement(design, about, Vec3<double>(10 * units::kUm, 0, 0),
                                      Vec3<double>::Zero(), false);
}

// The largest |ours - note| of the example's changes, um.
double worst_change_difference(const LegLengthsForDisplacement& ik) {
  double worst = 0;
  for (int i = 0; i < kLegs; ++i)
    worst = std::max(worst, std::abs((ik.lengths[i] - ik.nominal_lengths[i]) / units::kUm -
                                     note::kEq8ExampleDlUm[i]));
  return worst;
}

std::string motion_list(const Vec6<double>& motion) {
  std::string out;
  for (int k = 0; k < 6; ++k)
    out += std::string(k ? ", " : "") + kAxisSymbols[k] + " " +
           fixed(motion_display(k, motion[k]), 4) + " " + motion_unit(k);
  return out;
}

void example_section(std::ostringstream& out) {
  const Design d1 = note::design(1);
  constexpr ReferencePoint about = ReferencePoint::kMotionPlate;
  const LegLengthsForDisplacement ik = example_move(d1, about);
  const WholeSteps steps = whole_steps(d1.geometry, about, ik, units::kUm);
  out << "## Whole actuator steps: Section 4\n\n"
      << "The note's example after Eq. 8: dx = 10 um at the motion plate of configuration 1, "
         "exact inverse kinematics (ours), each change rounded to the nearest whole step of 1 um "
         "(`hexapod ik configs/decam-configuration-1.yaml --x 10um --step 1um`).\n\n"
      << "| leg | change, note [um] | change, ours [um] | steps, note | steps, ours |\n"
      << "|---|---|---|---|---|\n";
  for (int i = 0; i < kLegs; ++i)
    out << "| " << i + 1 << " | " << fixed(note::kEq8ExampleDlUm[i], 2) << " | "
        << fixed((ik.lengths[i] - ik.nominal_lengths[i]) / units::kUm, 4) << " | "
        << note::kEq8ExampleSteps[i] << " | " << steps.counts[i] << " |\n";
  // A pure translation moves every point of the platform alike: the reference point cannot
  // matter, only the configuration.
  double between_points = 0;
  for (const ReferencePoint p : {ReferencePoint::kCentreOfMass, ReferencePoint::kFocalPlane})
    between_points =
        std::max(between_points, (example_move(d1, p).lengths - ik.lengths).cwiseAbs().maxCoeff());
  const double worst1 = worst_change_difference(ik);
  const double worst2 = worst_change_difference(example_move(note::design(2), about));
  out << "\nOurs are within " << fixed(kChangeTolerance, 2)
      << " um of every printed change (two decimals from Eq. 8's three): largest difference "
      << fixed(worst1, 4) << " um"
      << (worst1 <= kChangeTolerance ? "" : " (NOT within the tolerance)")
      << ". Configuration 2 would give changes up to " << fixed(worst2, 2)
      << " um off. A translation moves every point of the platform alike, so the reference "
         "point does not matter: about the centre of mass or the focal plane the lengths "
      << (between_points <= kSamePoint
              ? std::string("are the same (to 1 pm).")
              : "differ by " + fixed(between_points / units::kUm, 4) + " um (NOT the same).");
  const Mat6<double> d = nominal_jacobian(d1.geometry, about).inverse();
  out << "\n\nThe rounded move leaves a pose error (forward kinematics of the rounded lengths "
         "minus the requested pose): "
      << (steps.pose_error ? motion_list(*steps.pose_error) : std::string("not computed"))
      << "; to first order, J⁻¹ (L′ − L): " << motion_list(d * (steps.lengths - ik.lengths))
      << ".\n\n";
}

void monte_carlo_section(std::ostringstream& out) {
  const StepRoundingMoves moves;
  const StepRoundingStatistics s =
      step_rounding_statistics(note::design(1), ReferencePoint::kMotionPlate, moves);
  out << "### Many moves: the rms error against the first order (Eq. 10)\n\n"
      << s.samples + s.failed << " moves (seed " << moves.seed
      << "), each of dx, dy, dz uniform in ±" << fixed(moves.max_translation / units::kUm, 0)
      << " um and θx, θy, θz in ±" << fixed(moves.max_angle / units::kArcsec, 0)
      << " arcsec about the motion plate of configuration 1, each leg's change rounded to whole "
         "steps of "
      << fixed(moves.step / units::kUm, 0) << " um and the pose error found by forward kinematics; "
      << (s.failed == 0 ? std::string("all converged")
                        : std::to_string(s.failed) + " did not converge and are left out")
      << ". First order: σ_a = √(Σ_j (J⁻¹)_aj²) S_L/√12, the rounding error of each leg uniform "
         "(variance S_L²/12) and independent. SE: the expected relative standard error of an rms "
         "over these samples, ½ √((2 + g)/N) with g the excess kurtosis of the sum of uniform "
         "errors (0.71% for a normal).\n\n"
      << "| axis | first order σ | rms of the moves | rms/σ − 1 | SE | in SEs |\n"
      << "|---|---|---|---|---|---|\n";
  double worst = 0;
  int worst_axis = 0;
  for (int k = 0; k < 6; ++k) {
    const double relative = s.rms[k] / s.first_order[k] - 1;
    const double in_se = relative / s.relative_standard_error[k];
    if (std::abs(in_se) > std::abs(worst)) {
      worst = in_se;
      worst_axis = k;
    }
    out << "| " << kAxisSymbols[k] << " | " << fixed(motion_display(k, s.first_order[k]), 4) << ' '
        << motion_unit(k) << " | " << fixed(motion_display(k, s.rms[k]), 4) << ' ' << motion_unit(k)
        << " | " << fixed(100 * relative, 2) << "% | "
        << fixed(100 * s.relative_standard_error[k], 2) << "% | " << fixed(in_se, 1) << " |\n";
  }
  const bool agree = std::abs(worst) <= kAgreementStandardErrors;
  out << "\nThe largest difference is " << fixed(std::abs(worst), 1)
      << " expected standard errors (" << kAxisSymbols[worst_axis] << "): "
      << (agree ? "the rms agrees with the first order on every axis (within "
                : "the rms does NOT agree with the first order (beyond ")
      << fixed(kAgreementStandardErrors, 0)
      << "). The note's Eq. 10 is this σ per σ_L; the first order holds because a move spans "
         "many steps, so each leg's rounding error is spread evenly over a step.\n\n";
}

}  // namespace

std::string whole_steps_markdown() {
  std::ostringstream out;
  example_section(out);
  monte_carlo_section(out);
  return out.str();
}

}  // namespace hexapod::io
