#include "hexapod/design/design_terms.hpp"

namespace hexapod {

template const std::array<TermFamily<double>, kTermGroups>& term_families<double>();
template bool evaluate_terms<double>(const TermSetup&, const std::vector<double>&,
                                     TermPieces<double>*);

}  // namespace hexapod
