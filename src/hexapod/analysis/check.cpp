#include "hexapod/analysis/check.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <utility>

#include "hexapod/analysis/errors.hpp"
#include "hexapod/core/resolution.hpp"
#include "hexapod/core/units.hpp"

namespace hexapod {
namespace {

struct DisplayUnit {
  const char* name;
  double si;
};

constexpr DisplayUnit kUm{"um", units::kUm};
constexpr DisplayUnit kMm{"mm", units::kMm};
constexpr DisplayUnit kArcsec{"arcsec", units::kArcsec};
constexpr DisplayUnit kDeg{"deg", units::kDeg};
constexpr DisplayUnit kNewton{"N", 1};
constexpr DisplayUnit kHz{"Hz", 1};
constexpr DisplayUnit kRatio{"", 1};

DisplayUnit fine_unit(int axis) { return axis < 3 ? kUm : kArcsec; }
DisplayUnit coarse_unit(int axis) { return axis < 3 ? kMm : kArcsec; }

CheckRow make_row(std::string id, const Provenance& provenance, Sense sense, double required,
                  double achieved, DisplayUnit unit, CheckDetail detail) {
  const double margin = sense == Sense::kAtMost ? required - achieved : achieved - required;
  return {std::move(id),
          provenance,
          sense,
          required,
          achieved,
          margin,
          margin >= 0 ? CheckStatus::kPass : CheckStatus::kFail,
          std::nullopt,
          unit.name,
          unit.si,
          std::move(detail)};
}

CheckRow not_evaluated_row(std::string id, const Provenance& provenance, Sense sense,
                           double required, DisplayUnit unit, CheckDetail detail,
                           NotEvaluatedCause cause) {
  return {std::move(id),
          provenance,
          sense,
          required,
          std::nullopt,
          std::nullopt,
          CheckStatus::kNotEvaluated,
          std::move(cause),
          unit.name,
          unit.si,
          std::move(detail)};
}

// The first of `needs` the design lacks.
std::optional<DesignDatum> first_missing(const Design& design,
                                         std::initializer_list<DesignDatum> needs) {
  for (const DesignDatum d : needs) {
    const bool present = d == DesignDatum::kLegs          ? design.legs.has_value()
                         : d == DesignDatum::kPayloadMass ? design.payload.mass.has_value()
                                                          : payload_inertia(design).has_value();
    if (!present) return d;
  }
  return std::nullopt;
}

// The requirement row of a limit of the range of motion.
const char* requirement_of(MotionConstraint c) {
  switch (c) {
    case MotionConstraint::kStroke:
      return "stroke";
    case MotionConstraint::kJointAngle:
      return "joint_angle";
    case MotionConstraint::kClearance:
      return "clearance";
    case MotionConstraint::kConditioning:
      return "conditioning";
    case MotionConstraint::kLoad:
      return "load";
  }
  return "";
}

void add_resolution_rows(const Requirements& req, const CheckResult& r,
                         std::vector<CheckRow>* rows) {
  if (!req.actuator || !req.actuator->step || !req.tolerances) return;
  const double step = *req.actuator->step;
  for (int k = 0; k < 6; ++k) {
    const std::optional<double>& half = req.tolerances->half_width[k];
    if (!half) continue;
    ResolutionDetail detail;
    detail.axis = k;
    detail.step = step;
    detail.h_per_step = r.nominal.steps.h_per_S_L[k];  // note units at the plane
    detail.range_searched = r.range.has_value();
    // In SI: translation m per m, rotation rad per m (the note's units divided by its factor).
    const double to_si = k < 3 ? 1.0 : units::kArcsec / units::kUm;
    double h_per_step = detail.h_per_step * to_si;
    if (r.range) {
      const MotionExtreme& worst = r.range->h_per_S_L[k];
      if (worst.value > h_per_step) {
        h_per_step = worst.value;
        detail.h_per_step = worst.value / to_si;
        detail.worst_at = worst.displacement;
      }
    }
    detail.allowed_step = allowed_actuator_step(*half, h_per_step);
    rows->push_back(make_row("resolution." + std::string(kAxisNames[k]), req.tolerances->provenance,
                             Sense::kAtMost, 2 * *half, h_per_step * step, fine_unit(k), detail));
  }
}

void add_load_row(const Requirements& req, const CheckResult& r, std::optional<double> weight,
                  std::vector<CheckRow>* rows) {
  if (!req.actuator || !req.actuator->load_rating) return;
  LoadDetail detail{r.nominal.forces.worst_leg, r.nominal.forces.max_abs_per_weight,
                    Vec6<double>::Zero()};
  if (!weight) {
    rows->push_back(not_evaluated_row("load", req.actuator->provenance, Sense::kAtMost,
                                      *req.actuator->load_rating, kNewton, detail,
                                      MissingDesignData{DesignDatum::kPayloadMass}));
    return;
  }
  if (r.range && r.range->force_per_weight.value > detail.force_per_weight) {
    detail.force_per_weight = r.range->force_per_weight.value;
    detail.leg = r.range->force_per_weight.index;
    detail.at = r.range->force_per_weight.displacement;
  }
  rows->push_back(make_row("load", req.actuator->provenance, Sense::kAtMost,
                           *req.actuator->load_rating, *weight * detail.force_per_weight, kNewton,
                           detail));
}

// Not evaluated when a limit fails at the nominal pose (no scale fits: the cause is that limit's
// row), or when the box's limits need data the design lacks (`missing`).
void add_range_rows(const Requirements& req, const RangeOfMotionAnalysis& a,
                    std::optional<DesignDatum> missing, std::vector<CheckRow>* rows) {
  const Provenance& p = req.range_of_motion->provenance;
  std::optional<NotEvaluatedCause> cause;
  if (missing)
    cause = MissingDesignData{*missing};
  else if (a.box_scale.fails_at_nominal)
    cause = FailsAtNominalPose{a.box_scale.binding, requirement_of(a.box_scale.binding)};
  const auto add = [&](std::string id, const ScaleResult& scale, RangeDetail detail) {
    rows->push_back(cause ? not_evaluated_row(std::move(id), p, Sense::kAtLeast, 1, kRatio,
                                              std::move(detail), *cause)
                          : make_row(std::move(id), p, Sense::kAtLeast, 1, scale.scale, kRatio,
                                     std::move(detail)));
  };
  for (int k = 0; k < 6; ++k) {
    if (!a.axis_scale[k]) continue;
    add("range." + std::string(kAxisNames[k]), *a.axis_scale[k],
        RangeDetail{k, *a.box.axes[k], *a.axis_scale[k]});
  }
  add("range.box", a.box_scale, RangeDetail{std::nullopt, {}, a.box_scale});
}

void add_stroke_row(const Requirements& req, const MotionLimits& limits,
                    const RangeOfMotionAnalysis& a, const Vec6<double>& nominal,
                    std::vector<CheckRow>* rows) {
  if (!req.stroke) return;
  // The side and leg with the least margin: required is that limit, achieved that extreme.
  double best = INFINITY, required = 0, achieved = 0;
  Sense sense = Sense::kAtMost;
  StrokeDetail detail;
  detail.relative_to_nominal = req.stroke->relative_to_nominal;
  for (int i = 0; i < kLegs; ++i) {
    const double base = detail.relative_to_nominal ? nominal[i] : 0.0;
    const double up = (*limits.length_max)[i] - a.length_max[i].value;
    const double down = a.length_min[i].value - (*limits.length_min)[i];
    if (up < best) {
      best = up;
      sense = Sense::kAtMost;
      required = (*limits.length_max)[i] - base;
      achieved = a.length_max[i].value - base;
      detail.leg = i;
      detail.at = a.length_max[i].displacement;
    }
    if (down < best) {
      best = down;
      sense = Sense::kAtLeast;
      required = (*limits.length_min)[i] - base;
      achieved = a.length_min[i].value - base;
      detail.leg = i;
      detail.at = a.length_min[i].displacement;
    }
  }
  rows->push_back(
      make_row("stroke", req.stroke->provenance, sense, required, achieved, kMm, detail));
}

void add_motion_rows(const Requirements& req, const RangeOfMotionAnalysis& a,
                     std::vector<CheckRow>* rows) {
  if (req.joint_cone)
    rows->push_back(make_row("joint_angle", req.joint_cone->provenance, Sense::kAtMost,
                             req.joint_cone->half_angle, a.joint_angle.value, kDeg,
                             JointAngleDetail{req.joint_cone->axes, a.joint_angle_on_platform,
                                              a.joint_angle.index, a.joint_angle.displacement}));
  if (req.clearance)
    rows->push_back(make_row("clearance", req.clearance->provenance, Sense::kAtLeast,
                             req.clearance->min_gap, a.gap.value, kMm,
                             ClearanceDetail{a.gap.index, a.gap_other_leg, a.gap.displacement}));
}

void add_conditioning_row(const Requirements& req, const MotionLimits& limits, const CheckResult& r,
                          double nominal_condition, std::vector<CheckRow>* rows) {
  if (!req.conditioning) return;
  double condition = nominal_condition;
  ConditioningDetail detail{limits.length_scale, Vec6<double>::Zero()};
  if (r.range && r.range->condition.value > condition) {
    condition = r.range->condition.value;
    detail.at = r.range->condition.displacement;
  }
  rows->push_back(make_row("conditioning", req.conditioning->provenance, Sense::kAtMost,
                           req.conditioning->max_condition, condition, kRatio, detail));
}

void add_deflection_rows(const Requirements& req, const Design& design, const CheckResult& r,
                         std::vector<CheckRow>* rows) {
  if (!req.deflection) return;
  const DeflectionRequirement& d = *req.deflection;
  const std::optional<DesignDatum> missing =
      first_missing(design, {DesignDatum::kLegs, DesignDatum::kPayloadMass});
  const AxisValues limits = deflection_limits(req);
  for (int k = 0; k < 6; ++k) {
    const std::optional<double>& limit = limits[k];
    if (!limit) continue;
    const Correction correction = !d.corrected ? Correction::kNone
                                  : d.limit[k] ? Correction::kWithinCorrectionRange
                                               : Correction::kWithinRange;
    std::string id = (d.corrected ? "correction." : "deflection.") + std::string(kAxisNames[k]);
    const DisplayUnit unit = d.corrected ? coarse_unit(k) : fine_unit(k);
    if (missing) {
      rows->push_back(not_evaluated_row(std::move(id), d.provenance, Sense::kAtMost, *limit, unit,
                                        DeflectionDetail{k, correction, 0, 0, 0},
                                        MissingDesignData{*missing}));
      continue;
    }
    const DeflectionAnalysis& g = r.elastic.gravity.value();
    const AxisExtremes<double>& e = g.from_alignment[k];
    const bool at_max = e.max.value >= -e.min.value;
    const OrientationExtremum<double>& worst = at_max ? e.max : e.min;
    rows->push_back(make_row(std::move(id), d.provenance, Sense::kAtMost, *limit, e.max_abs, unit,
                             DeflectionDetail{k, correction, g.weight, worst.theta, worst.gamma}));
  }
}

void add_focus_rows(const Requirements& req, const Design& design, const CheckResult& r,
                    std::vector<CheckRow>* rows) {
  if (!req.focus_move) return;
  const FocusMoveRequirement& f = *req.focus_move;
  const std::optional<DesignDatum> missing =
      first_missing(design, {DesignDatum::kLegs, DesignDatum::kPayloadMass});
  const AxisValues limits = focus_move_limits(req);
  for (int k = 0; k < 6; ++k) {
    const std::optional<double>& limit = limits[k];
    if (!limit) continue;
    const Provenance& provenance = f.limit[k] ? f.provenance : req.tolerances->provenance;
    std::string id = "focus_move." + std::string(kAxisNames[k]);
    if (missing) {
      rows->push_back(not_evaluated_row(std::move(id), provenance, Sense::kAtMost, *limit,
                                        fine_unit(k), FocusMoveDetail{k, f.distance, 0, 0},
                                        MissingDesignData{*missing}));
      continue;
    }
    const AxisExtremes<double>& e = r.elastic.focus_move.value().absolute[k];
    const OrientationExtremum<double>& worst = e.max.value >= -e.min.value ? e.max : e.min;
    rows->push_back(make_row(std::move(id), provenance, Sense::kAtMost, *limit, e.max_abs,
                             fine_unit(k),
                             FocusMoveDetail{k, f.distance, worst.theta, worst.gamma}));
  }
}

// The smallest one-step force S_L / c_i over the legs against the joints' breakaway force.
void add_binding_row(const Requirements& req, const CheckResult& r, std::vector<CheckRow>* rows) {
  if (!req.joint_binding) return;
  const JointBindingRequirement& b = *req.joint_binding;
  JointBindingDetail detail{0, *req.actuator->step, 0, b.lever_arm.value_or(0)};
  if (!r.elastic.one_step_forces) {
    rows->push_back(not_evaluated_row("joint_binding", b.provenance, Sense::kAtLeast,
                                      b.breakaway_force, kNewton, detail,
                                      MissingDesignData{DesignDatum::kLegs}));
    return;
  }
  const Vec6<double>& forces = *r.elastic.one_step_forces;
  forces.minCoeff(&detail.leg);
  detail.stiffness = 1 / (*r.elastic.compliances)[detail.leg];
  rows->push_back(make_row("joint_binding", b.provenance, Sense::kAtLeast, b.breakaway_force,
                           forces[detail.leg], kNewton, detail));
}

void add_mode_row(const Requirements& req, const Design& design, const CheckResult& r,
                  std::vector<CheckRow>* rows) {
  if (!req.first_mode) return;
  if (const std::optional<DesignDatum> missing = first_missing(
          design, {DesignDatum::kLegs, DesignDatum::kPayloadMass, DesignDatum::kPayloadInertia})) {
    rows->push_back(not_evaluated_row(
        "first_mode", req.first_mode->provenance, Sense::kAtLeast, req.first_mode->min_frequency,
        kHz, FirstModeDetail{"", InertiaSource{}}, MissingDesignData{*missing}));
    return;
  }
  const ModalAnalysis& m = r.elastic.modal.value();
  rows->push_back(make_row("first_mode", req.first_mode->provenance, Sense::kAtLeast,
                           req.first_mode->min_frequency, m.modes.frequencies_hz[0], kHz,
                           FirstModeDetail{m.descriptions[0].name, m.inertia_source}));
}

}  // namespace

CheckResult run_check(const Design& design, const Requirements& req, const CheckOptions& options) {
  CheckResult r;
  r.design_name = design.name;
  r.requirements_name = req.name;
  r.plane = req.plane;

  AnalysisOptions analysis_options;
  analysis_options.orientations = req.orientations.range;
  analysis_options.tolerances.plane = req.plane;
  if (req.tolerances) analysis_options.tolerances.half_width = req.tolerances->half_width;
  r.nominal = analyze(design.geometry, analysis_options);

  // The load rating needs the payload's weight; without it the load and the range rows (whose
  // limits include the load) are not evaluated, the rest are.
  const bool load_unknown = req.actuator && req.actuator->load_rating && !design.payload.mass;
  Requirements evaluable = req;
  if (load_unknown) evaluable.actuator->load_rating.reset();
  const MotionLimits limits = motion_limits(design.geometry, evaluable, design.payload.mass);
  const MotionEvaluator evaluator(design.geometry, req.plane, limits);
  const PoseEvaluation nominal_pose = evaluator.evaluate(Vec6<double>::Zero());
  if (req.range_of_motion)
    r.range = analyze_range_of_motion(evaluator, *req.range_of_motion, req.plane, options.range);

  if (req.deflection || req.focus_move || req.first_mode || req.joint_binding) {
    ElasticOptions elastic;
    if (req.actuator && req.actuator->step) elastic.actuator_step = *req.actuator->step;
    elastic.orientations = req.orientations.range;
    elastic.plane = req.plane;
    if (req.focus_move) elastic.focus_move = req.focus_move->distance;
    if (req.deflection) {
      elastic.aligned_theta = req.deflection->aligned_theta;
      elastic.aligned_gamma = req.deflection->aligned_gamma;
    }
    r.elastic = analyze_elastic(design, elastic);
  }

  add_resolution_rows(req, r, &r.rows);
  add_load_row(req, r, design.payload.mass ? std::optional<double>(limits.weight) : std::nullopt,
               &r.rows);
  if (r.range) {
    add_range_rows(
        req, *r.range,
        load_unknown ? std::optional<DesignDatum>(DesignDatum::kPayloadMass) : std::nullopt,
        &r.rows);
    add_stroke_row(req, limits, *r.range, nominal_pose.leg_lengths, &r.rows);
    add_motion_rows(req, *r.range, &r.rows);
  }
  add_conditioning_row(req, limits, r, nominal_pose.condition, &r.rows);
  add_deflection_rows(req, design, r, &r.rows);
  add_focus_rows(req, design, r, &r.rows);
  add_mode_row(req, design, r, &r.rows);
  add_binding_row(req, r, &r.rows);
  const auto any = [&](CheckStatus status) {
    return std::any_of(r.rows.begin(), r.rows.end(),
                       [&](const CheckRow& row) { return row.status == status; });
  };
  r.verdict = any(CheckStatus::kFail)           ? CheckVerdict::kFail
              : any(CheckStatus::kNotEvaluated) ? CheckVerdict::kIncomplete
                                                : CheckVerdict::kPass;
  for (const CheckRow& row : r.rows) {
    if (!std::isfinite(row.required) || (row.achieved && !std::isfinite(*row.achieved)))
      throw DesignError("requirement " + row.id + " evaluated to a non-finite value");
  }
  return r;
}

}  // namespace hexapod
