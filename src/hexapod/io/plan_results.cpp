#include "hexapod/io/plan_results.hpp"

namespace hexapod::io {

void write_plan_results(OutputDirectory& dir, const Design& nominal,
                        const CalibrationPlanRequest& request, const CalibrationPlanRun& run,
                        const PlanContext& context, const std::string& text,
                        const std::string& json) {
  dir.write("poses.csv", plan_poses_csv(nominal, request, run, context));
  dir.write("plan.txt", text);
  dir.write("plan.json", json);
}

}  // namespace hexapod::io
