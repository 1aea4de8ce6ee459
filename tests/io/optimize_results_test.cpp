// Tests of io/optimize_results.hpp on the shipped min-force problem and a two-point Pareto sweep:
// the optimized designs load back as ring designs, the history, texts and reports are there;
// without gnuplot no figure (and report.md links none).
#include "hexapod/io/optimize_results.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "hexapod/io/design_loader.hpp"
#include "hexapod/io/yaml_document.hpp"
#include "support/results_dir.hpp"
#include "support/run_command.hpp"

namespace hexapod::io::optimize_results_test {
namespace {

const std::string kProblems = std::string(HEXAPOD_SOURCE_DIR) + "/problems/";

struct LoadedRun {
  LoadedProblem problem;
  OptimizationInput input;
  OptimizeContext context;
};

LoadedRun load(const std::string& name) {
  const LoadedProblem p = load_problem_file(kProblems + name + ".yaml");
  return {p,
          {p.spec, p.solver, p.design, p.requirements},
          {p.spec.name, p.path, p.design_path, p.requirements_path}};
}

TEST(OptimizeResults, TheOptimumLoadsBackBesideItsHistoryAndReport) {
  const LoadedRun run = load("decam-min-force");
  const OptimizationResult result = optimize(run.input);
  const std::filesystem::path dir = support::fresh_results_dir("optimize-results");
  {
    const support::WithoutGnuplot no_figures;
    OutputDirectory out(dir, false);
    write_optimize_results(out, run.problem, run.input, result, run.context, "TEXT\n");
    out.commit();
  }
  EXPECT_EQ(support::file_names(dir),
            (std::set<std::string>{"design.yaml", "history.csv", "optimize.txt", "report.md"}));
  EXPECT_EQ(support::read_file((dir / "optimize.txt").string()), "TEXT\n");
  EXPECT_EQ(support::read_file((dir / "history.csv").string()),
            provenance_comment_block(run.context.provenance) + history_csv(result.solve));
  EXPECT_EQ(support::read_file((dir / "report.md").string()),
            optimize_markdown(run.input, result, run.context, {}));
  const Design optimum = load_design_file((dir / "design.yaml").string());
  EXPECT_EQ(optimum.name, result.optimum.design.name);
  ASSERT_TRUE(optimum.rings.has_value());
  EXPECT_NEAR(optimum.rings->motion_radius, result.optimum.design.rings->motion_radius, 1e-9);
  std::filesystem::remove_all(dir);
}

TEST(OptimizeResults, AParetoSweepWritesADesignAndATextPerPoint) {
  LoadedRun run = load("decam-pareto-step-mode");
  run.input.spec.pareto->points = 2;
  const std::vector<ParetoPoint> points = pareto_sweep(run.input);
  const std::filesystem::path dir = support::fresh_results_dir("pareto-results");
  {
    const support::WithoutGnuplot no_figures;
    OutputDirectory out(dir, false);
    write_pareto_results(out, run.problem, run.input, points, run.context, "TEXT\n");
    out.commit();
  }
  EXPECT_EQ(support::file_names(dir),
            (std::set<std::string>{"pareto-1.txt", "pareto-1.yaml", "pareto-2.txt", "pareto-2.yaml",
                                   "pareto.csv", "pareto.txt", "report.md"}));
  EXPECT_EQ(support::read_file((dir / "report.md").string()),
            "# " + run.problem.spec.name + "\n\n```\nTEXT\n```\n\n");
  EXPECT_EQ(support::read_file((dir / "pareto-2.txt").string()),
            optimize_text(run.input, points[1].result, run.context));
  EXPECT_TRUE(load_design_file((dir / "pareto-1.yaml").string()).rings.has_value());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hexapod::io::optimize_results_test
