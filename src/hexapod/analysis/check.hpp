// Feasibility of a design against a requirement set (`hexapod check`; docs/check.md, "What each
// row computes"): one row per requirement with what is required, what the design achieves, the
// margin (positive = met, in the requirement's unit) and what drives it. The rows:
// resolution.<axis> (h_i = (sum_j |(J^-1)_ij|) S_L <= 2 half_width_i, note Eq. 11), load,
// range.<axis>, range.box, stroke, joint_angle, clearance, conditioning (over the range of
// motion), deflection.<axis>, correction.<axis> (Figure 8), focus_move.<axis> (Figure 9) and
// first_mode (Appendix C). Values are SI; each row names its display unit, and its detail says what
// drives it, as data (io/check_row_text.hpp puts both in words). A row that cannot be evaluated
// says why, as data: the design lacks what it needs (legs, payload mass or inertia), or (the
// range rows) another requirement already fails at the nominal pose, so no scale of the box fits.
// The verdict: pass (every row passes), fail (any fails), incomplete (none fails, some are not
// evaluated).
#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "hexapod/analysis/analysis.hpp"
#include "hexapod/analysis/elastic.hpp"
#include "hexapod/analysis/range_of_motion.hpp"
#include "hexapod/analysis/requirements.hpp"
#include "hexapod/core/design.hpp"

namespace hexapod {

enum class Sense { kAtMost, kAtLeast };

// What each kind of row reports beside its numbers: what words its requirement (the step, the
// range, the distance) and what drives its achieved value (where in the range of motion or over
// the orientations it is reached). Displacements are m, rad about the plane (zero: the nominal
// pose); axes and legs 0-based.
struct ResolutionDetail {
  int axis = 0;
  double step = 0;  // S_L, m
  // h_i / S_L where the achieved value is reached, in the note's units (um/um; arcsec/um for a
  // rotation).
  double h_per_step = 0;
  bool range_searched = false;  // false: the nominal pose only
  // Where in the range the worst exceeds the nominal pose's; unset: the nominal pose is the worst.
  std::optional<Vec6<double>> worst_at;
  double allowed_step = 0;  // m, 2 half_width_i / (h_i / S_L): the step that just meets it
};
struct LoadDetail {
  int leg = 0;
  double force_per_weight = 0;  // |F/w| of that leg, the worst over the orientations
  Vec6<double> at = Vec6<double>::Zero();
};
struct RangeDetail {
  std::optional<int> axis;  // unset: the box, all axes together
  AxisRange range;          // the axis's required range (m or rad)
  ScaleResult scale;
};
struct StrokeDetail {
  bool relative_to_nominal = false;  // the limits are changes from the nominal leg lengths
  int leg = 0;                       // the longest (Sense::kAtMost) or shortest leg
  Vec6<double> at = Vec6<double>::Zero();
};
struct JointAngleDetail {
  JointAxes axes = JointAxes::kNominalLeg;
  bool on_platform = false;  // the platform joint (false: the base joint)
  int leg = 0;
  Vec6<double> at = Vec6<double>::Zero();
};
struct ClearanceDetail {
  int leg = 0, other_leg = 0;
  Vec6<double> at = Vec6<double>::Zero();
};
struct ConditioningDetail {
  double length_scale = 0;  // m, the rotations' scale in the Jacobian
  Vec6<double> at = Vec6<double>::Zero();
};
// How a gravity deflection is held: against its limit, or corrected by an active loop within the
// range of motion or within the correction range.
enum class Correction { kNone, kWithinRange, kWithinCorrectionRange };
struct DeflectionDetail {
  int axis = 0;
  Correction correction = Correction::kNone;
  double weight = 0;            // N, the payload's
  double theta = 0, gamma = 0;  // rad, the worst orientation (gamma unwrapped)
};
struct FocusMoveDetail {
  int axis = 0;
  double distance = 0;          // m, the focus move
  double theta = 0, gamma = 0;  // rad, the worst orientation (gamma unwrapped)
};
struct JointBindingDetail {
  int leg = 0;           // the leg with the smallest one-step force
  double step = 0;       // m, the actuator step S_L
  double stiffness = 0;  // N/m, that leg's 1 / c_i
  double lever_arm = 0;  // m, when the breakaway was given as a torque; else 0
};
struct FirstModeDetail {
  std::string mode;  // the mode's name (core describe_mode)
  InertiaSource inertia;
};
using CheckDetail =
    std::variant<ResolutionDetail, LoadDetail, RangeDetail, StrokeDetail, JointAngleDetail,
                 ClearanceDetail, ConditioningDetail, DeflectionDetail, FocusMoveDetail,
                 FirstModeDetail, JointBindingDetail>;

enum class CheckStatus { kPass, kFail, kNotEvaluated };

// Design data a requirement needs.
enum class DesignDatum { kLegs, kPayloadMass, kPayloadInertia };
struct MissingDesignData {
  DesignDatum datum;  // the first the design lacks
};
// The range rows when a limit of the box fails at the nominal pose (scale 0 for every box).
struct FailsAtNominalPose {
  MotionConstraint constraint;
  std::string requirement_id;  // the row of that limit: "load", "clearance", ...
};
using NotEvaluatedCause = std::variant<MissingDesignData, FailsAtNominalPose>;

struct CheckRow {
  std::string id;  // "resolution.theta_x", "range.box", ...
  Provenance provenance;
  Sense sense;
  double required;                 // SI
  std::optional<double> achieved;  // SI; unset when not evaluated
  std::optional<double> margin;  // SI, > 0 when met: required - achieved (at most), achieved - req.
  CheckStatus status;
  std::optional<NotEvaluatedCause> not_evaluated_because;  // set exactly when not evaluated
  std::string unit;  // the display unit: "um", "arcsec", "mm", "deg", "N", "Hz", "" (a ratio)
  double unit_si;    // the display unit in SI (1e-6 for um)
  CheckDetail detail;
};

struct CheckOptions {
  RangeOptions range;
};

enum class CheckVerdict { kPass, kFail, kIncomplete };

struct CheckResult {
  std::string design_name;
  std::string requirements_name;
  ReferencePoint plane;
  std::vector<CheckRow> rows;
  CheckVerdict verdict;
  Analysis nominal;
  std::optional<RangeOfMotionAnalysis> range;
  ElasticAnalysis elastic;
};

// Rows whose design data is missing are not evaluated (the rest are). Throws DesignError when the
// geometry is singular.
CheckResult run_check(const Design& design, const Requirements& requirements,
                      const CheckOptions& options = {});

}  // namespace hexapod
