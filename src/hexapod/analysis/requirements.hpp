// A requirement set (an RFI or a specification) as `hexapod check` holds it; its file format, block
// by block: docs/formats.md, "Requirement files (YAML)". Each block is optional (a requirement not
// given is not checked) and says where its values come from: the RFI (or a published
// specification), the note, or an assumption, with a line of basis. SI units (m, rad, N, Hz).
#pragma once

#include <array>
#include <optional>
#include <string>

#include "hexapod/core/geometry.hpp"
#include "hexapod/core/joint_angles.hpp"
#include "hexapod/core/statics.hpp"

namespace hexapod {

// Where a requirement comes from: the RFI, a published specification or documentation of the
// machine, the note, or an assumption. In files: rfi, spec, note, assumption (in this order).
enum class SourceKind { kRfi, kSpec, kNote, kAssumption };

// "RFI", "spec", "note", "assumption".
const char* source_kind_name(SourceKind kind);

struct Provenance {
  SourceKind kind = SourceKind::kAssumption;
  std::string basis;  // a line of where or why, e.g. "DECam RFI Rev. 2, via the note Section 4"
};

using AxisValues = std::array<std::optional<double>, 6>;  // m for x, y, z; rad for rotations

struct ToleranceRequirement {
  Provenance provenance;
  AxisValues half_width;
};

struct ActuatorRequirement {
  Provenance provenance;
  std::optional<double> step;         // S_L, m
  std::optional<double> load_rating;  // N
};

struct OrientationRequirement {
  Provenance provenance;
  OrientationRange range;
};

struct AxisRange {
  double min;  // m or rad, <= 0
  double max;  // >= 0
};

struct RangeOfMotionRequirement {
  Provenance provenance;
  std::array<std::optional<AxisRange>, 6> axes;  // about the requirements' plane
};

struct StrokeRequirement {
  Provenance provenance;
  bool relative_to_nominal = true;  // min/max are changes of each leg's nominal length
  std::array<double, kLegs> min;    // m
  std::array<double, kLegs> max;    // m
};

struct JointConeRequirement {
  Provenance provenance;
  double half_angle;  // rad, both joints of every leg
  JointAxes axes = JointAxes::kNominalLeg;
};

struct ClearanceRequirement {
  Provenance provenance;
  std::array<double, kLegs> leg_diameter;  // m
  double min_gap;                          // m, between the surfaces of any two legs
};

struct ConditioningRequirement {
  Provenance provenance;
  double max_condition;
  // The length that turns the rotation columns into lengths (m); unset: the mean distance of the
  // platform joints from the reference point.
  std::optional<double> length_scale;
};

struct DeflectionRequirement {
  Provenance provenance;
  // Corrected by an active loop: the deflection need not be small, but the correction must fit
  // in `limit` (when unset, the range of motion on that axis).
  bool corrected = false;
  AxisValues limit;          // the largest |deflection from the alignment orientation| per axis
  double aligned_theta = 0;  // rad
  double aligned_gamma = 0;  // rad
};

struct FocusMoveRequirement {
  Provenance provenance;
  double distance = 0.010;  // m along the camera axis (the note's 10 mm)
  AxisValues limit;         // unset axes take the tolerance half widths
};

// The joints must let one actuator step move the system: the force of one step on a leg's joints,
// S_L / c_i (analysis/elastic.hpp), at least the joints' breakaway force, given as a force or as a
// torque at a lever arm (force = torque / arm).
struct JointBindingRequirement {
  Provenance provenance;
  double breakaway_force;                   // N
  std::optional<double> torque, lever_arm;  // N m and m, when it was given as a torque
};

struct FirstModeRequirement {
  Provenance provenance;
  double min_frequency;  // Hz
};

struct Requirements {
  std::string name;
  std::string source;
  ReferencePoint plane = ReferencePoint::kFocalPlane;
  OrientationRequirement orientations;  // the note's full range unless given
  std::optional<ToleranceRequirement> tolerances;
  std::optional<ActuatorRequirement> actuator;
  std::optional<RangeOfMotionRequirement> range_of_motion;
  std::optional<StrokeRequirement> stroke;
  std::optional<JointConeRequirement> joint_cone;
  std::optional<ClearanceRequirement> clearance;
  std::optional<ConditioningRequirement> conditioning;
  std::optional<DeflectionRequirement> deflection;
  std::optional<FocusMoveRequirement> focus_move;
  std::optional<FirstModeRequirement> first_mode;
  std::optional<JointBindingRequirement> joint_binding;
};

// The limit of each axis's deflection row, as `check` and the optimizer's deflection and
// correction constraints draw it: the given limit or, for a corrected deflection without one, the
// smaller side of the range of motion on that axis; unset where the axis has no row.
AxisValues deflection_limits(const Requirements& r);
// The same for the focus move: the given limit or else the tolerance half width.
AxisValues focus_move_limits(const Requirements& r);

}  // namespace hexapod
