// The terms of design_terms.hpp with their exact gradients with respect to chosen design values,
// by forward-mode automatic differentiation: ceres::Jet<double, kJetWidth> seeded on up to
// kJetWidth of the chosen values at a time, in as many passes as they need (the cost of a pass is
// about kJetWidth + 1 value evaluations, so a problem with five free variables pays for six, not
// for the parametrisation's 10 or 19 values). The only translation unit that instantiates the
// terms with Jets is design_terms_jet.cpp.
#pragma once

#include <array>
#include <vector>

#include "hexapod/design/design_terms.hpp"

namespace hexapod {

inline constexpr int kJetWidth = 6;

struct TermDerivatives {
  TermPieces<double> values;
  // Per group: pieces x chosen values, row-major: d piece_q / d values[wrt[j]] at [q * n + j],
  // n = wrt.size().
  std::array<std::vector<double>, kTermGroups> gradients;
};

// `wrt`: indices into `values` (design_variables order). False where the model is undefined (as
// evaluate_terms).
bool evaluate_terms_with_gradients(const TermSetup& setup, const std::vector<double>& values,
                                   const std::vector<int>& wrt, TermDerivatives* out);

}  // namespace hexapod
