#include "hexapod/io/kinematics_report.hpp"

#include <sstream>

#include "hexapod/core/units.hpp"
#include "hexapod/io/format.hpp"

namespace hexapod::io {
namespace {

nlohmann::json design_entry(const Design& design, const KinematicsContext& context) {
  return {{"name", design.name}, {"file", context.design_origin}};
}

nlohmann::json um_triple(const Vec3<double>& m) {
  return {m.x() / units::kUm, m.y() / units::kUm, m.z() / units::kUm};
}

nlohmann::json arcsec_triple(const Vec3<double>& rad) {
  return {rad.x() / units::kArcsec, rad.y() / units::kArcsec, rad.z() / units::kArcsec};
}

}  // namespace

std::string ik_text(const Design& design, const LegLengthsForDisplacement& ik,
                    const KinematicsContext& context) {
  const Vec3<double>& dt = ik.translation;
  const Vec3<double>& angles = ik.angles;
  std::ostringstream out;
  out << "hexapod ik: " << design.name << '\n'
      << provenance_text(context.provenance, "  ") << "  pose about the "
      << reference_point_name(context.about) << ": dx = " << fixed(dt.x() / units::kUm, 3)
      << " um, dy = " << fixed(dt.y() / units::kUm, 3)
      << " um, dz = " << fixed(dt.z() / units::kUm, 3)
      << " um; theta_x = " << fixed(angles.x() / units::kArcsec, 3)
      << " arcsec, theta_y = " << fixed(angles.y() / units::kArcsec, 3)
      << " arcsec, theta_z = " << fixed(angles.z() / units::kArcsec, 3) << " arcsec ("
      << (ik.small_angle ? "small-angle rotation, note Eq. 36" : "exact Rx Ry Rz, note Eq. 33")
      << ")\n  " << pad_right("leg", 6) << pad_left("length [mm]", 14)
      << pad_left("change [um]", 14) << '\n';
  for (int i = 0; i < kLegs; ++i)
    out << "  " << pad_right(std::to_string(i + 1), 6)
        << pad_left(fixed(ik.lengths[i] / units::kMm, 6), 14)
        << pad_left(fixed((ik.lengths[i] - ik.nominal_lengths[i]) / units::kUm, 4), 14) << '\n';
  return out.str();
}

nlohmann::json ik_json(const Design& design, const LegLengthsForDisplacement& ik,
                       const KinematicsContext& context) {
  nlohmann::json out = {
      {"design", design_entry(design, context)},
      {"provenance", provenance_json(context.provenance)},
      {"reference", std::string(reference_point_name(context.about))},
      {"rotation", ik.small_angle ? "small-angle I + Mx tx + My ty + Mz tz (note Eq. 36)"
                                  : "exact Rx Ry Rz (note Eq. 33)"},
      {"translation_um", um_triple(ik.translation)},
      {"rotation_arcsec", arcsec_triple(ik.angles)},
      {"leg_lengths_mm", nlohmann::json::array()},
      {"length_changes_um", nlohmann::json::array()}};
  for (int i = 0; i < kLegs; ++i) {
    out["leg_lengths_mm"].push_back(ik.lengths[i] / units::kMm);
    out["length_changes_um"].push_back((ik.lengths[i] - ik.nominal_lengths[i]) / units::kUm);
  }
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
    out << "    d" << names[k] << " = " << pad_left(fixed(fk.translation[k] / units::kUm, 4), 14)
        << " um\n";
  for (int k = 0; k < 3; ++k)
    out << "    theta_" << names[k] << " = "
        << pad_left(fixed(fk.angles[k] / units::kArcsec, 4), 10) << " arcsec\n";
  out << "  converged in " << fk.fk.iterations << " Newton iterations; largest leg residual "
      << fixed(fk.fk.max_residual / 1e-9, 6) << " nm\n";
  return out.str();
}

nlohmann::json fk_json(const Design& design, const DisplacementForLengths& fk,
                       const KinematicsContext& context) {
  return {{"design", design_entry(design, context)},
          {"provenance", provenance_json(context.provenance)},
          {"reference", std::string(reference_point_name(context.about))},
          {"translation_um", um_triple(fk.translation)},
          {"rotation_arcsec", arcsec_triple(fk.angles)},
          {"rotation_convention", "R = Rx(theta_x) Ry(theta_y) Rz(theta_z) (note Eq. 33)"},
          {"iterations", fk.fk.iterations},
          {"max_residual_nm", fk.fk.max_residual / 1e-9}};
}

}  // namespace hexapod::io
