#include "hexapod/io/check_row_text.hpp"

#include <cmath>
#include <cstdio>

#include "hexapod/core/units.hpp"
#include "hexapod/io/display_units.hpp"
#include "hexapod/io/elastic_report.hpp"

namespace hexapod::io {
namespace {

std::string printf_text(const char* spec, double value) {
  char text[64];
  std::snprintf(text, sizeof text, spec, value);
  return text;
}

// A signed motion in the unit that reads well (display_units.hpp): "+5.000 mm", "-400.0 arcsec".
std::string signed_motion_text(int axis, double si) {
  const std::string text = motion_text(axis, si);
  return si > 0 ? "+" + text : text;
}

std::string leg_name(int leg) { return "leg " + std::to_string(leg + 1); }

std::string at_text(const Vec6<double>& d) { return " at " + describe_displacement(d); }

std::string orientation_at(double theta, double gamma) {
  return "theta " + printf_text("%.1f", theta / units::kDeg) + " deg, gamma " +
         turn_degrees_text(gamma, 1) + " deg";
}

std::string scale_driver(const ScaleResult& s) {
  if (s.capped) return "nothing binds up to " + printf_text("%g", s.scale) + " times the range";
  std::string text = motion_constraint_name(s.binding);
  if (s.leg >= 0) text += " (" + leg_name(s.leg) + ")";
  return text + " binds at " + describe_displacement(s.displacement);
}

std::string axis_name(int axis) { return kAxisNames[axis]; }

struct RequirementWords {
  const CheckRow& row;
  std::string operator()(const ResolutionDetail& d) const {
    return "positioning resolution " + axis_name(d.axis) +
           " at S_L = " + printf_text("%g", d.step / units::kUm) + " um";
  }
  std::string operator()(const LoadDetail&) const { return "actuator load"; }
  std::string operator()(const RangeDetail& d) const {
    if (!d.axis) return "range of motion, all axes together (largest scale)";
    const int k = *d.axis;
    const std::string span =
        signed_motion_text(k, d.range.min) + " to " + signed_motion_text(k, d.range.max);
    return "range of motion " + axis_name(k) + " alone, " + span + " (largest scale that fits)";
  }
  std::string operator()(const StrokeDetail& d) const {
    return std::string(d.relative_to_nominal ? "leg length change from nominal" : "leg length") +
           " within the stroke";
  }
  std::string operator()(const JointAngleDetail& d) const {
    return std::string("joint angle from the joint axis (") +
           (d.axes == JointAxes::kNominalLeg ? "axes along the nominal legs"
                                             : "axes along the plate normals") +
           ")";
  }
  std::string operator()(const ClearanceDetail&) const { return "gap between leg surfaces"; }
  std::string operator()(const ConditioningDetail&) const {
    return "Jacobian condition number at the plane";
  }
  std::string operator()(const DeflectionDetail& d) const {
    const std::string what = "gravity deflection " + axis_name(d.axis) + " from alignment";
    switch (d.correction) {
      case Correction::kWithinRange:
        return what + " (corrected: within the range of motion)";
      case Correction::kWithinCorrectionRange:
        return what + " (corrected: within the correction range)";
      case Correction::kNone:
        break;
    }
    return what;
  }
  std::string operator()(const FocusMoveDetail& d) const {
    return "deflection change " + axis_name(d.axis) + " for a " +
           printf_text("%g", d.distance / units::kMm) + " mm focus move";
  }
  std::string operator()(const FirstModeDetail&) const { return "first eigenfrequency"; }
  std::string operator()(const JointBindingDetail& d) const {
    return "force of one actuator step on the joints (breakaway" +
           std::string(d.lever_arm > 0 ? " torque / lever arm " + length_text(d.lever_arm) : "") +
           ")";
  }
};

struct DriverWords {
  const CheckRow& row;
  std::string operator()(const ResolutionDetail& d) const {
    std::string text = "h/S_L " + printf_text("%.3f", d.h_per_step) +
                       (d.axis < 3 ? "" : " arcsec/um") + " (Eq. 11)";
    if (d.worst_at)
      text += at_text(*d.worst_at);
    else if (d.range_searched)
      text += " at the nominal pose, the worst in the range";
    return text + "; allowed actuator step " + length_text(d.allowed_step) +
           (d.range_searched ? ", the worst over the range of motion" : ", at the nominal pose");
  }
  std::string operator()(const LoadDetail& d) const {
    return leg_name(d.leg) + ", |F/w| " + printf_text("%.4f", d.force_per_weight) +
           " over the orientation range" + at_text(d.at);
  }
  std::string operator()(const RangeDetail& d) const { return scale_driver(d.scale); }
  std::string operator()(const StrokeDetail& d) const {
    return leg_name(d.leg) + (row.sense == Sense::kAtMost ? " longest" : " shortest") +
           at_text(d.at);
  }
  std::string operator()(const JointAngleDetail& d) const {
    return std::string(d.on_platform ? "platform" : "base") + " joint of " + leg_name(d.leg) +
           at_text(d.at);
  }
  std::string operator()(const ClearanceDetail& d) const {
    return "legs " + std::to_string(d.leg + 1) + " and " + std::to_string(d.other_leg + 1) +
           at_text(d.at);
  }
  std::string operator()(const ConditioningDetail& d) const {
    return "rotations scaled by " + length_text(d.length_scale) + at_text(d.at);
  }
  std::string operator()(const DeflectionDetail& d) const {
    return "leg compliance under " + printf_text("%.0f", d.weight / units::kStandardGravity) +
           " kg, worst at " + orientation_at(d.theta, d.gamma) + " (Section 5)";
  }
  std::string operator()(const FocusMoveDetail& d) const {
    return "loads and lengths recomputed at the moved pose, worst at " +
           orientation_at(d.theta, d.gamma) + " (Figure 9)";
  }
  std::string operator()(const FirstModeDetail& d) const {
    return d.mode + " (Appendix C; inertia " + inertia_source_text(d.inertia) + ")";
  }
  std::string operator()(const JointBindingDetail& d) const {
    return leg_name(d.leg) + ", the least stiff: k " +
           printf_text("%.1f", d.stiffness * units::kUm) + " N/um times the step " +
           length_text(d.step) + " (Section 4)";
  }
};

}  // namespace

std::string check_requirement_text(const CheckRow& row) {
  return std::visit(RequirementWords{row}, row.detail);
}

std::string check_driver_text(const CheckRow& row) {
  if (row.status == CheckStatus::kNotEvaluated) return "not evaluated: " + not_evaluated_text(row);
  return std::visit(DriverWords{row}, row.detail);
}

namespace {

struct CauseWords {
  std::string operator()(const MissingDesignData& m) const {
    switch (m.datum) {
      case DesignDatum::kLegs:
        return "the design has no legs block";
      case DesignDatum::kPayloadMass:
        return "the design has no payload mass";
      case DesignDatum::kPayloadInertia:
        return "the design has no payload inertia (payload.inertia or payload.cylinder)";
    }
    return "";
  }
  std::string operator()(const FailsAtNominalPose& f) const {
    return std::string("the ") + motion_constraint_name(f.constraint) +
           " fails at the nominal pose (" + f.requirement_id + ")";
  }
};

}  // namespace

std::string not_evaluated_text(const CheckRow& row) {
  if (!row.not_evaluated_because) return "";
  return std::visit(CauseWords{}, *row.not_evaluated_because);
}

const char* check_status_text(CheckStatus status) {
  switch (status) {
    case CheckStatus::kPass:
      return "PASS";
    case CheckStatus::kFail:
      return "FAIL";
    case CheckStatus::kNotEvaluated:
      return "NOT EVALUATED";
  }
  return "";
}

std::string describe_displacement(const Vec6<double>& d) {
  std::string text;
  for (int k = 0; k < 6; ++k) {
    if (d[k] == 0) continue;
    if (!text.empty()) text += ", ";
    text += axis_name(k) + " = " + signed_motion_text(k, d[k]);
  }
  return text.empty() ? "the nominal pose" : text;
}

}  // namespace hexapod::io
