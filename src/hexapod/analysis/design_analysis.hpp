// `hexapod analyze` in one call: the nominal analysis of the geometry (analysis.hpp: leg lengths,
// Jacobians, resolution, allowed steps, forces) and the elastic analysis of the design
// (elastic.hpp: deflection, focus-move change, modes, where the design gives payload and legs) and
// the load each insertion point puts on its ring (ring_loads.hpp, per unit payload weight).
#pragma once

#include "hexapod/analysis/analysis.hpp"
#include "hexapod/analysis/elastic.hpp"
#include "hexapod/analysis/ring_loads.hpp"
#include "hexapod/core/design.hpp"

namespace hexapod {

struct DesignAnalysis {
  Analysis nominal;
  ElasticAnalysis elastic;
  RingLoads ring_loads;
};

// @throws DesignError as analyze() and analyze_elastic() do (a singular geometry or stiffness).
DesignAnalysis analyze_design(const Design& design, const AnalysisOptions& analysis,
                              const ElasticOptions& elastic);

}  // namespace hexapod
