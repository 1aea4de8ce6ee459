// The entries of term_family.hpp, one per group of pieces, in TermGroup order: name, what the
// group needs, what it takes into the setup, its bounds (a constraint family's, after the scaling
// its pieces have), its piece labels and its evaluation. The math is in design_terms.hpp.
#pragma once

#include <array>
#include <limits>

#include "hexapod/analysis/elastic.hpp"
#include "hexapod/core/units.hpp"
#include "hexapod/design/deflection_pieces.hpp"
#include "hexapod/design/term_family.hpp"
#include "hexapod/design/term_labels.hpp"
#include "hexapod/design/term_pieces.hpp"

namespace hexapod {

namespace detail {

inline constexpr double kNoBound = std::numeric_limits<double>::infinity();

inline PieceBounds at_most_one(const TermSetup&, int) { return {-kNoBound, 1}; }

inline void take_nothing(const Design&, const Requirements&, TermSetup*) {}

inline void take_tolerances(const Design&, const Requirements& r, TermSetup* s) {
  s->half_width = r.tolerances->half_width;
}

inline void take_stroke(const Design&, const Requirements& r, TermSetup* s) {
  s->stroke = r.stroke;
}

inline void take_dynamics(const Design& d, const Requirements&, TermSetup* s) {
  s->mass = *d.payload.mass;
  s->inertia_cm = payload_inertia(d)->first;
  s->legs = *d.legs;
}

// The payload's weight and the legs' compliances: what a gravity deflection needs.
inline void take_elastic(const Design& d, const Requirements&, TermSetup* s) {
  s->weight = *d.payload.mass * units::kStandardGravity;
  s->legs = *d.legs;
}

inline void take_deflection_limits(const Design& d, const Requirements& r, TermSetup* s) {
  take_elastic(d, r, s);
  s->deflection_limit = deflection_limits(r);
}

inline void take_focus_move(const Design& d, const Requirements& r, TermSetup* s) {
  take_elastic(d, r, s);
  if (r.focus_move) s->focus_distance = r.focus_move->distance;
  s->focus_limit = focus_move_limits(r);
}

inline void take_condition_length(const Design&, const Requirements& r, TermSetup* s) {
  if (r.conditioning) s->condition_length = r.conditioning->length_scale;
}

}  // namespace detail

template <typename T>
const std::array<TermFamily<T>, kTermGroups>& term_families() {
  using D = TermDatum;
  using detail::kNoBound;
  static const std::array<TermFamily<T>, kTermGroups> families = {{
      {.group = TermGroup::kForcePerWeight,
       .name = metric_info(Metric::kMaxForcePerWeight).name.c_str(),
       .metric = Metric::kMaxForcePerWeight,
       .needs = {},
       .poses = TermPoses::kNominal,
       .fill = detail::take_nothing,
       .bounds = nullptr,
       .label = leg_label,
       .evaluate = force_per_weight_pieces<T>},
      {.group = TermGroup::kAllowedStep,
       .name = metric_info(Metric::kAllowedStep).name.c_str(),
       .metric = Metric::kAllowedStep,
       .needs = {D::kTolerances},
       .poses = TermPoses::kEvery,
       .fill = detail::take_tolerances,
       .bounds = nullptr,
       .label = axis_pose_label,
       .evaluate = allowed_step_pieces<T>},
      {.group = TermGroup::kFrequency,
       .name = metric_info(Metric::kFirstMode).name.c_str(),
       .metric = Metric::kFirstMode,
       .needs = {D::kPayloadMass, D::kPayloadInertia, D::kLegs},
       .poses = TermPoses::kNominal,
       .fill = detail::take_dynamics,
       .bounds = nullptr,
       .label = mode_label,
       .evaluate = frequency_pieces<T>},
      {.group = TermGroup::kStrokeUse,
       .name = metric_info(Metric::kStrokeUse).name.c_str(),
       .metric = Metric::kStrokeUse,
       .needs = {D::kStroke, D::kRangeOfMotion},
       .poses = TermPoses::kAwayFromNominal,
       .fill = detail::take_stroke,
       .bounds = nullptr,
       .label = stroke_use_label,
       .evaluate = stroke_use_pieces<T>},
      {.group = TermGroup::kIsotropyDefect,
       .name = metric_info(Metric::kIsotropyDefect).name.c_str(),
       .metric = Metric::kIsotropyDefect,
       .needs = {},
       .poses = TermPoses::kNominal,
       .fill = detail::take_nothing,
       .bounds = nullptr,
       .label = nominal_label,
       .evaluate = isotropy_defect_pieces<T>},
      {.group = TermGroup::kResolution,
       .name = "resolution",
       .constraint = ConstraintFamily::kResolution,
       .needs = {D::kTolerances, D::kActuatorStep},
       .poses = TermPoses::kEvery,
       .fill =
           [](const Design& d, const Requirements& r, TermSetup* s) {
             detail::take_tolerances(d, r, s);
             s->step = *r.actuator->step;
           },
       .bounds = detail::at_most_one,
       .label = axis_pose_label,
       .evaluate = resolution_pieces<T>,
       .part_of = toleranced_axis_part},
      {.group = TermGroup::kLoad,
       .name = "load",
       .constraint = ConstraintFamily::kLoad,
       .needs = {D::kLoadRating, D::kPayloadMass},
       .poses = TermPoses::kEvery,
       .fill =
           [](const Design& d, const Requirements& r, TermSetup* s) {
             s->load_rating = *r.actuator->load_rating;
             s->weight = *d.payload.mass * units::kStandardGravity;
           },
       .bounds = detail::at_most_one,
       .label = leg_pose_label,
       .evaluate = load_pieces<T>},
      {.group = TermGroup::kStroke,
       .name = "stroke",
       .constraint = ConstraintFamily::kStroke,
       .needs = {D::kStroke, D::kRangeOfMotion},
       .poses = TermPoses::kEvery,
       .fill = detail::take_stroke,
       .bounds =
           [](const TermSetup& s, int q) {
             const int leg = q % kLegs;
             const double span = s.stroke->max[leg] - s.stroke->min[leg];
             return PieceBounds{s.stroke->min[leg] / span, s.stroke->max[leg] / span};
           },
       .label = leg_pose_label,
       .evaluate = stroke_pieces<T>},
      {.group = TermGroup::kJointAngle,
       .name = "joint_angle",
       .constraint = ConstraintFamily::kJointAngle,
       .needs = {D::kJointCone, D::kRangeOfMotion},
       .poses = TermPoses::kEvery,
       .fill =
           [](const Design&, const Requirements& r, TermSetup* s) {
             s->cone_half_angle = r.joint_cone->half_angle;
             s->joint_axes = r.joint_cone->axes;
           },
       .bounds = detail::at_most_one,
       .label = joint_pose_label,
       .evaluate = joint_angle_pieces<T>},
      {.group = TermGroup::kClearance,
       .name = "clearance",
       .constraint = ConstraintFamily::kClearance,
       .needs = {D::kClearance, D::kRangeOfMotion},
       .poses = TermPoses::kEvery,
       .fill =
           [](const Design&, const Requirements& r, TermSetup* s) {
             s->leg_diameter = r.clearance->leg_diameter;
             s->min_gap = r.clearance->min_gap;
           },
       .bounds =
           [](const TermSetup& s, int) {
             double mean_diameter = 0;
             for (double d : s.leg_diameter) mean_diameter += d / kLegs;
             return PieceBounds{s.min_gap / mean_diameter, kNoBound};
           },
       .label = leg_pair_pose_label,
       .evaluate = clearance_pieces<T>},
      {.group = TermGroup::kConditioning,
       .name = "conditioning",
       .constraint = ConstraintFamily::kConditioning,
       .needs = {D::kConditioning},
       .poses = TermPoses::kEvery,
       .fill =
           [](const Design&, const Requirements& r, TermSetup* s) {
             s->max_condition = r.conditioning->max_condition;
             s->condition_length = r.conditioning->length_scale;
           },
       .bounds = detail::at_most_one,
       .label = pose_only_label,
       .evaluate = conditioning_pieces<T>},
      {.group = TermGroup::kFirstMode,
       .name = "first_mode",
       .constraint = ConstraintFamily::kFirstMode,
       .needs = {D::kFirstMode, D::kPayloadMass, D::kPayloadInertia, D::kLegs},
       .poses = TermPoses::kNominal,
       .fill =
           [](const Design& d, const Requirements& r, TermSetup* s) {
             detail::take_dynamics(d, r, s);
             s->min_frequency = r.first_mode->min_frequency;
           },
       .bounds =
           [](const TermSetup&, int) {
             return PieceBounds{1, kNoBound};
           },
       .label = mode_label,
       .evaluate = first_mode_pieces<T>,
       .part_of = mode_part},
      {.group = TermGroup::kMaxDeflection,
       .name = metric_info(Metric::kMaxDeflection).name.c_str(),
       .metric = Metric::kMaxDeflection,
       .needs = {D::kPayloadMass, D::kLegs},
       .poses = TermPoses::kNominal,
       .fill = detail::take_elastic,
       .bounds = nullptr,
       .label = measure_label,
       .evaluate = max_deflection_pieces<T>},
      {.group = TermGroup::kFocusMoveChange,
       .name = metric_info(Metric::kFocusMoveChange).name.c_str(),
       .metric = Metric::kFocusMoveChange,
       .needs = {D::kPayloadMass, D::kLegs},
       .poses = TermPoses::kNominal,
       .fill = detail::take_focus_move,
       .bounds = nullptr,
       .label = measure_label,
       .evaluate = focus_move_change_pieces<T>},
      {.group = TermGroup::kConditionNumber,
       .name = metric_info(Metric::kConditioning).name.c_str(),
       .metric = Metric::kConditioning,
       .needs = {},
       .poses = TermPoses::kEvery,
       .fill = detail::take_condition_length,
       .bounds = nullptr,
       .label = pose_only_label,
       .evaluate = condition_number_pieces<T>},
      {.group = TermGroup::kDeflection,
       .name = "deflection",
       .constraint = ConstraintFamily::kDeflection,
       .needs = {D::kUncorrectedDeflection, D::kPayloadMass, D::kLegs},
       .poses = TermPoses::kNominal,
       .fill = detail::take_deflection_limits,
       .bounds = detail::at_most_one,
       .label = deflection_label,
       .evaluate = deflection_limit_pieces<T>},
      {.group = TermGroup::kCorrection,
       .name = "correction",
       .constraint = ConstraintFamily::kCorrection,
       .needs = {D::kCorrectedDeflection, D::kPayloadMass, D::kLegs},
       .poses = TermPoses::kNominal,
       .fill = detail::take_deflection_limits,
       .bounds = detail::at_most_one,
       .label = deflection_label,
       .evaluate = deflection_limit_pieces<T>},
      {.group = TermGroup::kFocusMove,
       .name = "focus_move",
       .constraint = ConstraintFamily::kFocusMove,
       .needs = {D::kFocusMove, D::kPayloadMass, D::kLegs},
       .poses = TermPoses::kNominal,
       .fill = detail::take_focus_move,
       .bounds = detail::at_most_one,
       .label = focus_move_label,
       .evaluate = focus_move_pieces<T>},
      {.group = TermGroup::kHPerStep,
       .name = "h_per_S_L",
       .metric = Metric::h_per_step(kWhole),
       .needs = {},
       .poses = TermPoses::kEvery,
       .fill = detail::take_nothing,
       .bounds = nullptr,
       .label = every_axis_pose_label,
       .evaluate = h_per_step_pieces<T>,
       .part_of = every_axis_part},
      {.group = TermGroup::kSigmaPerStep,
       .name = "sigma_per_sigma_L",
       .metric = Metric::sigma_per_step(kWhole),
       .needs = {},
       .poses = TermPoses::kEvery,
       .fill = detail::take_nothing,
       .bounds = nullptr,
       .label = every_axis_pose_label,
       .evaluate = sigma_per_step_pieces<T>,
       .part_of = every_axis_part},
      {.group = TermGroup::kModeFrequency,
       .name = "mode_frequency",
       .metric = Metric::mode_frequency(kWhole),
       .needs = {D::kPayloadMass, D::kPayloadInertia, D::kLegs},
       .poses = TermPoses::kNominal,
       .fill = detail::take_dynamics,
       .bounds = nullptr,
       .label = mode_label,
       .evaluate = frequency_pieces<T>,
       .part_of = mode_part},
      {.group = TermGroup::kModeSpacing,
       .name = metric_info(Metric::kModeSpacing).name.c_str(),
       .metric = Metric::kModeSpacing,
       .needs = {D::kPayloadMass, D::kPayloadInertia, D::kLegs},
       .poses = TermPoses::kNominal,
       .fill = detail::take_dynamics,
       .bounds = nullptr,
       .label = mode_gap_label,
       .evaluate = mode_spacing_pieces<T>},
      {.group = TermGroup::kMaxLegLength,
       .name = metric_info(Metric::kMaxLegLength).name.c_str(),
       .metric = Metric::kMaxLegLength,
       .needs = {},
       .poses = TermPoses::kEvery,
       .fill = detail::take_nothing,
       .bounds = nullptr,
       .label = leg_pose_label,
       .evaluate = leg_length_pieces<T>},
  }};
  return families;
}

extern template const std::array<TermFamily<double>, kTermGroups>& term_families<double>();

}  // namespace hexapod
