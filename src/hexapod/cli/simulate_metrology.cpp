// hexapod simulate-metrology [CONFIG] --poses N --seed S --out DIR: a synthetic as-built hexapod
// (joint, offset and gain errors of the given sizes) and what a metrology campaign would measure
// on it (poses in a box, reading and instrument noise; calibration/simulated_metrology.hpp). Writes
// DIR/data.csv (the metrology CSV that `hexapod calibrate` reads) and DIR/truth.yaml (the as-built
// design, explicit joints with its reading offsets and gains), for planning a calibration: how
// many poses, over what range, with what instrument.
#include <iostream>
#include <memory>
#include <optional>

#include "hexapod/calibration/simulated_metrology.hpp"
#include "hexapod/cli/commands.hpp"
#include "hexapod/cli/design_options.hpp"
#include "hexapod/io/builtin_inputs.hpp"
#include "hexapod/io/design_writer.hpp"
#include "hexapod/io/format.hpp"
#include "hexapod/io/metrology_csv.hpp"
#include "hexapod/io/output_dir.hpp"
#include "hexapod/io/quantity.hpp"
#include "hexapod/io/yaml_document.hpp"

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
  std::string at;  // a metrology CSV whose poses to measure at
  OutputOptions output;
};

int run_simulate(const SimulateOptions& o) {
  const LoadedDesign loaded = load_design(o.design);
  constexpr int kLength = static_cast<int>(io::Dimension::kLength);
  constexpr int kAngle = static_cast<int>(io::Dimension::kAngle);
  constexpr int kNumber = static_cast<int>(io::Dimension::kDimensionless);
  SimulationOptions s;
  s.poses = o.poses;
  s.seed = o.seed;
  s.pose_seed = o.pose_seed;
  s.joint_error = option_quantity("--joint-error", o.joint_error, kLength);
  s.offset_error = option_quantity("--offset-error", o.offset_error, kLength);
  s.gain_error = option_quantity("--gain-error", o.gain_error, kNumber);
  s.reading_noise = option_quantity("--noise", o.noise, kLength);
  s.position_noise = option_quantity("--position-noise", o.position_noise, kLength);
  s.angle_noise = option_quantity("--angle-noise", o.angle_noise, kAngle);
  s.translation_range = option_quantity("--translation", o.translation, kLength);
  s.rotation_range = option_quantity("--rotation", o.rotation, kAngle);
  s.about = reference_point(o.reference);
  if (!o.at.empty())
    for (const io::MetrologyRow& row : io::read_metrology_file(o.at).rows)
      s.at.push_back(row.base_T_platform);
  for (const auto& [name, value] : {std::pair{"--joint-error", s.joint_error},
                                    {"--offset-error", s.offset_error},
                                    {"--gain-error", s.gain_error},
                                    {"--noise", s.reading_noise},
                                    {"--position-noise", s.position_noise},
                                    {"--angle-noise", s.angle_noise},
                                    {"--translation", s.translation_range},
                                    {"--rotation", s.rotation_range}})
    if (!(value >= 0)) throw io::InputError(std::string(name) + ": must not be negative");
  const SimulatedMetrology sim = simulate_metrology(loaded.design, s);

  io::MetrologyData data;
  data.source = "hexapod simulate-metrology";
  for (std::size_t n = 0; n < sim.measurements.size(); ++n) {
    io::MetrologyRow row;
    row.pose_id = "P" + std::to_string(n + 1);
    row.line = 0;
    row.base_T_platform = sim.measurements[n].base_T_platform;
    row.readings = sim.measurements[n].readings;
    row.weight = sim.measurements[n].weight;
    data.rows.push_back(row);
  }
  const std::string poses_text = o.at.empty() ? "poses in +-" + o.translation + " and +-" +
                                                    o.rotation + " about the " +
                                                    std::string(reference_point_words(s.about))
                                              : "the poses of " + o.at;
  const std::string settings =
      "seed " + std::to_string(o.seed) +
      (o.pose_seed ? ", pose seed " + std::to_string(*o.pose_seed) : std::string()) + "; " +
      poses_text + "; joint errors " + o.joint_error + ", offset errors " + o.offset_error +
      ", gain errors " + o.gain_error + " (1 sigma); noise " + o.noise + " on readings, " +
      o.position_noise + " and " + o.angle_noise + " on poses";
  const std::vector<std::string> header = {
      "Simulated by hexapod simulate-metrology from " + loaded.origin, settings};
  io::OutputDirectory dir(o.output.dir, o.output.force);
  dir.write("data.csv", io::metrology_csv(data, header));
  // The start's file text keeps its payload and legs blocks in truth.yaml (--set overrides of
  // those are not carried over; the geometry and readings are the simulated ones).
  const std::string start_text = o.design.config.empty() ? std::string(io::kDefaultDesignText)
                                                         : io::read_file_text(o.design.config);
  dir.write("truth.yaml", io::joints_design_yaml(
                              start_text, loaded.design.name + " as built (simulated)",
                              "hexapod simulate-metrology", sim.truth, sim.truth_readings, header));
  dir.commit();
  std::cout << "hexapod simulate-metrology: " << sim.measurements.size() << " poses of "
            << loaded.design.name << " as built (simulated), " << settings << "\n"
            << "wrote " << o.output.dir << "/data.csv (the measurements) and " << o.output.dir
            << "/truth.yaml (the as-built design)\n";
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
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  sub->add_option("--seed", options->seed, "random seed of the as-built errors (and the poses)")
      ->capture_default_str();
  sub->add_option("--pose-seed", options->pose_seed,
                  "another seed for the poses and the noise: fresh poses of the same hexapod");
  sub->add_option("--joint-error", options->joint_error,
                  "1 sigma of every joint coordinate's error")
      ->capture_default_str();
  sub->add_option("--offset-error", options->offset_error, "1 sigma of each reading offset")
      ->capture_default_str();
  sub->add_option("--gain-error", options->gain_error, "1 sigma of each gain, relative")
      ->capture_default_str();
  sub->add_option("--noise", options->noise, "1 sigma of the reading noise")->capture_default_str();
  sub->add_option("--position-noise", options->position_noise,
                  "1 sigma of the instrument's position noise per axis")
      ->capture_default_str();
  sub->add_option("--angle-noise", options->angle_noise,
                  "1 sigma of the instrument's angle noise per axis")
      ->capture_default_str();
  sub->add_option("--translation", options->translation, "pose range +- on x, y, z")
      ->capture_default_str();
  sub->add_option("--rotation", options->rotation, "pose range +- on each angle")
      ->capture_default_str();
  add_reference_option(*sub, options->reference);
  sub->add_option("--at", options->at,
                  "measure at the poses of this metrology CSV (e.g. plan-calibration's "
                  "poses.csv; its readings are ignored) instead of drawing --poses of them");
  sub->add_option("--out", options->output.dir, "the new directory for data.csv and truth.yaml")
      ->required();
  sub->add_flag("--force", options->output.force, "replace the --out directory if it exists");
  sub->callback([options, command] { *command = [options] { return run_simulate(*options); }; });
}

}  // namespace hexapod::cli
