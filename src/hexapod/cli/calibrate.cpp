// hexapod calibrate DESIGN DATA.csv: the built hexapod's joints, reading offsets (and gains) from
// metrology data (calibration/calibration_run.hpp), reported by io/calibration_report.hpp; with
// --validate OTHER.csv also the nominal and the calibrated model on other data, with --truth
// DESIGN the errors against a known as-built design; the plausibility bound --plausible-change.
// --json for machines; --out DIR writes the calibrated design, calibrate.txt, calibrate.json,
// report.md and the residual figure. Laser-tracker data (sighted targets, told by its header)
// goes to the target bundle (cli/calibrate_targets.hpp), with --targets SURVEY and
// --target-noise. Exit status as calibration_exit_status (cli/calibration_options.hpp) gives it:
// 0 when the fit is to be believed, 1 otherwise; 2 on bad input.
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
  std::string truth;
  CalibrationModelOptions model;
  std::string plausible_change = "5 mm";
  bool accept_undetermined = false;
  std::string loss = "none";
  std::string loss_scale = "auto";
  bool fit_frames = false;
  bool a_priori_sigmas = false;
  int max_iterations = CalibrationOptions{}.max_iterations;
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
  if (o.loss_scale != "auto")
    options.loss_scale =
        option_quantity("--loss-scale", o.loss_scale, static_cast<int>(io::Dimension::kLength));
  options.fit_frames = o.fit_frames;
  options.max_iterations = o.max_iterations;
  io::CalibrationContext context{loaded.origin, calibration_model_text(o.model),
                                 o.model.noise, options.loss,
                                 o.loss_scale,  o.validate};
  context.a_priori_sigmas = o.a_priori_sigmas;
  context.plausible_change = o.plausible_change;
  context.accept_undetermined = o.accept_undetermined;
  context.truth = o.truth;
  CalibrationChecks checks = calibration_checks(o.plausible_change);
  checks.a_priori_sigmas = o.a_priori_sigmas;
  std::optional<io::InputRecord> truth_input;  // recorded after the data read
  if (!o.truth.empty()) {
    const LoadedDesign truth = load_truth(o.truth, loaded);
    checks.truth = truth.design;
    truth_input = truth.input;
  }
  const std::string data_text = io::read_input_bytes(o.data, io::TextFormat::kCsv);
  std::vector<io::InputRecord> inputs = {loaded.input, io::file_input("data", o.data, data_text)};
  if (io::is_target_csv(data_text)) {
    if (o.fit_frames)
      throw io::InputError("--fit-frames: " + o.data +
                           " sights targets, whose fit always includes the tracker frame");
    return calibrate_targets({&loaded, options, checks, o.data, data_text, o.survey, o.target_noise,
                              o.validate, context, inputs, truth_input, o.output, o.json});
  }
  if (!o.survey.empty())
    throw io::InputError("--targets " + o.survey + ": " + o.data +
                         " gives measured poses, not sighted targets (T1_x_mm, ...)");
  const io::MetrologyData data = io::read_metrology_text(data_text, o.data);
  io::check_reading_unit(data, loaded.design.readings, loaded.origin);
  const std::vector<Measurement> measured = io::metrology_measurements(data);
  checks.alternatives = io::alternative_measurements(data);
  std::optional<std::vector<Measurement>> validation;
  CalibrationRun run;
  try {
    check_calibration_input(measured, options);  // before the validation data is read
    if (!o.validate.empty()) {
      const std::string text = io::read_input_bytes(o.validate, io::TextFormat::kCsv);
      const io::MetrologyData validation_data = io::read_metrology_text(text, o.validate);
      io::check_reading_unit(validation_data, loaded.design.readings, loaded.origin);
      validation = io::metrology_measurements(validation_data);
      inputs.push_back(io::file_input("validation", o.validate, text));
    }
    run = run_calibration(loaded.design, measured, options, validation, checks);
  } catch (const std::invalid_argument& e) {
    throw io::InputError(o.data + ": " + e.what());
  }
  if (truth_input) inputs.push_back(*truth_input);
  context.provenance = this_run(inputs);
  const std::string text = io::calibration_text(loaded.design, data, run, context);
  const std::string json = io::calibration_json(loaded.design, data, run, context).dump(2) + "\n";
  if (!o.output.dir.empty()) {
    io::OutputDirectory dir(o.output.dir, o.output.force);
    io::write_calibration_results(dir, loaded.text, loaded.design, data, run, context, text, json);
    dir.commit();
    std::cerr << "hexapod: wrote " << o.output.dir << "/\n";
  }
  std::cout << (o.json ? json : text);
  return calibration_exit_status(run, o.accept_undetermined);
}

}  // namespace

void setup_calibrate(CLI::App& app, Command* command) {
  auto options = std::make_shared<CalibrateOptions>();
  CLI::App* sub = app.add_subcommand(
      "calibrate",
      "Estimate a built hexapod's joints and reading offsets (and gains) from metrology data "
      "(CSV: measured poses and leg readings), with uncertainties, the directions the data "
      "cannot see, outliers, what is implausible and, on validation data, the pose error "
      "removed. Exit status 0 when every leg's fit converged, no other pose convention fits the "
      "data ten times better and the data determines every parameter, 1 otherwise, 2 on bad "
      "input.\nExample: hexapod calibrate "
      "configs/decam-configuration-2.yaml results/sim/data.csv --validate results/sim2/data.csv");
  sub->add_option("design", options->design, "the nominal design (YAML)")->required();
  sub->add_option("data", options->data, "metrology data (CSV)")->required();
  sub->add_option("--validate", options->validate, "other metrology data to validate on (CSV)");
  sub->add_option(
      "--truth", options->truth,
      "the as-built design to compare with (YAML, e.g. simulate-metrology's truth.yaml)");
  sub->add_option("--plausible-change", options->plausible_change,
                  "the largest plausible change of a joint coordinate or an offset")
      ->capture_default_str();
  sub->add_flag("--accept-undetermined", options->accept_undetermined,
                "exit 0 even when the data cannot determine every parameter");
  add_calibration_model_options(*sub, options->model);
  sub->add_option("--loss", options->loss, "none, huber or cauchy")->capture_default_str();
  sub->add_option("--loss-scale", options->loss_scale,
                  "where the robust loss bends: a length, or auto (2.5 robust spreads of the "
                  "least-squares residuals)")
      ->capture_default_str();
  sub->add_flag("--fit-frames", options->fit_frames,
                "also fit the metrology frame in the base frame and the measured frame in the "
                "platform frame (6 + 6 parameters)");
  sub->add_flag("--a-priori-sigmas", options->a_priori_sigmas,
                "report the sigmas for the stated --noise, not scaled by the residuals");
  sub->add_option("--max-iterations", options->max_iterations,
                  "the iteration limit of each solver stage")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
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
