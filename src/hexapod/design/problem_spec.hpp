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
//   max_deflection        the worst gravity deflection of the plane over the orientations, as the
//                         problem's DeflectionMeasure takes it (nominal pose), um or arcsec
//   focus_move_change     the worst change of that deflection for the focus move, um or arcsec
//   conditioning          max over the range poses of kappa_2 of the scaled Jacobian
// clang-format on
// A max-type metric can only be minimized, a min-type one only maximized (the epigraph form of
// design/design_nlp.hpp needs it); isotropy_defect is minimized.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "hexapod/design/parametrization.hpp"

namespace hexapod {

enum class Metric {
  kMaxForcePerWeight,
  kAllowedStep,
  kFirstMode,
  kStrokeUse,
  kIsotropyDefect,
  kMaxDeflection,
  kFocusMoveChange,
  kConditioning
};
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

// What max_deflection and focus_move_change take of the deflection dx = V g (core/deflection.hpp)
// over the orientations: per-axis weights (max_k w_k |dx_k|, the axes all translations or all
// rotations), or the length of the lateral pair (x, y) or the tilt pair (theta_x, theta_y);
// max_deflection from the alignment orientation of the requirement set's deflection block (the
// zenith without one) unless absolute. The focus-move change is absolute, as `check` takes it.
enum class DeflectionAxes { kLateral, kTilt, kWeighted };
struct DeflectionMeasure {
  DeflectionAxes axes = DeflectionAxes::kLateral;
  std::array<double, 6> weights{};  // kWeighted, per axis; 0 leaves the axis out
  bool absolute = false;
  bool rotational() const;
};

struct ProblemSpec;
// Whether max_deflection or focus_move_change is in the objective, a bound or the sweep.
bool uses_deflection_measure(const ProblemSpec& spec);
// metric_info with the display unit of the problem's measure: arcsec for a rotational one.
MetricInfo metric_info(const ProblemSpec& spec, Metric m);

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
//   deflection   |gravity deflection from the alignment| <= limit  deflection, mass, legs
//   correction   the same for a corrected deflection (the range)   deflection (corrected), ...
//   focus_move   |change of the deflection for the move| <= limit  focus_move, mass, legs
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
  kFirstMode,
  kDeflection,
  kCorrection,
  kFocusMove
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
  DeflectionMeasure deflection;  // what max_deflection and focus_move_change measure
};

}  // namespace hexapod
