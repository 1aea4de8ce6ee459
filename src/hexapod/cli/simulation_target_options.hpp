// simulate-metrology's options for the laser-tracker form and the frames: --targets N (on the
// default layout) or --survey FILE (the targets of a survey), --base-targets M, --target-noise,
// --tracker-frame (the target form), and --metrology-frame, --measured-frame (the pose form's
// frames, "x, y, z, rx, ry, rz" with units: io/frame_text.hpp), turned into the simulation's
// options and echoed as the user gave them.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "hexapod/calibration/simulated_metrology.hpp"
#include "hexapod/io/run_provenance.hpp"
#include "hexapod/io/simulation_results.hpp"

namespace hexapod::cli {

struct SimulationTargetOptions {
  int targets = 0, base_targets = 0;
  std::string survey;
  std::string target_noise = "10 um";
  std::string tracker_frame, metrology_frame, measured_frame;
};

void add_simulation_target_options(CLI::App& command, SimulationTargetOptions& options);

// Fills the simulation's target and frame options and the settings' echo; reads the survey, whose
// record is added to `inputs`. Throws io::InputError naming the option (a bad quantity or frame,
// fewer than three targets, a target option in the pose form or a pose-form option in the target
// form) or the survey's place.
void apply_simulation_target_options(const SimulationTargetOptions& options,
                                     SimulationOptions* simulation,
                                     io::SimulationSettings* settings,
                                     std::vector<io::InputRecord>* inputs);

}  // namespace hexapod::cli
