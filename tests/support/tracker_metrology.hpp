// Simulated laser-tracker metrology of the note's configuration 2 for the tests of the target
// bundle (calibration/target_bundle.hpp): a tracker 2 m away and turned about every axis, and the
// as-built truth moved into the gauge the bundle reports it in.
#pragma once

#include <vector>

#include "hexapod/calibration/simulated_metrology.hpp"
#include "hexapod/core/rigid_fit.hpp"
#include "hexapod/core/rotation.hpp"
#include "support/note_designs.hpp"

namespace hexapod::support {

// The tracker frame in the base frame: 2 m out, turned by up to 30 deg.
inline Pose<double> tracker_frame() {
  return {tip_tilt_twist(0.01, -0.02, 0.5), Vec3<double>(2.0, -0.5, 0.3)};
}

inline SimulationOptions tracker_options(int poses, int targets, int base_targets,
                                         std::uint64_t pose_seed = 1) {
  SimulationOptions o;
  o.poses = poses;
  o.seed = 3;
  o.pose_seed = pose_seed;
  o.targets = targets;
  o.base_targets = base_targets;
  o.base_T_tracker = tracker_frame();
  return o;
}

// The rigid motion that moves a set of joints onto the nominal ones (the bundle's gauge).
inline Pose<double> onto_nominal(const std::array<Vec3<double>, kLegs>& joints,
                                 const std::array<Vec3<double>, kLegs>& nominal) {
  return *rigid_fit(std::vector<Vec3<double>>(joints.begin(), joints.end()),
                    std::vector<Vec3<double>>(nominal.begin(), nominal.end()));
}

// The truth as the bundle reports it: without base targets the base frame moved so that the
// base joints sit on the nominal ones as well as a rigid motion can put them (base_gauge), with
// estimated targets the platform frame likewise (platform_gauge).
struct GaugedTruth {
  Geometry<double> geometry;
  Pose<double> base_T_tracker;
  std::vector<Vec3<double>> targets_platform;
  std::vector<Pose<double>> base_T_platform;
};

inline GaugedTruth gauged_truth(const SimulatedMetrology& s, const SimulationOptions& o,
                                const Geometry<double>& nominal, bool base_gauge,
                                bool platform_gauge) {
  const Pose<double> g = base_gauge ? onto_nominal(s.truth.a_base, nominal.a_base) : Pose<double>();
  const Pose<double> h =
      platform_gauge ? onto_nominal(s.truth.b_platform, nominal.b_platform) : Pose<double>();
  GaugedTruth t;
  t.geometry = s.truth;
  for (int i = 0; i < kLegs; ++i) {
    t.geometry.a_base[i] = g * s.truth.a_base[i];
    t.geometry.b_platform[i] = h * s.truth.b_platform[i];
  }
  t.base_T_tracker = g * o.base_T_tracker;
  for (const Vec3<double>& target : s.survey.platform) t.targets_platform.push_back(h * target);
  for (const Pose<double>& pose : s.true_poses) t.base_T_platform.push_back(g * pose * h.inverse());
  return t;
}

}  // namespace hexapod::support
