#include "hexapod/cli/calibrate_targets.hpp"

#include <iostream>
#include <stdexcept>

#include "hexapod/calibration/target_run.hpp"
#include "hexapod/cli/calibration_options.hpp"
#include "hexapod/cli/run_record.hpp"
#include "hexapod/io/calibration_results.hpp"
#include "hexapod/io/input_error.hpp"
#include "hexapod/io/input_file.hpp"
#include "hexapod/io/quantity.hpp"
#include "hexapod/io/target_csv.hpp"
#include "hexapod/io/target_report.hpp"
#include "hexapod/io/target_survey.hpp"

namespace hexapod::cli {
namespace {

// The validation file: the target form, with the calibration data's targets.
io::TargetData validation_data(const std::string& path, const io::TargetData& data,
                               std::vector<io::InputRecord>* inputs) {
  const std::string text = io::read_input_bytes(path, io::TextFormat::kCsv);
  if (!io::is_target_csv(text))
    throw io::InputError(path + ": --validate takes data of the form of " + data.source +
                         ", sighted targets (T1_x_mm, ...): poses measured otherwise are not "
                         "in the frame the calibration found");
  io::TargetData validation = io::read_target_text(text, path);
  if (validation.platform_targets != data.platform_targets ||
      validation.base_targets != data.base_targets)
    throw io::InputError(path + ": sights " + std::to_string(validation.platform_targets) +
                         " platform and " + std::to_string(validation.base_targets) +
                         " base targets, " + data.source + " " +
                         std::to_string(data.platform_targets) + " and " +
                         std::to_string(data.base_targets) + ": validate on the same targets");
  inputs->push_back(io::file_input("validation", path, text));
  return validation;
}

}  // namespace

int calibrate_targets(const TargetCalibrateInput& in) {
  const Design& design = in.design->design;
  std::vector<io::InputRecord> inputs = in.inputs;
  TargetBundleOptions options;
  options.legs = in.legs;
  options.target_sigma =
      option_quantity("--target-noise", in.target_noise, static_cast<int>(io::Dimension::kLength));
  const io::TargetData data = io::read_target_text(in.data_text, in.data);
  io::check_reading_unit(data, design.readings, in.design->origin);
  TargetSurvey survey;
  if (!in.survey.empty()) {
    const std::string text = io::read_input_bytes(in.survey, io::TextFormat::kYaml);
    survey = io::read_survey_text(text, in.survey);
    inputs.push_back(io::file_input("survey", in.survey, text));
  }
  io::check_survey_against(data, survey, in.survey);
  TargetCalibrationRun r;
  try {
    check_target_bundle_input(data.measurements, survey, options);  // before --validate is read
    r = run_target_calibration(design, data.measurements, survey, options);
  } catch (const std::invalid_argument& e) {
    throw io::InputError(in.data + ": " + e.what());
  }
  std::optional<std::vector<Measurement>> validation;
  if (!in.validate.empty()) {
    const io::TargetData validation_targets = validation_data(in.validate, data, &inputs);
    io::check_reading_unit(validation_targets, design.readings, in.design->origin);
    try {
      validation = tracked_measurements(r.bundle, survey, validation_targets.measurements);
    } catch (const std::invalid_argument& e) {
      throw io::InputError(in.validate + ": " + e.what());
    }
    r.run = calibration_run(design, r.bundle.calibration, r.bundle.residuals_before, validation);
  }
  try {
    check_calibration_run(design, tracked_poses(r.bundle, data.measurements), in.checks, &r.run);
  } catch (const std::invalid_argument& e) {
    throw io::InputError(in.data + ": " + e.what());
  }
  if (in.truth_input) inputs.push_back(*in.truth_input);
  io::CalibrationContext context = in.context;
  context.provenance = this_run(inputs);
  std::vector<Pose<double>> poses;
  for (const TrackedPose& p : r.bundle.poses) poses.push_back(p.base_T_platform);
  const io::MetrologyData tracked = io::tracked_metrology_data(data, poses);
  const io::TargetContext target_context{in.survey, in.target_noise};
  const std::string text = io::calibration_text(design, tracked, r.run, context) +
                           io::target_text(data, r.bundle, target_context);
  nlohmann::json json_value = io::calibration_json(design, tracked, r.run, context);
  json_value["targets"] = io::target_json(data, r.bundle, target_context);
  const std::string json = json_value.dump(2) + "\n";
  if (!in.output.dir.empty()) {
    io::OutputDirectory dir(in.output.dir, in.output.force);
    io::write_calibration_results(dir, in.design->text, design, tracked, r.run, context, text,
                                  json);
    dir.commit();
    std::cerr << "hexapod: wrote " << in.output.dir << "/\n";
  }
  std::cout << (in.json ? json : text);
  return calibration_exit_status(r.run, in.context.accept_undetermined);
}

}  // namespace hexapod::cli
