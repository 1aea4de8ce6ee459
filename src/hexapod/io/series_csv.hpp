// CSV series behind the note's figures: F/w over gamma for each theta (Figures 3, 4, 5, 6),
// h_i/S_L, sigma_i/sigma_L over delta0 (Figure 7), the focal-plane deflection and its focus-move
// change over gamma for each theta (Figures 8, 9), and the vibration modes. The first lines,
// starting with '#', say what the file holds, for which design, and the run's provenance (its
// command, inputs with their SHA-256, overrides, version and revision); the header row names
// every column with its unit.
#pragma once

#include <string>
#include <vector>

#include "hexapod/analysis/elastic.hpp"
#include "hexapod/analysis/series.hpp"
#include "hexapod/core/design.hpp"
#include "hexapod/io/run_provenance.hpp"

namespace hexapod::io {

std::string force_series_csv(const Design& design, const RunProvenance& provenance,
                             const std::vector<ForceSeriesPoint>& series);

std::string resolution_series_csv(const Design& design, const RunProvenance& provenance,
                                  ReferencePoint plane,
                                  const std::vector<ResolutionSeriesPoint>& series);

// `what` says which motion it is (gravity deflection or focus-move change).
std::string deflection_series_csv(const Design& design, const RunProvenance& provenance,
                                  const std::string& what,
                                  const std::vector<DeflectionSeriesPoint>& series);

std::string modes_csv(const Design& design, const RunProvenance& provenance,
                      const ModalAnalysis& modal);

}  // namespace hexapod::io
