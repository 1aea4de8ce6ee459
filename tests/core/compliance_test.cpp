// Verifies core/compliance.hpp: a bare leg is the bar of the note's Eq. 20, joint and actuator
// compliances add in series, a given body stiffness replaces L / (E A), each leg uses its own
// length and specification, and the templates instantiate with ceres::Jet.
#include "hexapod/core/compliance.hpp"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "hexapod/core/units.hpp"

namespace hexapod::compliance_test {
namespace {

using Jet2 = ceres::Jet<double, 2>;

// Compliances are ~1e-8 m/N and sums of two or three of them: a few ulps of that.
constexpr double kComplianceRoundoff = 1e-22;
// Forward-mode derivatives of a quotient and a sum: a few ulps of the O(1e-8) values.
constexpr double kJetTolerance = 1e-22;

constexpr double kSteelModulus = 200e9;                                  // Pa, the note's E
const double kOneInchArea = units::kPi * std::pow(units::kInch / 2, 2);  // m^2, the note's A

LegCompliance<double> note_leg() { return {kSteelModulus, kOneInchArea, 0.0, 0.0, 0.0}; }

TEST(ComplianceTest, BareLegIsTheBarOfEq20) {
  const double length = 0.68;  // m, the note's legs
  EXPECT_NEAR(leg_compliance(note_leg(), length),
              bar_compliance(length, kOneInchArea, kSteelModulus), kComplianceRoundoff);
  // 0.066 um per kgf, as printed (two digits).
  constexpr double kNoteRounding = 0.0005;
  EXPECT_NEAR(leg_compliance(note_leg(), length) * units::kStandardGravity / units::kUm, 0.066,
              kNoteRounding);
}

TEST(ComplianceTest, JointAndActuatorCompliancesAddInSeries) {
  const double length = 0.68;  // m
  LegCompliance<double> leg = note_leg();
  leg.joint_compliance = 2e-9;     // m/N
  leg.actuator_compliance = 5e-9;  // m/N
  EXPECT_NEAR(leg_compliance(leg, length),
              bar_compliance(length, kOneInchArea, kSteelModulus) + 2e-9 + 5e-9,
              kComplianceRoundoff);
}

TEST(ComplianceTest, AxialStiffnessReplacesTheBar) {
  LegCompliance<double> leg = note_leg();
  leg.axial_stiffness = 1e8;  // N/m
  leg.joint_compliance = 3e-9;
  // The length no longer enters: the stiffness is that of the whole leg body.
  for (const double length : {0.5, 0.68, 1.2})
    EXPECT_NEAR(leg_compliance(leg, length), 1e-8 + 3e-9, kComplianceRoundoff) << length;
}

TEST(ComplianceTest, EachLegUsesItsOwnSpecificationAndLength) {
  std::array<LegCompliance<double>, kLegs> legs;
  legs.fill(note_leg());
  legs[2].actuator_compliance = 4e-9;
  legs[5].axial_stiffness = 2e8;
  const Vec6<double> lengths = (Vec6<double>() << 0.60, 0.62, 0.64, 0.66, 0.68, 0.70).finished();
  const Vec6<double> compliances = leg_compliances(legs, lengths);
  for (int i = 0; i < kLegs; ++i) {
    EXPECT_NEAR(compliances[i], leg_compliance(legs[i], lengths[i]), kComplianceRoundoff) << i;
  }
  EXPECT_NEAR(compliances[2] - bar_compliance(0.64, kOneInchArea, kSteelModulus), 4e-9,
              kComplianceRoundoff);
  EXPECT_NEAR(compliances[5], 5e-9, kComplianceRoundoff);
}

TEST(ComplianceTest, InstantiatesWithJetAndDifferentiatesTheLength) {
  // d c / d L = 1 / (E A) for the bar; d c / d c_joint = 1.
  LegCompliance<Jet2> leg{Jet2(kSteelModulus), Jet2(kOneInchArea), Jet2(0.0), Jet2(0.0, 1),
                          Jet2(1e-9)};
  const Jet2 c = leg_compliance(leg, Jet2(0.68, 0));
  LegCompliance<double> leg_double = note_leg();
  leg_double.actuator_compliance = 1e-9;
  EXPECT_NEAR(c.a, leg_compliance(leg_double, 0.68), kJetTolerance);
  EXPECT_NEAR(c.v[0], 1 / (kSteelModulus * kOneInchArea), kJetTolerance);
  EXPECT_NEAR(c.v[1], 1.0, kJetTolerance);
  std::array<LegCompliance<Jet2>, kLegs> legs;
  legs.fill(leg);
  const Vec6<Jet2> lengths = Vec6<Jet2>::Constant(Jet2(0.68));
  EXPECT_NEAR(leg_compliances(legs, lengths)[3].a, c.a, kJetTolerance);
}

}  // namespace
}  // namespace hexapod::compliance_test
