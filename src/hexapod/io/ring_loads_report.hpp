// The load each pair of insertion points puts on its ring (analysis/ring_loads.hpp), as `hexapod
// analyze` reports it: a text table (at most 100 columns), JSON (key ring_loads) and a Markdown
// section of report.md. Per unit payload weight always; in N (and N m for the couple) when the
// design gives payload.mass, else "n/a" in text and null in JSON with the reason.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "hexapod/analysis/ring_loads.hpp"
#include "hexapod/core/design.hpp"

namespace hexapod::io {

std::string ring_loads_text(const Design& design, const RingLoads& loads);

// Adds `ring_loads` to `report`.
void add_ring_loads_json(const Design& design, const RingLoads& loads, nlohmann::json& report);

std::string ring_loads_markdown(const Design& design, const RingLoads& loads);

}  // namespace hexapod::io
