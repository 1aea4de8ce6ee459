#include "hexapod/design/term_setup.hpp"

#include <stdexcept>
#include <vector>

#include "hexapod/analysis/errors.hpp"
#include "hexapod/analysis/range_of_motion.hpp"
#include "hexapod/design/term_family.hpp"

namespace hexapod {

TermSetup term_setup(const ProblemSpec& spec, const Design& design,
                     const Requirements& requirements) {
  TermSetup s;
  try {
    s.basis = design_basis(spec.parametrization, design);
  } catch (const std::invalid_argument& e) {
    throw DesignError(e.what());
  }
  s.plane = requirements.plane;
  s.orientations = requirements.orientations.range;
  s.measure = spec.deflection;
  if (requirements.deflection)
    s.aligned_gravity = gravity_direction(requirements.deflection->aligned_theta,
                                          requirements.deflection->aligned_gamma);
  s.displacements.push_back(Vec6<double>::Zero());
  if (requirements.range_of_motion) {
    int corners = 0, axis_ends = 0;
    const std::vector<Vec6<double>> points =
        range_points(*requirements.range_of_motion, 0, &corners, &axis_ends);
    s.displacements.insert(s.displacements.end(), points.begin(), points.begin() + corners);
  }
  const auto want = [&](TermGroup g) { s.wanted[static_cast<int>(g)] = true; };
  for (const ObjectiveTerm& t : spec.objective.terms) want(metric_group(t.metric));
  for (const MetricBound& b : spec.metric_bounds) want(metric_group(b.metric));
  if (spec.pareto) want(metric_group(spec.pareto->metric));
  for (const ConstraintChoice& c : spec.constraints) want(family_group(c.family));

  for (const TermFamily<double>& family : term_families<double>()) {
    if (!s.wanted[static_cast<int>(family.group)]) continue;
    if (const std::optional<TermDatum> missing = first_missing(family, design, requirements))
      throw DesignError(term_user(family) + " needs " + term_datum_name(*missing));
    family.fill(design, requirements, &s);
  }
  return s;
}

}  // namespace hexapod
