// The conventions a metrology file's orientation columns may be written in: the documented one of
// each form (docs/formats.md, "Metrology data (CSV)") and the others a tracker or a script
// commonly writes, which calibrate tries on the data (calibration/plausibility.hpp) to say when
// the file was probably written in one of them:
//
// clang-format off
//   angles (rx, ry, rz)        kAnglesXyz         R = Rx(rx) Ry(ry) Rz(rz)        documented
//                              kAnglesZyx         R = Rz(rz) Ry(ry) Rx(rx)        reversed order
//                              kAnglesXyzPassive  R = (Rx(rx) Ry(ry) Rz(rz))^T    passive
//                              kAnglesZyxPassive  R = (Rz(rz) Ry(ry) Rx(rx))^T    both
//   quaternion (qw, qx, qy, qz) kQuaternionWxyz   q = (w, x, y, z) = (qw, qx, qy, qz)  documented
//                              kQuaternionXyzw    q = (qz, qw, qx, qy): x, y, z, w written
//                                                 under the columns qw, qx, qy, qz
//                              kQuaternionConjugate      R^T of kQuaternionWxyz (passive)
//                              kQuaternionXyzwConjugate  R^T of kQuaternionXyzw
//   Euler (phi, theta, gamma)  kEulerZyz          R = Rz(phi) Ry(theta) Rz(gamma)  documented
//   (the note's Eq. 27)        kEulerZyzReversed  R = Rz(gamma) Ry(theta) Rz(phi)  reversed order
//                              kEulerZyzPassive   R = (Rz(phi) Ry(theta) Rz(gamma))^T  passive
// clang-format on
//
// q is Hamilton's, R its active rotation (as Eigen::Quaterniond), normalised. The values are the
// columns as read, in SI: (rx, ry, rz) or (phi, theta, gamma) in rad, or (qw, qx, qy, qz) by
// column name.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "hexapod/core/types.hpp"

namespace hexapod::io {

enum class OrientationForm { kAngles, kQuaternion, kEulerZyz };

enum class OrientationConvention {
  kAnglesXyz,
  kAnglesZyx,
  kAnglesXyzPassive,
  kAnglesZyxPassive,
  kQuaternionWxyz,
  kQuaternionXyzw,
  kQuaternionConjugate,
  kQuaternionXyzwConjugate,
  kEulerZyz,
  kEulerZyzReversed,
  kEulerZyzPassive,
};

// The documented convention of a form.
OrientationConvention documented_convention(OrientationForm form);

// The other conventions of a form, in the order of the table above.
std::vector<OrientationConvention> alternative_conventions(OrientationForm form);

// R under a convention from the columns' values (angles: the first three).
Mat3<double> rotation_under(OrientationConvention convention, const Eigen::Vector4d& values);

// The values of R in a form's documented convention, the inverse of rotation_under: the angles
// of tip_tilt_twist_angles (|ry| <= 90 deg); the quaternion with qw >= 0; the Euler angles of
// euler_zyz_angles (theta in [0, 180] deg; at theta = 0 or 180 deg, where only phi + gamma or
// phi - gamma is defined, gamma = 0). The last value is 0 for three angles.
Eigen::Vector4d orientation_values(OrientationForm form, const Mat3<double>& rotation);

// In words for a report: "R = Rz(rz) Ry(ry) Rx(rx) (the angles in the reversed order)".
std::string convention_text(OrientationConvention convention);

// A short name for JSON: "angles_zyx", "quaternion_xyzw", ...
std::string convention_name(OrientationConvention convention);

}  // namespace hexapod::io
