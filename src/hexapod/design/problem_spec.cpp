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
      {Metric::kMaxDeflection, "max_deflection",
       "worst gravity deflection over the orientations (nominal pose)", Aggregate::kMax, "um",
       units::kUm},
      {Metric::kFocusMoveChange, "focus_move_change",
       "worst change of the gravity deflection for the focus move", Aggregate::kMax, "um",
       units::kUm},
      {Metric::kConditioning, "conditioning",
       "largest condition number of the scaled Jacobian (range poses)", Aggregate::kMax, "", 1.0},
  };
  return infos;
}

std::size_t metric_index(Metric m) {
  for (std::size_t k = 0; k < metric_infos().size(); ++k)
    if (metric_infos()[k].metric == m) return k;
  throw std::logic_error("metric_index: unknown metric");
}

const MetricInfo& metric_info(Metric m) { return metric_infos()[metric_index(m)]; }

bool DeflectionMeasure::rotational() const {
  if (axes != DeflectionAxes::kWeighted) return axes == DeflectionAxes::kTilt;
  for (int k = 3; k < 6; ++k)
    if (weights[k] != 0) return true;
  return false;
}

bool uses_deflection_measure(const ProblemSpec& spec) {
  const auto measured = [](Metric m) {
    return m == Metric::kMaxDeflection || m == Metric::kFocusMoveChange;
  };
  for (const ObjectiveTerm& t : spec.objective.terms)
    if (measured(t.metric)) return true;
  for (const MetricBound& b : spec.metric_bounds)
    if (measured(b.metric)) return true;
  return spec.pareto && measured(spec.pareto->metric);
}

MetricInfo metric_info(const ProblemSpec& spec, Metric m) {
  MetricInfo info = metric_info(m);
  if ((m == Metric::kMaxDeflection || m == Metric::kFocusMoveChange) &&
      spec.deflection.rotational()) {
    info.unit = "arcsec";
    info.unit_si = units::kArcsec;
  }
  return info;
}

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
