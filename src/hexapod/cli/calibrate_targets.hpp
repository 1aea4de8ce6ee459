// `hexapod calibrate` for laser-tracker data (a target-form metrology CSV, io/target_csv.hpp): the
// survey (--targets SURVEY, io/target_survey.hpp) checked against the data, the target bundle
// (calibration/target_run.hpp) with --target-noise, the validation data (target form, through
// the fit's targets), and the report: calibrate's leg tables (io/calibration_report.hpp) for the
// poses the bundle found, then the targets' (io/target_report.hpp), as text or JSON, and --out
// as for the pose form. The plausibility is that of the nominal legs at the poses the bundle
// found. Exit status as for the pose form (calibration_exit_status).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "hexapod/calibration/calibration_run.hpp"
#include "hexapod/calibration/fit.hpp"
#include "hexapod/cli/design_options.hpp"
#include "hexapod/io/calibration_report.hpp"

namespace hexapod::cli {

struct TargetCalibrateInput {
  const LoadedDesign* design = nullptr;
  CalibrationOptions legs;
  CalibrationChecks checks;             // the plausibility bound and the truth (no alternatives)
  std::string data, data_text;          // the file as given and its bytes
  std::string survey;                   // empty: the targets estimated
  std::string target_noise;             // as given: "10 um"
  std::string validate;                 // empty: none
  io::CalibrationContext context;       // the options in words; its provenance is filled here
  std::vector<io::InputRecord> inputs;  // read so far (the design, the data); more added here
  std::optional<io::InputRecord> truth_input;  // recorded last
  OutputOptions output;
  bool json = false;
};

// Throws io::InputError (exit status 2) for bad input, naming the file or option.
int calibrate_targets(const TargetCalibrateInput& input);

}  // namespace hexapod::cli
