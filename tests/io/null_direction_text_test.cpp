// Tests of io/null_direction_text.hpp: the words for each kind of near-null direction of
// configuration 2's leg 5 (calibration/null_direction.hpp classifies them), and one line per
// distinct description with the count of the directions it stands for.
#include "hexapod/io/null_direction_text.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "hexapod/analysis/note_values.hpp"
#include "hexapod/core/ring_geometry.hpp"

namespace hexapod::io::null_direction_text_test {
namespace {

constexpr int kLeg = 4;

std::string words(const Eigen::VectorXd& direction) {
  const Geometry<double> g = ring_geometry(note::configuration(2));
  return describe_null_direction(classify_null_direction(kLeg, direction, g));
}

TEST(NullDirectionText, NamesTheKnownDegeneracies) {
  const Geometry<double> g = ring_geometry(note::configuration(2));
  const Pose<double>& pose = g.base_T_platform_nominal;
  const Vec3<double> along = (pose * g.b_platform[kLeg] - g.a_base[kLeg]).normalized();
  Eigen::VectorXd offset_along = Eigen::VectorXd::Zero(kLegParameters);
  offset_along.segment<3>(kAx) = -along;
  offset_along[kOffset] = 1;
  EXPECT_NE(words(offset_along)
                .find("leg 5: the offset and the position "
                      "of its joints along the leg"),
            std::string::npos);
  Eigen::VectorXd single = Eigen::VectorXd::Zero(kLegParameters);
  single[kBz] = 1;
  EXPECT_NE(words(single).find("b_z barely changes the leg length"), std::string::npos);
  Eigen::VectorXd together = Eigen::VectorXd::Zero(kLegParameters);
  const Vec3<double> across = along.cross(Vec3<double>::UnitZ()).normalized();
  together.segment<3>(kAx) = across;
  together.segment<3>(kBx) = pose.rotation.transpose() * across;
  EXPECT_NE(words(together).find("both of its joints"), std::string::npos);
  Eigen::VectorXd gain_offset = Eigen::VectorXd::Zero(kLegParameters);
  gain_offset[kOffset] = 0.68;
  gain_offset[kGain] = -1;
  EXPECT_NE(words(gain_offset).find("the offset and the gain"), std::string::npos);
  Eigen::VectorXd other = Eigen::VectorXd::Zero(kLegParameters);
  other[kAz] = 0.8;
  other[kOffset] = -0.6;
  EXPECT_EQ(words(other),
            "leg 5: a_z and offset cannot be told apart with these poses (direction: a_z 0.80, "
            "offset -0.60)");
}

TEST(NullDirectionText, ACombinationListsItsComponentsWithAnAnd) {
  NullDirection d;
  d.leg = 1;
  d.kind = NullDirectionKind::kCombination;
  d.components = {{kOffset, -0.7}, {kAz, 0.5}, {kBy, 0.3}};
  EXPECT_EQ(describe_null_direction(d),
            "leg 2: offset, a_z and b_y cannot be told apart with these poses (direction: offset "
            "-0.70, a_z 0.50, b_y 0.30)");
}

TEST(NullDirectionText, OneLinePerDistinctDescription) {
  NullDirection gain;
  gain.leg = 2;
  gain.kind = NullDirectionKind::kGainUnseen;
  NullDirection a_x = gain;
  a_x.kind = NullDirectionKind::kJointCoordinate;
  a_x.parameter = kAx;
  const std::vector<std::string> lines = undetermined_directions({gain, a_x, gain, gain});
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], describe_null_direction(gain) + " (3 directions)");
  EXPECT_EQ(lines[1], describe_null_direction(a_x));
  EXPECT_EQ(lines[0].rfind("leg 3: the gain barely changes the model", 0), 0u) << lines[0];
  EXPECT_TRUE(undetermined_directions({}).empty());
}

}  // namespace
}  // namespace hexapod::io::null_direction_text_test
