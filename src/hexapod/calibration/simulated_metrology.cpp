#include "hexapod/calibration/simulated_metrology.hpp"

#include <cmath>
#include <limits>

#include "hexapod/analysis/errors.hpp"
#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/leg_readings.hpp"
#include "hexapod/core/rotation.hpp"
#include "hexapod/core/seeded_draws.hpp"
#include "hexapod/core/units.hpp"

namespace hexapod {
namespace {

Vec3<double> noisy(const Vec3<double>& v, double sigma, SeededDraws& draw) {
  Vec3<double> out = v;
  for (int c = 0; c < 3; ++c) out[c] += draw.normal(sigma);
  return out;
}

}  // namespace

std::vector<Vec3<double>> default_platform_targets(const Geometry<double>& nominal, int count) {
  const Vec3<double> centre = nominal.reference(ReferencePoint::kMotionPlate);
  double radius = 0;
  for (const Vec3<double>& b : nominal.b_platform) radius += (b - centre).head<2>().norm() / kLegs;
  std::vector<Vec3<double>> targets;
  for (int j = 0; j < count; ++j) {
    const double angle = 2 * units::kPi * j / count;
    targets.push_back(centre + radius * Vec3<double>(std::cos(angle), std::sin(angle), 0));
  }
  return targets;
}

std::vector<Vec3<double>> default_base_targets(const Geometry<double>& nominal, int count) {
  double radius = 0;
  for (const Vec3<double>& a : nominal.a_base) radius += 1.1 * a.head<2>().norm() / kLegs;
  std::vector<Vec3<double>> targets;
  for (int m = 0; m < count; ++m) {
    const double angle = 2 * units::kPi * (m + 0.5) / count;
    targets.emplace_back(radius * std::cos(angle), radius * std::sin(angle), 0);
  }
  return targets;
}

SimulatedMetrology simulate_metrology(const Design& design, const SimulationOptions& o) {
  SeededDraws draw(o.seed);
  SeededDraws pose_draw(o.pose_seed.value_or(o.seed) ^ 0x9e3779b97f4a7c15ULL);    // another stream
  SeededDraws target_draw(o.pose_seed.value_or(o.seed) ^ 0xd1b54a32d192ed03ULL);  // and a third
  SimulatedMetrology s;
  s.survey.platform = o.target_positions.empty()
                          ? default_platform_targets(design.geometry, o.targets)
                          : o.target_positions;
  s.survey.base = o.base_target_positions.empty()
                      ? default_base_targets(design.geometry, o.base_targets)
                      : o.base_target_positions;
  const bool targets = !s.survey.platform.empty();
  s.base_T_metrology = o.base_T_metrology;
  s.platform_T_measured = o.platform_T_measured;
  s.base_T_tracker = o.base_T_tracker;
  const Pose<double> metrology_T_base = o.base_T_metrology.inverse();
  const Pose<double> tracker_T_base = o.base_T_tracker.inverse();
  s.truth = design.geometry;
  s.truth_readings = design.readings;  // its unit; the offsets and gains are drawn below
  for (int i = 0; i < kLegs; ++i) {
    for (int k = 0; k < 3; ++k) s.truth.a_base[i][k] += draw.normal(o.joint_error);
    for (int k = 0; k < 3; ++k) s.truth.b_platform[i][k] += draw.normal(o.joint_error);
    s.truth_readings.offset[i] = design.readings.offset[i] + draw.normal(o.offset_error);
    s.truth_readings.gain[i] = design.readings.gain[i] * (1 + draw.normal(o.gain_error));
  }
  const Vec3<double> about = design.geometry.reference(o.about);
  const int count = o.at.empty() ? o.poses : static_cast<int>(o.at.size());
  for (int n = 0; n < count; ++n) {
    Pose<double> pose;
    if (o.at.empty()) {
      Vec3<double> dt;
      for (int k = 0; k < 3; ++k) dt[k] = pose_draw.symmetric(o.translation_range);
      const double rx = pose_draw.symmetric(o.rotation_range),
                   ry = pose_draw.symmetric(o.rotation_range),
                   rz = pose_draw.symmetric(o.rotation_range);
      // The pose is defined on the nominal geometry's frames, which the truth shares.
      pose = pose_about(design.geometry, about, dt, tip_tilt_twist(rx, ry, rz));
    } else {
      pose = o.at[n];
    }
    const Vec6<double> lengths = leg_lengths(s.truth, pose);
    Measurement m;
    for (int i = 0; i < kLegs; ++i) {
      if (!(lengths[i] > 0)) throw DesignError("a simulated pose gives a leg of zero length");
      m.readings[i] = leg_reading_from_length(s.truth_readings, i, lengths[i]) +
                      pose_draw.normal(o.reading_noise) / s.truth_readings.gain[i];
    }
    const Pose<double> measured = metrology_T_base * pose * o.platform_T_measured;
    m.base_T_platform = measured;
    for (int k = 0; k < 3; ++k)
      m.base_T_platform.translation[k] += pose_draw.normal(o.position_noise);
    const double ex = pose_draw.normal(o.angle_noise), ey = pose_draw.normal(o.angle_noise),
                 ez = pose_draw.normal(o.angle_noise);
    m.base_T_platform.rotation = tip_tilt_twist(ex, ey, ez) * measured.rotation;
    s.true_poses.push_back(pose);
    if (!targets) {
      s.measurements.push_back(m);
      continue;
    }
    TargetMeasurement t;
    t.readings = m.readings;
    const Pose<double> tracker_T_platform = tracker_T_base * pose;
    for (const Vec3<double>& target : s.survey.platform)
      t.platform_tracker.push_back(noisy(tracker_T_platform * target, o.target_noise, target_draw));
    for (const Vec3<double>& target : s.survey.base)
      t.base_tracker.push_back(noisy(tracker_T_base * target, o.target_noise, target_draw));
    s.target_measurements.push_back(t);
  }
  return s;
}

}  // namespace hexapod
