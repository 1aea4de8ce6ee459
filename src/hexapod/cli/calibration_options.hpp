// The calibration-model options that `calibrate` and `plan-calibration` share: --fit-gains,
// --noise (1 sigma of a leg-length residual), --joint-prior, --offset-prior, --gain-prior (relative
// to the nominal gain: "100 ppm", "0.01 %" or a bare fraction) and --hold LEG.PARAMETER, turned
// into calibration/fit.hpp's CalibrationOptions, and echoed in words as the user gave them; and
// calibrate's --plausible-change with the data's other readings (calibration/calibration_run.hpp's
// CalibrationChecks) and its --truth design.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "hexapod/calibration/calibration_run.hpp"
#include "hexapod/calibration/fit.hpp"
#include "hexapod/cli/design_options.hpp"
#include "hexapod/io/metrology_csv.hpp"

namespace hexapod::cli {

struct CalibrationModelOptions {
  bool fit_gains = false;
  std::string noise = "1 um";
  std::string joint_prior = "0 mm", offset_prior = "0 mm", gain_prior = "0";
  std::vector<std::string> hold;
};

void add_calibration_model_options(CLI::App& command, CalibrationModelOptions& options);

// Throws io::InputError naming the option (a bad quantity or unit, an unknown --hold).
CalibrationOptions calibration_options(const CalibrationModelOptions& options);

// calibrate's checks besides the fit: the plausibility bound --plausible-change (a positive
// length); the alternative pose conventions are the caller's (pose-form data only). Throws
// io::InputError naming the option.
CalibrationChecks calibration_checks(const std::string& plausible_change);

// calibrate's exit status: 0 when every leg's fit converged, no other pose convention fits the
// data far better and the data determines every parameter (or `accept_undetermined`), else 1.
int calibration_exit_status(const CalibrationRun& run, bool accept_undetermined);

// calibrate --truth FILE: the as-built design to compare with, its input recorded as "truth".
// Throws io::InputError as load_design does, or when its readings count other units than the
// nominal design's (their gains could not be compared).
LoadedDesign load_truth(const std::string& path, const LoadedDesign& nominal);

// "free: joints, offsets[, gains]; noise 1 um; priors: joints 0 mm, offsets 0 mm[, gains 0]".
std::string calibration_model_text(const CalibrationModelOptions& options);

}  // namespace hexapod::cli
