// Laser-tracker metrology of a built hexapod (docs/calibration.md, "Laser-tracker targets"): at
// each pose the tracker measures, in its own frame, the retro-reflector targets it sees on the
// platform (and, optionally, fixed targets on the base), beside the six leg readings:
//
// clang-format off
//   platform target j at pose k   y_kj = tracker_T_platform_k t_j       t_j platform frame
//   base target m at pose k       z_km = tracker_T_base c_m             c_m base frame (surveyed)
//   leg i at pose k               |base_T_tracker tracker_T_platform_k b_i - a_i|
//                                   = offset_i + gain_i reading_ik
// clang-format on
//
// The target positions t_j come from a survey or are estimated; c_m always come from a survey.
// SI units (m); targets and poses 0-based here, T1, B1, ... in files and messages.
#pragma once

#include <optional>
#include <vector>

#include "hexapod/core/geometry.hpp"

namespace hexapod {

struct TargetMeasurement {
  // Per platform target, tracker frame, m; nullopt where the tracker did not see it.
  std::vector<std::optional<Vec3<double>>> platform_tracker;
  // Per base target, tracker frame, m; nullopt where it was not measured at this pose.
  std::vector<std::optional<Vec3<double>>> base_tracker;
  Vec6<double> readings = Vec6<double>::Zero();  // m, as the actuators report them
  double weight = 1;                             // of every residual of the pose
};

struct TargetSurvey {
  std::vector<Vec3<double>> platform;  // t_j, platform frame, m; empty: estimated by the bundle
  std::vector<Vec3<double>> base;      // c_m, base frame, m; one per base target
};

}  // namespace hexapod
