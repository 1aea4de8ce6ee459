#include "hexapod/cli/simulation_target_options.hpp"

#include "hexapod/cli/design_options.hpp"
#include "hexapod/io/frame_text.hpp"
#include "hexapod/io/input_error.hpp"
#include "hexapod/io/input_file.hpp"
#include "hexapod/io/input_limits.hpp"
#include "hexapod/io/quantity.hpp"
#include "hexapod/io/target_survey.hpp"

namespace hexapod::cli {
namespace {

Pose<double> frame_option(const char* option, const std::string& text) {
  if (text.empty()) return {};
  try {
    return io::parse_frame(text);
  } catch (const io::QuantityError& e) {
    throw io::InputError(std::string(option) + " \"" + text + "\": " + e.what());
  }
}

}  // namespace

void add_simulation_target_options(CLI::App& command, SimulationTargetOptions& o) {
  command
      .add_option("--targets", o.targets,
                  "sight N laser-tracker targets on the platform (the target form of data.csv, "
                  "on the motion plate's circle) instead of measuring poses")
      ->check(CLI::Range(0, io::kMaxTargets));
  command.add_option("--survey", o.survey,
                     "the targets of this survey (YAML, as targets.yaml) instead of --targets");
  command.add_option("--base-targets", o.base_targets, "also sight M fixed targets on the base")
      ->check(CLI::Range(0, io::kMaxTargets));
  command.add_option("--target-noise", o.target_noise, "1 sigma per coordinate of a sighting")
      ->capture_default_str();
  command.add_option("--tracker-frame", o.tracker_frame,
                     "the tracker frame in the base frame, \"x, y, z, rx, ry, rz\" with units "
                     "(default: the base frame)");
  command.add_option("--metrology-frame", o.metrology_frame,
                     "the pose form: write the poses in this frame, \"x, y, z, rx, ry, rz\" in "
                     "the base frame (e.g. \"12 mm, -5 mm, 30 mm, 0.2 deg, -0.1 deg, 0.5 deg\")");
  command.add_option("--measured-frame", o.measured_frame,
                     "the pose form: measure the pose of this frame fixed on the platform, \"x, "
                     "y, z, rx, ry, rz\" in the platform frame");
}

void apply_simulation_target_options(const SimulationTargetOptions& o,
                                     SimulationOptions* simulation,
                                     io::SimulationSettings* settings,
                                     std::vector<io::InputRecord>* inputs) {
  if (!o.survey.empty() && o.targets > 0)
    throw io::InputError("--targets and --survey: give one of them (the survey places its own)");
  if (!o.survey.empty() && o.base_targets > 0)
    throw io::InputError("--base-targets and --survey: the survey places its base targets");
  if (o.targets > 0 && o.targets < 3)
    throw io::InputError("--targets " + std::to_string(o.targets) +
                         ": a pose needs at least three targets");
  if (o.base_targets > 0 && o.base_targets < 3)
    throw io::InputError("--base-targets " + std::to_string(o.base_targets) +
                         ": base targets fix the tracker frame only from three on");
  if (!o.survey.empty()) {
    const std::string text = io::read_input_bytes(o.survey, io::TextFormat::kYaml);
    const TargetSurvey survey = io::read_survey_text(text, o.survey);
    if (survey.platform.empty())
      throw io::InputError(o.survey + ": --survey needs platform_targets, where to place them");
    simulation->target_positions = survey.platform;
    simulation->base_target_positions = survey.base;
    inputs->push_back(io::file_input("survey", o.survey, text));
  }
  simulation->targets = o.targets;
  simulation->base_targets = o.base_targets;
  const bool target_form = o.targets > 0 || !o.survey.empty();
  if (!target_form && o.base_targets > 0)
    throw io::InputError("--base-targets: base targets need platform targets (--targets N)");
  if (!target_form && !o.tracker_frame.empty())
    throw io::InputError("--tracker-frame: the tracker frame is for the target form (--targets N)");
  if (target_form) {
    for (const auto& [option, text] : {std::pair{"--metrology-frame", &o.metrology_frame},
                                       std::pair{"--measured-frame", &o.measured_frame}})
      if (!text->empty())
        throw io::InputError(std::string(option) +
                             ": a frame of the pose form; with targets the tracker frame is "
                             "--tracker-frame and the targets' positions the platform frame's");
    if (simulation->position_noise != 0 || simulation->angle_noise != 0)
      throw io::InputError(
          "--position-noise and --angle-noise are the pose form's; the target form's noise is "
          "--target-noise");
  }
  simulation->target_noise =
      option_quantity("--target-noise", o.target_noise, static_cast<int>(io::Dimension::kLength));
  if (!(simulation->target_noise >= 0))
    throw io::InputError("--target-noise: must not be negative");
  simulation->base_T_tracker = frame_option("--tracker-frame", o.tracker_frame);
  simulation->base_T_metrology = frame_option("--metrology-frame", o.metrology_frame);
  simulation->platform_T_measured = frame_option("--measured-frame", o.measured_frame);
  settings->targets = target_form ? static_cast<int>(simulation->target_positions.empty()
                                                         ? o.targets
                                                         : simulation->target_positions.size())
                                  : 0;
  settings->base_targets = static_cast<int>(simulation->base_target_positions.empty()
                                                ? o.base_targets
                                                : simulation->base_target_positions.size());
  settings->survey = o.survey;
  settings->target_noise = o.target_noise;
  settings->tracker_frame = o.tracker_frame;
  settings->metrology_frame = o.metrology_frame;
  settings->measured_frame = o.measured_frame;
}

}  // namespace hexapod::cli
