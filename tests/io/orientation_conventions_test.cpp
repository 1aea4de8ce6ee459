// Tests of io/orientation_conventions.hpp: the documented conventions are the format's (Rx Ry Rz,
// and the Hamilton quaternion as Eigen reads it), each alternative is the rotation its name says
// (the reversed order, the passive form, the scalar last, the conjugate), the note's Euler angles
// (Eq. 27) and their alternatives, every convention has its own name and words, the lists hold
// each form's own, and each form's values of a rotation give it back (rotation -> values ->
// rotation), at the Euler angles' gimbal poses theta = 0 and 180 deg too.
#include "hexapod/io/orientation_conventions.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <set>

#include "hexapod/core/rotation.hpp"
#include "hexapod/core/units.hpp"

namespace hexapod::io::orientation_conventions_test {
namespace {

using units::kDeg;

// Products of a few rotations of magnitude-1 elements: a few roundings (~1e-16).
constexpr double kSameRotation = 1e-15;

const double kRx = 10 * kDeg, kRy = -20 * kDeg, kRz = 30 * kDeg;

double difference(const Mat3<double>& a, const Mat3<double>& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

Eigen::Quaterniond turn() {
  return Eigen::AngleAxisd(kRx, Eigen::Vector3d::UnitX()) *
         Eigen::AngleAxisd(kRy, Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(kRz, Eigen::Vector3d::UnitZ());
}

TEST(OrientationConventions, TheDocumentedOnesAreTheFormats) {
  const Mat3<double> r = tip_tilt_twist(kRx, kRy, kRz);
  EXPECT_EQ(documented_convention(OrientationForm::kAngles), OrientationConvention::kAnglesXyz);
  EXPECT_EQ(documented_convention(OrientationForm::kQuaternion),
            OrientationConvention::kQuaternionWxyz);
  EXPECT_EQ(rotation_under(OrientationConvention::kAnglesXyz, {kRx, kRy, kRz, 0}), r);
  const Eigen::Quaterniond q = turn();
  EXPECT_LE(
      difference(
          rotation_under(OrientationConvention::kQuaternionWxyz, {q.w(), q.x(), q.y(), q.z()}), r),
      kSameRotation);
}

TEST(OrientationConventions, EachAlternativeIsTheRotationItsNameSays) {
  const Mat3<double> r = tip_tilt_twist(kRx, kRy, kRz);
  const Eigen::Vector4d angles(kRx, kRy, kRz, 0);
  EXPECT_LE(difference(rotation_under(OrientationConvention::kAnglesZyx, angles),
                       rot_z(kRz) * rot_y(kRy) * rot_x(kRx)),
            kSameRotation);
  EXPECT_EQ(rotation_under(OrientationConvention::kAnglesXyzPassive, angles), r.transpose());
  // (Rz Ry Rx)^T = Rx(-rx) Ry(-ry) Rz(-rz).
  EXPECT_LE(difference(rotation_under(OrientationConvention::kAnglesZyxPassive, angles),
                       tip_tilt_twist(-kRx, -kRy, -kRz)),
            kSameRotation);
  // x, y, z, w written under qw, qx, qy, qz: read with the scalar last, it is R again.
  const Eigen::Quaterniond q = turn();
  const Eigen::Vector4d shifted(q.x(), q.y(), q.z(), q.w());
  EXPECT_LE(difference(rotation_under(OrientationConvention::kQuaternionXyzw, shifted), r),
            kSameRotation);
  EXPECT_GT(difference(rotation_under(OrientationConvention::kQuaternionWxyz, shifted), r), 0.1)
      << "read as documented it is another rotation";
  EXPECT_LE(difference(rotation_under(OrientationConvention::kQuaternionXyzwConjugate, shifted),
                       r.transpose()),
            kSameRotation);
  const Eigen::Vector4d documented(q.w(), q.x(), q.y(), q.z());
  EXPECT_LE(difference(rotation_under(OrientationConvention::kQuaternionConjugate, documented),
                       r.transpose()),
            kSameRotation);
}

TEST(OrientationConventions, EveryConventionHasItsOwnNameAndWords) {
  std::set<std::string> names, words;
  for (const OrientationForm form :
       {OrientationForm::kAngles, OrientationForm::kQuaternion, OrientationForm::kEulerZyz}) {
    std::vector<OrientationConvention> all = alternative_conventions(form);
    EXPECT_EQ(all.size(), form == OrientationForm::kEulerZyz ? 2u : 3u);
    for (const OrientationConvention c : all) EXPECT_NE(c, documented_convention(form));
    all.push_back(documented_convention(form));
    for (const OrientationConvention c : all) {
      EXPECT_TRUE(names.insert(convention_name(c)).second) << convention_name(c);
      EXPECT_TRUE(words.insert(convention_text(c)).second) << convention_text(c);
      const char* prefix = form == OrientationForm::kAngles       ? "angles"
                           : form == OrientationForm::kQuaternion ? "quat"
                                                                  : "euler";
      EXPECT_EQ(convention_name(c).rfind(prefix, 0), 0u);
    }
  }
  EXPECT_EQ(names.size(), 11u);
}

TEST(OrientationConventions, TheEulerAnglesAreTheNotesAndTheirAlternativesWhatTheySay) {
  const double phi = 25 * kDeg, theta = 40 * kDeg, gamma = -70 * kDeg;
  const Eigen::Vector4d values(phi, theta, gamma, 0);
  EXPECT_EQ(documented_convention(OrientationForm::kEulerZyz), OrientationConvention::kEulerZyz);
  EXPECT_LE(difference(rotation_under(OrientationConvention::kEulerZyz, values),
                       rot_z(phi) * rot_y(theta) * rot_z(gamma)),
            kSameRotation);
  EXPECT_LE(difference(rotation_under(OrientationConvention::kEulerZyzReversed, values),
                       rot_z(gamma) * rot_y(theta) * rot_z(phi)),
            kSameRotation);
  EXPECT_LE(difference(rotation_under(OrientationConvention::kEulerZyzPassive, values),
                       (rot_z(phi) * rot_y(theta) * rot_z(gamma)).transpose()),
            kSameRotation);
}

// rotation -> values -> rotation for every form. Euler angles: theta = 0 (Rz(phi + gamma): only
// the sum is defined, gamma is written 0 and phi carries the sum) and theta = 180 deg (only
// phi - gamma), and near them, where phi and gamma are each found to ~1e-16 / sin(theta) but R
// to a few roundings.
TEST(OrientationConventions, EachFormsValuesGiveTheRotationBack) {
  const std::vector<Mat3<double>> rotations = {
      Mat3<double>::Identity(),
      tip_tilt_twist(kRx, kRy, kRz),
      euler_zyz(0.3, 0.0, 0.5),          // theta = 0: Rz(0.8)
      euler_zyz(-2.0, units::kPi, 0.4),  // theta = 180 deg
      euler_zyz(1.0, 1e-9, -0.25),       // near the gimbal pose
      euler_zyz(3.0, 2.0, -3.1),         // phi and gamma near +-180 deg
      euler_zyz(0.2, units::kPi - 1e-7, 1.1)};
  for (const OrientationForm form :
       {OrientationForm::kAngles, OrientationForm::kQuaternion, OrientationForm::kEulerZyz})
    for (std::size_t k = 0; k < rotations.size(); ++k) {
      const Eigen::Vector4d values = orientation_values(form, rotations[k]);
      EXPECT_LE(difference(rotation_under(documented_convention(form), values), rotations[k]),
                4 * kSameRotation)
          << convention_name(documented_convention(form)) << " rotation " << k;
    }
  // The gimbal pose: gamma is 0 and phi the sum of the two turns about z.
  const Eigen::Vector4d zenith =
      orientation_values(OrientationForm::kEulerZyz, euler_zyz(0.3, 0.0, 0.5));
  EXPECT_EQ(zenith[1], 0);
  EXPECT_EQ(zenith[2], 0);
  EXPECT_NEAR(zenith[0], 0.8, kSameRotation);
  // theta in [0, 180] deg; the quaternion's scalar not negative.
  const Mat3<double> r = rot_x(2.5) * rot_z(1.0);
  EXPECT_GE(orientation_values(OrientationForm::kEulerZyz, r)[1], 0);
  EXPECT_GE(orientation_values(OrientationForm::kQuaternion, r)[0], 0);
}

}  // namespace
}  // namespace hexapod::io::orientation_conventions_test
