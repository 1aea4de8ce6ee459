// The results of `hexapod simulate-metrology` (calibration/simulated_metrology.hpp), filled into
// an io/output_dir.hpp directory, which the caller commits: data.csv (the measurements as
// metrology CSV, poses P1, P2, ...: io/metrology_csv.hpp, or in the target form
// io/target_csv.hpp), targets.yaml in the target form (the targets' true positions as a survey:
// io/target_survey.hpp) and truth.yaml (the as-built design, explicit joints with its readings:
// io/design_writer.hpp), all led by the same comments, which end with the frames' truth when a
// frame is given ("frames (truth): base_T_tracker 2000 mm, ..., 30 deg", io/frame_text.hpp); and
// the one-paragraph summary the command prints.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "hexapod/calibration/simulated_metrology.hpp"
#include "hexapod/core/design.hpp"
#include "hexapod/io/orientation_conventions.hpp"
#include "hexapod/io/output_dir.hpp"
#include "hexapod/io/run_provenance.hpp"

namespace hexapod::io {

// The simulation's settings as the user gave them: the quantities as typed, with their units.
struct SimulationSettings {
  std::uint64_t seed = 1;
  std::optional<std::uint64_t> pose_seed;
  std::string at;  // the metrology CSV whose poses were measured; empty: drawn in the box
  std::string translation, rotation;
  ReferencePoint about = ReferencePoint::kMotionPlate;
  std::string joint_error, offset_error, gain_error;
  std::string noise, position_noise, angle_noise;
  // The target form: platform targets (0: the pose form) on the default layout or from `survey`,
  // base targets, the target noise; the frames as typed (empty: not given, the identity).
  int targets = 0, base_targets = 0;
  std::string survey, target_noise;
  std::string tracker_frame, metrology_frame, measured_frame;
  // The pose form's orientation columns in data.csv (io/orientation_conventions.hpp).
  OrientationForm orientation = OrientationForm::kAngles;
};

// "seed 3, pose seed 4; poses in +-20 mm and +-1 deg about the motion plate; joint errors 0.5
// mm, ... (1 sigma); noise 1 um on readings, 0 um and 0 arcsec on poses", or in the target form
// "...; noise 1 um on readings; 4 targets on the motion plate's circle, 3 base targets, 10 um
// noise per coordinate; tracker frame 2000 mm, ..."
std::string simulation_settings_text(const SimulationSettings& settings);

// "frames (truth): base_T_tracker ..." for the frames given (io/frame_text.hpp), or "".
std::string simulation_frames_text(const SimulationSettings& settings,
                                   const SimulatedMetrology& simulation);

struct SimulationContext {
  std::string design_origin;  // the design file, or "built-in default (...)"
  // The design's file text: truth.yaml keeps its payload and legs blocks (--set overrides of
  // those are not carried over; the geometry and readings are the simulated ones).
  std::string start_yaml;
  SimulationSettings settings;
  RunProvenance provenance{};  // the inputs read, the overrides, the command, version, revision
};

// Throws InputError when a file cannot be written.
void write_simulation_results(OutputDirectory& dir, const Design& nominal,
                              const SimulatedMetrology& simulation,
                              const SimulationContext& context);

// "hexapod simulate-metrology: N poses of NAME as built (simulated), SETTINGS" and the files
// written under `dir`, each wrapped to the terminal width (io/text_wrap.hpp).
std::string simulation_summary(const Design& nominal, const SimulatedMetrology& simulation,
                               const SimulationContext& context, const std::string& dir);

}  // namespace hexapod::io
