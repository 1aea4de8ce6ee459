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
//   h_per_S_L.<axis>      max over the range poses of h_a / S_L = sum_j |(J_p^-1)_aj| (note Eq. 11)
//   sigma_per_sigma_L.<axis>  max over the range poses of sqrt(sum_j (J_p^-1)_aj^2) (note Eq. 10)
//   mode_frequency.<k>    the k-th eigenfrequency (ascending, k = 1..6), Hz: one piece, min-type
//   mode_spacing          min over k of (f_{k+1} - f_k) / f_k, the smallest relative gap between
//                         adjacent modes (0 at a degenerate pair, where it is not differentiable)
//   max_leg_length        max over legs and range poses of L_i, m
// clang-format on
// A parameterised metric is one kind and a part (the axis or the mode), named "kind.<part>". A
// max-type metric can only be minimized, a min-type one only maximized (the epigraph form of
// design/design_nlp.hpp needs it); isotropy_defect is minimized.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "hexapod/design/parametrization.hpp"

namespace hexapod {

enum class MetricKind {
  kMaxForcePerWeight,
  kAllowedStep,
  kFirstMode,
  kStrokeUse,
  kIsotropyDefect,
  kMaxDeflection,
  kFocusMoveChange,
  kConditioning,
  kHPerStep,       // part: the axis 0..5 (x, y, z, theta_x, theta_y, theta_z)
  kSigmaPerStep,   // part: the axis
  kModeFrequency,  // part: the mode 0..5 (ascending)
  kModeSpacing,
  kMaxLegLength
};

// What the part of a parameterised metric or constraint family selects: the pieces of one axis
// or of one mode (term_family.hpp, TermFamily::part_of).
enum class PartKind { kNone, kAxis, kMode };
inline constexpr int kWhole = -1;  // no part: every piece

// A metric: its kind and, for a parameterised one, its part. The plain metrics are the constants
// Metric::kMaxForcePerWeight, ...; the others are made by h_per_step(axis) and the like.
struct Metric {
  MetricKind kind;
  int part = kWhole;
  bool operator==(const Metric&) const = default;

  static const Metric kMaxForcePerWeight, kAllowedStep, kFirstMode, kStrokeUse, kIsotropyDefect,
      kMaxDeflection, kFocusMoveChange, kConditioning, kModeSpacing, kMaxLegLength;
  static Metric h_per_step(int axis) { return {MetricKind::kHPerStep, axis}; }
  static Metric sigma_per_step(int axis) { return {MetricKind::kSigmaPerStep, axis}; }
  static Metric mode_frequency(int mode) { return {MetricKind::kModeFrequency, mode}; }
};
inline const Metric Metric::kMaxForcePerWeight{MetricKind::kMaxForcePerWeight};
inline const Metric Metric::kAllowedStep{MetricKind::kAllowedStep};
inline const Metric Metric::kFirstMode{MetricKind::kFirstMode};
inline const Metric Metric::kStrokeUse{MetricKind::kStrokeUse};
inline const Metric Metric::kIsotropyDefect{MetricKind::kIsotropyDefect};
inline const Metric Metric::kMaxDeflection{MetricKind::kMaxDeflection};
inline const Metric Metric::kFocusMoveChange{MetricKind::kFocusMoveChange};
inline const Metric Metric::kConditioning{MetricKind::kConditioning};
inline const Metric Metric::kModeSpacing{MetricKind::kModeSpacing};
inline const Metric Metric::kMaxLegLength{MetricKind::kMaxLegLength};

enum class Aggregate { kMax, kMin };

struct MetricInfo {
  Metric metric;
  std::string name;   // in files: "first_mode", "h_per_S_L.theta_x"
  const char* words;  // in reports
  Aggregate aggregate;
  const char* unit;  // display unit ("" for a ratio)
  double unit_si;    // the display unit in SI
};

// Every metric, the parameterised ones once per part (each kind's parts together, in order).
const std::vector<MetricInfo>& metric_infos();
const MetricInfo& metric_info(Metric m);
// The position of a metric in metric_infos().
std::size_t metric_index(Metric m);
// What a kind's part selects (kNone for a plain metric).
PartKind metric_parts(MetricKind kind);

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
// Whether a report shows the metric: every plain one, and a parameterised one the problem names
// (in the objective, a bound or the sweep).
bool reported_metric(const ProblemSpec& spec, Metric m);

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
// re-checked on the full sample by `check` (analysis/check.hpp). resolution and first_mode can be
// kept for one part: resolution.<axis> (a toleranced axis), first_mode.<k> (mode k only).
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

// A constraint family of a problem, whole or one part of it (resolution.theta_x: that axis's
// rows; first_mode.2: mode 2's).
struct ConstraintChoice {
  ConstraintChoice(ConstraintFamily f, int p = kWhole) : family(f), part(p) {}
  ConstraintFamily family;
  int part;
  bool operator==(const ConstraintChoice&) const = default;
};
// What a family's part selects (kNone: the family is whole only).
PartKind family_parts(ConstraintFamily f);
// "resolution", "resolution.theta_x", "first_mode.2"; "x", "2": a part's suffix.
std::string part_suffix(PartKind kind, int part);
std::string constraint_name(const ConstraintChoice& c);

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
  std::vector<ConstraintChoice> constraints;
  std::vector<MetricBound> metric_bounds;
  std::optional<ParetoSweep> pareto;
  DeflectionMeasure deflection;  // what max_deflection and focus_move_change measure
};

}  // namespace hexapod
