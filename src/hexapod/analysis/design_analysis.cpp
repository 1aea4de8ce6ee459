#include "hexapod/analysis/design_analysis.hpp"

namespace hexapod {

DesignAnalysis analyze_design(const Design& design, const AnalysisOptions& analysis,
                              const ElasticOptions& elastic) {
  return {analyze(design.geometry, analysis), analyze_elastic(design, elastic)};
}

}  // namespace hexapod
