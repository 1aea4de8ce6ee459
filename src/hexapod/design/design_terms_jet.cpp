#include "hexapod/design/design_terms_jet.hpp"

#include <ceres/jet.h>

#include <algorithm>
#include <stdexcept>

namespace hexapod {

bool evaluate_terms_with_gradients(const TermSetup& setup, const std::vector<double>& values,
                                   const std::vector<int>& wrt, TermDerivatives* out) {
  using Jet = ceres::Jet<double, kJetWidth>;
  if (values.size() != design_variables(setup.basis.parametrization).size())
    throw std::invalid_argument("evaluate_terms_with_gradients: wrong number of values");
  const int n = static_cast<int>(wrt.size());
  if (n == 0) return evaluate_terms<double>(setup, values, &out->values);
  TermPieces<Jet> pieces;
  for (int first = 0; first < n; first += kJetWidth) {
    const int width = std::min(kJetWidth, n - first);
    std::vector<Jet> seeded(values.begin(), values.end());
    for (int k = 0; k < width; ++k) seeded[wrt.at(first + k)].v[k] = 1;
    if (!evaluate_terms<Jet>(setup, seeded, &pieces)) return false;
    for (int group = 0; group < kTermGroups; ++group) {
      const std::vector<Jet>& in = pieces.groups[group];
      std::vector<double>& gradient = out->gradients[group];
      if (first == 0) {
        out->values.groups[group].resize(in.size());
        for (std::size_t q = 0; q < in.size(); ++q) out->values.groups[group][q] = in[q].a;
        gradient.assign(in.size() * n, 0.0);
      }
      for (std::size_t q = 0; q < in.size(); ++q)
        for (int k = 0; k < width; ++k) gradient[q * n + first + k] = in[q].v[k];
    }
  }
  return true;
}

}  // namespace hexapod
