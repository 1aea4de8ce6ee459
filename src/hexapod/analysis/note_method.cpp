#include "hexapod/analysis/note_method.hpp"

#include <Eigen/LU>

#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/pose_kinematics.hpp"
#include "hexapod/core/rotation.hpp"
#include "hexapod/core/statics.hpp"
#include "hexapod/core/units.hpp"

namespace hexapod {

Mat6<double> finite_motion_jacobian(const Geometry<double>& g, ReferencePoint plane,
                                    double translation_step, double rotation_step_arcsec) {
  const Vec6<double> nominal = leg_lengths(g, g.base_T_platform_nominal);
  Mat6<double> m;
  for (int k = 0; k < 6; ++k) {
    Vec3<double> dt = Vec3<double>::Zero(), angles = Vec3<double>::Zero();
    double step_note_units;  // um or arcsec
    if (k < 3) {
      dt[k] = translation_step;
      step_note_units = translation_step / units::kUm;
    } else {
      angles[k - 3] = rotation_step_arcsec * units::kArcsec;
      step_note_units = rotation_step_arcsec;
    }
    const Pose<double> moved =
        pose_about(g, g.reference(plane), dt, tip_tilt_twist(angles.x(), angles.y(), angles.z()));
    m.col(k) = (leg_lengths(g, moved) - nominal) / units::kUm / step_note_units;
  }
  return m;
}

DeflectionMatrix<double> note_focus_move_matrix(
    const Geometry<double>& g, const std::array<LegCompliance<double>, kLegs>& legs,
    ReferencePoint plane, double weight_newton, double focus_move_m) {
  const Pose<double>& nominal = g.base_T_platform_nominal;
  const Pose<double> moved = pose_about(
      g, g.reference(plane), (focus_move_m * (nominal.rotation * Vec3<double>::UnitZ())).eval(),
      Mat3<double>::Identity().eval());
  const auto forces_at = [&](const Pose<double>& pose) {
    PoseKinematics<double> k = pose_kinematics(g, pose, g.reference(plane));
    invert_jacobians(&k);  // U is NaN where J_cm is singular
    return k.force_vectors();
  };
  const Mat6<double> inverse_plane = nominal_jacobian(g, plane).inverse();
  const Vec6<double> compliances = leg_compliances(legs, leg_lengths(g, nominal));
  return deflection_matrix<double>(inverse_plane, compliances,
                                   (forces_at(moved) - forces_at(nominal)).eval(), weight_newton);
}

}  // namespace hexapod
