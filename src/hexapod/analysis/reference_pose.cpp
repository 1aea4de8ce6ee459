#include "hexapod/analysis/reference_pose.hpp"

#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/rotation.hpp"

namespace hexapod {

LegLengthsForDisplacement leg_lengths_for_displacement(const Geometry<double>& g,
                                                       ReferencePoint about,
                                                       const Vec3<double>& translation,
                                                       const Vec3<double>& angles,
                                                       bool small_angle) {
  LegLengthsForDisplacement r;
  r.translation = translation;
  r.angles = angles;
  r.small_angle = small_angle;
  const Mat3<double> rotation = small_angle
                                    ? tip_tilt_twist_small(angles.x(), angles.y(), angles.z())
                                    : tip_tilt_twist(angles.x(), angles.y(), angles.z());
  r.base_T_platform = pose_about(g, g.reference(about), translation, rotation);
  r.lengths = leg_lengths(g, r.base_T_platform);
  r.nominal_lengths = leg_lengths(g, g.base_T_platform_nominal);
  return r;
}

DisplacementForLengths displacement_for_lengths(const Geometry<double>& g, ReferencePoint about,
                                                const Vec6<double>& lengths,
                                                bool changes_from_nominal) {
  DisplacementForLengths r;
  r.lengths = changes_from_nominal
                  ? Vec6<double>(leg_lengths(g, g.base_T_platform_nominal) + lengths)
                  : lengths;
  r.fk = forward_kinematics(g, r.lengths, g.base_T_platform_nominal);
  if (r.fk.status != FkStatus::kConverged) return r;
  Mat3<double> rotation;
  displacement_about(g, g.reference(about), r.fk.pose, &r.translation, &rotation);
  r.angles = tip_tilt_twist_angles(rotation);
  return r;
}

}  // namespace hexapod
