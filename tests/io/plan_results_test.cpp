// Tests of io/plan_results.hpp: the results directory of a plan holds poses.csv (the planned
// poses as metrology CSV) and the text and JSON as given.
#include "hexapod/io/plan_results.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "hexapod/io/builtin_inputs.hpp"
#include "hexapod/io/design_loader.hpp"
#include "hexapod/io/metrology_csv.hpp"
#include "hexapod/io/yaml_document.hpp"
#include "support/results_dir.hpp"
#include "support/run_command.hpp"

namespace hexapod::io::plan_results_test {
namespace {

TEST(PlanResults, TheDirectoryHoldsThePosesAndTheReport) {
  const Design nominal = load_design_text(kDefaultDesignText, "built-in", {});
  CalibrationPlanRequest request;
  request.poses = 10;
  request.candidates = 50;
  const CalibrationPlanRun run = run_calibration_plan(nominal, request);
  const PlanContext context{"built-in default", "model", "1 um", "20 mm", "1 deg", ""};
  const std::filesystem::path dir = support::fresh_results_dir("plan-results");
  {
    OutputDirectory out(dir, false);
    write_plan_results(out, nominal, request, run, context, "TEXT\n", "{}\n");
    out.commit();
  }
  EXPECT_EQ(support::file_names(dir),
            (std::set<std::string>{"plan.json", "plan.txt", "poses.csv"}));
  EXPECT_EQ(support::read_file((dir / "plan.txt").string()), "TEXT\n");
  EXPECT_EQ(support::read_file((dir / "plan.json").string()), "{}\n");
  EXPECT_EQ(support::read_file((dir / "poses.csv").string()),
            plan_poses_csv(nominal, request, run, context));
  EXPECT_EQ(read_metrology_file((dir / "poses.csv").string()).rows.size(), 10u);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hexapod::io::plan_results_test
