// Verifies calibration/frame_gauge.hpp: the fix moves rigidly displaced joints back onto the
// nominal ones and the frames with them, so that every leg vector is unchanged; the constraints
// see exactly the six rigid motions of a side.
#include "hexapod/calibration/frame_gauge.hpp"

#include <gtest/gtest.h>

#include <Eigen/SVD>

#include "hexapod/analysis/note_values.hpp"
#include "hexapod/core/ring_geometry.hpp"
#include "hexapod/core/units.hpp"

namespace hexapod {
namespace {

using units::kDeg;
using units::kMm;

TEST(FrameGauge, TheFixUndoesARigidMotionOfTheJointsAndKeepsEveryLeg) {
  const Geometry<double> nominal = ring_geometry(note::configuration(2));
  const Pose<double> g{tip_tilt_twist(0.3 * kDeg, -0.2 * kDeg, 1.0 * kDeg),
                       Vec3<double>(5, -3, 20) * kMm};
  const Pose<double> h{tip_tilt_twist(-0.1 * kDeg, 0.4 * kDeg, 0.2 * kDeg),
                       Vec3<double>(1, 2, -3) * kMm};
  std::array<Vec3<double>, kLegs> a, b;
  for (int i = 0; i < kLegs; ++i) {
    a[i] = g * nominal.a_base[i];
    b[i] = h * nominal.b_platform[i];
  }
  Pose<double> metrology = g, measured = h;
  const Pose<double> measured_pose{tip_tilt_twist(0.01, 0.02, -0.03), Vec3<double>(0, 0, 1)};
  const auto leg = [&](int i) {
    return Vec3<double>(metrology * measured_pose * measured.inverse() * b[i] - a[i]);
  };
  std::array<Vec3<double>, kLegs> before;
  for (int i = 0; i < kLegs; ++i) before[i] = leg(i);
  fix_gauge(nominal, {true, true}, &a, &b, &metrology, &measured);
  for (int i = 0; i < kLegs; ++i) {
    EXPECT_LT((a[i] - nominal.a_base[i]).norm(), 1e-12);
    EXPECT_LT((b[i] - nominal.b_platform[i]).norm(), 1e-12);
    // The leg vectors turn with the base gauge motion but keep their lengths.
    EXPECT_NEAR(leg(i).norm(), before[i].norm(), 1e-12);
  }
}

TEST(FrameGauge, TheConstraintsSeeTheSixRigidMotionsOfEachSideAndNothingElse) {
  const Geometry<double> nominal = ring_geometry(note::configuration(2));
  std::vector<std::array<int, 2>> columns;
  for (int i = 0; i < kLegs; ++i)
    for (int c = 0; c < 6; ++c) columns.push_back({i, c});
  columns.push_back({-1, 0});  // an offset, say
  const Eigen::MatrixXd g = gauge_constraints(nominal, {true, true}, columns);
  ASSERT_EQ(g.rows(), 12);
  ASSERT_EQ(g.cols(), 37);
  // An infinitesimal turn of the base joints about z and a shift of the platform ones in x.
  Eigen::VectorXd turn = Eigen::VectorXd::Zero(37), shift = Eigen::VectorXd::Zero(37);
  for (int i = 0; i < kLegs; ++i) {
    const Vec3<double> d = Vec3<double>::UnitZ().cross(nominal.a_base[i]);
    turn.segment<3>(6 * i) = d;
    shift[6 * i + 3] = 1;
  }
  EXPECT_GT((g * turn).norm(), 1e-3);
  EXPECT_GT((g * shift).norm(), 1);
  EXPECT_EQ(Eigen::JacobiSVD<Eigen::MatrixXd>(g).rank(), 12);
  // A step of the offset alone is not a gauge motion.
  Eigen::VectorXd offset = Eigen::VectorXd::Zero(37);
  offset[36] = 1;
  EXPECT_EQ((g * offset).norm(), 0);
  EXPECT_EQ(gauge_constraints(nominal, {false, true}, columns).rows(), 6);
}

}  // namespace
}  // namespace hexapod
