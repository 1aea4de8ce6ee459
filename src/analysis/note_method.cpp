#include "analysis/note_method.hpp"

#include "core/kinematics.hpp"
#include "core/rotation.hpp"
#include "core/units.hpp"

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

}  // namespace hexapod
