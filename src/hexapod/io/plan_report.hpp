// The report of `hexapod plan-calibration` (calibration/plan_run.hpp): the candidates and what
// the limits dropped, the plan's criterion in words, per leg the predicted 1-sigma of every
// parameter for the planned poses and for the random baseline (one unit per column, um or mm; the
// gain's relative to the nominal gain, in ppm or %; gain_ppm in the JSON) with the smallest over
// the largest singular value (explained in a note), the directions the plan cannot determine and
// the planned poses as displacements (mm; arcsec or deg); as text at most 100 columns wide (the
// search's exchanges only in the JSON), as JSON
//   {design, poses, candidates: {generated, inside_limits}, reference, noise, exchanges,
//    converged, log_det_information: {planned, random}, worst_sigma_random_over_planned,
//    legs: [{planned: {sigma, ...}, random: {...}}], undetermined, planned_poses}
// and the planned poses as metrology CSV (io/metrology_csv.hpp) with the nominal readings: the
// results directory's poses.csv, beside plan.txt and plan.json.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "hexapod/calibration/plan_run.hpp"
#include "hexapod/core/design.hpp"
#include "hexapod/io/run_provenance.hpp"

namespace hexapod::io {

struct PlanContext {
  std::string design_origin;  // the design file, or "built-in default (...)"
  std::string model;          // the model options in words: "free: joints, offsets; noise ..."
  // As the user gave them: "1 um", "20 mm", "1 deg".
  std::string noise, translation, rotation;
  std::string limits_origin;   // the requirement set whose limits the poses respect; empty: none
  RunProvenance provenance{};  // the inputs read, the overrides, the command, version, revision
};

std::string plan_text(const Design& nominal, const CalibrationPlanRequest& request,
                      const CalibrationPlanRun& run, const PlanContext& context);

nlohmann::json plan_json(const Design& nominal, const CalibrationPlanRequest& request,
                         const CalibrationPlanRun& run, const PlanContext& context);

// poses.csv: the planned poses P1, P2, ... with the readings the nominal design gives there.
std::string plan_poses_csv(const Design& nominal, const CalibrationPlanRequest& request,
                           const CalibrationPlanRun& run, const PlanContext& context);

}  // namespace hexapod::io
