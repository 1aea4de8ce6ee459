#include "hexapod/io/requirements_loader.hpp"

#include <algorithm>
#include <array>
#include <optional>
#include <string_view>
#include <vector>

#include "hexapod/analysis/analysis.hpp"
#include "hexapod/core/units.hpp"
#include "hexapod/io/format.hpp"
#include "hexapod/io/input_file.hpp"
#include "hexapod/io/quoted.hpp"
#include "hexapod/io/yaml_document.hpp"

namespace hexapod::io {
namespace {

constexpr std::string_view kAxisKeys[] = {"source", "basis",   "x",       "y",
                                          "z",      "theta_x", "theta_y", "theta_z"};
constexpr std::string_view kLimitKeys[] = {"x", "y", "z", "theta_x", "theta_y", "theta_z"};
constexpr std::string_view kOrientationKeys[] = {"source", "basis", "zenith_angle", "rotation"};
constexpr std::string_view kActuatorKeys[] = {"source", "basis", "step", "load_rating"};
constexpr std::string_view kStrokeKeys[] = {"source", "basis", "change", "length"};
constexpr std::string_view kConeKeys[] = {"source", "basis", "half_angle", "axes"};
constexpr std::string_view kClearanceKeys[] = {"source", "basis", "leg_diameter", "min_gap"};
constexpr std::string_view kConditioningKeys[] = {"source", "basis", "max_condition",
                                                  "length_scale"};
constexpr std::string_view kDeflectionKeys[] = {"source", "basis", "max", "corrected",
                                                "aligned_at"};
constexpr std::string_view kFocusKeys[] = {"source", "basis", "distance", "max"};
constexpr std::string_view kModeKeys[] = {"source", "basis", "min_frequency"};
constexpr std::string_view kBindingKeys[] = {"source", "basis", "breakaway_force",
                                             "breakaway_torque", "lever_arm"};
constexpr std::string_view kSourceKinds[] = {"rfi", "spec", "note", "assumption"};  // SourceKind
constexpr std::string_view kPlanes[] = {"motion_plate", "centre_of_mass", "focal_plane"};
constexpr std::string_view kAxesConventions[] = {"nominal_leg", "plate_normal"};

// Whether any axis has a value (AxisValues, or the axis ranges of a box).
template <typename Axes>
bool any_axis(const Axes& axes) {
  return std::any_of(axes.begin(), axes.end(), [](const auto& a) { return a.has_value(); });
}

Dimension axis_dimension(int axis) { return axis < 3 ? Dimension::kLength : Dimension::kAngle; }

// One of `names`, as its index; in any case of its letters when `any_case` (a source kind, which
// the reports print as "RFI").
int read_choice(const Document& doc, const Value& value, Keys names, std::string_view what,
                bool any_case = false) {
  const std::string text = read_text(doc, value);
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == text || (any_case && equal_ignoring_case(names[i], text)))
      return static_cast<int>(i);
  }
  doc.fail(value.place,
           "unknown " + std::string(what) + " " + quote_value(text) + " (" + join(names) + ")");
}

double read_nonnegative(const Document& doc, const Value& value, Dimension dimension) {
  const double si = read_quantity(doc, value, dimension);
  if (!(si >= 0)) doc.fail(value.place, "must not be negative, got " + describe(value.node));
  return si;
}

// The block's mapping, checked, with its provenance: where the values come from and why.
Mapping read_block(const Document& doc, const Value& value, Keys keys, Provenance* provenance) {
  Mapping block(doc, value);
  block.check_known(keys);
  const Value source = block.required("source");
  provenance->kind =
      static_cast<SourceKind>(read_choice(doc, source, kSourceKinds, "source", true));
  const Value basis = block.required("basis");
  provenance->basis = read_text(doc, basis);
  if (trim(provenance->basis).empty())
    doc.fail(basis.place, "must not be empty: say where the values come from or why");
  return block;
}

// [min, max] with min < max.
std::array<double, 2> read_interval(const Document& doc, const Value& value, Dimension dimension) {
  const std::array<double, 2> range =
      read_quantities<2>(doc, value, dimension, "values [min, max]");
  if (!(range[0] < range[1]))
    doc.fail(value.place, "expected min < max, got " + describe(value.node[0]) + " and " +
                              describe(value.node[1]));
  return range;
}

// Per-axis positive limits in a mapping with the axis keys (x: 25 um, theta_x: 1 arcsec).
AxisValues read_axis_limits(const Document& doc, const Mapping& map) {
  AxisValues values;
  for (int k = 0; k < 6; ++k) {
    if (const std::optional<Value> v = map.optional(kAxisNames[k]))
      values[k] = read_positive(doc, *v, axis_dimension(k));
  }
  return values;
}

AxisValues read_limit_mapping(const Document& doc, const Value& value) {
  const Mapping map(doc, value);
  map.check_known(kLimitKeys);
  const AxisValues values = read_axis_limits(doc, map);
  if (!any_axis(values))
    doc.fail(value.place, "give a limit for at least one axis (" + join(kLimitKeys) + ")");
  return values;
}

OrientationRequirement read_orientations(const Document& doc, const Value& value) {
  OrientationRequirement o;
  const Mapping block = read_block(doc, value, kOrientationKeys, &o.provenance);
  if (!block.optional("zenith_angle") && !block.optional("rotation"))
    doc.fail(value.place, "give zenith_angle, rotation or both (or leave the block out)");
  if (const std::optional<Value> zenith = block.optional("zenith_angle")) {
    const std::array<double, 2> theta = read_interval(doc, *zenith, Dimension::kAngle);
    if (theta[0] < 0 || theta[1] > units::kPi)
      doc.fail(zenith->place, "the zenith angle must lie in [0 deg, 180 deg]");
    o.range.theta_min = theta[0];
    o.range.theta_max = theta[1];
  }
  if (const std::optional<Value> rotation = block.optional("rotation")) {
    const std::array<double, 2> gamma = read_interval(doc, *rotation, Dimension::kAngle);
    if (gamma[1] - gamma[0] > 2 * units::kPi * (1 + 1e-12))
      doc.fail(rotation->place, "the rotation range must not exceed 360 deg");
    o.range.gamma_min = gamma[0];
    o.range.gamma_max = gamma[1];
  }
  return o;
}

RangeOfMotionRequirement read_range(const Document& doc, const Value& value) {
  RangeOfMotionRequirement r;
  const Mapping block = read_block(doc, value, kAxisKeys, &r.provenance);
  for (int k = 0; k < 6; ++k) {
    const std::optional<Value> v = block.optional(kAxisNames[k]);
    if (!v) continue;
    if (v->node.IsSequence()) {
      const std::array<double, 2> range = read_interval(doc, *v, axis_dimension(k));
      if (range[0] > 0 || range[1] < 0)
        doc.fail(v->place, "the range must contain 0 (the nominal pose), got " +
                               describe(v->node[0]) + " to " + describe(v->node[1]));
      r.axes[k] = AxisRange{range[0], range[1]};
    } else {
      const double half = read_positive(doc, *v, axis_dimension(k));
      r.axes[k] = AxisRange{-half, half};
    }
  }
  if (!any_axis(r.axes))
    doc.fail(value.place, "give the range of at least one axis (" + join(kLimitKeys) + ")");
  return r;
}

// [min, max] for every leg, or a list of six of them.
void read_leg_intervals(const Document& doc, const Value& value, std::array<double, kLegs>* lo,
                        std::array<double, kLegs>* hi) {
  const bool per_leg = value.node.IsSequence() && value.node.size() == kLegs;
  if (!per_leg) {
    const std::array<double, 2> range = read_interval(doc, value, Dimension::kLength);
    lo->fill(range[0]);
    hi->fill(range[1]);
    return;
  }
  const std::vector<Value> items = read_items(doc, value, kLegs, "[min, max] pairs, one per leg");
  for (int i = 0; i < kLegs; ++i) {
    const std::array<double, 2> range = read_interval(doc, items[i], Dimension::kLength);
    (*lo)[i] = range[0];
    (*hi)[i] = range[1];
  }
}

StrokeRequirement read_stroke(const Document& doc, const Value& value) {
  StrokeRequirement s;
  const Mapping block = read_block(doc, value, kStrokeKeys, &s.provenance);
  const std::optional<Value> change = block.optional("change");
  const std::optional<Value> length = block.optional("length");
  if (change && length)
    doc.fail(length->place, "give either change (about the nominal lengths) or length, not both");
  if (!change && !length) doc.fail(value.place, "missing required key 'change' (or length)");
  s.relative_to_nominal = change.has_value();
  read_leg_intervals(doc, change ? *change : *length, &s.min, &s.max);
  if (change) {
    for (int i = 0; i < kLegs; ++i) {
      if (s.min[i] > 0 || s.max[i] < 0)
        doc.fail(change->place, "the change must contain 0 (the nominal length)");
    }
  } else {
    for (int i = 0; i < kLegs; ++i) {
      if (!(s.min[i] > 0)) doc.fail(length->place, "leg lengths must be positive");
    }
  }
  return s;
}

JointConeRequirement read_cone(const Document& doc, const Value& value) {
  JointConeRequirement c;
  const Mapping block = read_block(doc, value, kConeKeys, &c.provenance);
  const Value half = block.required("half_angle");
  c.half_angle = read_positive(doc, half, Dimension::kAngle);
  if (c.half_angle >= units::kPi / 2)
    doc.fail(half.place, "a joint cone half-angle must be less than 90 deg");
  if (const std::optional<Value> axes = block.optional("axes"))
    c.axes = static_cast<JointAxes>(read_choice(doc, *axes, kAxesConventions, "joint axes"));
  return c;
}

ClearanceRequirement read_clearance(const Document& doc, const Value& value) {
  ClearanceRequirement c;
  const Mapping block = read_block(doc, value, kClearanceKeys, &c.provenance);
  const Value diameter = block.required("leg_diameter");
  if (diameter.node.IsSequence()) {
    const std::vector<Value> items = read_items(doc, diameter, kLegs, "diameters, one per leg");
    for (int i = 0; i < kLegs; ++i) c.leg_diameter[i] = read_positive_length(doc, items[i]);
  } else {
    c.leg_diameter.fill(read_positive_length(doc, diameter));
  }
  c.min_gap = read_nonnegative(doc, block.required("min_gap"), Dimension::kLength);
  return c;
}

ConditioningRequirement read_conditioning(const Document& doc, const Value& value) {
  ConditioningRequirement c;
  const Mapping block = read_block(doc, value, kConditioningKeys, &c.provenance);
  const Value max = block.required("max_condition");
  c.max_condition = read_quantity(doc, max, Dimension::kDimensionless);
  if (!(c.max_condition >= 1))
    doc.fail(max.place, "a condition number is at least 1, got " + describe(max.node));
  if (const std::optional<Value> scale = block.optional("length_scale"))
    c.length_scale = read_positive_length(doc, *scale);
  return c;
}

DeflectionRequirement read_deflection(const Document& doc, const Value& value) {
  DeflectionRequirement d;
  const Mapping block = read_block(doc, value, kDeflectionKeys, &d.provenance);
  if (const std::optional<Value> corrected = block.optional("corrected"))
    d.corrected = read_bool(doc, *corrected);
  if (const std::optional<Value> max = block.optional("max")) {
    d.limit = read_limit_mapping(doc, *max);
  } else if (!d.corrected) {
    doc.fail(value.place,
             "missing required key 'max' (or corrected: true, when an active loop corrects the "
             "deflection)");
  }
  if (const std::optional<Value> aligned = block.optional("aligned_at")) {
    const std::array<double, 2> at =
        read_quantities<2>(doc, *aligned, Dimension::kAngle, "angles [theta, gamma]");
    if (at[0] < 0 || at[0] > units::kPi)
      doc.fail(aligned->place, "the zenith angle theta must lie in [0 deg, 180 deg]");
    d.aligned_theta = at[0];
    d.aligned_gamma = at[1];
  }
  return d;
}

FocusMoveRequirement read_focus(const Document& doc, const Value& value) {
  FocusMoveRequirement f;
  const Mapping block = read_block(doc, value, kFocusKeys, &f.provenance);
  if (const std::optional<Value> distance = block.optional("distance"))
    f.distance = read_positive_length(doc, *distance);
  if (const std::optional<Value> max = block.optional("max"))
    f.limit = read_limit_mapping(doc, *max);
  return f;
}

Requirements read_requirements(const Document& doc, const YAML::Node& root) {
  const Mapping top(doc, {root, {"", root.Mark()}});
  top.check_known(kRequirementKeys);
  Requirements r;
  read_name_and_source(doc, top, &r.name, &r.source);
  if (const std::optional<Value> plane = top.optional("plane"))
    r.plane = static_cast<ReferencePoint>(read_choice(doc, *plane, kPlanes, "plane"));
  if (const std::optional<Value> v = top.optional("orientations"))
    r.orientations = read_orientations(doc, *v);
  else
    r.orientations.provenance = {SourceKind::kNote,
                                 "Section 3: zenith angle 0-90 deg, all rotations"};
  if (const std::optional<Value> v = top.optional("tolerances")) {
    ToleranceRequirement t;
    const Mapping block = read_block(doc, *v, kAxisKeys, &t.provenance);
    t.half_width = read_axis_limits(doc, block);
    if (!any_axis(t.half_width))
      doc.fail(v->place, "give the tolerance of at least one axis (" + join(kLimitKeys) + ")");
    r.tolerances = t;
  }
  if (const std::optional<Value> v = top.optional("actuator")) {
    ActuatorRequirement a;
    const Mapping block = read_block(doc, *v, kActuatorKeys, &a.provenance);
    if (const std::optional<Value> step = block.optional("step"))
      a.step = read_positive_length(doc, *step);
    if (const std::optional<Value> rating = block.optional("load_rating"))
      a.load_rating = read_positive(doc, *rating, Dimension::kForce);
    if (!a.step && !a.load_rating)
      doc.fail(v->place, "missing required key 'step' (or load_rating)");
    r.actuator = a;
  }
  if (const std::optional<Value> v = top.optional("range_of_motion"))
    r.range_of_motion = read_range(doc, *v);
  if (const std::optional<Value> v = top.optional("stroke")) r.stroke = read_stroke(doc, *v);
  if (const std::optional<Value> v = top.optional("joint_cone")) r.joint_cone = read_cone(doc, *v);
  if (const std::optional<Value> v = top.optional("clearance"))
    r.clearance = read_clearance(doc, *v);
  if (const std::optional<Value> v = top.optional("conditioning"))
    r.conditioning = read_conditioning(doc, *v);
  if (const std::optional<Value> v = top.optional("deflection")) {
    r.deflection = read_deflection(doc, *v);
    if (r.deflection->corrected && !any_axis(r.deflection->limit) && !r.range_of_motion)
      doc.fail(v->place,
               "a corrected deflection without 'max' is checked within the range of motion: add a "
               "'range_of_motion' block (or 'max')");
  }
  if (const std::optional<Value> v = top.optional("focus_move")) {
    r.focus_move = read_focus(doc, *v);
    if (!any_axis(r.focus_move->limit) && !r.tolerances)
      doc.fail(v->place, "missing required key 'max' (there are no tolerances to default to)");
  }
  if (const std::optional<Value> v = top.optional("first_mode")) {
    FirstModeRequirement m;
    const Mapping block = read_block(doc, *v, kModeKeys, &m.provenance);
    m.min_frequency = read_positive(doc, block.required("min_frequency"), Dimension::kFrequency);
    r.first_mode = m;
  }
  if (const std::optional<Value> v = top.optional("joint_binding")) {
    JointBindingRequirement b;
    const Mapping block = read_block(doc, *v, kBindingKeys, &b.provenance);
    const std::optional<Value> force = block.optional("breakaway_force");
    const std::optional<Value> torque = block.optional("breakaway_torque");
    const std::optional<Value> arm = block.optional("lever_arm");
    if (force && (torque || arm))
      doc.fail((torque ? torque : arm)->place,
               "give either breakaway_force or breakaway_torque with its lever_arm, not both");
    if (force) {
      b.breakaway_force = read_positive(doc, *force, Dimension::kForce);
    } else if (torque) {
      if (!arm) doc.fail(torque->place, "a breakaway_torque needs its lever_arm (a length)");
      b.torque = read_positive(doc, *torque, Dimension::kTorque);
      b.lever_arm = read_positive(doc, *arm, Dimension::kLength);
      b.breakaway_force = *b.torque / *b.lever_arm;
    } else {
      doc.fail(v->place, arm ? "a lever_arm needs its breakaway_torque"
                             : "missing required key 'breakaway_force' (or breakaway_torque "
                               "with lever_arm)");
    }
    if (!r.actuator || !r.actuator->step)
      doc.fail(v->place,
               "the one-step force is the actuator step times the leg stiffness: give "
               "actuator.step");
    r.joint_binding = b;
  }
  if (r.actuator && r.actuator->step && !r.tolerances)
    doc.fail(top.required("actuator").place,
             "the actuator step is checked against the tolerances: add a 'tolerances' block");
  const bool needs_range = r.stroke || r.joint_cone || r.clearance;
  if (needs_range && !r.range_of_motion) {
    const char* what = r.stroke ? "stroke" : r.joint_cone ? "joint_cone" : "clearance";
    doc.fail(top.required(what).place,
             std::string("is checked over the range of motion: add a 'range_of_motion' block"));
  }
  return r;
}

}  // namespace

Requirements load_requirements_text(const std::string& yaml_text, const std::string& display_name) {
  const YAML::Node root = load_mapping_document(yaml_text, display_name, FileKind::kRequirements);
  return read_requirements(Document(display_name, kNoOverrides), root);
}

Requirements load_requirements_file(const std::string& path) {
  return load_requirements_text(read_input_file(path, TextFormat::kYaml), path);
}

}  // namespace hexapod::io
