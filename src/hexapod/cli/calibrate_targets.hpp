// `hexapod calibrate` for laser-tracker data (a target-form metrology CSV, io/target_csv.hpp): the
// survey (--targets SURVEY, io/target_survey.hpp) checked against the data, the target bundle
// (calibration/target_run.hpp) with --target-noise, the validation data (target form, through
// the fit's targets), and the report: calibrate's leg tables (io/calibration_report.hpp) for the
// poses the bundle found, then the targets' (io/target_report.hpp), as text or JSON, and --out
// as for the pose form. Exit status 0 when the bundle converged, 1 otherwise.
#pragma once

#include <string>
#include <vector>

#include "hexapod/calibration/fit.hpp"
#include "hexapod/cli/design_options.hpp"
#include "hexapod/io/calibration_report.hpp"

namespace hexapod::cli {

struct TargetCalibrateInput {
  const LoadedDesign* design = nullptr;
  CalibrationOptions legs;
  std::string data, data_text;     // the file as given and its bytes
  std::string survey;              // empty: the targets estimated
  std::string target_noise;        // as given: "10 um"
  std::string validate;            // empty: none
  io::CalibrationContext context;  // the model in words; its provenance is filled here
  OutputOptions output;
  bool json = false;
};

// Throws io::InputError (exit status 2) for bad input, naming the file or option.
int calibrate_targets(const TargetCalibrateInput& input);

}  // namespace hexapod::cli
