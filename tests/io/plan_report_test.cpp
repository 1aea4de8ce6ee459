// Tests of io/plan_report.hpp on a plan for configuration 2: the text's header, candidates line,
// sigma table (one planned and one random row per leg, held parameters shown as such) and planned
// poses; the JSON; and poses.csv, which reads back as the nominal readings at the planned poses.
#include "hexapod/io/plan_report.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "hexapod/io/builtin_inputs.hpp"
#include "hexapod/io/design_loader.hpp"
#include "hexapod/io/metrology_csv.hpp"
#include "support/text_lines.hpp"

namespace hexapod::io::plan_report_test {
namespace {

using support::find_line;
using support::line_wider_than;
using support::lines_of;

// poses.csv holds 15 significant digits: readings of ~0.7 m to 1e-12 m.
constexpr double kWrittenReading = 1e-12;  // m

struct Fixture {
  Design nominal = load_design_text(kDefaultDesignText, "built-in", {});
  CalibrationPlanRequest request;
  CalibrationPlanRun run;
  PlanContext context{"built-in default",
                      "free: joints, offsets; held: 1 parameters",
                      "1 um",
                      "20 mm",
                      "1 deg",
                      ""};
};

const Fixture& fixture() {
  static const Fixture f = [] {
    Fixture f;
    f.request.poses = 12;
    f.request.candidates = 100;
    f.request.model.held[2][kOffset] = true;
    f.run = run_calibration_plan(f.nominal, f.request);
    return f;
  }();
  return f;
}

TEST(PlanReport, TextHasTheHeaderTheSigmaTableAndThePoses) {
  const Fixture& f = fixture();
  const std::string text = plan_text(f.nominal, f.request, f.run, f.context);
  const std::vector<std::string> lines = lines_of(text);
  ASSERT_GT(lines.size(), 30u);
  EXPECT_EQ(line_wider_than(text, 100), "");
  EXPECT_EQ(lines[0], "hexapod plan-calibration: 12 poses for " + f.nominal.name);
  EXPECT_EQ(lines[1], "model: free: joints, offsets; held: 1 parameters");
  EXPECT_EQ(lines[2].rfind("candidates: " + std::to_string(f.run.candidates.generated) +
                               " poses in +-20 mm, +-1 deg about the ",
                           0),
            0u)
      << lines[2];
  EXPECT_EQ(lines[3], "  points); all kept (--no-limits)") << "wrapped onto an indented line";
  const int plan = find_line(lines, "plan: D-optimal, the 12 candidates that together determine");
  ASSERT_EQ(plan, 4);
  EXPECT_EQ(lines[plan + 1],
            "  (the largest log det of the Fisher information, summed over the legs)");
  EXPECT_EQ(lines[plan + 2],
            "baseline: 12 of the same candidates at random (--seed 1), for comparison");
  const int table = find_line(lines, "predicted 1 sigma of each parameter for 1 um noise:");
  ASSERT_EQ(table, plan + 4);
  EXPECT_EQ(
      lines[table + 1],
      "leg  poses         a_x      a_y      a_z      b_x      b_y      b_z   offset  sv ratio");
  // One unit per column: from 12 poses the base joints' and the offsets' sigmas pass 1 mm.
  EXPECT_EQ(
      lines[table + 2],
      "                    mm       mm       mm       um       um       um       mm       (1)");
  for (int i = 0; i < kLegs; ++i) {
    EXPECT_EQ(lines[table + 3 + 2 * i].rfind("  " + std::to_string(i + 1) + "  planned ", 0), 0u);
    EXPECT_EQ(lines[table + 4 + 2 * i].rfind("     random  ", 0), 0u);
  }
  EXPECT_NE(lines[table + 7].find("     held  "), std::string::npos) << lines[table + 7];
  EXPECT_EQ(lines[table + 15].rfind("(1) the smallest over the largest singular value", 0), 0u);
  const int poses = find_line(lines, "planned poses (displacements about the motion plate):");
  ASSERT_GT(poses, table + 15);
  // Translations within +-20 mm in mm; the box's corners turn 1 deg = 3600 arcsec: deg.
  EXPECT_EQ(lines[poses + 1],
            "pose        x [mm]       y [mm]       z [mm]     rx [deg]     ry [deg]     rz [deg]");
  EXPECT_EQ(lines[poses + 2].rfind("P1   ", 0), 0u);
  EXPECT_EQ(lines.size(), static_cast<std::size_t>(poses) + 2u + 12u + 1u);  // and a blank line
  EXPECT_EQ(text.substr(text.size() - 2), "\n\n");
  for (const char* solver_word : {"exchange", "greedy", "swap", "converged"})
    EXPECT_EQ(text.find(solver_word), std::string::npos) << solver_word;
}

TEST(PlanReport, TheLimitsAreNamedWhenGiven) {
  const Fixture& f = fixture();
  PlanContext context = f.context;
  context.limits_origin = "limits.yaml";
  EXPECT_NE(plan_text(f.nominal, f.request, f.run, context)
                .find(std::to_string(f.run.candidates.poses.size()) +
                      " inside the stroke, joint-angle and clearance limits of limits.yaml"),
            std::string::npos);
}

TEST(PlanReport, JsonHasEveryLegAndThePlannedPoses) {
  const Fixture& f = fixture();
  const nlohmann::json j = plan_json(f.nominal, f.request, f.run, f.context);
  EXPECT_EQ(j.at("poses"), 12);
  EXPECT_EQ(j.at("noise"), "1 um");
  EXPECT_EQ(j.at("reference"), "motion_plate");
  EXPECT_EQ(j.at("log_det_information").at("random").get<double>(), f.run.baseline_log_det);
  ASSERT_EQ(j.at("legs").size(), 6u);
  EXPECT_FALSE(j.at("legs")[2].at("planned").at("sigma").contains("offset_um")) << "held";
  EXPECT_TRUE(j.at("legs")[3].at("planned").at("sigma").contains("offset_um"));
  ASSERT_EQ(j.at("planned_poses").size(), 12u);
  EXPECT_EQ(j.at("planned_poses")[0].at("pose_id"), "P1");
}

TEST(PlanReport, PosesCsvReadsBackAsTheExpectedReadings) {
  const Fixture& f = fixture();
  const MetrologyData back =
      read_metrology_text(plan_poses_csv(f.nominal, f.request, f.run, f.context), "poses.csv");
  ASSERT_EQ(back.rows.size(), 12u);
  for (std::size_t k = 0; k < back.rows.size(); ++k) {
    EXPECT_EQ(back.rows[k].pose_id, "P" + std::to_string(k + 1));
    for (int i = 0; i < kLegs; ++i)
      EXPECT_NEAR(back.rows[k].readings[i], f.run.expected[k].readings[i], kWrittenReading);
  }
}

// A design whose readings are motor revolutions, planned with its gains free: the gain's sigma is
// relative to the nominal gain (ppm in the JSON), and poses.csv gives the readings in rev.
TEST(PlanReport, GainsRelativeAndReadingsInTheDesignsUnit) {
  const Design rev = load_design_text(std::string(kDefaultDesignText) +
                                          "readings:\n  unit: rev\n  offset: 600 mm\n"
                                          "  gain: 75.69 mm/rev\n",
                                      "rev.yaml", {});
  CalibrationPlanRequest request;
  request.poses = 12;
  request.candidates = 100;
  request.model.fit_gains = true;
  const CalibrationPlanRun run = run_calibration_plan(rev, request);
  const PlanContext& context = fixture().context;
  const std::string text = plan_text(rev, request, run, context);
  EXPECT_EQ(line_wider_than(text, 100), "");
  EXPECT_NE(text.find("\ngain: relative to the nominal gain\n"), std::string::npos) << text;
  const std::vector<std::string> lines = lines_of(text);
  const int header = find_line(lines, "leg  poses   ");
  ASSERT_GE(header, 0) << text;
  EXPECT_NE(lines[header].find("     gain"), std::string::npos) << lines[header];
  const nlohmann::json j = plan_json(rev, request, run, context);
  for (int i = 0; i < kLegs; ++i)
    EXPECT_DOUBLE_EQ(j.at("legs")[i].at("planned").at("sigma").at("gain_ppm").get<double>(),
                     run.plan.predicted[i].sigma[kGain] * 1e6);
  const std::string csv = plan_poses_csv(rev, request, run, context);
  EXPECT_NE(csv.find(",L1_rev,"), std::string::npos);
  const MetrologyData back = read_metrology_text(csv, "poses.csv");
  EXPECT_EQ(back.reading_unit, ReadingUnit::kRevolution);
  for (std::size_t k = 0; k < back.rows.size(); ++k)
    for (int i = 0; i < kLegs; ++i)  // 15 significant digits of about 1.3 rev
      EXPECT_NEAR(back.rows[k].readings[i], run.expected[k].readings[i], 1e-13);
}

}  // namespace
}  // namespace hexapod::io::plan_report_test
