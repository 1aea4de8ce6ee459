// hexapod calibrate DESIGN DATA.csv: the built hexapod's joints, reading offsets (and gains) from
// metrology data (calibration/calibration_run.hpp), reported by io/calibration_report.hpp; with
// --validate OTHER.csv also the nominal and the calibrated model on other data. --json for
// machines; --out DIR writes the calibrated design, calibrate.txt, calibrate.json, report.md and
// the residual figure. Laser-tracker data (sighted targets, told by its header) goes to the target
// bundle (cli/calibrate_targets.hpp), with --targets SURVEY and --target-noise. Exit status 0 when
// every leg's fit converged, 1 otherwise, 2 on bad input.
#include <iostream>
#include <memory>
#include <optional>

#include "hexapod/calibration/calibration_run.hpp"
#include "hexapod/cli/calibrate_targets.hpp"
#include "hexapod/cli/calibration_options.hpp"
#include "hexapod/cli/commands.hpp"
#include "hexapod/cli/design_options.hpp"
#include "hexapod/cli/run_record.hpp"
#include "hexapod/io/calibration_report.hpp"
#include "hexapod/io/calibration_results.hpp"
#include "hexapod/io/input_error.hpp"
#include "hexapod/io/input_file.hpp"
#include "hexapod/io/metrology_csv.hpp"
#include "hexapod/io/quantity.hpp"
#include "hexapod/io/target_csv.hpp"

namespace hexapod::cli {
namespace {

struct CalibrateOptions {
  std::string design;
  std::string data;
  std::string validate;
  CalibrationModelOptions model;
  std::string loss = "none";
  std::string loss_scale = "100 um";
  std::string survey, target_noise = "10 um";  // the target form
  bool json = false;
  OutputOptions output;
};

Loss loss_option(const std::string& name) {
  if (name == "none") return Loss::kNone;
  if (name == "huber") return Loss::kHuber;
  if (name == "cauchy") return Loss::kCauchy;
  throw io::InputError("--loss " + name + ": expected none, huber or cauchy");
}

int run_calibrate(const CalibrateOptions& o) {
  const LoadedDesign loaded = load_design({o.design, {}});
  CalibrationOptions options = calibration_options(o.model);  // the options first, then the data
  options.loss = loss_option(o.loss);
  options.loss_scale =
      option_quantity("--loss-scale", o.loss_scale, static_cast<int>(io::Dimension::kLength));
  const std::string data_text = io::read_input_bytes(o.data, io::TextFormat::kCsv);
  if (io::is_target_csv(data_text))
    return calibrate_targets({&loaded,
                              options,
                              o.data,
                              data_text,
                              o.survey,
                              o.target_noise,
                              o.validate,
                              {loaded.origin, calibration_model_text(o.model), o.model.noise,
                               options.loss, o.loss_scale, o.validate},
                              o.output,
                              o.json});
  if (!o.survey.empty())
    throw io::InputError("--targets " + o.survey + ": " + o.data +
                         " gives measured poses, not sighted targets (T1_x_mm, ...)");
  const io::MetrologyData data = io::read_metrology_text(data_text, o.data);
  std::vector<io::InputRecord> inputs = {loaded.input, io::file_input("data", o.data, data_text)};
  const std::vector<Measurement> measured = io::metrology_measurements(data);
  std::optional<std::vector<Measurement>> validation;
  CalibrationRun run;
  try {
    check_calibration_input(measured, options);  // before the validation data is read
    if (!o.validate.empty()) {
      const std::string text = io::read_input_bytes(o.validate, io::TextFormat::kCsv);
      validation = io::metrology_measurements(io::read_metrology_text(text, o.validate));
      inputs.push_back(io::file_input("validation", o.validate, text));
    }
    run = run_calibration(loaded.design, measured, options, validation);
  } catch (const std::invalid_argument& e) {
    throw io::InputError(o.data + ": " + e.what());
  }
  const io::CalibrationContext context{loaded.origin,   calibration_model_text(o.model),
                                       o.model.noise,   options.loss,
                                       o.loss_scale,    o.validate,
                                       this_run(inputs)};
  const std::string text = io::calibration_text(loaded.design, data, run, context);
  const std::string json = io::calibration_json(loaded.design, data, run, context).dump(2) + "\n";
  if (!o.output.dir.empty()) {
    io::OutputDirectory dir(o.output.dir, o.output.force);
    io::write_calibration_results(dir, loaded.text, loaded.design, data, run, context, text, json);
    dir.commit();
    std::cerr << "hexapod: wrote " << o.output.dir << "/\n";
  }
  std::cout << (o.json ? json : text);
  return run.converged ? 0 : 1;
}

}  // namespace

void setup_calibrate(CLI::App& app, Command* command) {
  auto options = std::make_shared<CalibrateOptions>();
  CLI::App* sub = app.add_subcommand(
      "calibrate",
      "Estimate a built hexapod's joints and reading offsets (and gains) from metrology data "
      "(CSV: measured poses and leg readings), with uncertainties, the directions the data "
      "cannot see, outliers and, on validation data, the pose error removed. Exit status 0 when "
      "every leg's fit converged, 1 otherwise, 2 on bad input.\nExample: hexapod calibrate "
      "configs/decam-configuration-2.yaml results/sim/data.csv --validate results/sim2/data.csv");
  sub->add_option("design", options->design, "the nominal design (YAML)")->required();
  sub->add_option("data", options->data, "metrology data (CSV)")->required();
  sub->add_option("--validate", options->validate, "other metrology data to validate on (CSV)");
  add_calibration_model_options(*sub, options->model);
  sub->add_option("--loss", options->loss, "none, huber or cauchy")->capture_default_str();
  sub->add_option("--loss-scale", options->loss_scale, "where the robust loss bends")
      ->capture_default_str();
  sub->add_option("--targets", options->survey,
                  "laser-tracker data: the targets' survey (YAML); without it their positions "
                  "are estimated");
  sub->add_option("--target-noise", options->target_noise,
                  "laser-tracker data: 1 sigma per coordinate of a sighted target")
      ->capture_default_str();
  sub->add_flag("--json", options->json, "print the result as JSON");
  add_output_options(*sub, options->output,
                     "design.yaml (calibrated, explicit joints), calibrate.txt, calibrate.json, "
                     "report.md and the residual figure");
  sub->callback([options, command] { *command = [options] { return run_calibrate(*options); }; });
}

}  // namespace hexapod::cli
