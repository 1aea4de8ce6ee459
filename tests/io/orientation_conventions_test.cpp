// Tests of io/orientation_conventions.hpp: the documented conventions are the format's (Rx Ry Rz,
// and the Hamilton quaternion as Eigen reads it), each alternative is the rotation its name says
// (the reversed order, the passive form, the scalar last, the conjugate), every convention has
// its own name and words, and the lists hold each form's own.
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
  for (const OrientationForm form : {OrientationForm::kAngles, OrientationForm::kQuaternion}) {
    std::vector<OrientationConvention> all = alternative_conventions(form);
    EXPECT_EQ(all.size(), 3u);
    for (const OrientationConvention c : all) EXPECT_NE(c, documented_convention(form));
    all.push_back(documented_convention(form));
    for (const OrientationConvention c : all) {
      EXPECT_TRUE(names.insert(convention_name(c)).second) << convention_name(c);
      EXPECT_TRUE(words.insert(convention_text(c)).second) << convention_text(c);
      EXPECT_EQ(convention_name(c).rfind(form == OrientationForm::kAngles ? "angles" : "quat", 0),
                0u);
    }
  }
  EXPECT_EQ(names.size(), 8u);
}

}  // namespace
}  // namespace hexapod::io::orientation_conventions_test
