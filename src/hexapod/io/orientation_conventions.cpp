#include "hexapod/io/orientation_conventions.hpp"

#include <Eigen/Geometry>

#include "hexapod/core/rotation.hpp"

namespace hexapod::io {

OrientationConvention documented_convention(OrientationForm form) {
  switch (form) {
    case OrientationForm::kAngles:
      return OrientationConvention::kAnglesXyz;
    case OrientationForm::kQuaternion:
      return OrientationConvention::kQuaternionWxyz;
    case OrientationForm::kEulerZyz:
      return OrientationConvention::kEulerZyz;
  }
  return OrientationConvention::kAnglesXyz;
}

std::vector<OrientationConvention> alternative_conventions(OrientationForm form) {
  if (form == OrientationForm::kAngles)
    return {OrientationConvention::kAnglesZyx, OrientationConvention::kAnglesXyzPassive,
            OrientationConvention::kAnglesZyxPassive};
  if (form == OrientationForm::kEulerZyz)
    return {OrientationConvention::kEulerZyzReversed, OrientationConvention::kEulerZyzPassive};
  return {OrientationConvention::kQuaternionXyzw, OrientationConvention::kQuaternionConjugate,
          OrientationConvention::kQuaternionXyzwConjugate};
}

Mat3<double> rotation_under(OrientationConvention convention, const Eigen::Vector4d& v) {
  const auto quaternion = [](double w, double x, double y, double z) {
    return Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  };
  switch (convention) {
    case OrientationConvention::kAnglesXyz:
      return tip_tilt_twist(v[0], v[1], v[2]);
    case OrientationConvention::kAnglesZyx:
      return rot_z(v[2]) * rot_y(v[1]) * rot_x(v[0]);
    case OrientationConvention::kAnglesXyzPassive:
      return tip_tilt_twist(v[0], v[1], v[2]).transpose();
    case OrientationConvention::kAnglesZyxPassive:
      return (rot_z(v[2]) * rot_y(v[1]) * rot_x(v[0])).transpose();
    case OrientationConvention::kQuaternionWxyz:
      return quaternion(v[0], v[1], v[2], v[3]);
    case OrientationConvention::kQuaternionXyzw:
      return quaternion(v[3], v[0], v[1], v[2]);
    case OrientationConvention::kQuaternionConjugate:
      return quaternion(v[0], v[1], v[2], v[3]).transpose();
    case OrientationConvention::kQuaternionXyzwConjugate:
      return quaternion(v[3], v[0], v[1], v[2]).transpose();
    case OrientationConvention::kEulerZyz:
      return euler_zyz(v[0], v[1], v[2]);
    case OrientationConvention::kEulerZyzReversed:
      return euler_zyz(v[2], v[1], v[0]);
    case OrientationConvention::kEulerZyzPassive:
      return euler_zyz(v[0], v[1], v[2]).transpose();
  }
  return Mat3<double>::Identity();
}

Eigen::Vector4d orientation_values(OrientationForm form, const Mat3<double>& rotation) {
  Eigen::Vector4d values = Eigen::Vector4d::Zero();
  switch (form) {
    case OrientationForm::kAngles:
      values.head<3>() = tip_tilt_twist_angles(rotation);
      break;
    case OrientationForm::kEulerZyz:
      values.head<3>() = euler_zyz_angles(rotation);
      break;
    case OrientationForm::kQuaternion: {
      Eigen::Quaterniond q(rotation);
      if (q.w() < 0) q.coeffs() = -q.coeffs();
      values << q.w(), q.x(), q.y(), q.z();
      break;
    }
  }
  return values;
}

std::string convention_text(OrientationConvention convention) {
  switch (convention) {
    case OrientationConvention::kAnglesXyz:
      return "R = Rx(rx) Ry(ry) Rz(rz)";
    case OrientationConvention::kAnglesZyx:
      return "R = Rz(rz) Ry(ry) Rx(rx) (the angles in the reversed order)";
    case OrientationConvention::kAnglesXyzPassive:
      return "R = (Rx(rx) Ry(ry) Rz(rz))^T (the passive rotation)";
    case OrientationConvention::kAnglesZyxPassive:
      return "R = (Rz(rz) Ry(ry) Rx(rx))^T (the reversed order, passive)";
    case OrientationConvention::kQuaternionWxyz:
      return "the quaternion (w, x, y, z) in the columns qw, qx, qy, qz";
    case OrientationConvention::kQuaternionXyzw:
      return "the quaternion written x, y, z, w in the columns qw, qx, qy, qz (the scalar last)";
    case OrientationConvention::kQuaternionConjugate:
      return "the conjugate quaternion (the passive rotation, R^T)";
    case OrientationConvention::kQuaternionXyzwConjugate:
      return "the quaternion written x, y, z, w in the columns qw, qx, qy, qz, conjugated (R^T)";
    case OrientationConvention::kEulerZyz:
      return "R = Rz(phi) Ry(theta) Rz(gamma) (the note's Euler angles, Eq. 27)";
    case OrientationConvention::kEulerZyzReversed:
      return "R = Rz(gamma) Ry(theta) Rz(phi) (the Euler angles in the reversed order)";
    case OrientationConvention::kEulerZyzPassive:
      return "R = (Rz(phi) Ry(theta) Rz(gamma))^T (the passive rotation)";
  }
  return "";
}

std::string convention_name(OrientationConvention convention) {
  switch (convention) {
    case OrientationConvention::kAnglesXyz:
      return "angles_xyz";
    case OrientationConvention::kAnglesZyx:
      return "angles_zyx";
    case OrientationConvention::kAnglesXyzPassive:
      return "angles_xyz_passive";
    case OrientationConvention::kAnglesZyxPassive:
      return "angles_zyx_passive";
    case OrientationConvention::kQuaternionWxyz:
      return "quaternion_wxyz";
    case OrientationConvention::kQuaternionXyzw:
      return "quaternion_xyzw";
    case OrientationConvention::kQuaternionConjugate:
      return "quaternion_conjugate";
    case OrientationConvention::kQuaternionXyzwConjugate:
      return "quaternion_xyzw_conjugate";
    case OrientationConvention::kEulerZyz:
      return "euler_zyz";
    case OrientationConvention::kEulerZyzReversed:
      return "euler_zyz_reversed";
    case OrientationConvention::kEulerZyzPassive:
      return "euler_zyz_passive";
  }
  return "";
}

}  // namespace hexapod::io
