// Verifies core/rotation.hpp against the note's Appendix A: the active, right-handed Rx, Ry, Rz
// (Eqs. 25-26), the Euler product of Eq. 27 (and that Eq. 28's printed element (1,3) is a
// misprint), the identities of Eqs. 29-30, the small-angle error of Eqs. 35-36, the inverse of tip,
// tilt and twist, and Rodrigues' formula across its small-angle branch.
#include "hexapod/core/rotation.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <random>

#include "hexapod/core/units.hpp"

namespace hexapod::rotation_test {
namespace {

using units::kArcsec;
using units::kDeg;
using units::kPi;

// Elements of a rotation are O(1) and built from a handful of products: a few ulps of 1.
constexpr double kRoundoff = 1e-14;
// Near the Rodrigues threshold |v| = 1e-8 an element differs from 1 by ~1e-16, which is what
// double can resolve there: two ulps of 1.
constexpr double kTwoUlpsOfOne = 2 * 2.220446049250313e-16;
// Eq. 35: the neglected terms of Eq. 36 are products of two angles (plus third-order terms), so
// their largest element is at most |theta|^2 = theta_x^2 + theta_y^2 + theta_z^2 for small angles.
constexpr double kSecondOrderFactor = 1.0;
// The note's requirement (Eq. 35-36): 1 arcsec of tip or tilt.
constexpr double kOneArcsec = kArcsec;

double max_abs_diff(const Mat3<double>& a, const Mat3<double>& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

void expect_rotation(const Mat3<double>& r) {
  EXPECT_LT(max_abs_diff(r.transpose() * r, Mat3<double>::Identity()), kRoundoff);
  EXPECT_NEAR(r.determinant(), 1.0, kRoundoff);
}

TEST(RotationTest, AxisRotationsAreOrthonormalWithUnitDeterminant) {
  for (const double angle : {-2.5, -0.3, 0.0, 0.7, 1.9, 3.1}) {
    SCOPED_TRACE(angle);
    expect_rotation(rot_x(angle));
    expect_rotation(rot_y(angle));
    expect_rotation(rot_z(angle));
  }
}

TEST(RotationTest, AxisRotationsAreActiveAndRightHanded) {
  const Vec3<double> ex = Vec3<double>::UnitX(), ey = Vec3<double>::UnitY(),
                     ez = Vec3<double>::UnitZ();
  // A positive quarter turn about each axis carries the next axis into the one after (x->y->z->x).
  EXPECT_LT((rot_z(90 * kDeg) * ex - ey).norm(), kRoundoff);
  EXPECT_LT((rot_x(90 * kDeg) * ey - ez).norm(), kRoundoff);
  EXPECT_LT((rot_y(90 * kDeg) * ez - ex).norm(), kRoundoff);
  // And agrees with Eigen's (active, right-handed) angle-axis at a general angle.
  const double a = 0.37;
  EXPECT_LT(max_abs_diff(rot_x(a), Eigen::AngleAxisd(a, ex).toRotationMatrix()), kRoundoff);
  EXPECT_LT(max_abs_diff(rot_y(a), Eigen::AngleAxisd(a, ey).toRotationMatrix()), kRoundoff);
  EXPECT_LT(max_abs_diff(rot_z(a), Eigen::AngleAxisd(a, ez).toRotationMatrix()), kRoundoff);
}

TEST(RotationTest, EulerZyzIsTheProductOfEq27) {
  std::mt19937 rng(27);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (int k = 0; k < 100; ++k) {
    const double phi = angle(rng), theta = angle(rng), gamma = angle(rng);
    // An independent construction of Rz(phi) Ry(theta) Rz(gamma).
    const Mat3<double> expected = (Eigen::AngleAxisd(phi, Vec3<double>::UnitZ()) *
                                   Eigen::AngleAxisd(theta, Vec3<double>::UnitY()) *
                                   Eigen::AngleAxisd(gamma, Vec3<double>::UnitZ()))
                                      .toRotationMatrix();
    EXPECT_LT(max_abs_diff(euler_zyz(phi, theta, gamma), expected), kRoundoff);
  }
}

TEST(RotationTest, EulerZyzElement13IsCosPhiSinThetaNotTheEq28Misprint) {
  const double phi = 0.4, theta = 0.9, gamma = -1.2;
  const double element = euler_zyz(phi, theta, gamma)(0, 2);
  EXPECT_NEAR(element, std::cos(phi) * std::sin(theta), kRoundoff);
  const double misprint = std::sin(phi) * std::sin(theta);
  EXPECT_GT(std::abs(element - misprint), 0.1);
}

TEST(RotationTest, Eq29RotationAboutXFromEulerAngles) {
  for (const double t : {-1.3, -0.2, 0.0, 0.5, 2.2}) {
    SCOPED_TRACE(t);
    EXPECT_LT(max_abs_diff(rot_x(t), euler_zyz(3 * kPi / 2, t, -3 * kPi / 2)), kRoundoff);
  }
}

TEST(RotationTest, Eq30RotationsAboutYAndZFromEulerAngles) {
  for (const double t : {-1.3, -0.2, 0.0, 0.5, 2.2}) {
    SCOPED_TRACE(t);
    EXPECT_LT(max_abs_diff(rot_y(t), euler_zyz(0.0, t, 0.0)), kRoundoff);
    EXPECT_LT(max_abs_diff(rot_z(t), euler_zyz(t, 0.0, 0.0)), kRoundoff);
    EXPECT_LT(max_abs_diff(rot_z(t), euler_zyz(0.0, 0.0, t)), kRoundoff);
  }
}

TEST(RotationTest, SmallAngleFormDiffersByAtMostTheSquaredAngle) {
  std::mt19937 rng(35);
  std::uniform_real_distribution<double> angle(-0.01, 0.01);
  for (int k = 0; k < 200; ++k) {
    const double tx = angle(rng), ty = angle(rng), tz = angle(rng);
    const double theta_sq = tx * tx + ty * ty + tz * tz;
    const double diff = max_abs_diff(tip_tilt_twist(tx, ty, tz), tip_tilt_twist_small(tx, ty, tz));
    EXPECT_LE(diff, kSecondOrderFactor * theta_sq);
  }
}

TEST(RotationTest, SmallAngleErrorIsSecondOrder) {
  // Halving every angle quarters the error of Eq. 36 (to within the third-order terms).
  const double tx = 3e-3, ty = -2e-3, tz = 1e-3;
  const double full = max_abs_diff(tip_tilt_twist(tx, ty, tz), tip_tilt_twist_small(tx, ty, tz));
  const double half = max_abs_diff(tip_tilt_twist(tx / 2, ty / 2, tz / 2),
                                   tip_tilt_twist_small(tx / 2, ty / 2, tz / 2));
  EXPECT_NEAR(full / half, 4.0, 0.05);
}

TEST(RotationTest, SmallAngleFormIsGoodToOneArcsecAt400Arcsec) {
  // The note's argument after Eq. 35: with every angle at +-400 arcsec the neglected terms stay
  // below the 1 arcsec requirement.
  const double a = 400 * kArcsec;
  for (const double sx : {-1.0, 1.0})
    for (const double sy : {-1.0, 1.0})
      for (const double sz : {-1.0, 1.0}) {
        const double diff = max_abs_diff(tip_tilt_twist(sx * a, sy * a, sz * a),
                                         tip_tilt_twist_small(sx * a, sy * a, sz * a));
        EXPECT_LT(diff, kOneArcsec);
      }
}

TEST(RotationTest, SmallAngleFormExceedsOneArcsecBeyondTheNotesLimit) {
  // The limit of the argument is theta^2 = 1 arcsec, theta = 454 arcsec: at 500 arcsec on every
  // axis Eq. 36 is no longer good to 1 arcsec, so the previous test has teeth.
  const double a = 500 * kArcsec;
  EXPECT_GT(max_abs_diff(tip_tilt_twist(a, a, a), tip_tilt_twist_small(a, a, a)), kOneArcsec);
}

TEST(RotationTest, TipTiltTwistAnglesInvertsTipTiltTwist) {
  std::mt19937 rng(33);
  // Open interval (-pi/2, pi/2).
  std::uniform_real_distribution<double> angle(std::nextafter(-kPi / 2, 0.0), kPi / 2);
  for (int k = 0; k < 1000; ++k) {
    const Vec3<double> expected(angle(rng), angle(rng), angle(rng));
    const Vec3<double> got =
        tip_tilt_twist_angles(tip_tilt_twist(expected.x(), expected.y(), expected.z()));
    // asin and the two atan2 lose accuracy as 1 / cos(theta_y) towards gimbal lock.
    const double tolerance = kRoundoff / std::cos(expected.y());
    EXPECT_LT((got - expected).cwiseAbs().maxCoeff(), tolerance) << expected.transpose();
  }
}

TEST(RotationTest, EulerZyzAnglesInvertEulerZyz) {
  std::mt19937 rng(35);
  std::uniform_real_distribution<double> turn(-kPi, kPi), tilt(1e-6, kPi - 1e-6);
  for (int k = 0; k < 1000; ++k) {
    const Vec3<double> expected(turn(rng), tilt(rng), turn(rng));
    const Vec3<double> got = euler_zyz_angles(euler_zyz(expected.x(), expected.y(), expected.z()));
    // atan2 of the sine-scaled entries: rounding over sin(theta).
    const double tolerance = kRoundoff / std::sin(expected.y());
    EXPECT_LT((got - expected).cwiseAbs().maxCoeff(), tolerance) << expected.transpose();
  }
  // Eq. 29 and 30: Rx(t) = R(3 pi / 2, t, -3 pi / 2), Ry(t) = R(0, t, 0).
  const double t = 1e-3;
  EXPECT_LT((euler_zyz_angles(rot_x(t)) - Vec3<double>(-kPi / 2, t, kPi / 2)).norm(), kRoundoff);
  EXPECT_LT((euler_zyz_angles(rot_y(t)) - Vec3<double>(0, t, 0)).norm(), kRoundoff);
  // theta = 0 and pi: only phi + gamma (or phi - gamma) is defined; the angles give R back.
  for (const double theta : {0.0, kPi}) {
    const Mat3<double> r = euler_zyz(0.3, theta, 0.5);
    const Vec3<double> a = euler_zyz_angles(r);
    EXPECT_LT(max_abs_diff(euler_zyz(a.x(), a.y(), a.z()), r), kRoundoff) << theta;
  }
}

TEST(RotationTest, RotationFromVectorIsOrthonormal) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> component(-2.0, 2.0);
  for (int k = 0; k < 100; ++k) {
    const Vec3<double> v(component(rng), component(rng), component(rng));
    SCOPED_TRACE(v.transpose());
    expect_rotation(rotation_from_vector(v));
  }
}

TEST(RotationTest, RotationFromVectorMatchesEigenAngleAxis) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> component(-2.0, 2.0);
  for (int k = 0; k < 100; ++k) {
    const Vec3<double> v(component(rng), component(rng), component(rng));
    const Mat3<double> expected = Eigen::AngleAxisd(v.norm(), v.normalized()).toRotationMatrix();
    EXPECT_LT(max_abs_diff(rotation_from_vector(v), expected), kRoundoff) << v.transpose();
  }
}

TEST(RotationTest, RotationFromVectorIsContinuousThroughTheSmallAngleBranch) {
  // The series branch is taken for |v| < 1e-8. On both sides the result must match the series to
  // third order (exact to 1e-25 here) within what double resolves.
  const Vec3<double> axis = Vec3<double>(0.3, -0.5, 0.8).normalized();
  for (const double norm : {1e-9, 0.5e-8, 0.999999e-8, 1e-8, 1.000001e-8, 2e-8, 1e-7}) {
    const Vec3<double> v = norm * axis;
    const Mat3<double> k = skew(v);
    const Mat3<double> expected = Mat3<double>::Identity() + k + 0.5 * k * k + k * k * k / 6.0;
    EXPECT_LT(max_abs_diff(rotation_from_vector(v), expected), kTwoUlpsOfOne) << norm;
  }
}

}  // namespace
}  // namespace hexapod::rotation_test
