// `hexapod ik` and `hexapod fk` about a reference point p (platform frame, Geometry::reference):
//
//   ik   T = pose_about(p, dt, R)  (Eq. 3), R = Rx Ry Rz (Eq. 33) or I + Mx tx + My ty + Mz tz
//        (Eq. 36, small_angle); the leg lengths |T b_i - a_i| (Eqs. 5-6)
//   fk   T from the leg lengths by Newton from the nominal pose (core/forward_kinematics.hpp);
//        dt = T p - T0 p and the tip, tilt and twist of R = R_T R_T0^T (displacement_about)
//
// in actuator terms too: the reading of leg i is (L_i - offset_i) / gain_i, and fk may be given
// readings, L_i = offset_i + gain_i reading_i (the design's LegReadings, as calibrate defines
// them: core/design.hpp). Base frame; SI units (m, rad), readings in the design's reading unit
// (m for a length, rev or count: core/design.hpp, ReadingUnit).
#pragma once

#include "hexapod/core/design.hpp"
#include "hexapod/core/forward_kinematics.hpp"
#include "hexapod/core/geometry.hpp"

namespace hexapod {

struct LegLengthsForDisplacement {
  Vec3<double> translation;  // dt of p, m
  Vec3<double> angles;       // theta_x, theta_y, theta_z, rad
  bool small_angle = false;  // R from Eq. 36 instead of the exact Eq. 33
  Pose<double> base_T_platform;
  Vec6<double> lengths;           // m
  Vec6<double> nominal_lengths;   // m, at the nominal pose
  Vec6<double> readings;          // the reading unit: what the actuators read at `lengths`
  Vec6<double> nominal_readings;  // the reading unit, at the nominal pose
};

LegLengthsForDisplacement leg_lengths_for_displacement(const Design& design, ReferencePoint about,
                                                       const Vec3<double>& translation,
                                                       const Vec3<double>& angles,
                                                       bool small_angle);

// What fk is given for each leg.
enum class LegInput {
  kLengths,   // absolute lengths between the joint centres, m
  kChanges,   // changes from the nominal leg lengths, m
  kReadings,  // actuator readings in the design's reading unit (converted by its LegReadings)
};

struct DisplacementForLengths {
  Vec6<double> lengths;   // m, the target
  Vec6<double> readings;  // the reading unit (m, rev or count), at the target lengths
  Vec6<double> nominal_lengths;
  FkResult<double> fk;
  // Meaningful only when fk.status == FkStatus::kConverged.
  Vec3<double> translation = Vec3<double>::Zero();  // dt of p, m
  Vec3<double> angles = Vec3<double>::Zero();       // tip, tilt, twist about p, rad
};

DisplacementForLengths displacement_for_legs(const Design& design, ReferencePoint about,
                                             const Vec6<double>& values, LegInput input);

}  // namespace hexapod
