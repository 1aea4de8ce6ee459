// A metrology measurement (src/hexapod/calibration/measurement.hpp): by default a reading is the
// leg length itself (offset 0, gain 1 in the model), so the readings of a nominal design at a pose
// are its inverse kinematics; the weight defaults to 1.
#include "hexapod/calibration/measurement.hpp"

#include <gtest/gtest.h>

#include "hexapod/analysis/note_values.hpp"
#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/ring_geometry.hpp"
#include "hexapod/core/rotation.hpp"

namespace hexapod::measurement_test {
namespace {

TEST(Measurement, DefaultsAndTheModelAtOffsetZeroGainOne) {
  const Measurement empty;
  EXPECT_EQ(empty.weight, 1);
  EXPECT_EQ(empty.readings, Vec6<double>::Zero());
  const Geometry<double> g = ring_geometry(note::configuration(2));
  Measurement m;
  m.base_T_platform = pose_about(g, g.reference(ReferencePoint::kFocalPlane),
                                 Vec3<double>(1e-3, -2e-3, 3e-3), tip_tilt_twist(1e-3, 0.0, -1e-3));
  m.readings = leg_lengths(g, m.base_T_platform);
  for (int i = 0; i < kLegs; ++i)
    EXPECT_EQ(leg_length(m.base_T_platform, g.a_base[i], g.b_platform[i]), m.readings[i]);
}

}  // namespace
}  // namespace hexapod::measurement_test
