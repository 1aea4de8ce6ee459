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
//   measured   t + N(0, position_noise^2) per axis, R turned by N(0, angle_noise^2) per axis
// clang-format on
//
// Deterministic: the truth from `seed`, the poses and the noise from `pose_seed` (default `seed`),
// each a std::mt19937_64, normal draws by a Box-Muller transform written out (the same data with
// every standard library). SI units.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "hexapod/calibration/measurement.hpp"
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
};

struct SimulatedMetrology {
  Geometry<double> truth;
  LegReadings truth_readings;
  std::vector<Measurement> measurements;
  std::vector<Pose<double>> true_poses;  // before the instrument's noise
};

// Throws DesignError when a drawn pose cannot be reached (a leg of zero length).
SimulatedMetrology simulate_metrology(const Design& design, const SimulationOptions& options);

}  // namespace hexapod
