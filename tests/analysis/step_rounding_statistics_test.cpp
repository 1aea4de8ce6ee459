// Verifies analysis/step_rounding_statistics.hpp: over 10000 random moves about the motion plate
// of configuration 1 rounded to whole 1 um steps, the rms pose error per axis agrees with the
// first order sigma_a = sqrt(sum_j D_aj^2) S_L / sqrt(12) within 4 expected standard errors
// (each under 1/sqrt(2N) = 0.71%: at most 2.8%); the first order is the note's Eq. 10; the
// moves are the same on every run.
#include "hexapod/analysis/step_rounding_statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "hexapod/analysis/note_values.hpp"
#include "hexapod/core/units.hpp"

namespace hexapod::step_rounding_statistics_test {
namespace {

// Eq. 10 is printed with two decimals, summed from Eq. 9's three-decimal entries: the tolerance
// docs/reproduction.md holds Eqs. 10-19 to.
constexpr double kEq10Tolerance = 0.02;

TEST(StepRoundingStatistics, TheRmsAgreesWithTheFirstOrder) {
  const StepRoundingMoves moves;  // 10000 moves, 1 um steps
  const StepRoundingStatistics s =
      step_rounding_statistics(note::design(1), ReferencePoint::kMotionPlate, moves);
  ASSERT_EQ(s.failed, 0);
  ASSERT_EQ(s.samples, moves.samples);
  for (int a = 0; a < 6; ++a) {
    // The expected relative standard error of an rms of N samples is at most a normal's.
    EXPECT_LE(s.relative_standard_error[a], 1 / std::sqrt(2.0 * s.samples)) << a;
    EXPECT_GT(s.relative_standard_error[a], 0) << a;
    EXPECT_NEAR(s.rms[a] / s.first_order[a], 1,
                kAgreementStandardErrors * s.relative_standard_error[a])
        << "axis " << a;
  }
}

TEST(StepRoundingStatistics, TheFirstOrderIsEq10) {
  StepRoundingMoves moves;
  moves.samples = 10;
  const StepRoundingStatistics s =
      step_rounding_statistics(note::design(1), ReferencePoint::kMotionPlate, moves);
  const double sigma_l = moves.step / std::sqrt(12.0);
  for (const note::Vector& v : note::vectors()) {
    if (v.kind != note::VectorKind::kSigma || v.configuration != 1 ||
        v.plane != ReferencePoint::kMotionPlate)
      continue;
    for (int a = 0; a < 6; ++a) {
      // Eq. 10 is in um and arcsec per um of sigma_L.
      const double per_unit = a < 3 ? units::kUm : units::kArcsec;
      EXPECT_NEAR(s.first_order[a] / sigma_l * units::kUm / per_unit, v.printed[a], kEq10Tolerance)
          << v.equation << " axis " << a;
    }
  }
}

TEST(StepRoundingStatistics, TheMovesAreTheSameOnEveryRun) {
  StepRoundingMoves moves;
  moves.samples = 200;
  const StepRoundingStatistics a =
      step_rounding_statistics(note::design(1), ReferencePoint::kMotionPlate, moves);
  const StepRoundingStatistics b =
      step_rounding_statistics(note::design(1), ReferencePoint::kMotionPlate, moves);
  EXPECT_EQ(a.rms, b.rms);
  moves.seed = 2;
  const StepRoundingStatistics c =
      step_rounding_statistics(note::design(1), ReferencePoint::kMotionPlate, moves);
  EXPECT_NE(a.rms, c.rms);
}

}  // namespace
}  // namespace hexapod::step_rounding_statistics_test
