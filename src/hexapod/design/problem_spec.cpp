#include "hexapod/design/problem_spec.hpp"

#include <stdexcept>

#include "hexapod/analysis/analysis.hpp"
#include "hexapod/core/units.hpp"
#include "hexapod/design/term_family.hpp"

namespace hexapod {

namespace {

// The parameterised metrics, one entry per part: h and sigma per axis (um/um for a translation,
// arcsec/um for a rotation), the eigenfrequencies per mode.
void add_parts(std::vector<MetricInfo>* infos) {
  constexpr double kArcsecPerUm = units::kArcsec / units::kUm;
  for (int a = 0; a < 6; ++a)
    infos->push_back({Metric::h_per_step(a), "h_per_S_L." + part_suffix(PartKind::kAxis, a),
                      "worst pose error interval per actuator step on one axis (range poses)",
                      Aggregate::kMax, a < 3 ? "um/um" : "arcsec/um", a < 3 ? 1.0 : kArcsecPerUm});
  for (int a = 0; a < 6; ++a)
    infos->push_back({Metric::sigma_per_step(a),
                      "sigma_per_sigma_L." + part_suffix(PartKind::kAxis, a),
                      "worst rms pose error per rms actuator error on one axis (range poses)",
                      Aggregate::kMax, a < 3 ? "um/um" : "arcsec/um", a < 3 ? 1.0 : kArcsecPerUm});
  for (int k = 0; k < 6; ++k)
    infos->push_back(
        {Metric::mode_frequency(k), "mode_frequency." + part_suffix(PartKind::kMode, k),
         "one eigenfrequency, by its place in ascending order", Aggregate::kMin, "Hz", 1.0});
}

}  // namespace

const std::vector<MetricInfo>& metric_infos() {
  static const std::vector<MetricInfo> infos = [] {
    std::vector<MetricInfo> list = {
        {Metric::kMaxForcePerWeight, "max_force_per_weight",
         "largest |F/w| over the orientations (nominal pose)", Aggregate::kMax, "", 1.0},
        {Metric::kAllowedStep, "allowed_step",
         "largest actuator step that keeps every toleranced axis in tolerance (range poses)",
         Aggregate::kMin, "um", units::kUm},
        {Metric::kFirstMode, "first_mode", "lowest eigenfrequency", Aggregate::kMin, "Hz", 1.0},
        {Metric::kStrokeUse, "stroke_use", "largest leg-length change over its stroke limit",
         Aggregate::kMax, "", 1.0},
        {Metric::kIsotropyDefect, "isotropy_defect",
         "distance of J_t^T J_t / 2 from the identity (squared Frobenius norm)", Aggregate::kMax,
         "", 1.0},
        {Metric::kMaxDeflection, "max_deflection",
         "worst gravity deflection over the orientations (nominal pose)", Aggregate::kMax, "um",
         units::kUm},
        {Metric::kFocusMoveChange, "focus_move_change",
         "worst change of the gravity deflection for the focus move", Aggregate::kMax, "um",
         units::kUm},
        {Metric::kConditioning, "conditioning",
         "largest condition number of the scaled Jacobian (range poses)", Aggregate::kMax, "", 1.0},
        {Metric::kModeSpacing, "mode_spacing",
         "smallest relative gap (f_k+1 - f_k) / f_k between adjacent eigenfrequencies",
         Aggregate::kMin, "", 1.0},
        {Metric::kMaxLegLength, "max_leg_length", "longest leg over the range poses",
         Aggregate::kMax, "mm", units::kMm},
    };
    add_parts(&list);
    return list;
  }();
  return infos;
}

PartKind metric_parts(MetricKind kind) {
  switch (kind) {
    case MetricKind::kHPerStep:
    case MetricKind::kSigmaPerStep:
      return PartKind::kAxis;
    case MetricKind::kModeFrequency:
      return PartKind::kMode;
    default:
      return PartKind::kNone;
  }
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

bool reported_metric(const ProblemSpec& spec, Metric m) {
  if (m.part == kWhole) return true;
  for (const ObjectiveTerm& t : spec.objective.terms)
    if (t.metric == m) return true;
  for (const MetricBound& b : spec.metric_bounds)
    if (b.metric == m) return true;
  return spec.pareto && spec.pareto->metric == m;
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

PartKind family_parts(ConstraintFamily f) {
  if (f == ConstraintFamily::kResolution) return PartKind::kAxis;
  if (f == ConstraintFamily::kFirstMode) return PartKind::kMode;
  return PartKind::kNone;
}

std::string part_suffix(PartKind kind, int part) {
  if (kind == PartKind::kAxis) return kAxisNames[part];
  return std::to_string(part + 1);
}

std::string constraint_name(const ConstraintChoice& c) {
  const std::string name = constraint_family_name(c.family);
  if (c.part == kWhole) return name;
  return name + "." + part_suffix(family_parts(c.family), c.part);
}

}  // namespace hexapod
