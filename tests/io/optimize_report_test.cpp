// The report of `hexapod optimize` (src/hexapod/io/optimize_report.hpp) for a real run of the
// shipped min-force problem: every free variable and metric with its unit at the start and the
// optimum, the check row by row, the verdict, the history CSV one row per iteration, the
// convergence figure one curve per start, the Pareto table and CSV, and the verdict of each
// outcome.
#include "hexapod/io/optimize_report.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "hexapod/io/optimize_json.hpp"
#include "hexapod/io/problem_loader.hpp"
#include "support/text_lines.hpp"

namespace hexapod::io::optimize_report_test {
namespace {

const std::string kProblems = std::string(HEXAPOD_SOURCE_DIR) + "/problems/";

OptimizationInput input(const std::string& name) {
  const LoadedProblem p = load_problem_file(kProblems + name + ".yaml");
  return {p.spec, p.solver, p.design, p.requirements};
}

const OptimizeContext kContext{"min force", "problems/decam-min-force.yaml", "design.yaml",
                               "requirements.yaml"};

TEST(OptimizeReport, TextShowsStartAgainstOptimumWithUnits) {
  const OptimizationInput in = input("decam-min-force");
  const OptimizationResult r = optimize(in);
  const std::string text = optimize_text(in, r, kContext);
  for (const char* fragment :
       {"hexapod optimize: min force\n",
        "objective: minimize "
        "max_force_per_weight",
        "solver: slsqp, 1 start; the best converged after", "motion_ring_radius       612.500 mm",
        "fixed_ring_radius", "at a bound", "max_force_per_weight      0.5825", "objective",
        "first_mode             35.588 Hz", "allowed_step            3.257 um",
        "max_deflection        226.963 um", "focus_move_change       4.755 um",
        "conditioning              3.2806", "resolution.theta_x", "PASS", "OPTIMAL: the solver"})
    EXPECT_NE(text.find(fragment), std::string::npos) << fragment << "\n" << text;
  EXPECT_EQ(text.find("nan"), std::string::npos);
  // Neither max_deflection nor focus_move_change is in the problem: no measure line.
  EXPECT_EQ(text.find("deflection measure:"), std::string::npos) << text;
  // The solver's own words only when verbose.
  EXPECT_EQ(text.find("FTOL_REACHED"), std::string::npos) << text;
  OptimizeContext verbose = kContext;
  verbose.verbose = true;
  EXPECT_NE(optimize_text(in, r, verbose).find("best start 1: FTOL_REACHED"), std::string::npos);
  for (const std::string& line : support::lines_of(text)) EXPECT_LE(line.size(), 100u) << line;

  const std::string csv = history_csv(r.solve);
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "start,iteration,objective,max_violation");
  int rows = 0;
  while (std::getline(lines, line)) ++rows;
  EXPECT_EQ(rows, static_cast<int>(r.solve.best_start().history.size()));

  const Figure figure = convergence_figure(r.solve, {"min force", "problem"});
  ASSERT_EQ(figure.panels.size(), 2u);
  ASSERT_EQ(figure.panels[0].curves.size(), 1u);
  EXPECT_EQ(figure.panels[0].curves[0].label, "start 1 (best)");
  EXPECT_EQ(figure.panels[0].curves[0].x.size(), r.solve.best_start().history.size());

  const std::string markdown = optimize_markdown(in, r, kContext, {{"convergence.png", "C"}});
  EXPECT_NE(markdown.find("| motion_ring_radius | 612.500 mm |"), std::string::npos) << markdown;
  EXPECT_NE(markdown.find("![C](convergence.png)"), std::string::npos);
  EXPECT_NE(markdown.find("**OPTIMAL:"), std::string::npos);
}

// The metrics of one axis or one mode in the text and the JSON, in their units: h_per_S_L.theta_x
// in arcsec/um (configuration 2's worst over the range poses is 0.614 arcsec/um, docs/math.md),
// mode_frequency.2 in Hz, the longest leg in mm; an axis the problem does not name is not shown.
TEST(OptimizeReport, AxisAndModeMetricsAreShownInTheirUnits) {
  LoadedProblem p = load_problem_file(kProblems + "decam-min-force.yaml");
  p.spec.objective = {false, {{Metric::h_per_step(3), 1}}};
  p.spec.constraints = {{ConstraintFamily::kResolution, 2}};
  p.spec.metric_bounds = {{Metric::mode_frequency(1), 20.0, std::nullopt}};
  p.solver.max_evaluations = 1;  // the words, not the optimum
  const OptimizationInput in{p.spec, p.solver, p.design, p.requirements};
  const OptimizationResult r = optimize(in);
  const std::string text = optimize_text(in, r, kContext);
  for (const char* fragment :
       {"objective: minimize h_per_S_L.theta_x", "h_per_S_L.theta_x     0.614 arcsec/um",
        "mode_frequency.2            35.588 Hz", "max_leg_length             695.909 mm",
        "mode_spacing                   0.0000"})
    EXPECT_NE(text.find(fragment), std::string::npos) << fragment << "\n" << text;
  EXPECT_EQ(text.find("h_per_S_L.x"), std::string::npos) << text;
  for (const std::string& line : support::lines_of(text)) EXPECT_LE(line.size(), 100u) << line;
  const nlohmann::json json = optimize_json(p, in, r, kContext);
  bool theta_x = false;
  for (const nlohmann::json& m : json["metrics"]) {
    EXPECT_NE(m["name"], "h_per_S_L.x");
    if (m["name"] != "h_per_S_L.theta_x") continue;
    theta_x = true;
    EXPECT_EQ(m["display_unit"], "arcsec/um");
    EXPECT_NEAR(m["start"].get<double>() / m["display_unit_si"].get<double>(), 0.614, 5e-4);
  }
  EXPECT_TRUE(theta_x);
}

TEST(OptimizeReport, TheDeflectionMeasureIsWordedAndSetsTheUnit) {
  OptimizationInput in = input("decam-min-deflection");
  in.solver.max_evaluations = 1;  // the words, not the optimum
  const OptimizationResult lateral = optimize(in);
  std::string text = optimize_text(in, lateral, kContext);
  EXPECT_NE(text.find("deflection measure: the lateral deflection |(x, y)|, from the alignment "
                      "orientation (theta 0.0 deg,"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("max_deflection        226.963 um"), std::string::npos) << text;
  in.spec.deflection = {DeflectionAxes::kTilt, {}, true};
  const OptimizationResult tilt = optimize(in);
  text = optimize_text(in, tilt, kContext);
  EXPECT_NE(text.find("deflection measure: the tilt |(theta_x, theta_y)|, absolute"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("max_deflection"), std::string::npos);
  EXPECT_NE(text.find(" arcsec "), std::string::npos);
  in.spec.deflection = {DeflectionAxes::kWeighted, {0, 0, 2, 0, 0, 0}, false};
  text = optimize_text(in, optimize(in), kContext);
  EXPECT_NE(text.find("deflection measure: the largest of 2 |z|, from the alignment"),
            std::string::npos)
      << text;
}

// A point that cannot meet its sweep bound is worded against that bound (the point's own
// problem, pareto_point_input), in the measure's unit.
TEST(OptimizeReport, AParetoPointShortOfItsBoundSaysSo) {
  OptimizationInput in = input("decam-pareto-deflection-force");
  in.spec.pareto = ParetoSweep{Metric::kMaxDeflection, 60e-6, 50e-6, 2};  // below the stiffest
  in.solver.max_evaluations = 20;
  const std::vector<ParetoPoint> points = pareto_sweep(in);
  ASSERT_EQ(points.size(), 2u);
  const OptimizationInput last = pareto_point_input(in, points[1].bound);
  ASSERT_FALSE(points[1].result.feasible);
  const std::string verdict = optimize_verdict(last, points[1].result);
  EXPECT_NE(verdict.find("allowed <= 50.000 um"), std::string::npos) << verdict;
  EXPECT_NE(pareto_text(in, points, kContext).find("50.000 um"), std::string::npos);
}

TEST(OptimizeReport, ParetoTableAndCsvHaveOneRowPerPoint) {
  OptimizationInput in = input("decam-pareto-step-mode");
  in.spec.pareto->points = 2;
  const std::vector<ParetoPoint> points = pareto_sweep(in);
  const std::string text = pareto_text(in, points, kContext);
  EXPECT_NE(text.find("maximize allowed_step with first_mode >= each bound"), std::string::npos)
      << text;
  EXPECT_NE(text.find("25.000 Hz"), std::string::npos) << text;
  EXPECT_NE(text.find("45.000 Hz"), std::string::npos) << text;
  const std::string csv = pareto_csv(in, points);
  EXPECT_EQ(
      csv.rfind("bound_first_mode_Hz,allowed_step_um,first_mode_Hz,converged,feasible,check\n", 0),
      0u)
      << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
  const Figure figure = pareto_figure(in, points, {"sweep", "problem"});
  ASSERT_EQ(figure.panels.size(), 1u);
  EXPECT_EQ(figure.panels[0].x_label, "first_mode (Hz)");
  EXPECT_EQ(figure.panels[0].y_label, "allowed_step (um)");
  ASSERT_FALSE(figure.panels[0].curves.empty());
  EXPECT_EQ(figure.panels[0].curves.back().label, "start: DECam configuration 2");
  EXPECT_NEAR(figure.panels[0].curves.back().x[0], 35.588, 1e-3);  // Hz, its first mode
}

TEST(OptimizeReport, VerdictOfARunCutShort) {
  OptimizationInput in = input("decam-min-force");
  in.solver.max_evaluations = 2;
  const OptimizationResult r = optimize(in);
  const std::string verdict = optimize_verdict(in, r);
  EXPECT_EQ(verdict.rfind("NOT OPTIMAL: best point found; ", 0), 0u) << verdict;
  EXPECT_NE(verdict.find("the solver stopped before converging"), std::string::npos) << verdict;
}

// The verdict words what failed from the requirements, in their units; the solver's names and
// scaling ("load[leg 2, corner 1] = 1.5") stay out of it.
TEST(OptimizeReport, VerdictNamesEachFailureInTheRequirementsUnits) {
  OptimizationInput in = input("decam-min-force");
  OptimizationResult r;
  EXPECT_EQ(optimize_verdict(in, r), "FAILED: no start could be evaluated by the solver");
  r.solve.starts.resize(1);
  r.solve.starts[0].status = "STOPPED";
  r.solve.best = 0;
  r.violations.worst = {{"load[leg 2, corner 1]", 1.5, -INFINITY, 1},
                        {"max_force_per_weight[leg 4] - t", 0.1, -INFINITY, 0}};
  r.violations.total = 5;
  r.violations.families = {ConstraintFamily::kLoad};
  r.violations.metric_bounds = {0};
  in.spec.metric_bounds = {{Metric::kFirstMode, 80.0, std::nullopt}};
  r.optimum.metrics.assign(metric_infos().size(), std::nullopt);
  r.optimum.metrics[metric_index(Metric::kFirstMode)] = 44.21;
  r.optimum.check.rows.push_back({"load",
                                  {SourceKind::kAssumption, "rating"},
                                  Sense::kAtMost,
                                  25000,
                                  30521,
                                  -5521,
                                  CheckStatus::kFail,
                                  std::nullopt,
                                  "N",
                                  1,
                                  LoadDetail{3, 0.6, Vec6<double>::Zero()}});
  r.optimum.check.verdict = CheckVerdict::kFail;
  const std::string shortfall = "actuator load is 30521 N, allowed <= 25000 N: exceeded";
  EXPECT_EQ(check_shortfall_text(r.optimum.check.rows[0]), shortfall);
  EXPECT_EQ(optimize_verdict(in, r), "NOT OPTIMAL: best point found; NOT feasible: " + shortfall +
                                         "; first_mode 44.210 Hz, required >= 80.000 Hz; the "
                                         "solver stopped before converging");
  EXPECT_EQ(optimized_design_line(in, r, "p.yaml"),
            "best point found by hexapod optimize p.yaml, NOT feasible: " + shortfall +
                "; first_mode 44.210 Hz, required >= 80.000 Hz; the solver stopped before "
                "converging");
  r.converged = r.feasible = true;
  EXPECT_EQ(optimize_verdict(in, r),
            "NOT OPTIMAL: best point found; fails the check: " + shortfall);
  r.check_pass = true;
  r.optimum.check.rows.clear();
  r.optimum.check.verdict = CheckVerdict::kPass;
  EXPECT_EQ(optimize_verdict(in, r),
            "OPTIMAL: the solver converged, the point meets every constraint, and the optimized "
            "design passes every requirement of the check");
  EXPECT_EQ(
      optimized_design_line(in, r, "p.yaml"),
      "Optimized by hexapod optimize p.yaml (optimal: converged, feasible, passes the check)");
}

// Progress in the metric's name and unit; the start and the scaled values only when verbose.
TEST(OptimizeReport, ProgressLineSaysTheMetric) {
  const OptimizationInput in = input("decam-max-step");
  const DesignProgress p{{1, 8, 10, -1.02, 0.0}, 3.3e-6};
  EXPECT_EQ(progress_line(in, p, false), "iteration 10: allowed_step 3.300 um, constraints met");
  EXPECT_EQ(progress_line(in, p, true).rfind("start 2/8  iteration 10: allowed_step 3.300 um", 0),
            0u);
  const DesignProgress violated{{0, 1, 3, 1, 0.05}, 3.3e-6};
  EXPECT_EQ(progress_line(in, violated, false),
            "iteration 3: allowed_step 3.300 um, constraints exceeded by up to 5.00 % of their "
            "limits");
}

}  // namespace
}  // namespace hexapod::io::optimize_report_test
