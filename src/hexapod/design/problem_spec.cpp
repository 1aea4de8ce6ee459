#include "hexapod/design/problem_spec.hpp"

#include <stdexcept>

#include "hexapod/core/units.hpp"
#include "hexapod/design/term_family.hpp"

namespace hexapod {

const std::vector<MetricInfo>& metric_infos() {
  static const std::vector<MetricInfo> infos = {
      {Metric::kMaxForcePerWeight, "max_force_per_weight",
       "largest |F/w| over the orientations (nominal pose)", Aggregate::kMax, "", 1.0},
      {Metric::kAllowedStep, "allowed_step",
       "largest actuator step that keeps every toleranced axis in tolerance (range poses)",
       Aggregate::kMin, "um", units::kUm},
      {Metric::kFirstMode, "first_mode", "lowest eigenfrequency", Aggregate::kMin, "Hz", 1.0},
      {Metric::kStrokeUse, "stroke_use", "largest leg-length change over its stroke limit",
       Aggregate::kMax, "", 1.0},
      {Metric::kIsotropyDefect, "isotropy_defect",
       "distance of J_t^T J_t / 2 from the identity (squared Frobenius norm)", Aggregate::kMax, "",
       1.0},
  };
  return infos;
}

std::size_t metric_index(Metric m) {
  for (std::size_t k = 0; k < metric_infos().size(); ++k)
    if (metric_infos()[k].metric == m) return k;
  throw std::logic_error("metric_index: unknown metric");
}

const MetricInfo& metric_info(Metric m) { return metric_infos()[metric_index(m)]; }

// The names are the entries' (term_families.hpp).
const char* constraint_family_name(ConstraintFamily f) { return term_family(f).name; }

bool constraint_family_from_name(const std::string& name, ConstraintFamily* f) {
  for (const TermFamily<double>& family : term_families<double>()) {
    if (family.constraint && name == family.name) {
      *f = *family.constraint;
      return true;
    }
  }
  return false;
}

}  // namespace hexapod
