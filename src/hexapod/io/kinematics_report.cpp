#include "hexapod/io/kinematics_report.hpp"

#include <sstream>
#include <string_view>
#include <vector>

#include "hexapod/analysis/analysis.hpp"
#include "hexapod/core/rotation.hpp"
#include "hexapod/core/units.hpp"
#include "hexapod/io/display_units.hpp"
#include "hexapod/io/format.hpp"
#include "hexapod/io/reading_units.hpp"

namespace hexapod::io {
namespace {

// Significant digits of the pose values: 0.1 nm on a 1 mm move, 0.1 narcsec on 1 deg.
constexpr int kPoseDigits = 7;
// And of the pose error of a rounded move: 1 nm on a 1 um error, 1 pm on a 1 nm one.
constexpr int kErrorDigits = 4;

const char* const kDisplacementNames[6] = {"dx", "dy", "dz", "theta_x", "theta_y", "theta_z"};

nlohmann::json design_entry(const Design& design, const KinematicsContext& context) {
  return {{"name", design.name}, {"file", context.design_origin}};
}

nlohmann::json um_triple(const Vec3<double>& m) {
  return {m.x() / units::kUm, m.y() / units::kUm, m.z() / units::kUm};
}

nlohmann::json arcsec_triple(const Vec3<double>& rad) {
  return {rad.x() / units::kArcsec, rad.y() / units::kArcsec, rad.z() / units::kArcsec};
}

// The six per-leg values of `si` (a Vec6 or an array), each in `unit` (m per mm, ...; 1 for a
// plain number).
template <typename PerLeg>
nlohmann::json six_in(const PerLeg& si, double unit) {
  nlohmann::json out = nlohmann::json::array();
  for (int i = 0; i < kLegs; ++i) out.push_back(si[i] / unit);
  return out;
}

nlohmann::json readings_entry(const Design& design, const Vec6<double>& readings) {
  const ReadingUnit unit = design.readings.unit;
  return {{readings_key("readings", unit), six_in(readings, reading_unit(unit).si_per_unit)},
          {"reading_offsets_mm", six_in(design.readings.offset, units::kMm)},
          {gains_key("reading_gains", unit),
           six_in(design.readings.gain, gain_unit(unit).si_per_unit)}};
}

// Fixed decimals for a column in `unit`: 0.1 nm in um, 1 nm in mm and m; 1e-8 rev (under 1 nm
// at 100 mm/rev) and 1e-3 count.
int column_decimals(const DisplayUnit& unit) {
  const std::string_view name = unit.name;
  if (name == "um") return 4;
  if (name == "mm") return 6;
  if (name == "rev") return 8;
  if (name == "count") return 3;
  return 9;
}

std::string leg_column(const Vec6<double>& values, int leg, const DisplayUnit& unit) {
  return fixed(values[leg] / unit.si_per_unit, column_decimals(unit));
}

// The leg table: length in mm, change from nominal and reading each in its column's unit (a
// reading that is not a length in its own: rev, count); with `steps`, their counts.
std::string leg_table(const Vec6<double>& lengths, const Vec6<double>& nominal,
                      const Vec6<double>& readings, ReadingUnit unit,
                      const WholeSteps* steps = nullptr) {
  const Vec6<double> changes = lengths - nominal;
  const DisplayUnit mm{"mm", units::kMm};
  const DisplayUnit change_unit = length_unit_for(std::span<const double>(changes.data(), kLegs));
  const DisplayUnit reading_unit =
      unit == ReadingUnit::kLength
          ? length_unit_for(std::span<const double>(readings.data(), kLegs))
          : io::reading_unit(unit);
  std::ostringstream out;
  out << "  " << pad_right("leg", 6) << pad_left("length [mm]", 16)
      << pad_left(std::string("change [") + change_unit.name + "]", 16)
      << pad_left(std::string("reading [") + reading_unit.name + "]", 18)
      << (steps ? pad_left("steps", 12) : "") << '\n';
  for (int i = 0; i < kLegs; ++i)
    out << "  " << pad_right(std::to_string(i + 1), 6) << pad_left(leg_column(lengths, i, mm), 16)
        << pad_left(leg_column(changes, i, change_unit), 16)
        << pad_left(leg_column(readings, i, reading_unit), 18)
        << (steps ? pad_left(std::to_string(steps->counts[i]), 12) : "") << '\n';
  return out.str();
}

std::string checked_names(const MotionLimits& limits) {
  std::vector<std::string_view> names;
  if (limits.length_min) names.push_back(motion_constraint_name(MotionConstraint::kStroke));
  if (limits.cone_half_angle)
    names.push_back(motion_constraint_name(MotionConstraint::kJointAngle));
  if (limits.leg_diameter) names.push_back(motion_constraint_name(MotionConstraint::kClearance));
  std::string text;
  for (const std::string_view name : names) text += (text.empty() ? "" : ", ") + std::string(name);
  return text;
}

std::string violation_text(const PlacementCheck& check, MotionConstraint c) {
  const PoseEvaluation& e = check.evaluation;
  const MotionLimits& limits = check.limits;
  const int leg = e.margin_leg[static_cast<int>(c)];
  std::ostringstream out;
  out << "warning: " << motion_constraint_name(c) << ": ";
  switch (c) {
    case MotionConstraint::kStroke: {
      out << "leg " << leg + 1 << " is " << io::length_text(e.leg_lengths[leg], kPoseDigits)
          << " long, outside its stroke " << io::length_text((*limits.length_min)[leg], kPoseDigits)
          << " .. " << io::length_text((*limits.length_max)[leg], kPoseDigits);
      std::string others;
      for (int i = 0; i < kLegs; ++i)
        if (i != leg && (e.leg_lengths[i] < (*limits.length_min)[i] ||
                         e.leg_lengths[i] > (*limits.length_max)[i]))
          others += (others.empty() ? "" : ", ") + std::to_string(i + 1);
      if (!others.empty()) out << "\n      also outside their stroke: legs " << others;
      break;
    }
    case MotionConstraint::kJointAngle: {
      const bool base = e.base_joint_angles[leg] >= e.platform_joint_angles[leg];
      out << io::angle_text(base ? e.base_joint_angles[leg] : e.platform_joint_angles[leg])
          << " at the " << (base ? "base" : "platform") << " joint of leg " << leg + 1
          << ", allowed <= " << io::angle_text(*limits.cone_half_angle);
      break;
    }
    case MotionConstraint::kClearance:
      out << "legs " << e.gap_legs[0] + 1 << " and " << e.gap_legs[1] + 1 << " are "
          << io::length_text(e.min_gap)
          << " apart (surface gap), required >= " << io::length_text(limits.min_gap);
      break;
    default:  // conditioning and load are not placement limits: check_placement never lists them
      out << "outside its limit";
      break;
  }
  return out.str();
}

nlohmann::json limits_json(const std::optional<KinematicsLimits>& limits) {
  if (!limits) return nullptr;
  const PlacementCheck& check = limits->check;
  nlohmann::json violations = nlohmann::json::array();
  for (const MotionConstraint c : check.violated) {
    const int k = static_cast<int>(c);
    const int leg = check.evaluation.margin_leg[k];
    violations.push_back({{"limit", motion_constraint_name(c)},
                          {"leg", leg >= 0 ? nlohmann::json(leg + 1) : nlohmann::json(nullptr)},
                          {"margin", *check.evaluation.margin[k]},
                          {"margin_unit", c == MotionConstraint::kJointAngle ? "rad" : "m"},
                          {"message", violation_text(check, c)}});
  }
  return {{"requirements", limits->origin},
          {"checked", checked_names(check.limits)},
          {"pass", check.pass()},
          {"violations", violations}};
}

std::string limits_block(const std::optional<KinematicsLimits>& limits) {
  return limits ? placement_text(*limits) : "";
}

// "    dx = 25.00000 um, dy = 0 um, dz = 0 um" and the same for theta_x, theta_y, theta_z: a
// motion's six components (m, rad) in units that read well.
std::string motion_lines(const Vec6<double>& motion, int digits) {
  std::string out;
  for (int k = 0; k < 6; ++k)
    out += (k % 3 == 0 ? "    " : ", ") + std::string(kDisplacementNames[k]) + " = " +
           io::motion_text(k, motion[k], digits) + (k % 3 == 2 ? "\n" : "");
  return out;
}

// "    Euler angles (note Eq. 27): phi = -90.0000 deg, theta = 1.00000 arcsec, gamma = 90.0000 deg"
// for the rotation R = Rx Ry Rz of `angles`, R = Rz(phi) Ry(theta) Rz(gamma): phi and gamma in
// degrees, theta as a rotation reads.
std::string euler_line(const Vec3<double>& angles) {
  const Vec3<double> e = euler_zyz_angles(tip_tilt_twist(angles.x(), angles.y(), angles.z()));
  return "    Euler angles (note Eq. 27): phi = " + fixed(e.x() / units::kDeg, 4) +
         " deg, theta = " + io::motion_text(3, e.y(), kPoseDigits) +
         ", gamma = " + fixed(e.z() / units::kDeg, 4) + " deg\n";
}

nlohmann::json euler_json(const Vec3<double>& angles) {
  const Vec3<double> e = euler_zyz_angles(tip_tilt_twist(angles.x(), angles.y(), angles.z()));
  return {e.x() / units::kDeg, e.y() / units::kDeg, e.z() / units::kDeg};
}

// The step, how the changes were rounded, and the pose error the rounded move leaves (or why
// forward kinematics could not find it).
std::string whole_steps_text(const WholeSteps& steps) {
  std::string out = "  steps of " + io::length_text(steps.step) +
                    ": each leg's change rounded to the nearest whole step (halves away from "
                    "zero)\n  pose error of the rounded move (fk of the rounded lengths, from the "
                    "requested pose, minus it):\n";
  if (!steps.pose_error)
    return out + "    not computed: fk of the rounded lengths failed: " +
           fk_status_message(steps.fk.status) + "\n";
  return out + motion_lines(*steps.pose_error, kErrorDigits);
}

nlohmann::json whole_steps_json(const WholeSteps& steps) {
  nlohmann::json error = nullptr;
  if (steps.pose_error) {
    error = nlohmann::json::object();
    for (int k = 0; k < 6; ++k)
      error[kAxisNames[k]] = (*steps.pose_error)[k] / (k < 3 ? units::kUm : units::kArcsec);
  }
  return {{"step_um", steps.step / units::kUm},
          {"steps", steps.counts},
          {"rounded_pose_error_um_arcsec", error}};
}

}  // namespace

std::string placement_text(const KinematicsLimits& limits) {
  const PlacementCheck& check = limits.check;
  const std::string checked = checked_names(check.limits);
  if (checked.empty())
    return "  " + limits.origin + " gives no stroke, joint cone or clearance limit: none checked\n";
  std::string out = "  limits of " + limits.origin + ":\n    checked: " + checked + "\n";
  if (check.pass()) return out + "    within every one\n";
  for (const MotionConstraint c : check.violated) out += "    " + violation_text(check, c) + "\n";
  return out;
}

std::string ik_text(const Design& design, const LegLengthsForDisplacement& ik,
                    const KinematicsContext& context, const std::optional<WholeSteps>& steps) {
  std::ostringstream out;
  Vec6<double> requested;
  requested << ik.translation, ik.angles;
  out << "hexapod ik: " << design.name << '\n'
      << provenance_text(context.provenance, "  ") << "  pose about the "
      << reference_point_name(context.about) << ":\n"
      << motion_lines(requested, kPoseDigits) << (ik.small_angle ? "" : euler_line(ik.angles))
      << "  ("
      << (ik.small_angle ? "small-angle rotation, note Eq. 36" : "exact Rx Ry Rz, note Eq. 33")
      << "; readings from the design's offsets and gains)\n"
      << leg_table(ik.lengths, ik.nominal_lengths, ik.readings, design.readings.unit,
                   steps ? &*steps : nullptr)
      << (steps ? whole_steps_text(*steps) : "") << limits_block(context.limits);
  return out.str();
}

nlohmann::json ik_json(const Design& design, const LegLengthsForDisplacement& ik,
                       const KinematicsContext& context, const std::optional<WholeSteps>& steps) {
  nlohmann::json out = {
      {"design", design_entry(design, context)},
      {"provenance", provenance_json(context.provenance)},
      {"reference", std::string(reference_point_name(context.about))},
      {"rotation", ik.small_angle ? "small-angle I + Mx tx + My ty + Mz tz (note Eq. 36)"
                                  : "exact Rx Ry Rz (note Eq. 33)"},
      {"translation_um", um_triple(ik.translation)},
      {"rotation_arcsec", arcsec_triple(ik.angles)},
      {"euler_zyz_deg", ik.small_angle ? nlohmann::json(nullptr) : euler_json(ik.angles)},
      {"leg_lengths_mm", six_in(ik.lengths, units::kMm)},
      {"length_changes_um", six_in(ik.lengths - ik.nominal_lengths, units::kUm)}};
  out.update(readings_entry(design, ik.readings));
  if (steps) out.update(whole_steps_json(*steps));
  out["limits"] = limits_json(context.limits);
  return out;
}

std::string fk_text(const Design& design, const DisplacementForLengths& fk,
                    const KinematicsContext& context) {
  std::ostringstream out;
  out << "hexapod fk: " << design.name << '\n'
      << provenance_text(context.provenance, "  ") << "  pose about the "
      << reference_point_name(context.about) << " (R = Rx Ry Rz, note Eq. 33):\n";
  const char* names[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k)
    out << "    d" << names[k] << " = " << io::motion_text(k, fk.translation[k], kPoseDigits)
        << '\n';
  for (int k = 0; k < 3; ++k)
    out << "    theta_" << names[k] << " = " << io::motion_text(k + 3, fk.angles[k], kPoseDigits)
        << '\n';
  out << euler_line(fk.angles)
      << leg_table(fk.lengths, fk.nominal_lengths, fk.readings, design.readings.unit)
      << "  converged in " << fk.fk.iterations << " Newton iterations; largest leg residual "
      << fixed(fk.fk.max_residual / 1e-9, 6) << " nm\n"
      << limits_block(context.limits);
  return out.str();
}

nlohmann::json fk_json(const Design& design, const DisplacementForLengths& fk,
                       const KinematicsContext& context) {
  nlohmann::json out = {
      {"design", design_entry(design, context)},
      {"provenance", provenance_json(context.provenance)},
      {"reference", std::string(reference_point_name(context.about))},
      {"translation_um", um_triple(fk.translation)},
      {"rotation_arcsec", arcsec_triple(fk.angles)},
      {"rotation_convention", "R = Rx(theta_x) Ry(theta_y) Rz(theta_z) (note Eq. 33)"},
      {"euler_zyz_deg", euler_json(fk.angles)},
      {"leg_lengths_mm", six_in(fk.lengths, units::kMm)},
      {"length_changes_um", six_in(fk.lengths - fk.nominal_lengths, units::kUm)},
      {"iterations", fk.fk.iterations},
      {"max_residual_nm", fk.fk.max_residual / 1e-9}};
  out.update(readings_entry(design, fk.readings));
  out["limits"] = limits_json(context.limits);
  return out;
}

}  // namespace hexapod::io
