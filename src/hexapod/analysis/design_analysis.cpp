#include "hexapod/analysis/design_analysis.hpp"

#include <utility>

namespace hexapod {

DesignAnalysis analyze_design(const Design& design, const AnalysisOptions& analysis,
                              const ElasticOptions& elastic) {
  Analysis nominal = analyze(design.geometry, analysis);
  const RingLoads ring_loads = analyze_ring_loads(design.geometry, nominal.forces);
  return {std::move(nominal), analyze_elastic(design, elastic), ring_loads};
}

}  // namespace hexapod
