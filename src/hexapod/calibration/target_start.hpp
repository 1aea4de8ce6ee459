// Where the target bundle (calibration/target_bundle.hpp) starts, in closed form:
//
// clang-format off
//   poses      tracker_T_platform_k = rigid_fit(t_j -> y_kj)      (Horn; the targets seen at k)
//              estimated targets: t_j in the frame F of the first pose (y_0j), each further pose
//              placed from three or more targets already placed, each new target from its pose
//   frame      base targets:    tracker_T_base = rigid_fit(c_m -> z_km), base_T_tracker its inverse
//              else B_k = forward kinematics of the readings on the nominal model (from the
//              nominal pose):   surveyed targets  base_T_tracker = rigid_fit(T_k b_i -> B_k b_i)
//                               estimated         hand-eye A_k X = X C_k, A_k = B_k B_r^-1,
//                                                 C_k = T_k T_r^-1 (r the first pose FK solves):
//                                                 R_X by Kabsch of the rotation vectors of C_k onto
//                                                 A_k's, t_X by least squares of
//                                                 (R_Ak - I) t_X = R_X t_Ck - t_Ak
//   platform   estimated targets: F_T_platform = rigid_fit(b_i -> T_k^-1 base_T_tracker^-1 B_k b_i),
//              the poses and targets moved to the platform frame the nominal joints define
// clang-format on
//
// On noiseless data the surveyed poses are exact; the frame is exact when the nominal model is
// the truth. SI units.
#pragma once

#include <vector>

#include "hexapod/calibration/target_measurement.hpp"
#include "hexapod/core/design.hpp"

namespace hexapod {

struct TargetStart {
  Pose<double> base_T_tracker;
  std::vector<Pose<double>> tracker_T_platform;  // per pose
  std::vector<Vec3<double>> targets_platform;    // the survey's, or estimated
};

// Throws std::invalid_argument (naming the pose or target, 1-based) when a pose sees fewer than
// three targets (with estimated targets: fewer than three that other poses place) or only
// collinear ones, a target is never seen, or, to find the frame without base targets, forward
// kinematics of the nominal model fails at every pose or (estimated targets) the poses do not
// turn the platform about two axes (by 1e-5 rad rms about the second).
TargetStart target_start(const Geometry<double>& nominal, const LegReadings& readings,
                         const std::vector<TargetMeasurement>& data, const TargetSurvey& survey);

}  // namespace hexapod
