// The terms of design_terms.hpp with their exact gradients with respect to the design values,
// by forward-mode automatic differentiation (ceres::Jet with one derivative per value of the
// parametrisation: 10 symmetric, 19 free). The only translation unit that instantiates the terms
// with Jets is design_terms_jet.cpp.
#pragma once

#include <array>
#include <vector>

#include "design/design_terms.hpp"

namespace hexapod {

struct TermDerivatives {
  TermPieces<double> values;
  // Per group: pieces x design values, row-major: d piece_q / d value_j at [q * n + j].
  std::array<std::vector<double>, kTermGroups> gradients;
};

// False where the model is undefined (as evaluate_terms).
bool evaluate_terms_with_gradients(const TermSetup& setup, const std::vector<double>& values,
                                   TermDerivatives* out);

}  // namespace hexapod
