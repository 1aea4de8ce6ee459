#include "hexapod/io/simulation_results.hpp"

#include <vector>

#include "hexapod/io/design_writer.hpp"
#include "hexapod/io/frame_text.hpp"
#include "hexapod/io/metrology_csv.hpp"
#include "hexapod/io/target_csv.hpp"
#include "hexapod/io/target_survey.hpp"
#include "hexapod/io/text_wrap.hpp"

namespace hexapod::io {
namespace {

std::vector<std::string> simulation_header(const SimulationContext& context,
                                           const SimulatedMetrology& simulation) {
  std::vector<std::string> lines = {
      "Simulated by hexapod simulate-metrology from " + context.design_origin,
      simulation_settings_text(context.settings)};
  const std::string frames = simulation_frames_text(context.settings, simulation);
  if (!frames.empty()) lines.push_back(frames);
  return with_provenance(lines, context.provenance);
}

}  // namespace

std::string simulation_frames_text(const SimulationSettings& s,
                                   const SimulatedMetrology& simulation) {
  std::string text;
  const auto add = [&](const std::string& given, const char* name, const Pose<double>& pose) {
    if (given.empty()) return;
    text += (text.empty() ? "frames (truth; x, y, z, rx, ry, rz with R = Rx Ry Rz): " : "; ") +
            std::string(name) + " " + frame_text(pose);
  };
  add(s.metrology_frame, "base_T_metrology", simulation.base_T_metrology);
  add(s.measured_frame, "platform_T_measured", simulation.platform_T_measured);
  add(s.tracker_frame, "base_T_tracker", simulation.base_T_tracker);
  return text;
}

std::string simulation_settings_text(const SimulationSettings& s) {
  const std::string poses = s.at.empty()
                                ? "poses in +-" + s.translation + " and +-" + s.rotation +
                                      " about the " + std::string(reference_point_words(s.about))
                                : "the poses of " + s.at;
  const std::string start =
      "seed " + std::to_string(s.seed) +
      (s.pose_seed ? ", pose seed " + std::to_string(*s.pose_seed) : std::string()) + "; " + poses +
      "; joint errors " + s.joint_error + ", offset errors " + s.offset_error + ", gain errors " +
      s.gain_error + " (1 sigma); noise " + s.noise + " on readings";
  const auto frame = [](const char* what, const std::string& given) {
    return given.empty() ? std::string() : std::string("; ") + what + " " + given;
  };
  if (s.targets == 0)
    return start + ", " + s.position_noise + " and " + s.angle_noise + " on poses" +
           frame("poses in the metrology frame", s.metrology_frame) +
           frame("of the platform frame", s.measured_frame);
  const std::string layout =
      s.survey.empty() ? " on the motion plate's circle" : " of the survey " + s.survey;
  return start + "; " + std::to_string(s.targets) + " targets" + layout +
         (s.base_targets > 0 ? ", " + std::to_string(s.base_targets) + " base targets" : "") +
         ", noise " + s.target_noise + " per coordinate" + frame("tracker frame", s.tracker_frame);
}

void write_simulation_results(OutputDirectory& dir, const Design& nominal,
                              const SimulatedMetrology& simulation,
                              const SimulationContext& context) {
  const std::vector<std::string> header = simulation_header(context, simulation);
  const std::string source = "hexapod simulate-metrology";
  if (simulation.target_form()) {
    dir.write("data.csv", target_csv(target_data(source, simulation.target_measurements,
                                                 simulation.truth_readings),
                                     header));
    dir.write("targets.yaml", survey_yaml(simulation.survey, header));
  } else {
    dir.write("data.csv",
              metrology_csv(metrology_data(source, simulation.measurements,
                                           simulation.truth_readings, context.settings.orientation),
                            header));
  }
  dir.write("truth.yaml",
            joints_design_yaml(context.start_yaml, nominal.name + " as built (simulated)",
                               "hexapod simulate-metrology", simulation.truth,
                               simulation.truth_readings, header, nominal.reference_points_given));
}

std::string simulation_summary(const Design& nominal, const SimulatedMetrology& simulation,
                               const SimulationContext& context, const std::string& dir) {
  return wrap_text("hexapod simulate-metrology: " + std::to_string(simulation.true_poses.size()) +
                       " poses of " + nominal.name + " as built (simulated), " +
                       simulation_settings_text(context.settings),
                   "", "  ") +
         wrap_text("wrote " + dir + "/data.csv (the measurements)" +
                       (simulation.target_form()
                            ? ", " + dir + "/targets.yaml (the targets' true positions, a survey)"
                            : std::string()) +
                       " and " + dir + "/truth.yaml (the as-built design)",
                   "", "  ");
}

}  // namespace hexapod::io
