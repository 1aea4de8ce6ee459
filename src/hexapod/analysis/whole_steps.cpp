#include "hexapod/analysis/whole_steps.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/rotation.hpp"

namespace hexapod {

WholeSteps whole_steps(const Geometry<double>& g, ReferencePoint about,
                       const LegLengthsForDisplacement& ik, double step) {
  if (!(step > 0)) throw std::invalid_argument("the step must be positive");
  if (!(step >= kMinActuatorStep && step <= kMaxActuatorStep))
    throw std::invalid_argument("the step must be from 1 nm to 10 mm");
  constexpr double kLargestCount = 0x1.0p53;
  WholeSteps r;
  r.step = step;
  for (int i = 0; i < kLegs; ++i) {
    const double count = std::round((ik.lengths[i] - ik.nominal_lengths[i]) / step);
    if (!(std::abs(count) < kLargestCount))
      throw std::invalid_argument("leg " + std::to_string(i + 1) +
                                  " would move 2^53 steps or more");
    r.counts[i] = static_cast<std::int64_t>(count);
    r.lengths[i] = ik.nominal_lengths[i] + count * step;
  }
  const Vec3<double> p = g.reference(about);
  Vec6<double> requested;
  requested << ik.translation, ik.angles;
  r.fk = forward_kinematics(g, r.lengths, displaced_pose(g, p, requested));
  if (r.fk.status != FkStatus::kConverged) return r;
  Vec3<double> dt;
  Mat3<double> rotation;
  displacement_about(g, p, r.fk.pose, &dt, &rotation);
  Vec6<double> reached;
  reached << dt, tip_tilt_twist_angles(rotation);
  r.pose_error = reached - requested;
  return r;
}

}  // namespace hexapod
