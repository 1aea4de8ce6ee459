#include "hexapod/analysis/reference_pose.hpp"

#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/leg_readings.hpp"
#include "hexapod/core/rotation.hpp"

namespace hexapod {

LegLengthsForDisplacement leg_lengths_for_displacement(const Design& design, ReferencePoint about,
                                                       const Vec3<double>& translation,
                                                       const Vec3<double>& angles,
                                                       bool small_angle) {
  const Geometry<double>& g = design.geometry;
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
  r.readings = leg_readings_from_lengths(design.readings, r.lengths);
  r.nominal_readings = leg_readings_from_lengths(design.readings, r.nominal_lengths);
  return r;
}

DisplacementForLengths displacement_for_legs(const Design& design, ReferencePoint about,
                                             const Vec6<double>& values, LegInput input) {
  const Geometry<double>& g = design.geometry;
  DisplacementForLengths r;
  r.nominal_lengths = leg_lengths(g, g.base_T_platform_nominal);
  switch (input) {
    case LegInput::kLengths:
      r.lengths = values;
      break;
    case LegInput::kChanges:
      r.lengths = r.nominal_lengths + values;
      break;
    case LegInput::kReadings:
      r.lengths = leg_lengths_from_readings(design.readings, values);
      break;
  }
  r.readings = leg_readings_from_lengths(design.readings, r.lengths);
  r.fk = forward_kinematics(g, r.lengths, g.base_T_platform_nominal);
  if (r.fk.status != FkStatus::kConverged) return r;
  Mat3<double> rotation;
  displacement_about(g, g.reference(about), r.fk.pose, &r.translation, &rotation);
  r.angles = tip_tilt_twist_angles(rotation);
  return r;
}

}  // namespace hexapod
