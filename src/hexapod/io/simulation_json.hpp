// The JSON of `hexapod simulate-metrology --json`: the design, the settings as the user gave
// them, the as-built truth (each joint's error from the nominal design in mm, base and platform
// frames; the reading offsets in mm and gains), the number of measured poses and the files
// written. An object at the top, so that keys can be added.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "hexapod/calibration/simulated_metrology.hpp"
#include "hexapod/core/design.hpp"
#include "hexapod/io/simulation_results.hpp"

namespace hexapod::io {

nlohmann::json simulation_json(const Design& nominal, const SimulatedMetrology& simulation,
                               const SimulationContext& context, const std::string& dir);

}  // namespace hexapod::io
