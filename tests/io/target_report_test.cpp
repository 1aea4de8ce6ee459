// Tests of io/target_report.hpp on target bundles of simulated tracker data of configuration 2:
// the text's residual table (a row per target, the moved target's down-weighted sightings from
// the pose it moved), the warning, the estimated targets' table, the tracker frame and the
// bundle's size, within 100 columns; the JSON's keys, units and nulls.
#include "hexapod/io/target_report.hpp"

#include <gtest/gtest.h>

#include <string>

#include "hexapod/core/units.hpp"
#include "support/text_lines.hpp"
#include "support/tracker_metrology.hpp"

namespace hexapod::io::target_report_test {
namespace {

using support::find_line;
using support::line_wider_than;
using support::lines_of;

struct Report {
  TargetData data;
  TargetBundle bundle;
};

// 60 poses of 4 targets (estimated or surveyed, with 3 base targets when surveyed); T3 knocked by
// 0.3 mm from pose 31 on.
Report report(bool estimated) {
  const Design d = support::note_design(2);
  const SimulationOptions o = support::tracker_options(60, 4, estimated ? 0 : 3);
  SimulatedMetrology s = simulate_metrology(d, o);
  for (std::size_t k = 30; k < s.target_measurements.size(); ++k)
    *s.target_measurements[k].platform_tracker[2] +=
        (o.base_T_tracker.inverse() * s.true_poses[k]).rotation *
        Vec3<double>(0.3 * units::kMm, 0, 0);
  Report r;
  r.data = target_data("data.csv", s.target_measurements, LegReadings{});
  TargetSurvey survey = s.survey;
  if (estimated) survey.platform.clear();
  r.bundle = target_bundle(d.geometry, d.readings, s.target_measurements, survey, {});
  return r;
}

const TargetContext kContext{"targets.yaml", "10 um"};

TEST(TargetReport, TextNamesTheMovedTargetAndFitsTheTerminal) {
  const Report r = report(false);
  const std::string text = target_text(r.data, r.bundle, kContext);
  const std::vector<std::string> lines = lines_of(text);
  EXPECT_EQ(line_wider_than(text, 100), "") << text;
  EXPECT_EQ(lines[0].rfind("laser-tracker targets: 4 on the platform, 3 on the base, positions "
                           "from the survey targets.yaml;",
                           0),
            0u)
      << text;
  const int table = find_line(lines, "target     sightings");
  ASSERT_GE(table, 0) << text;
  EXPECT_EQ(lines[table + 1].rfind("  T1              60", 0), 0u) << lines[table + 1];
  EXPECT_NE(lines[table + 3].find("30, from pose P31"), std::string::npos) << lines[table + 3];
  EXPECT_EQ(lines[table + 5].rfind("  B1              60", 0), 0u) << lines[table + 5];
  EXPECT_GE(find_line(lines, "WARNING: targets whose sightings the robust stage down-weights"), 0);
  EXPECT_GE(find_line(lines, "  T3: 30 of 60 sightings down-weighted, the first at pose P31;"), 0)
      << text;
  EXPECT_LT(find_line(lines, "the targets' positions as estimated"), 0) << "surveyed";
  const int frame = find_line(lines, "tracker frame (base_T_tracker, R = Rx Ry Rz)");
  ASSERT_GE(frame, 0);
  EXPECT_NE(lines[frame].find("fixed by the base targets"), std::string::npos);
  EXPECT_EQ(lines[frame + 1].rfind("                 x               y               z", 0), 0u);
  EXPECT_GE(find_line(lines, "60 poses estimated (base frame); 1 sigma at most"), 0);
  EXPECT_GE(find_line(lines, "bundle: 408 unknowns (0 of them the gauge), "), 0) << text;
}

TEST(TargetReport, TextShowsTheEstimatedTargets) {
  const Report r = report(true);
  const std::string text = target_text(r.data, r.bundle, {"", "10 um"});
  const std::vector<std::string> lines = lines_of(text);
  EXPECT_EQ(line_wider_than(text, 100), "") << text;
  EXPECT_EQ(lines[0].rfind("laser-tracker targets: 4 on the platform, positions estimated; noise "
                           "10 um",
                           0),
            0u)
      << text;
  const int table = find_line(lines, "target      x [mm]      y [mm]      z [mm]     sigma x");
  ASSERT_GE(table, 0) << text;
  EXPECT_EQ(lines[table + 1].rfind("  T1       612.", 0), 0u) << lines[table + 1];
  EXPECT_GE(find_line(lines,
                      "tracker frame (base_T_tracker, R = Rx Ry Rz) and its 1 sigma, fitted "
                      "with the legs"),
            0)
      << text;
}

TEST(TargetReport, JsonHasTheTargetsFrameAndPoses) {
  const Report r = report(false);
  const nlohmann::json j = target_json(r.data, r.bundle, kContext);
  EXPECT_EQ(j["survey"], "targets.yaml");
  EXPECT_EQ(j["target_noise"], "10 um");
  EXPECT_FALSE(j["targets_estimated"].get<bool>());
  ASSERT_EQ(j["platform_targets"].size(), 4u);
  EXPECT_EQ(j["platform_targets"][2]["target"], "T3");
  EXPECT_EQ(j["platform_targets"][2]["down_weighted"], 30);
  EXPECT_EQ(j["platform_targets"][2]["first_down_weighted_pose"], "P31");
  EXPECT_TRUE(j["platform_targets"][0]["first_down_weighted_pose"].is_null());
  EXPECT_TRUE(j["platform_targets"][0]["sigma_um"].is_null()) << "surveyed";
  EXPECT_DOUBLE_EQ(j["platform_targets"][0]["position_mm"][0].get<double>(),
                   r.bundle.targets_platform[0].x() / units::kMm);
  EXPECT_DOUBLE_EQ(j["platform_targets"][2]["residual_rms_um"].get<double>(),
                   r.bundle.platform_residuals[2].rms / units::kUm);
  ASSERT_EQ(j["base_targets"].size(), 3u);
  EXPECT_EQ(j["moved_targets"], nlohmann::json::array({"T3"}));
  EXPECT_TRUE(j["tracker_frame"]["from_base_targets"].get<bool>());
  EXPECT_DOUBLE_EQ(j["tracker_frame"]["sigma_position_um"][2].get<double>(),
                   r.bundle.frame_sigma[2] / units::kUm);
  ASSERT_EQ(j["poses"].size(), 60u);
  EXPECT_EQ(j["poses"][59]["pose_id"], "P60");
  EXPECT_DOUBLE_EQ(j["poses"][5]["sigma_rotation_arcsec"][1].get<double>(),
                   r.bundle.poses[5].sigma[4] / units::kArcsec);
  EXPECT_EQ(j["unknowns"], r.bundle.unknowns);
  EXPECT_TRUE(j["robust_stage"].get<bool>());
  EXPECT_TRUE(j["variance_factor"].is_number());
  const Report e = report(true);
  const nlohmann::json je = target_json(e.data, e.bundle, {"", "10 um"});
  EXPECT_TRUE(je["survey"].is_null());
  EXPECT_DOUBLE_EQ(je["platform_targets"][1]["sigma_um"][0].get<double>(),
                   e.bundle.target_sigmas[1].x() / units::kUm);
}

}  // namespace
}  // namespace hexapod::io::target_report_test
