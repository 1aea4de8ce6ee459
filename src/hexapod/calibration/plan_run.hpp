// `hexapod plan-calibration` from the request to its result: the candidate poses in a box about a
// reference point inside the motion limits (candidate_poses.hpp), the D-optimal choice of
// `poses` of them (plan.hpp), the same number drawn at random from the same candidates as a
// baseline, the directions the plan still cannot determine (null_direction.hpp) and the readings
// the nominal design gives at the planned poses. SI units.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "hexapod/calibration/candidate_poses.hpp"
#include "hexapod/calibration/measurement.hpp"
#include "hexapod/calibration/null_direction.hpp"
#include "hexapod/calibration/plan.hpp"
#include "hexapod/core/design.hpp"
#include "hexapod/core/units.hpp"

namespace hexapod {

struct CalibrationPlanRequest {
  int poses = 30;
  int candidates = 2000;          // Sobol points of the box, besides its corners and axis ends
  double translation = 20e-3;     // m, the box's +- on x, y, z (0: not moved)
  double rotation = units::kDeg;  // rad, +- on each angle (0: not turned)
  ReferencePoint about = ReferencePoint::kMotionPlate;
  std::optional<MotionLimits> limits;  // unset: the whole box
  std::uint64_t seed = 1;              // of the random baseline
  CalibrationOptions model;
};

struct CalibrationPlanRun {
  CalibrationCandidates candidates;
  CalibrationPlan plan;
  std::vector<int> random;                     // the baseline's candidates, ascending
  std::array<LegUncertainty, kLegs> baseline;  // predicted at the random poses
  double baseline_log_det = 0;                 // log_det_information(baseline)
  // The largest over the legs of (largest random sigma) / (largest planned sigma); 0 when no leg
  // has a planned sigma.
  double worst_sigma_random_over_planned = 0;
  std::array<std::vector<NullDirection>, kLegs> undetermined;  // of the plan
  std::vector<Measurement> expected;  // the nominal design's readings at the planned poses
};

// The box: +-translation on x, y, z and +-rotation on the angles, the axes with a zero range left
// out.
RangeOfMotionRequirement calibration_box(double translation, double rotation);

// `count` distinct indices below n, ascending, by a partial Fisher-Yates shuffle on
// std::mt19937_64 (whose output the standard fixes): a seed gives the same subset everywhere.
// @pre 0 <= count <= n.
std::vector<int> random_subset(int n, int count, std::uint64_t seed);

// Throws std::invalid_argument, worded for the plan, when `poses` is fewer than a leg's free
// parameters under `model` (the plan could not determine them).
void check_plan_size(int poses, const CalibrationOptions& model);

// @throws std::invalid_argument from check_plan_size first, DesignError as calibration_candidates
// (no pose left), std::invalid_argument as plan_calibration and predict_calibration (more poses
// than candidates, bad model options).
CalibrationPlanRun run_calibration_plan(const Design& nominal,
                                        const CalibrationPlanRequest& request);

}  // namespace hexapod
