#include "hexapod/design/term_family.hpp"

#include <stdexcept>

namespace hexapod {

const TermFamily<double>& term_family(TermGroup g) {
  const TermFamily<double>& family = term_families<double>()[static_cast<int>(g)];
  if (family.group != g) throw std::logic_error("term_family: the entries are out of order");
  return family;
}

const TermFamily<double>& term_family(Metric m) {
  for (const TermFamily<double>& family : term_families<double>())
    if (family.metric && family.metric->kind == m.kind) return family;
  throw std::logic_error("term_family: no entry for a metric");
}

const TermFamily<double>& term_family(ConstraintFamily f) {
  for (const TermFamily<double>& family : term_families<double>())
    if (family.constraint == f) return family;
  throw std::logic_error("term_family: no entry for a constraint family");
}

TermGroup metric_group(Metric m) { return term_family(m).group; }
TermGroup family_group(ConstraintFamily f) { return term_family(f).group; }

std::vector<int> part_pieces(const TermFamily<double>& family, const TermSetup& s, int count,
                             int part) {
  if (part != kWhole && !family.part_of)
    throw std::logic_error("part_pieces: the group has no parts");
  std::vector<int> pieces;
  for (int q = 0; q < count; ++q)
    if (part == kWhole || family.part_of(s, q) == part) pieces.push_back(q);
  return pieces;
}

std::string term_user(const TermFamily<double>& family) {
  if (family.metric) return std::string("the metric ") + family.name;
  return std::string("the ") + family.name + " constraint";
}

std::optional<TermDatum> first_missing(const TermFamily<double>& family, const Design& design,
                                       const Requirements& requirements) {
  for (const TermDatum d : family.needs)
    if (!is_given(d, design, requirements)) return d;
  return std::nullopt;
}

}  // namespace hexapod
