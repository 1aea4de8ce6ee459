// hexapod plan-calibration [CONFIG] --poses N: which N poses to measure for `calibrate`
// (calibration/plan_run.hpp: D-optimal among candidates in a box about a reference point, inside
// the stroke, joint-angle and clearance limits of a requirement set, against N random ones),
// reported by io/plan_report.hpp. --json for machines; --out DIR writes poses.csv (ready for
// `simulate-metrology --at`), plan.txt and plan.json.
#include <iostream>
#include <memory>

#include "hexapod/calibration/plan_run.hpp"
#include "hexapod/cli/calibration_options.hpp"
#include "hexapod/cli/commands.hpp"
#include "hexapod/cli/design_options.hpp"
#include "hexapod/cli/run_record.hpp"
#include "hexapod/io/input_error.hpp"
#include "hexapod/io/input_limits.hpp"
#include "hexapod/io/plan_report.hpp"
#include "hexapod/io/plan_results.hpp"
#include "hexapod/io/quantity.hpp"

namespace hexapod::cli {
namespace {

struct PlanOptions {
  DesignOptions design;
  int poses = 30;
  int candidates = 2000;
  std::uint64_t seed = 1;
  std::string translation = "20 mm", rotation = "1 deg";
  std::string reference = "motion_plate";
  std::string requirements;
  bool no_limits = false;
  CalibrationModelOptions model;
  bool json = false;
  OutputOptions output;
};

int run_plan(const PlanOptions& o) {
  const LoadedDesign loaded = load_design(o.design);
  CalibrationPlanRequest request;
  request.poses = o.poses;
  request.candidates = o.candidates;
  request.seed = o.seed;
  request.model = calibration_options(o.model);
  request.translation =
      option_quantity("--translation", o.translation, static_cast<int>(io::Dimension::kLength));
  request.rotation =
      option_quantity("--rotation", o.rotation, static_cast<int>(io::Dimension::kAngle));
  if (!(request.translation >= 0) || !(request.rotation >= 0) ||
      request.translation + request.rotation == 0)
    throw io::InputError("--translation and --rotation must not be negative, nor both zero");
  request.about = reference_point(o.reference);
  io::PlanContext context{loaded.origin,
                          calibration_model_text(o.model),
                          o.model.noise,
                          o.translation,
                          o.rotation,
                          "",
                          this_run({loaded.input}, o.design.overrides)};
  if (!o.no_limits) {
    const LoadedRequirements req = load_requirements(o.requirements);
    request.limits = placement_limits(loaded.design.geometry, req.requirements);
    context.limits_origin = req.origin;
    context.provenance.inputs.push_back(req.input);
  }
  const CalibrationPlanRun run = run_calibration_plan(loaded.design, request);
  const std::string text = io::plan_text(loaded.design, request, run, context);
  const std::string json = io::plan_json(loaded.design, request, run, context).dump(2) + "\n";
  if (!o.output.dir.empty()) {
    io::OutputDirectory dir(o.output.dir, o.output.force);
    io::write_plan_results(dir, loaded.design, request, run, context, text, json);
    dir.commit();
    std::cerr << "hexapod: wrote " << o.output.dir << "/\n";
  }
  std::cout << (o.json ? json : text);
  return 0;
}

int run_plan_checked(const PlanOptions& o) {
  try {
    return run_plan(o);
  } catch (const std::invalid_argument& e) {
    throw io::InputError(e.what());
  }
}

}  // namespace

void setup_plan_calibration(CLI::App& app, Command* command) {
  auto options = std::make_shared<PlanOptions>();
  CLI::App* sub = app.add_subcommand(
      "plan-calibration",
      "Choose the poses to measure for a calibration: N D-optimal poses in a box about a "
      "reference point, inside the stroke, joint-angle and clearance limits of a requirement "
      "set, with the predicted 1-sigma of every parameter against N random poses.\nExample: "
      "hexapod plan-calibration configs/decam-configuration-2.yaml --poses 30 --noise 1um --out "
      "results/plan");
  add_design_options(*sub, options->design);
  sub->add_option("--poses", options->poses, "number of poses to plan")
      ->check(CLI::Range(1, io::kMaxPoses))
      ->capture_default_str();
  sub->add_option("--candidates", options->candidates,
                  "Sobol points of the box to choose from (besides its corners and axis ends)")
      ->check(CLI::Range(0, io::kMaxCandidates))
      ->capture_default_str();
  sub->add_option("--translation", options->translation, "box +- on x, y, z")
      ->capture_default_str();
  sub->add_option("--rotation", options->rotation, "box +- on each angle")->capture_default_str();
  add_reference_option(*sub, options->reference);
  sub->add_option("--requirements", options->requirements,
                  "requirement set whose stroke, joint cone and clearance the poses respect "
                  "(default: the built-in DECam RFI)");
  sub->add_flag("--no-limits", options->no_limits, "use the whole box, ignoring any limits");
  sub->add_option("--seed", options->seed, "seed of the random baseline")->capture_default_str();
  add_calibration_model_options(*sub, options->model);
  sub->add_flag("--json", options->json, "print the result as JSON");
  add_output_options(*sub, options->output, "poses.csv, plan.txt and plan.json");
  sub->callback(
      [options, command] { *command = [options] { return run_plan_checked(*options); }; });
}

}  // namespace hexapod::cli
