// What the optimizer's terms (design_terms.hpp) are made of: the groups of pieces, the fixed data
// of a problem (the setup) and the pieces themselves. Each group is one metric's or one constraint
// family's, described by one entry of term_families.hpp.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "hexapod/analysis/requirements.hpp"
#include "hexapod/core/compliance.hpp"
#include "hexapod/core/design.hpp"
#include "hexapod/core/geometry.hpp"
#include "hexapod/core/joint_angles.hpp"
#include "hexapod/core/statics.hpp"
#include "hexapod/design/parametrization.hpp"
#include "hexapod/design/problem_spec.hpp"

namespace hexapod {

// The groups of pieces, in the order of TermPieces::groups and of term_families().
enum class TermGroup {
  kForcePerWeight,  // metric max_force_per_weight, 6
  kAllowedStep,     // metric allowed_step, m, toleranced axes x poses
  kFrequency,       // metric first_mode, Hz, 6
  kStrokeUse,       // metric stroke_use, 12 per non-nominal pose
  kIsotropyDefect,  // metric isotropy_defect, 1
  kResolution,      // constraint, toleranced axes x poses
  kLoad,            // constraint, 6 per pose
  kStroke,          // constraint, 6 per pose
  kJointAngle,      // constraint, 12 per pose
  kClearance,       // constraint, 15 per pose
  kConditioning,    // constraint, 1 per pose
  kFirstMode,       // constraint, 6
  kMaxDeflection,   // metric max_deflection, m or rad: the measure's pieces (deflection_pieces.hpp)
  kFocusMoveChange,  // metric focus_move_change, m or rad: the same for the focus-move matrix
  kConditionNumber,  // metric conditioning, 1 per pose
  kDeflection,       // constraint, 2 per limited axis
  kCorrection,       // constraint, 2 per limited axis
  kFocusMove,        // constraint, 2 per limited axis
  kHPerStep,         // metric h_per_S_L.<axis>, m/m or rad/m, 6 axes per pose
  kSigmaPerStep,     // metric sigma_per_sigma_L.<axis>, m/m or rad/m, 6 axes per pose
  kModeFrequency,    // metric mode_frequency.<k>, Hz, 6
  kModeSpacing,      // metric mode_spacing, 5 relative gaps
  kMaxLegLength,     // metric max_leg_length, m, 6 per pose
};
inline constexpr int kTermGroups = 23;

// What stays fixed while the design values change: the design basis and the requirements'
// numbers (SI). A group is computed only when `wanted`; each group's entry fills its part.
struct TermSetup {
  DesignBasis basis;  // the parametrization and what its values are laid over
  ReferencePoint plane = ReferencePoint::kFocalPlane;
  OrientationRange orientations;
  std::vector<Vec6<double>> displacements;  // the nominal pose (zero) first, then the corners
  std::array<bool, kTermGroups> wanted{};
  AxisValues half_width;                    // tolerances (allowed step, resolution)
  double step = 0;                          // S_L, m (resolution)
  double weight = 0;                        // payload weight, N (load, deflection)
  double load_rating = 0;                   // N
  std::optional<StrokeRequirement> stroke;  // stroke, stroke use
  double cone_half_angle = 0;               // rad
  JointAxes joint_axes = JointAxes::kNominalLeg;
  std::array<double, kLegs> leg_diameter{};  // m (clearance)
  double min_gap = 0;                        // m
  double max_condition = 0;
  std::optional<double> condition_length;           // m; unset: the mean joint distance
  double mass = 0;                                  // kg (frequencies)
  Mat3<double> inertia_cm = Mat3<double>::Zero();   // kg m^2, base frame
  std::array<LegCompliance<double>, kLegs> legs{};  // frequencies, deflection
  double min_frequency = 0;                         // Hz
  DeflectionMeasure measure;                        // max_deflection, focus_move_change
  // The gravity direction at the alignment orientation (the zenith unless the requirement set's
  // deflection block says otherwise), base frame.
  Vec3<double> aligned_gravity{0, 0, -1};
  AxisValues deflection_limit;    // m or rad per axis (deflection, correction)
  double focus_distance = 0.010;  // m (the requirement set's focus move, else the note's 10 mm)
  AxisValues focus_limit;         // m or rad per axis (focus_move)
  bool exact = false;             // |x| exactly (re-evaluation), not smoothed (optimization)
};

template <typename T>
struct TermPieces {
  std::array<std::vector<T>, kTermGroups> groups;
  std::vector<T>& operator[](TermGroup g) { return groups[static_cast<int>(g)]; }
  const std::vector<T>& operator[](TermGroup g) const { return groups[static_cast<int>(g)]; }
};

// The fixed data of a problem's terms: the poses (the nominal one, then the corners of the range
// of motion) and what each wanted group's entry takes from the design and the requirements.
// Throws DesignError when a group needs data they do not give ("the load constraint needs
// payload.mass").
TermSetup term_setup(const ProblemSpec& spec, const Design& design,
                     const Requirements& requirements);

}  // namespace hexapod
