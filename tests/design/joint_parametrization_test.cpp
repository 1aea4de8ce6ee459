// The joint forms of the design vector (src/hexapod/design/joint_parametrization.hpp,
// parametrization.hpp): any design round-trips through its values, the symmetric form rebuilds
// legs 3-6 from legs 1-2 and refuses a design that is not three-fold symmetric, and the design at
// the values is an explicit-joint design.
#include "hexapod/design/joint_parametrization.hpp"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>

#include "hexapod/design/parametrization.hpp"
#include "hexapod/io/design_loader.hpp"

namespace hexapod::joint_parametrization_test {
namespace {

const std::string kSource = HEXAPOD_SOURCE_DIR;
// Values are copied, or turned by a rotation of unit determinant: a few ulps of 1 m.
constexpr double kCopied = 1e-12;
// The Rubin table is given to the micrometre; legs 3-6 rebuilt from legs 1-2 differ from it by
// the rounding of the turned coordinates, below 1.5 um (sqrt(2) of a half-micrometre each way).
constexpr double kTableRounding = 1.5e-6;

Design rubin() { return io::load_design_file(kSource + "/configs/rubin-camera-hexapod.yaml"); }

double largest_joint_difference(const Geometry<double>& a, const Geometry<double>& b) {
  double d = 0;
  for (int i = 0; i < kLegs; ++i) {
    d = std::max(d, (a.a_base[i] - b.a_base[i]).norm());
    d = std::max(d, (a.b_platform[i] - b.b_platform[i]).norm());
  }
  return d;
}

TEST(JointParametrization, NamesAreTheDesignFileKeysAndUnique) {
  for (const bool symmetric : {false, true}) {
    const std::vector<std::string> names = joint_variable_names(symmetric);
    EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
    EXPECT_EQ(names.size(), symmetric ? 13u : 39u);
    EXPECT_EQ(names.front(), "base_joints[1].x");
    EXPECT_EQ(names.back(), "platform_pose.translation.z");
  }
  EXPECT_EQ(joint_variable_names(false)[3 * kLegs], "platform_joints[1].x");
}

TEST(JointParametrization, EveryDesignRoundTripsThroughItsValues) {
  for (const std::string file : {"rubin-camera-hexapod.yaml", "decam-configuration-2.yaml"}) {
    const Design design = io::load_design_file(kSource + "/configs/" + file);
    const DesignBasis basis = design_basis(Parametrization::kJoints, design);
    const std::vector<double> values = values_of_design(Parametrization::kJoints, design);
    const Design back = design_at(basis, design, values);
    EXPECT_FALSE(back.rings) << file << ": the design at joint values is explicit joints";
    EXPECT_LE(largest_joint_difference(back.geometry, design.geometry), kCopied) << file;
    EXPECT_LE((back.geometry.base_T_platform_nominal.translation -
               design.geometry.base_T_platform_nominal.translation)
                  .norm(),
              kCopied);
    for (int k = 0; k < kReferencePoints; ++k)
      EXPECT_EQ(back.geometry.reference_platform[k], design.geometry.reference_platform[k]);
  }
}

TEST(JointParametrization, SymmetricFormRebuildsLegsThreeToSix) {
  const Design design = rubin();
  const DesignBasis basis = design_basis(Parametrization::kSymmetricJoints, design);
  EXPECT_NEAR(basis.joints.pair_turn, -2 * units::kPi / 3, kCopied)
      << "Rubin's pairs go clockwise: leg 3 is leg 1 turned by -120 deg";
  const std::vector<double> values = values_of_design(Parametrization::kSymmetricJoints, design);
  const Geometry<double> g = design_geometry(basis, values);
  EXPECT_LE(largest_joint_difference(g, design.geometry), kTableRounding);

  const Design decam = io::load_design_file(kSource + "/configs/decam-configuration-2.yaml");
  const DesignBasis ring_basis = design_basis(Parametrization::kSymmetricJoints, decam);
  EXPECT_NEAR(ring_basis.joints.pair_turn, 2 * units::kPi / 3, kCopied);
  EXPECT_LE(
      largest_joint_difference(
          design_geometry(ring_basis, values_of_design(Parametrization::kSymmetricJoints, decam)),
          decam.geometry),
      kCopied);
}

TEST(JointParametrization, SymmetricFormRefusesAnAsymmetricDesign) {
  Design design = rubin();
  design.geometry.b_platform[4].y() += 1e-4;  // 0.1 mm
  try {
    design_basis(Parametrization::kSymmetricJoints, design);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("platform_joints[5] is not platform_joints[1] turned by "
                                         "240 deg"),
              std::string::npos)
        << e.what();
  }
  EXPECT_NO_THROW(design_basis(Parametrization::kJoints, design));
}

TEST(JointParametrization, RingFormsNeedRings) {
  EXPECT_THROW(design_basis(Parametrization::kSymmetric, rubin()), std::invalid_argument);
  EXPECT_THROW(values_of_design(Parametrization::kFree, rubin()), std::invalid_argument);
}

}  // namespace
}  // namespace hexapod::joint_parametrization_test
