// Verifies calibration/null_direction.hpp on configuration 2's leg 5: the known degeneracies
// (offset against the joints along the leg, a single coordinate, both joints moved together,
// offset against gain) are recognised, anything else is a combination of its largest components,
// and the argument checks.
#include "hexapod/calibration/null_direction.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "hexapod/analysis/note_values.hpp"
#include "hexapod/core/ring_geometry.hpp"

namespace hexapod::null_direction_test {
namespace {

constexpr int kLeg = 4;

Geometry<double> nominal_geometry() { return ring_geometry(note::configuration(2)); }

Vec3<double> along_leg(const Geometry<double>& g) {
  const Pose<double>& pose = g.base_T_platform_nominal;
  return (pose * g.b_platform[kLeg] - g.a_base[kLeg]).normalized();
}

TEST(NullDirectionTest, TheKnownDegeneraciesAreRecognised) {
  const Geometry<double> g = nominal_geometry();
  const Vec3<double> along = along_leg(g);
  Eigen::VectorXd offset_along = Eigen::VectorXd::Zero(kLegParameters);
  offset_along.segment<3>(kAx) = -along;
  offset_along[kOffset] = 1;
  const NullDirection d = classify_null_direction(kLeg, offset_along, g);
  EXPECT_EQ(d.leg, kLeg);
  EXPECT_EQ(d.kind, NullDirectionKind::kOffsetAlongLeg);
  EXPECT_TRUE(d.components.empty());

  Eigen::VectorXd single = Eigen::VectorXd::Zero(kLegParameters);
  single[kBz] = -2;  // the scale and the sign do not matter
  const NullDirection s = classify_null_direction(kLeg, single, g);
  EXPECT_EQ(s.kind, NullDirectionKind::kJointCoordinate);
  EXPECT_EQ(s.parameter, kBz);

  Eigen::VectorXd together = Eigen::VectorXd::Zero(kLegParameters);
  const Vec3<double> across = along.cross(Vec3<double>::UnitZ()).normalized();
  together.segment<3>(kAx) = across;
  together.segment<3>(kBx) = g.base_T_platform_nominal.rotation.transpose() * across;
  EXPECT_EQ(classify_null_direction(kLeg, together, g).kind, NullDirectionKind::kJointsTogether);

  Eigen::VectorXd gain_offset = Eigen::VectorXd::Zero(kLegParameters);
  gain_offset[kOffset] = 0.68;
  gain_offset[kGain] = -1;
  EXPECT_EQ(classify_null_direction(kLeg, gain_offset, g).kind,
            NullDirectionKind::kOffsetAgainstGain);

  Eigen::VectorXd gain = Eigen::VectorXd::Zero(kLegParameters);
  gain[kGain] = 1;
  EXPECT_EQ(classify_null_direction(kLeg, gain, g).kind, NullDirectionKind::kGainUnseen);
  Eigen::VectorXd offset = Eigen::VectorXd::Zero(kLegParameters);
  offset[kOffset] = 1;
  EXPECT_EQ(classify_null_direction(kLeg, offset, g).kind, NullDirectionKind::kOffsetUnseen);
}

TEST(NullDirectionTest, AnythingElseIsItsLargestComponentsInOrder) {
  const Geometry<double> g = nominal_geometry();
  Eigen::VectorXd other = Eigen::VectorXd::Zero(kLegParameters);
  other[kAz] = 0.8;
  other[kOffset] = -0.6;
  other[kBx] = 0.01;  // a share of 1e-4: not named
  const NullDirection d = classify_null_direction(kLeg, other, g);
  EXPECT_EQ(d.kind, NullDirectionKind::kCombination);
  ASSERT_EQ(d.components.size(), 2u);
  EXPECT_EQ(d.components[0].first, kAz);
  EXPECT_EQ(d.components[1].first, kOffset);
  // The components of the unit direction.
  EXPECT_NEAR(d.components[0].second, 0.8 / other.norm(), 1e-15);
  EXPECT_NEAR(d.components[1].second, -0.6 / other.norm(), 1e-15);
}

TEST(NullDirectionTest, ClassifiesEveryColumnOfAnUncertainty) {
  const Geometry<double> g = nominal_geometry();
  LegUncertainty u;
  u.null_directions = Eigen::MatrixXd::Zero(kLegParameters, 2);
  u.null_directions(kGain, 0) = 1;
  u.null_directions(kAy, 1) = 1;
  const std::vector<NullDirection> d = classify_null_directions(kLeg, u, g);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].kind, NullDirectionKind::kGainUnseen);
  EXPECT_EQ(d[1].kind, NullDirectionKind::kJointCoordinate);
  EXPECT_EQ(d[1].parameter, kAy);
  EXPECT_TRUE(classify_null_directions(kLeg, LegUncertainty{}, g).empty());
}

TEST(NullDirectionTest, RejectsABadLegOrDirection) {
  const Geometry<double> g = nominal_geometry();
  Eigen::VectorXd unit = Eigen::VectorXd::Zero(kLegParameters);
  unit[kAx] = 1;
  EXPECT_THROW(classify_null_direction(6, unit, g), std::invalid_argument);
  EXPECT_THROW(classify_null_direction(-1, unit, g), std::invalid_argument);
  EXPECT_THROW(classify_null_direction(0, Eigen::VectorXd::Zero(kLegParameters), g),
               std::invalid_argument);
  EXPECT_THROW(classify_null_direction(0, Eigen::VectorXd::Ones(3), g), std::invalid_argument);
}

}  // namespace
}  // namespace hexapod::null_direction_test
