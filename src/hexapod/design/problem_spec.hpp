// A design-optimization problem as `hexapod optimize` states it, in SI (docs/optimization.md; the
// file format: docs/formats.md, "Problem files (YAML)"):
//
//   minimize (or maximize)  sum_k w_k m_k(x) / |m_k(x_start)|    a metric or a weighted sum
//   over the free design variables x (design/parametrization.hpp) inside their bounds,
//   subject to the constraint families drawn from the requirements and bounds on metrics.
//
// Each metric is an aggregate over a vector of smooth pieces, the worst one counting:
// clang-format off
//   max_force_per_weight  max over legs of the worst |F_i / w| over the orientations (nominal pose)
//   allowed_step          min over toleranced axes and the range poses of 2 W_i / (h_i / S_L), m
//   first_mode            the lowest eigenfrequency, Hz
//   stroke_use            max over legs and range poses of the leg-length change over its limit
//   isotropy_defect       || J_t^T J_t / 2 - I ||_F^2, J_t the translation columns of J: zero for
//                         legs along three mutually orthogonal directions (the cube arrangement)
// clang-format on
// A max-type metric can only be minimized, a min-type one only maximized (the epigraph form of
// design/design_nlp.hpp needs it); isotropy_defect is minimized.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "hexapod/design/parametrization.hpp"

namespace hexapod {

enum class Metric { kMaxForcePerWeight, kAllowedStep, kFirstMode, kStrokeUse, kIsotropyDefect };
enum class Aggregate { kMax, kMin };

struct MetricInfo {
  Metric metric;
  const char* name;   // in files
  const char* words;  // in reports
  Aggregate aggregate;
  const char* unit;  // display unit ("" for a ratio)
  double unit_si;    // the display unit in SI
};

const std::vector<MetricInfo>& metric_infos();
const MetricInfo& metric_info(Metric m);
// The position of a metric in metric_infos().
std::size_t metric_index(Metric m);

// The constraint families, named as the check rows they keep (analysis/check.hpp); each needs a
// requirement block (and design data) that the loader checks for; each is one entry of
// term_families.hpp (its name, needs, bounds and pieces).
// clang-format off
//   resolution   h_i(pose) <= 2 W_i at the actuator step           tolerances, actuator.step
//   load         w |F_i / w|(pose) <= rating                       actuator.load_rating, mass
//   stroke       leg lengths inside the stroke at every range pose  stroke, range_of_motion
//   joint_angle  every joint angle <= the cone at every range pose  joint_cone, range_of_motion
//   clearance    every leg gap >= the minimum at every range pose   clearance, range_of_motion
//   conditioning kappa_2 <= the maximum at every range pose         conditioning
//   first_mode   every eigenfrequency >= the minimum                first_mode, mass, inertia, legs
// clang-format on
// The range poses are the corners of the required box and the nominal pose; the final design is
// re-checked on the full sample by `check` (analysis/check.hpp).
enum class ConstraintFamily {
  kResolution,
  kLoad,
  kStroke,
  kJointAngle,
  kClearance,
  kConditioning,
  kFirstMode
};
const char* constraint_family_name(ConstraintFamily f);
bool constraint_family_from_name(const std::string& name, ConstraintFamily* f);

struct VariableBound {
  int index;     // into design_variables(parametrization)
  double lower;  // SI (m or rad)
  double upper;
};

struct ObjectiveTerm {
  Metric metric;
  double weight = 1;
};

struct Objective {
  bool maximize = false;
  std::vector<ObjectiveTerm> terms;  // one for a single metric
};

// A bound on a metric: every piece of its vector within [min, max] (SI).
struct MetricBound {
  Metric metric;
  std::optional<double> min, max;
};

// An epsilon-constraint sweep: the objective optimized with `metric` bounded by each of `points`
// values from `from` to `to` (>= for a min-type metric, <= for a max-type one), SI.
struct ParetoSweep {
  Metric metric;
  double from, to;
  int points;
};

struct ProblemSpec {
  std::string name;
  std::string description;
  Parametrization parametrization = Parametrization::kSymmetric;
  std::vector<VariableBound> variables;  // the free ones; every other value stays at the design's
  Objective objective;
  std::vector<ConstraintFamily> constraints;
  std::vector<MetricBound> metric_bounds;
  std::optional<ParetoSweep> pareto;
};

}  // namespace hexapod
