// A synthetic as-built hexapod and its metrology (`hexapod simulate-metrology`), for planning a
// calibration (docs/calibration.md, "Simulated metrology").
//
// clang-format off
//   truth      a_i + da_i, b_i + db_i, each coordinate ~ N(0, joint_error^2);
//              offset_i ~ o_i + N(0, offset_error^2);   gain_i ~ g_i (1 + N(0, gain_error^2))
//   poses      uniform in +-translation_range, +-rotation_range (R = Rx Ry Rz) about the
//              reference point, around the nominal pose; or the given ones (`at`)
//   readings   (|R b_i + t - a_i| - offset_i + N(0, reading_noise^2)) / gain_i, in the design's
//              reading unit (the noise a leg length: m)
//   pose form  the pose of the frame base_T_platform platform_T_measured, in the metrology frame:
//              M = base_T_metrology^-1 (R, t) platform_T_measured, then its translation
//              + N(0, position_noise^2) per axis and its rotation turned by N(0, angle_noise^2)
//              per axis
//   targets    y_kj = base_T_tracker^-1 (R, t) t_j + N(0, target_noise^2) per coordinate, and for
//              base targets z_km = base_T_tracker^-1 c_m + N(0, target_noise^2)
//              (calibration/target_measurement.hpp), instead of the pose form
// clang-format on
//
// The default target layouts: platform target j of N (0-based) at the height of the motion plate
// point, on the circle about it through the platform joints' mean horizontal distance from it,
// at the angle 360 deg j / N about the platform z axis; base target m of M in the base plane
// (z = 0) at 1.1 times the base joints' mean distance from the base z axis, at 360 deg (m + 1/2)
// / M.
//
// Deterministic: the truth from `seed`, the poses and the noise from `pose_seed` (default `seed`),
// the target noise from a third stream of `pose_seed`, each a std::mt19937_64, normal draws by a
// Box-Muller transform written out (the same data with every standard library). SI units.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "hexapod/calibration/measurement.hpp"
#include "hexapod/calibration/target_measurement.hpp"
#include "hexapod/core/design.hpp"
#include "hexapod/core/units.hpp"

namespace hexapod {

struct SimulationOptions {
  int poses = 100;
  std::uint64_t seed = 1;
  std::optional<std::uint64_t> pose_seed;  // unset: seed
  double joint_error = 0.5e-3;             // m, 1 sigma per coordinate
  double offset_error = 1e-3;              // m, 1 sigma
  double gain_error = 0;                   // 1 sigma, relative
  double reading_noise = 1e-6;             // m, 1 sigma of the leg length a reading gives
  double position_noise = 0;               // m, 1 sigma per axis
  double angle_noise = 0;                  // rad, 1 sigma per axis
  double translation_range = 20e-3;        // m, +-
  double rotation_range = units::kDeg;     // rad, +-
  ReferencePoint about = ReferencePoint::kMotionPlate;
  // When not empty: measure at these poses (base_T_platform) instead of drawing `poses` of them
  // (a plan from plan-calibration); the noise is drawn as before.
  std::vector<Pose<double>> at;
  // The pose form's frames (identities: the poses of the platform frame in the base frame).
  Pose<double> base_T_metrology, platform_T_measured;
  // The target form, when there are platform targets: `targets` on the default layout, or those
  // given (platform frame, m); base targets likewise (base frame, m).
  int targets = 0;
  std::vector<Vec3<double>> target_positions;
  int base_targets = 0;
  std::vector<Vec3<double>> base_target_positions;
  double target_noise = 10e-6;  // m, 1 sigma per coordinate
  Pose<double> base_T_tracker;
};

struct SimulatedMetrology {
  Geometry<double> truth;
  LegReadings truth_readings;
  std::vector<Measurement> measurements;               // the pose form (empty in the target form)
  std::vector<TargetMeasurement> target_measurements;  // the target form (else empty)
  TargetSurvey survey;                                 // the targets' true positions (target form)
  std::vector<Pose<double>> true_poses;  // base_T_platform, before the instrument's noise
  // The frames' truth (the options'): base_T_metrology and platform_T_measured (pose form),
  // base_T_tracker (target form).
  Pose<double> base_T_metrology, platform_T_measured, base_T_tracker;
  bool target_form() const { return !target_measurements.empty(); }
};

// The default layouts (above) of `count` targets.
std::vector<Vec3<double>> default_platform_targets(const Geometry<double>& nominal, int count);
std::vector<Vec3<double>> default_base_targets(const Geometry<double>& nominal, int count);

// Throws DesignError when a drawn pose cannot be reached (a leg of zero length).
SimulatedMetrology simulate_metrology(const Design& design, const SimulationOptions& options);

}  // namespace hexapod
