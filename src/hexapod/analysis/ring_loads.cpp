#include "hexapod/analysis/ring_loads.hpp"

#include <algorithm>
#include <limits>

#include "hexapod/core/load_worst.hpp"
#include "hexapod/core/rotation.hpp"

namespace hexapod {
namespace {

// n_i: from the fixed-ring joint to the motion-ring joint, nominal pose, base frame.
Vec3<double> leg_direction(const Geometry<double>& g, int leg) {
  return (g.base_T_platform_nominal * g.b_platform[leg] - g.a_base[leg]).normalized();
}

// The joints of `ring` in the base frame at the nominal pose.
std::array<Vec3<double>, kLegs> ring_joints(const Geometry<double>& g, Ring ring) {
  std::array<Vec3<double>, kLegs> joints;
  for (int i = 0; i < kLegs; ++i)
    joints[i] = ring == Ring::kFixed ? g.a_base[i] : g.base_T_platform_nominal * g.b_platform[i];
  return joints;
}

// W with f = W g per unit weight: the force `leg` puts on `ring`.
Mat3<double> joint_force_map(const Geometry<double>& g, const ForceAnalysis& f, Ring ring,
                             int leg) {
  const double sign = ring == Ring::kMotion ? 1 : -1;
  return sign * leg_direction(g, leg) * f.vectors.col(leg).transpose();
}

InsertionPairLoad pair_load(const Geometry<double>& g, const ForceAnalysis& f, Ring ring,
                            const std::array<Vec3<double>, kLegs>& joints,
                            std::array<int, 2> legs) {
  const Vec3<double> midpoint = (joints[legs[0]] + joints[legs[1]]) / 2;
  Mat3<double> resultant = Mat3<double>::Zero(), couple = Mat3<double>::Zero();
  for (const int leg : legs) {
    const Mat3<double> w = joint_force_map(g, f, ring, leg);
    resultant += w;
    couple += skew(Vec3<double>(joints[leg] - midpoint)) * w;
  }
  InsertionPairLoad p;
  p.legs = legs;
  p.separation = (joints[legs[0]] - joints[legs[1]]).norm();
  const LoadWorst force = max_norm_over_orientations(resultant, f.range);
  p.worst_per_weight = force.magnitude;
  p.theta = force.theta;
  p.gamma = force.gamma;
  const LoadWorst moment = max_norm_over_orientations(couple, f.range);
  p.worst_couple_per_weight = moment.magnitude;
  p.couple_theta = moment.theta;
  p.couple_gamma = moment.gamma;
  // The ring's frame at the midpoint: its axis through its centre, the radial direction out to m.
  const Pose<double>& nominal = g.base_T_platform_nominal;
  const Vec3<double> axis =
      ring == Ring::kFixed ? Vec3<double>::UnitZ() : Vec3<double>(nominal.rotation.col(2));
  const Vec3<double> centre =
      ring == Ring::kFixed ? Vec3<double>::Zero() : Vec3<double>(nominal.translation);
  Vec3<double> radial = midpoint - centre;
  radial -= radial.dot(axis) * axis;
  radial = radial.norm() > 0 ? radial.normalized().eval() : axis.unitOrthogonal();
  const Vec3<double> worst = resultant * gravity_direction(p.theta, p.gamma);
  p.components_per_weight = {worst.dot(radial), worst.dot(axis.cross(radial)), worst.dot(axis)};
  return p;
}

}  // namespace

std::array<std::array<int, 2>, 3> nearest_joint_pairs(
    const std::array<Vec3<double>, kLegs>& joints) {
  std::array<bool, kLegs> used{};
  std::array<std::array<int, 2>, 3> pairs;
  for (auto& pair : pairs) {
    double nearest = std::numeric_limits<double>::infinity();
    for (int i = 0; i < kLegs; ++i)
      for (int j = i + 1; j < kLegs; ++j) {
        const double d = (joints[i] - joints[j]).norm();
        if (used[i] || used[j] || !(d < nearest)) continue;
        nearest = d;
        pair = {i, j};
      }
    used[pair[0]] = used[pair[1]] = true;
  }
  std::sort(pairs.begin(), pairs.end());  // by their lower leg, for the reports
  return pairs;
}

Vec3<double> joint_force_per_weight(const Geometry<double>& g, const ForceAnalysis& f, Ring ring,
                                    int leg, const Vec3<double>& gravity) {
  return joint_force_map(g, f, ring, leg) * gravity;
}

RingLoads analyze_ring_loads(const Geometry<double>& g, const ForceAnalysis& f) {
  RingLoads loads;
  for (const Ring ring : {Ring::kFixed, Ring::kMotion}) {
    const std::array<Vec3<double>, kLegs> joints = ring_joints(g, ring);
    const std::array<std::array<int, 2>, 3> pairs = nearest_joint_pairs(joints);
    for (int k = 0; k < 3; ++k)
      (ring == Ring::kFixed ? loads.fixed : loads.motion)[k] =
          pair_load(g, f, ring, joints, pairs[k]);
  }
  return loads;
}

}  // namespace hexapod
