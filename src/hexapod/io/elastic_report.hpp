// The elastic sections of `hexapod analyze` (note Section 5, Appendix C): leg stiffness, gravity
// deflection of the focal plane (Figure 8), the focus-move change (Figure 9) and the vibration
// modes, as text and as JSON. In the text each deflection row is in the unit its values read well
// in (io/display_columns.hpp: um, mm; arcsec, deg), in the JSON in um (x, y, z) and arcsec
// (rotations); frequencies in Hz, stiffness in N/um, compliance in um/kN.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "hexapod/analysis/elastic.hpp"

namespace hexapod::io {

// Adds the keys legs, deflection, focus_move, modes (those that could be computed) and
// elastic_missing (what the design lacks) to `report`.
void add_elastic_json(const ElasticAnalysis& elastic, nlohmann::json& report);

std::string elastic_text(const ElasticAnalysis& elastic);

// "given", or "estimated as a solid cylinder of diameter 1.2 m and length 1.5 m about the camera
// axis" (the sizes as std::ostream prints a double: 6 significant digits).
std::string inertia_source_text(const InertiaSource& source);

}  // namespace hexapod::io
