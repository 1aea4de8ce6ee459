// hexapod simulate-metrology [CONFIG] --poses N --seed S --out DIR: a synthetic as-built hexapod
// (joint, offset and gain errors of the given sizes) and what a metrology campaign would measure
// on it (poses in a box, reading and instrument noise; calibration/simulated_metrology.hpp). Writes
// DIR/data.csv (the metrology CSV that `hexapod calibrate` reads) and DIR/truth.yaml (the as-built
// design; io/simulation_results.hpp), for planning a calibration: how many poses, over what
// range, with what instrument. With --targets N (or --survey) data.csv is in the laser-tracker
// form, with DIR/targets.yaml the targets' survey (cli/simulation_target_options.hpp). --json
// prints the settings and the as-built truth as JSON (io/simulation_json.hpp) instead of the
// summary.
#include <iostream>
#include <memory>
#include <optional>

#include "hexapod/calibration/simulated_metrology.hpp"
#include "hexapod/cli/commands.hpp"
#include "hexapod/cli/design_options.hpp"
#include "hexapod/cli/run_record.hpp"
#include "hexapod/cli/simulation_target_options.hpp"
#include "hexapod/io/input_error.hpp"
#include "hexapod/io/input_file.hpp"
#include "hexapod/io/input_limits.hpp"
#include "hexapod/io/metrology_csv.hpp"
#include "hexapod/io/quantity.hpp"
#include "hexapod/io/simulation_json.hpp"
#include "hexapod/io/simulation_results.hpp"

namespace hexapod::cli {
namespace {

struct SimulateOptions {
  DesignOptions design;
  int poses = 100;
  std::uint64_t seed = 1;
  std::optional<std::uint64_t> pose_seed;
  std::string joint_error = "0.5 mm", offset_error = "1 mm", gain_error = "0";
  std::string noise = "1 um", position_noise = "0 um", angle_noise = "0 arcsec";
  std::string translation = "20 mm", rotation = "1 deg";
  std::string reference = "motion_plate";
  std::string at;                      // a metrology CSV whose poses to measure at
  std::string orientation = "angles";  // data.csv's orientation columns
  SimulationTargetOptions targets;
  OutputOptions output;
  bool json = false;
};

int run_simulate(const SimulateOptions& o) {
  const LoadedDesign loaded = load_design(o.design);
  constexpr int kLength = static_cast<int>(io::Dimension::kLength);
  constexpr int kAngle = static_cast<int>(io::Dimension::kAngle);
  SimulationOptions s;
  s.poses = o.poses;
  s.seed = o.seed;
  s.pose_seed = o.pose_seed;
  const struct {
    const char* option;
    const std::string& text;
    int dimension;
    double& value;
  } quantities[] = {
      {"--joint-error", o.joint_error, kLength, s.joint_error},
      {"--offset-error", o.offset_error, kLength, s.offset_error},
      {"--gain-error", o.gain_error, static_cast<int>(io::Dimension::kDimensionless), s.gain_error},
      {"--noise", o.noise, kLength, s.reading_noise},
      {"--position-noise", o.position_noise, kLength, s.position_noise},
      {"--angle-noise", o.angle_noise, kAngle, s.angle_noise},
      {"--translation", o.translation, kLength, s.translation_range},
      {"--rotation", o.rotation, kAngle, s.rotation_range}};
  for (const auto& q : quantities) q.value = option_quantity(q.option, q.text, q.dimension);
  s.about = reference_point(o.reference);
  std::vector<io::InputRecord> inputs = {loaded.input};
  if (!o.at.empty()) {
    const std::string text = io::read_input_bytes(o.at, io::TextFormat::kCsv);
    for (const io::MetrologyRow& row : io::read_metrology_text(text, o.at).rows)
      s.at.push_back(row.base_T_platform);
    inputs.push_back(io::file_input("poses", o.at, text));
  }
  for (const auto& q : quantities)
    if (!(q.value >= 0)) throw io::InputError(std::string(q.option) + ": must not be negative");
  io::SimulationSettings settings;
  settings.seed = o.seed;
  settings.pose_seed = o.pose_seed;
  settings.at = o.at;
  settings.translation = o.translation;
  settings.rotation = o.rotation;
  settings.about = s.about;
  settings.joint_error = o.joint_error;
  settings.offset_error = o.offset_error;
  settings.gain_error = o.gain_error;
  settings.noise = o.noise;
  settings.position_noise = o.position_noise;
  settings.angle_noise = o.angle_noise;
  settings.orientation = o.orientation == "quaternion"  ? io::OrientationForm::kQuaternion
                         : o.orientation == "euler_zyz" ? io::OrientationForm::kEulerZyz
                                                        : io::OrientationForm::kAngles;
  apply_simulation_target_options(o.targets, &s, &settings, &inputs);
  const SimulatedMetrology sim = simulate_metrology(loaded.design, s);
  const io::SimulationContext context{loaded.origin, loaded.text, settings,
                                      this_run(inputs, o.design.overrides)};
  io::OutputDirectory dir(o.output.dir, o.output.force);
  io::write_simulation_results(dir, loaded.design, sim, context);
  dir.commit();
  if (o.json)
    std::cout << io::simulation_json(loaded.design, sim, context, o.output.dir).dump(2) << '\n';
  else
    std::cout << io::simulation_summary(loaded.design, sim, context, o.output.dir);
  return 0;
}

}  // namespace

void setup_simulate_metrology(CLI::App& app, Command* command) {
  auto options = std::make_shared<SimulateOptions>();
  CLI::App* sub = app.add_subcommand(
      "simulate-metrology",
      "Simulate an as-built hexapod and its metrology: joint, offset and gain errors of the "
      "given sizes, poses in a box, reading and instrument noise; writes data.csv (for "
      "calibrate) and truth.yaml (the as-built design).\nExample: hexapod simulate-metrology "
      "configs/decam-configuration-2.yaml --poses 200 --seed 7 --noise 1um --out results/sim");
  add_design_options(*sub, options->design);
  sub->add_option("--poses", options->poses, "number of measured poses")
      ->check(CLI::Range(1, io::kMaxPoses))
      ->capture_default_str();
  sub->add_option("--seed", options->seed, "random seed of the as-built errors (and the poses)")
      ->capture_default_str();
  sub->add_option("--pose-seed", options->pose_seed,
                  "another seed for the poses and the noise: fresh poses of the same hexapod");
  const auto quantity = [sub](const char* name, std::string& value, const char* help) {
    sub->add_option(name, value, help)->capture_default_str();
  };
  quantity("--joint-error", options->joint_error, "1 sigma of every joint coordinate's error");
  quantity("--offset-error", options->offset_error, "1 sigma of each reading offset");
  quantity("--gain-error", options->gain_error,
           "1 sigma of each gain, relative: 100 ppm, 0.01 % or 1e-4");
  quantity("--noise", options->noise, "1 sigma of the reading noise, as a leg length");
  quantity("--position-noise", options->position_noise,
           "1 sigma of the instrument's position noise per axis");
  quantity("--angle-noise", options->angle_noise,
           "1 sigma of the instrument's angle noise per axis");
  quantity("--translation", options->translation, "pose range +- on x, y, z");
  quantity("--rotation", options->rotation, "pose range +- on each angle");
  add_reference_option(*sub, options->reference);
  sub->add_option("--at", options->at,
                  "measure at the poses of this metrology CSV (e.g. plan-calibration's "
                  "poses.csv; its readings are ignored) instead of drawing --poses of them");
  sub->add_option("--orientation", options->orientation,
                  "data.csv's orientation columns (the pose form): angles (rx_deg, ry_deg, "
                  "rz_deg), quaternion (qw, qx, qy, qz) or euler_zyz (the note's Euler angles "
                  "phi_deg, theta_deg, gamma_deg)")
      ->check(CLI::IsMember({"angles", "quaternion", "euler_zyz"}))
      ->capture_default_str();
  add_simulation_target_options(*sub, options->targets);
  sub->add_option("--out", options->output.dir, "the new directory for data.csv and truth.yaml")
      ->required();
  sub->add_flag("--force", options->output.force, "replace the --out directory if it exists");
  sub->add_flag("--json", options->json,
                "print the settings and the as-built truth as JSON instead of the summary");
  sub->callback([options, command] { *command = [options] { return run_simulate(*options); }; });
}

}  // namespace hexapod::cli
