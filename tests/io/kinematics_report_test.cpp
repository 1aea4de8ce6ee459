// Tests of io/kinematics_report.hpp: ik's and fk's text (header, units, one row per leg) and JSON
// (the same numbers in um, arcsec and mm, with the readings) for configuration 2; large motions
// in mm and deg; a violated limit as a warning; ik --step's step counts and pose error, or why
// the error could not be found.
#include "hexapod/io/kinematics_report.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "hexapod/analysis/note_values.hpp"
#include "hexapod/core/units.hpp"
#include "support/requirement_fixtures.hpp"
#include "support/text_lines.hpp"

namespace hexapod::io::kinematics_report_test {
namespace {

using support::lines_of;

using units::kArcsec;
using units::kUm;

const KinematicsContext kContext{"design.yaml", ReferencePoint::kFocalPlane, {}, std::nullopt};

TEST(KinematicsReport, IkTextAndJson) {
  Design d = note::design(2);
  d.readings.offset.fill(600 * units::kMm);
  d.readings.gain.fill(2);
  const LegLengthsForDisplacement ik = leg_lengths_for_displacement(
      d, kContext.about, Vec3<double>(25 * kUm, 0, 0), Vec3<double>(kArcsec, 0, 0), true);
  const std::vector<std::string> lines = lines_of(ik_text(d, ik, kContext));
  ASSERT_EQ(lines.size(), 12u);
  EXPECT_EQ(lines[0], "hexapod ik: " + d.name);
  EXPECT_EQ(lines[1], "  pose about the focal_plane:");
  EXPECT_EQ(lines[2], "    dx = 25.00000 um, dy = 0 um, dz = 0 um");
  EXPECT_EQ(lines[3], "    theta_x = 1.000000 arcsec, theta_y = 0 arcsec, theta_z = 0 arcsec");
  EXPECT_EQ(lines[4],
            "  (small-angle rotation, note Eq. 36; readings from the design's offsets and gains)");
  EXPECT_EQ(lines[5], "  leg        length [mm]     change [um]      reading [mm]");
  EXPECT_EQ(lines[6].rfind("  1     ", 0), 0u);
  for (const std::string& line : lines) EXPECT_LE(line.size(), 100u) << line;
  const nlohmann::json j = ik_json(d, ik, kContext);
  EXPECT_EQ(j.at("reference"), "focal_plane");
  EXPECT_EQ(j.at("design").at("file"), "design.yaml");
  EXPECT_EQ(j.at("translation_um")[0].get<double>(), 25 * kUm / kUm);
  ASSERT_EQ(j.at("length_changes_um").size(), 6u);
  EXPECT_EQ(j.at("length_changes_um")[2].get<double>(),
            (ik.lengths[2] - ik.nominal_lengths[2]) / kUm);
  EXPECT_EQ(j.at("rotation"), "small-angle I + Mx tx + My ty + Mz tz (note Eq. 36)");
  EXPECT_DOUBLE_EQ(j.at("readings_mm")[0].get<double>(), (ik.lengths[0] / units::kMm - 600) / 2);
  EXPECT_EQ(j.at("reading_gains")[3].get<double>(), 2);
  EXPECT_TRUE(j.at("limits").is_null());
}

// Readings in motor revolutions show in rev, in the text and in the JSON's keys.
TEST(KinematicsReport, ReadingsInRevolutionsShowInRevolutions) {
  Design d = note::design(2);
  d.readings.unit = ReadingUnit::kRevolution;
  d.readings.offset.fill(600 * units::kMm);
  d.readings.gain.fill(75.69 * units::kMm);
  const LegLengthsForDisplacement ik = leg_lengths_for_displacement(
      d, kContext.about, Vec3<double>(25 * kUm, 0, 0), Vec3<double>(kArcsec, 0, 0), true);
  const std::vector<std::string> lines = lines_of(ik_text(d, ik, kContext));
  ASSERT_EQ(lines.size(), 12u);
  EXPECT_EQ(lines[5], "  leg        length [mm]     change [um]     reading [rev]");
  const double reading_rev = (ik.lengths[0] - 600 * units::kMm) / (75.69 * units::kMm);
  char expected[32];
  std::snprintf(expected, sizeof expected, "%18.8f", reading_rev);
  EXPECT_EQ(lines[6].substr(lines[6].size() - 18), expected) << lines[6];
  const nlohmann::json j = ik_json(d, ik, kContext);
  EXPECT_FALSE(j.contains("readings_mm"));
  EXPECT_FALSE(j.contains("reading_gains"));
  EXPECT_DOUBLE_EQ(j.at("readings_rev")[0].get<double>(), reading_rev);
  EXPECT_DOUBLE_EQ(j.at("reading_gains_mm_per_rev")[3].get<double>(), 75.69);
  EXPECT_DOUBLE_EQ(j.at("reading_offsets_mm")[3].get<double>(), 600);

  d.readings.unit = ReadingUnit::kCount;
  d.readings.gain.fill(50e-9);
  const nlohmann::json counts = ik_json(d, ik, kContext);
  EXPECT_DOUBLE_EQ(counts.at("reading_gains_nm_per_count")[0].get<double>(), 50);
  EXPECT_EQ(lines_of(ik_text(d, ik, kContext))[5],
            "  leg        length [mm]     change [um]   reading [count]");
}

TEST(KinematicsReport, FkTextAndJsonReadWell) {
  const Design d = note::design(2);
  Vec6<double> changes = Vec6<double>::Zero();
  changes[0] = 10 * kUm;
  const DisplacementForLengths fk =
      displacement_for_legs(d, kContext.about, changes, LegInput::kChanges);
  ASSERT_EQ(fk.fk.status, FkStatus::kConverged);
  const std::vector<std::string> lines = lines_of(fk_text(d, fk, kContext));
  ASSERT_EQ(lines.size(), 17u);
  EXPECT_EQ(lines[0], "hexapod fk: " + d.name);
  EXPECT_EQ(lines[1], "  pose about the focal_plane (R = Rx Ry Rz, note Eq. 33):");
  EXPECT_EQ(lines[2].rfind("    dx = ", 0), 0u);
  EXPECT_EQ(lines[5].rfind("    theta_x = ", 0), 0u);
  EXPECT_EQ(lines[8].rfind("    Euler angles (note Eq. 27): phi = ", 0), 0u) << lines[8];
  EXPECT_EQ(lines[9], "  leg        length [mm]     change [um]      reading [mm]");
  EXPECT_EQ(lines[16].rfind("  converged in " + std::to_string(fk.fk.iterations) +
                                " Newton iterations; largest leg residual ",
                            0),
            0u);
  const nlohmann::json j = fk_json(d, fk, kContext);
  EXPECT_EQ(j.at("iterations"), fk.fk.iterations);
  EXPECT_EQ(j.at("rotation_arcsec")[1].get<double>(), fk.angles[1] / kArcsec);
  EXPECT_EQ(j.at("rotation_convention"), "R = Rx(theta_x) Ry(theta_y) Rz(theta_z) (note Eq. 33)");
  EXPECT_DOUBLE_EQ(j.at("length_changes_um")[0].get<double>(),
                   (fk.lengths[0] - fk.nominal_lengths[0]) / kUm);
}

// ik --step: a steps column, then the step and the pose error in um and arcsec; the JSON's counts
// are integers and its error keyed by axis. Without steps neither appears.
TEST(KinematicsReport, WholeStepsShowTheirCountsAndThePoseError) {
  const Design d = note::design(1);
  const LegLengthsForDisplacement ik = leg_lengths_for_displacement(
      d, ReferencePoint::kMotionPlate, Vec3<double>(10 * kUm, 0, 0), Vec3<double>::Zero(), false);
  const WholeSteps steps = whole_steps(d.geometry, ReferencePoint::kMotionPlate, ik, kUm);
  ASSERT_TRUE(steps.pose_error.has_value());
  KinematicsContext context = kContext;
  context.about = ReferencePoint::kMotionPlate;
  const std::vector<std::string> lines = lines_of(ik_text(d, ik, context, steps));
  ASSERT_EQ(lines.size(), 17u);
  EXPECT_EQ(lines[6], "  leg        length [mm]     change [um]      reading [mm]       steps");
  EXPECT_EQ(lines[7].substr(lines[7].size() - 12), "           3");
  EXPECT_EQ(lines[8].substr(lines[8].size() - 12), "          -7");
  EXPECT_EQ(lines[13],
            "  steps of 1.000 um: each leg's change rounded to the nearest whole step (halves away "
            "from zero)");
  EXPECT_EQ(lines[15].rfind("    dx = ", 0), 0u) << lines[15];
  EXPECT_NE(lines[15].find(" um, dy = "), std::string::npos) << lines[15];
  EXPECT_EQ(lines[16].rfind("    theta_x = ", 0), 0u) << lines[16];
  EXPECT_NE(lines[16].find(" arcsec, theta_y = "), std::string::npos) << lines[16];
  for (const std::string& line : lines) EXPECT_LE(line.size(), 100u) << line;

  const nlohmann::json j = ik_json(d, ik, context, steps);
  EXPECT_EQ(j.at("step_um").get<double>(), 1);
  ASSERT_EQ(j.at("steps").size(), 6u);
  EXPECT_TRUE(j.at("steps")[1].is_number_integer());
  EXPECT_EQ(j.at("steps")[1].get<int>(), -7);
  const nlohmann::json& e = j.at("rounded_pose_error_um_arcsec");
  ASSERT_EQ(e.size(), 6u);
  EXPECT_EQ(e.at("x").get<double>(), (*steps.pose_error)[0] / kUm);
  EXPECT_EQ(e.at("theta_z").get<double>(), (*steps.pose_error)[5] / kArcsec);
  for (const char* key : {"y", "z", "theta_x", "theta_y"}) EXPECT_TRUE(e.contains(key)) << key;

  const nlohmann::json without = ik_json(d, ik, context);
  EXPECT_FALSE(without.contains("steps"));
  EXPECT_FALSE(without.contains("rounded_pose_error_um_arcsec"));
  EXPECT_EQ(lines_of(ik_text(d, ik, context)).size(), 13u);
}

TEST(KinematicsReport, AnErrorForwardKinematicsCouldNotFindIsNull) {
  const Design d = note::design(1);
  const LegLengthsForDisplacement ik = leg_lengths_for_displacement(
      d, ReferencePoint::kMotionPlate, Vec3<double>(10 * kUm, 0, 0), Vec3<double>::Zero(), false);
  WholeSteps steps = whole_steps(d.geometry, ReferencePoint::kMotionPlate, ik, kUm);
  steps.fk.status = FkStatus::kNoProgress;
  steps.pose_error.reset();
  const std::vector<std::string> lines = lines_of(ik_text(d, ik, kContext, steps));
  EXPECT_EQ(lines.back(), std::string("    not computed: fk of the rounded lengths failed: ") +
                              fk_status_message(FkStatus::kNoProgress));
  EXPECT_TRUE(ik_json(d, ik, kContext, steps).at("rounded_pose_error_um_arcsec").is_null());
}

// A large motion reads in mm and deg, never as 123836.2409 um or 30793.3515 arcsec.
TEST(KinematicsReport, LargeMotionsInMmAndDeg) {
  const Design d = note::design(2);
  const LegLengthsForDisplacement ik =
      leg_lengths_for_displacement(d, kContext.about, Vec3<double>(0, 0, 20 * units::kMm),
                                   Vec3<double>(0, 0, 2 * units::kDeg), false);
  const DisplacementForLengths fk =
      displacement_for_legs(d, kContext.about, ik.lengths, LegInput::kLengths);
  ASSERT_EQ(fk.fk.status, FkStatus::kConverged);
  const std::vector<std::string> lines = lines_of(fk_text(d, fk, kContext));
  EXPECT_EQ(lines[4], "    dz = 20.00000 mm");
  EXPECT_EQ(lines[7], "    theta_z = 2.000000 deg");
}

// With limits: one warning per violated limit, naming the leg and the stroke.
TEST(KinematicsReport, AViolatedLimitIsAWarning) {
  const Design d = note::design(2);
  Requirements r;
  r.stroke = StrokeRequirement{support::assumed(), true, {}, {}};
  r.stroke->min.fill(-15 * units::kMm);
  r.stroke->max.fill(15 * units::kMm);
  const LegLengthsForDisplacement ik = leg_lengths_for_displacement(
      d, kContext.about, Vec3<double>(0, 0, 500 * units::kMm), Vec3<double>::Zero(), false);
  Vec6<double> displacement = Vec6<double>::Zero();
  displacement[2] = 500 * units::kMm;
  KinematicsContext context = kContext;
  context.limits =
      KinematicsLimits{"rfi.yaml",
                       {},
                       check_placement(d.geometry, placement_limits(d.geometry, r), kContext.about,
                                       ik.base_T_platform, displacement)};
  const std::vector<std::string> lines = lines_of(ik_text(d, ik, context));
  ASSERT_EQ(lines.size(), 17u);
  EXPECT_EQ(lines[13], "  limits of rfi.yaml:");
  EXPECT_EQ(lines[14], "    checked: leg stroke");
  EXPECT_EQ(lines[15].rfind("    warning: leg stroke: leg ", 0), 0u) << lines[15];
  EXPECT_NE(lines[15].find("outside its stroke"), std::string::npos);
  EXPECT_EQ(lines[16].rfind("      also outside their stroke: legs ", 0), 0u) << lines[16];
  for (const std::string& line : lines) EXPECT_LE(line.size(), 100u) << line;
  const nlohmann::json j = ik_json(d, ik, context);
  EXPECT_FALSE(j.at("limits").at("pass").get<bool>());
  EXPECT_EQ(j.at("limits").at("violations")[0].at("limit"), "leg stroke");
}

}  // namespace
}  // namespace hexapod::io::kinematics_report_test
