// The elastic sections of `hexapod analyze` (note Section 5, Appendix C): leg stiffness, gravity
// deflection of the focal plane (Figure 8), the focus-move change (Figure 9) and the vibration
// modes, as text and as JSON. Deflections in um (x, y, z) and arcsec (rotations), frequencies in
// Hz, stiffness in N/um, compliance in um/kN.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "hexapod/analysis/elastic.hpp"

namespace hexapod::io {

// Adds the keys legs, deflection, focus_move, modes (those that could be computed) and
// elastic_missing (what the design lacks) to `report`.
void add_elastic_json(const ElasticAnalysis& elastic, nlohmann::json& report);

std::string elastic_text(const ElasticAnalysis& elastic);

}  // namespace hexapod::io
