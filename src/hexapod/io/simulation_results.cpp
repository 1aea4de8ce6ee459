#include "hexapod/io/simulation_results.hpp"

#include <vector>

#include "hexapod/io/design_writer.hpp"
#include "hexapod/io/metrology_csv.hpp"
#include "hexapod/io/text_wrap.hpp"

namespace hexapod::io {
namespace {

std::vector<std::string> simulation_header(const SimulationContext& context) {
  return with_provenance({"Simulated by hexapod simulate-metrology from " + context.design_origin,
                          simulation_settings_text(context.settings)},
                         context.provenance);
}

}  // namespace

std::string simulation_settings_text(const SimulationSettings& s) {
  const std::string poses = s.at.empty()
                                ? "poses in +-" + s.translation + " and +-" + s.rotation +
                                      " about the " + std::string(reference_point_words(s.about))
                                : "the poses of " + s.at;
  return "seed " + std::to_string(s.seed) +
         (s.pose_seed ? ", pose seed " + std::to_string(*s.pose_seed) : std::string()) + "; " +
         poses + "; joint errors " + s.joint_error + ", offset errors " + s.offset_error +
         ", gain errors " + s.gain_error + " (1 sigma); noise " + s.noise + " on readings, " +
         s.position_noise + " and " + s.angle_noise + " on poses";
}

void write_simulation_results(OutputDirectory& dir, const Design& nominal,
                              const SimulatedMetrology& simulation,
                              const SimulationContext& context) {
  const std::vector<std::string> header = simulation_header(context);
  dir.write("data.csv",
            metrology_csv(metrology_data("hexapod simulate-metrology", simulation.measurements,
                                         simulation.truth_readings),
                          header));
  dir.write("truth.yaml",
            joints_design_yaml(context.start_yaml, nominal.name + " as built (simulated)",
                               "hexapod simulate-metrology", simulation.truth,
                               simulation.truth_readings, header, nominal.reference_points_given));
}

std::string simulation_summary(const Design& nominal, const SimulatedMetrology& simulation,
                               const SimulationContext& context, const std::string& dir) {
  return wrap_text("hexapod simulate-metrology: " + std::to_string(simulation.measurements.size()) +
                       " poses of " + nominal.name + " as built (simulated), " +
                       simulation_settings_text(context.settings),
                   "", "  ") +
         wrap_text("wrote " + dir + "/data.csv (the measurements) and " + dir +
                       "/truth.yaml (the as-built design)",
                   "", "  ");
}

}  // namespace hexapod::io
