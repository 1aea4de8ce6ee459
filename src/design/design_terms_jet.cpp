#include "design/design_terms_jet.hpp"

#include <ceres/jet.h>

#include <stdexcept>

namespace hexapod {
namespace {

template <int N>
bool evaluate_with(const TermSetup& setup, const std::vector<double>& values,
                   TermDerivatives* out) {
  using Jet = ceres::Jet<double, N>;
  std::vector<Jet> seeded(N);
  for (int j = 0; j < N; ++j) seeded[j] = Jet(values[j], j);
  TermPieces<Jet> pieces;
  if (!evaluate_terms<Jet>(setup, seeded, &pieces)) return false;
  for (int group = 0; group < kTermGroups; ++group) {
    const std::vector<Jet>& in = pieces.groups[group];
    std::vector<double>& value = out->values.groups[group];
    std::vector<double>& gradient = out->gradients[group];
    value.resize(in.size());
    gradient.resize(in.size() * N);
    for (std::size_t q = 0; q < in.size(); ++q) {
      value[q] = in[q].a;
      for (int j = 0; j < N; ++j) gradient[q * N + j] = in[q].v[j];
    }
  }
  return true;
}

}  // namespace

bool evaluate_terms_with_gradients(const TermSetup& setup, const std::vector<double>& values,
                                   TermDerivatives* out) {
  constexpr int kSymmetricValues = 10, kFreeValues = 19;
  const int n = static_cast<int>(design_variables(setup.parametrization).size());
  if (static_cast<int>(values.size()) != n)
    throw std::invalid_argument("evaluate_terms_with_gradients: wrong number of values");
  if (n == kSymmetricValues) return evaluate_with<kSymmetricValues>(setup, values, out);
  if (n == kFreeValues) return evaluate_with<kFreeValues>(setup, values, out);
  throw std::logic_error("evaluate_terms_with_gradients: no Jet size for this parametrization");
}

}  // namespace hexapod
