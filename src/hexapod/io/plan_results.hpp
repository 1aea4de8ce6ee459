// The results directory of `hexapod plan-calibration` (filled into an io/output_dir.hpp directory,
// which the caller commits): poses.csv (the planned poses with the nominal readings, ready for
// `simulate-metrology --at`), plan.txt and plan.json (the report as given; io/plan_report.hpp).
#pragma once

#include <string>

#include "hexapod/io/output_dir.hpp"
#include "hexapod/io/plan_report.hpp"

namespace hexapod::io {

// Throws InputError when a file cannot be written.
void write_plan_results(OutputDirectory& dir, const Design& nominal,
                        const CalibrationPlanRequest& request, const CalibrationPlanRun& run,
                        const PlanContext& context, const std::string& text,
                        const std::string& json);

}  // namespace hexapod::io
