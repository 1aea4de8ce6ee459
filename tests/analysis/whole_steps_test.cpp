// Verifies analysis/whole_steps.hpp: the note's example (Section 4, after Eq. 8: dx = 10 um at
// the motion plate of configuration 1) in its printed changes and step counts; the pose error of
// a rounded move against an independent computation (inverse kinematics of the pose it reports
// gives the rounded lengths back); halves rounded away from zero; steps out of range refused.
#include "hexapod/analysis/whole_steps.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "hexapod/analysis/note_values.hpp"
#include "hexapod/core/units.hpp"

namespace hexapod::whole_steps_test {
namespace {

using units::kArcsec;
using units::kUm;

// The note prints the changes with two decimals, computed from Eq. 8's three decimals times 10:
// 0.005 um of rounding in each.
constexpr double kNoteChangeTolerance = 0.01;  // um
// Forward kinematics converges to 7e-14 m on these ~0.7 m legs; inverse kinematics of its pose
// adds double rounding. 1e-9 m leaves four orders of magnitude.
constexpr double kRoundTrip = 1e-9;  // m

TEST(WholeSteps, TheNotesExampleIsReproduced) {
  const Design d = note::design(1);
  const LegLengthsForDisplacement ik = leg_lengths_for_displacement(
      d, ReferencePoint::kMotionPlate, Vec3<double>(10 * kUm, 0, 0), Vec3<double>::Zero(), false);
  const WholeSteps steps = whole_steps(d.geometry, ReferencePoint::kMotionPlate, ik, kUm);
  for (int i = 0; i < kLegs; ++i) {
    EXPECT_NEAR((ik.lengths[i] - ik.nominal_lengths[i]) / kUm, note::kEq8ExampleDlUm[i],
                kNoteChangeTolerance)
        << "leg " << i + 1;
    EXPECT_EQ(steps.counts[i], note::kEq8ExampleSteps[i]) << "leg " << i + 1;
    EXPECT_EQ(steps.lengths[i], ik.nominal_lengths[i] + steps.counts[i] * kUm);
  }
  ASSERT_TRUE(steps.pose_error.has_value());
  EXPECT_EQ(steps.fk.status, FkStatus::kConverged);
}

// Each reference point, for a move along every axis that is not on whole steps.
constexpr ReferencePoint kReferencePoints[] = {
    ReferencePoint::kMotionPlate, ReferencePoint::kCentreOfMass, ReferencePoint::kFocalPlane};

TEST(WholeSteps, ThePoseErrorGivesTheRoundedLengthsBack) {
  const Design d = note::design(2);
  const Vec3<double> dt(25 * kUm, -13 * kUm, 4 * kUm);
  const Vec3<double> angles(3 * kArcsec, -1 * kArcsec, 7 * kArcsec);
  for (const ReferencePoint about : kReferencePoints) {
    const LegLengthsForDisplacement ik = leg_lengths_for_displacement(d, about, dt, angles, false);
    const WholeSteps steps = whole_steps(d.geometry, about, ik, kUm);
    ASSERT_TRUE(steps.pose_error.has_value());
    for (int i = 0; i < kLegs; ++i) EXPECT_LE(std::abs(steps.lengths[i] - ik.lengths[i]), kUm / 2);
    // Independently: the requested pose plus the error, through inverse kinematics.
    const Vec6<double>& e = *steps.pose_error;
    const LegLengthsForDisplacement reached =
        leg_lengths_for_displacement(d, about, dt + e.head<3>(), angles + e.tail<3>(), false);
    EXPECT_LT((reached.lengths - steps.lengths).cwiseAbs().maxCoeff(), kRoundTrip);
    // The error is of the size of a step's, not nothing (the move is not on whole steps).
    EXPECT_GT(e.head<3>().cwiseAbs().maxCoeff(), 1e-3 * kUm);
  }
}

TEST(WholeSteps, HalvesRoundAwayFromZero) {
  // A step of 2^-20 m: nominal + 2.5 steps is exact in double, so the change is exactly a half.
  const Design d = note::design(2);
  const double step = std::ldexp(1.0, -20);
  LegLengthsForDisplacement ik = leg_lengths_for_displacement(
      d, ReferencePoint::kMotionPlate, Vec3<double>::Zero(), Vec3<double>::Zero(), false);
  const double halves[kLegs] = {2.5, -2.5, 0.5, -0.5, 0, 1};
  for (int i = 0; i < kLegs; ++i) ik.lengths[i] = ik.nominal_lengths[i] + halves[i] * step;
  const WholeSteps steps = whole_steps(d.geometry, ReferencePoint::kMotionPlate, ik, step);
  const std::array<std::int64_t, kLegs> expected = {3, -3, 1, -1, 0, 1};
  EXPECT_EQ(steps.counts, expected);
}

TEST(WholeSteps, StepsOutOfRangeAreRefused) {
  const Design d = note::design(2);
  const LegLengthsForDisplacement ik = leg_lengths_for_displacement(
      d, ReferencePoint::kMotionPlate, Vec3<double>(10 * kUm, 0, 0), Vec3<double>::Zero(), false);
  for (const double step : {0.0, -1e-6, 1e-10, 0.1, std::numeric_limits<double>::quiet_NaN(),
                            std::numeric_limits<double>::infinity()})
    EXPECT_THROW(whole_steps(d.geometry, ReferencePoint::kMotionPlate, ik, step),
                 std::invalid_argument)
        << step;
  EXPECT_NO_THROW(whole_steps(d.geometry, ReferencePoint::kMotionPlate, ik, kMinActuatorStep));
  EXPECT_NO_THROW(whole_steps(d.geometry, ReferencePoint::kMotionPlate, ik, kMaxActuatorStep));
}

}  // namespace
}  // namespace hexapod::whole_steps_test
