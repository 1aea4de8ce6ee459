// `hexapod ik` and `hexapod fk` end to end: a round trip through both, and a clear failure.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/run_command.hpp"

namespace hexapod::support::kinematics_cli_test {
namespace {

TEST(KinematicsCli, IkThenFkRoundTrip) {
  const CommandResult ik =
      run_hexapod("ik --json --reference focal_plane --x 25um --z -5um --rx 1arcsec --rz 10arcsec");
  ASSERT_EQ(ik.status, 0) << ik.err;
  const nlohmann::json lengths = nlohmann::json::parse(ik.out)["leg_lengths_mm"];
  std::string list;
  for (int i = 0; i < 6; ++i) {
    char item[64];
    std::snprintf(item, sizeof item, "%s%.12fmm", i ? "," : "", lengths[i].get<double>());
    list += item;
  }
  const CommandResult fk = run_hexapod("fk --json --reference focal_plane --lengths " + list);
  ASSERT_EQ(fk.status, 0) << fk.err;
  const nlohmann::json pose = nlohmann::json::parse(fk.out);
  // Lengths printed to 1e-12 mm: the pose comes back to well below a nanometre.
  EXPECT_NEAR(pose["translation_um"][0].get<double>(), 25, 1e-5);
  EXPECT_NEAR(pose["translation_um"][2].get<double>(), -5, 1e-5);
  EXPECT_NEAR(pose["rotation_arcsec"][0].get<double>(), 1, 1e-5);
  EXPECT_NEAR(pose["rotation_arcsec"][2].get<double>(), 10, 1e-5);
}

TEST(KinematicsCli, FkOfOneLegMatchesEq13Column) {
  // dL_1 = 10 um moves the motion plate by 10 times Eq. 13's first column (to first order).
  const CommandResult fk = run_hexapod("fk --json --changes 10um,0um,0um,0um,0um,0um");
  ASSERT_EQ(fk.status, 0) << fk.err;
  const nlohmann::json pose = nlohmann::json::parse(fk.out);
  EXPECT_NEAR(pose["translation_um"][1].get<double>(), -5.10, 0.01);
  EXPECT_NEAR(pose["translation_um"][2].get<double>(), 2.27, 0.01);
  EXPECT_NEAR(pose["rotation_arcsec"][1].get<double>(), -1.47, 0.01);
}

TEST(KinematicsCli, ImpossibleLengthsFailClearly) {
  const CommandResult fk = run_hexapod("fk --lengths 300mm,300mm,300mm,300mm,300mm,300mm");
  EXPECT_EQ(fk.status, 2);
  EXPECT_NE(fk.err.find("no pose found"), std::string::npos) << fk.err;
  EXPECT_TRUE(fk.out.empty());
}

TEST(KinematicsCli, OptionWithoutUnitIsRejected) {
  const CommandResult ik = run_hexapod("ik --x 25");
  EXPECT_EQ(ik.status, 2);
  EXPECT_NE(ik.err.find("--x 25: missing unit"), std::string::npos) << ik.err;
  const CommandResult fk = run_hexapod("fk --changes 1um,2um");
  EXPECT_EQ(fk.status, 2);
  EXPECT_NE(fk.err.find("expected 6"), std::string::npos) << fk.err;
}

}  // namespace
}  // namespace hexapod::support::kinematics_cli_test
