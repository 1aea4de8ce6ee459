// `hexapod ik` and `hexapod fk` end to end: a round trip through both, readings, limits (exit 1
// with a warning), values with a space or split over two arguments, and a clear failure.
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

TEST(KinematicsCli, FkFromIksReadingsGivesThePoseBack) {
  // The default design reads lengths (offset 0, gain 1); with --set the readings differ.
  const std::string design = "--set 'readings={offset: 600 mm, gain: 2}' --reference focal_plane";
  const CommandResult ik = run_hexapod("ik --json " + design + " --x '25 um' --ry 3arcsec");
  ASSERT_EQ(ik.status, 0) << ik.err;
  const nlohmann::json j = nlohmann::json::parse(ik.out);
  std::string readings;
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(j["readings_mm"][i].get<double>(), (j["leg_lengths_mm"][i].get<double>() - 600) / 2,
                1e-9);
    char item[64];
    std::snprintf(item, sizeof item, " %.12fmm", j["readings_mm"][i].get<double>());
    readings += item;
  }
  const CommandResult fk = run_hexapod("fk --json " + design + " --readings" + readings);
  ASSERT_EQ(fk.status, 0) << fk.err;
  const nlohmann::json pose = nlohmann::json::parse(fk.out);
  EXPECT_NEAR(pose["translation_um"][0].get<double>(), 25, 1e-5);
  EXPECT_NEAR(pose["rotation_arcsec"][1].get<double>(), 3, 1e-5);
}

TEST(KinematicsCli, ReadingsInRevolutionsGoBothWays) {
  const std::string design =
      "--set 'readings={unit: rev, offset: 600 mm, gain: 75.69 mm/rev}' --reference focal_plane";
  const CommandResult ik = run_hexapod("ik --json " + design + " --x '25 um' --ry 3arcsec");
  ASSERT_EQ(ik.status, 0) << ik.err;
  const nlohmann::json j = nlohmann::json::parse(ik.out);
  std::string readings;
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(j["readings_rev"][i].get<double>(),
                (j["leg_lengths_mm"][i].get<double>() - 600) / 75.69, 1e-12);
    char item[64];
    std::snprintf(item, sizeof item, "%s%.14frev", i ? "," : " ",
                  j["readings_rev"][i].get<double>());
    readings += item;
  }
  const CommandResult fk = run_hexapod("fk --json " + design + " --readings" + readings);
  ASSERT_EQ(fk.status, 0) << fk.err;
  const nlohmann::json pose = nlohmann::json::parse(fk.out);
  EXPECT_NEAR(pose["translation_um"][0].get<double>(), 25, 1e-5);
  EXPECT_NEAR(pose["rotation_arcsec"][1].get<double>(), 3, 1e-5);
  const CommandResult text = run_hexapod("ik " + design + " --x '25 um'");
  EXPECT_NE(text.out.find("reading [rev]"), std::string::npos) << text.out;
  // A reading without its unit, or a length for a design that reads revolutions, is named.
  const CommandResult bare = run_hexapod("fk " + design + " --readings 1,1,1,1,1,1");
  EXPECT_EQ(bare.status, 2);
  EXPECT_NE(bare.err.find("--readings (leg 1) 1: missing unit: expected a number of revolutions "
                          "such as '12.5 rev'"),
            std::string::npos)
      << bare.err;
  const CommandResult length = run_hexapod("fk " + design + " --readings 1mm,1,1,1,1,1");
  EXPECT_EQ(length.status, 2);
  EXPECT_NE(length.err.find("unit 'mm' is a length, not a number of revolutions"),
            std::string::npos)
      << length.err;
}

TEST(KinematicsCli, AViolatedLimitWarnsAndExitsOne) {
  const std::string rfi = " --requirements configs/requirements/decam-rfi.yaml";
  const CommandResult far = run_hexapod("ik --z 500mm" + rfi);
  EXPECT_EQ(far.status, 1) << far.err;
  EXPECT_NE(far.out.find("warning: leg stroke: leg "), std::string::npos) << far.out;
  const CommandResult near = run_hexapod("ik --z 5um" + rfi);
  EXPECT_EQ(near.status, 0) << near.err;
  EXPECT_NE(near.out.find("  limits of configs/requirements/decam-rfi.yaml:\n    checked: leg "
                          "stroke, joint angle, leg clearance\n    within every one\n"),
            std::string::npos)
      << near.out;
  // Without --requirements nothing is checked.
  const CommandResult unchecked = run_hexapod("ik --z 500mm");
  EXPECT_EQ(unchecked.status, 0);
  EXPECT_EQ(unchecked.out.find("warning"), std::string::npos);
}

// The note's example (Section 4): dx = 10 um at the motion plate of configuration 1 in 1 um steps.
TEST(KinematicsCli, IkInWholeSteps) {
  const CommandResult ik =
      run_hexapod("ik configs/decam-configuration-1.yaml --json --x 10um --step 1um");
  ASSERT_EQ(ik.status, 0) << ik.err;
  const nlohmann::json j = nlohmann::json::parse(ik.out);
  EXPECT_EQ(j.at("steps"), nlohmann::json::parse("[3, -7, 4, 4, -7, 3]"));
  EXPECT_EQ(j.at("step_um").get<double>(), 1);
  const nlohmann::json& e = j.at("rounded_pose_error_um_arcsec");
  for (const char* key : {"x", "y", "z", "theta_x", "theta_y", "theta_z"})
    EXPECT_TRUE(e.at(key).is_number()) << key;
  const CommandResult text =
      run_hexapod("ik configs/decam-configuration-1.yaml --x 10um --step 1um");
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("pose error of the rounded move"), std::string::npos) << text.out;
  const CommandResult plain = run_hexapod("ik --json --x 10um");
  ASSERT_EQ(plain.status, 0) << plain.err;
  EXPECT_FALSE(nlohmann::json::parse(plain.out).contains("steps"));
}

// Eq. 29: Rx(t) = R(3 pi / 2, t, -3 pi / 2); the Euler form gives the tip's lengths, and fk of
// them reports those Euler angles back (to the 1e-12 mm the lengths are printed with).
TEST(KinematicsCli, EulerAnglesAreAPoseInput) {
  const CommandResult euler = run_hexapod("ik --json --euler 270deg,20arcsec,-270deg --z 5um");
  const CommandResult tip = run_hexapod("ik --json --rx 20arcsec --z 5um");
  ASSERT_EQ(euler.status, 0) << euler.err;
  ASSERT_EQ(tip.status, 0) << tip.err;
  const nlohmann::json a = nlohmann::json::parse(euler.out), b = nlohmann::json::parse(tip.out);
  std::string list;
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(a["leg_lengths_mm"][i].get<double>(), b["leg_lengths_mm"][i].get<double>(), 1e-12)
        << i;
    char item[64];
    std::snprintf(item, sizeof item, "%s%.12fmm", i ? "," : "",
                  b["leg_lengths_mm"][i].get<double>());
    list += item;
  }
  EXPECT_NEAR(a["rotation_arcsec"][0].get<double>(), 20, 1e-9);
  const CommandResult fk = run_hexapod("fk --json --lengths " + list);
  ASSERT_EQ(fk.status, 0) << fk.err;
  const nlohmann::json e = nlohmann::json::parse(fk.out)["euler_zyz_deg"];
  EXPECT_NEAR(e[0].get<double>(), -90, 1e-4);  // phi, defined to 1e-12 mm / (20 arcsec lever)
  EXPECT_NEAR(e[1].get<double>() * 3600, 20, 1e-5);
  EXPECT_NEAR(e[2].get<double>(), 90, 1e-4);
  EXPECT_NE(
      run_hexapod("ik --euler -90deg,20arcsec,90deg")
          .out.find(
              "Euler angles (note Eq. 27): phi = -90.0000 deg, theta = 20.00000 arcsec, gamma "
              "= 90.0000 deg"),
      std::string::npos);
  for (const char* bad :
       {"--euler 1deg,2deg", "--euler 1deg,2,3deg", "--euler 0deg,0deg,0deg --rx 1arcsec",
        "--euler 0deg,0deg,0deg --small-angle"}) {
    const CommandResult r = run_hexapod(std::string("ik ") + bad);
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_TRUE(r.out.empty()) << bad;
  }
}

TEST(KinematicsCli, BadStepsAreNamed) {
  for (const char* step : {"0um", "-1um", "1", "1m", "0.1nm", "abc", "1arcsec"}) {
    const CommandResult ik = run_hexapod(std::string("ik --x 10um --step ") + step);
    EXPECT_EQ(ik.status, 2) << step;
    EXPECT_NE(ik.err.find(std::string("--step ") + step + ":"), std::string::npos)
        << step << ": " << ik.err;
    EXPECT_TRUE(ik.out.empty()) << step;
  }
}

TEST(KinematicsCli, AValueSplitOverTwoArgumentsIsNamed) {
  const CommandResult ik = run_hexapod("ik --x 25 um");
  EXPECT_EQ(ik.status, 2);
  EXPECT_NE(ik.err.find("the value of --x is split over two arguments ('25' 'um'): write --x "
                        "25um or --x '25 um'"),
            std::string::npos)
      << ik.err;
  EXPECT_TRUE(ik.out.empty());
  EXPECT_EQ(run_hexapod("ik --x '25 um'").status, 0);
  EXPECT_EQ(run_hexapod("ik --x=25um").status, 0);
}

}  // namespace
}  // namespace hexapod::support::kinematics_cli_test
