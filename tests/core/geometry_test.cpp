// The joint geometry (src/hexapod/core/geometry.hpp): the mean joint distance of a ring design is
// its closed form, and turning the design about the base z axis keeps every leg length.
#include "hexapod/core/geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "hexapod/analysis/note_values.hpp"
#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/ring_geometry.hpp"

namespace hexapod::geometry_test {
namespace {

constexpr double kRounding = 1e-12;  // m: sums and products of ~1 m values

TEST(Geometry, MeanJointDistanceOfARingDesign) {
  const RingParameters<double> rings = note::configuration(2);
  const Geometry<double> g = ring_geometry(rings);
  // Every platform joint is at radius r, height (A' - A) / 2 below the motion-plate centre.
  const double dz = (rings.joint_separation - rings.plate_separation) / 2;
  EXPECT_NEAR(mean_joint_distance(g, Vec3<double>(Vec3<double>::Zero())),
              std::hypot(rings.motion_radius, dz), kRounding);
  const Vec3<double> focal = g.reference(ReferencePoint::kFocalPlane);
  EXPECT_NEAR(mean_joint_distance(g, focal), std::hypot(rings.motion_radius, dz - focal.z()),
              kRounding);
}

TEST(Geometry, TurningAboutBaseZKeepsLegLengths) {
  const Geometry<double> g = ring_geometry(note::configuration(2));
  const Geometry<double> turned = rotated_about_base_z(g, 0.3);
  const Vec6<double> before = leg_lengths(g, g.base_T_platform_nominal);
  const Vec6<double> after = leg_lengths(turned, turned.base_T_platform_nominal);
  for (int i = 0; i < kLegs; ++i) EXPECT_NEAR(before[i], after[i], kRounding);
}

}  // namespace
}  // namespace hexapod::geometry_test
