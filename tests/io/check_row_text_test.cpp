// Tests of io/check_row_text.hpp: a displacement in words, and each kind of check row's
// requirement and driver in words from hand-built rows (the units, the signs, the nominal pose,
// the wrapped orientation).
#include "hexapod/io/check_row_text.hpp"

#include <gtest/gtest.h>

#include <string>

#include "hexapod/core/units.hpp"

namespace hexapod::io::check_row_text_test {
namespace {

using units::kArcsec;
using units::kDeg;
using units::kMm;
using units::kUm;

CheckRow row_of(CheckDetail detail, Sense sense = Sense::kAtMost) {
  CheckRow row{};
  row.id = "id";
  row.sense = sense;
  row.detail = std::move(detail);
  return row;
}

Vec6<double> x_at(double x) {
  Vec6<double> d = Vec6<double>::Zero();
  d[kX] = x;
  return d;
}

TEST(CheckRowText, DescribeDisplacement) {
  EXPECT_EQ(describe_displacement(Vec6<double>::Zero()), "the nominal pose");
  Vec6<double> d = Vec6<double>::Zero();
  d[kX] = 5 * kMm;
  d[kThetaY] = -400 * kArcsec;
  EXPECT_EQ(describe_displacement(d), "x = +5.000 mm, theta_y = -400.0 arcsec");
  d[kThetaY] = 0.5 * kDeg;  // 1800 arcsec: still arcsec, below 1 deg
  EXPECT_EQ(describe_displacement(d), "x = +5.000 mm, theta_y = +1800 arcsec");
  d[kThetaY] = 1.5 * kDeg;  // deg from 3600 arcsec on; lengths in um below 1 mm
  d[kX] = -0.332 * kMm;
  EXPECT_EQ(describe_displacement(d), "x = -332.0 um, theta_y = +1.500 deg");
}

TEST(CheckRowText, ResolutionSaysWhereTheWorstIs) {
  ResolutionDetail d{kThetaX, 3 * kUm, 0.1234, false, std::nullopt, 5.5 * kUm};
  CheckRow row = row_of(d);
  EXPECT_EQ(check_requirement_text(row), "positioning resolution theta_x at S_L = 3 um");
  EXPECT_EQ(check_driver_text(row),
            "h/S_L 0.123 arcsec/um (Eq. 11); allowed actuator step 5.500 um, at the nominal pose");
  d.axis = kY;
  d.range_searched = true;
  EXPECT_EQ(check_driver_text(row_of(d)),
            "h/S_L 0.123 (Eq. 11) at the nominal pose, the worst in the range; allowed actuator "
            "step 5.500 um, the worst over the range of motion");
  d.worst_at = x_at(-1 * kMm);
  EXPECT_EQ(check_driver_text(row_of(d)),
            "h/S_L 0.123 (Eq. 11) at x = -1.000 mm; allowed actuator step 5.500 um, the worst over "
            "the range of motion");
}

TEST(CheckRowText, LoadStrokeJointsClearanceAndConditioning) {
  EXPECT_EQ(check_driver_text(row_of(LoadDetail{1, 0.58254, Vec6<double>::Zero()})),
            "leg 2, |F/w| 0.5825 over the orientation range at the nominal pose");
  EXPECT_EQ(check_requirement_text(row_of(LoadDetail{})), "actuator load");
  const StrokeDetail stroke{true, 3, x_at(2 * kMm)};
  EXPECT_EQ(check_requirement_text(row_of(stroke)),
            "leg length change from nominal within the stroke");
  EXPECT_EQ(check_driver_text(row_of(stroke)), "leg 4 longest at x = +2.000 mm");
  EXPECT_EQ(check_driver_text(row_of(stroke, Sense::kAtLeast)), "leg 4 shortest at x = +2.000 mm");
  EXPECT_EQ(check_requirement_text(row_of(StrokeDetail{})), "leg length within the stroke");
  const JointAngleDetail joint{JointAxes::kPlateNormal, true, 0, x_at(1 * kMm)};
  EXPECT_EQ(check_requirement_text(row_of(joint)),
            "joint angle from the joint axis (axes along the plate normals)");
  EXPECT_EQ(check_driver_text(row_of(joint)), "platform joint of leg 1 at x = +1.000 mm");
  EXPECT_EQ(check_driver_text(row_of(ClearanceDetail{1, 2, Vec6<double>::Zero()})),
            "legs 2 and 3 at the nominal pose");
  EXPECT_EQ(check_driver_text(row_of(ConditioningDetail{0.68, Vec6<double>::Zero()})),
            "rotations scaled by 680.0 mm at the nominal pose");
}

TEST(CheckRowText, RangeRowsNameTheSpanAndWhatBinds) {
  ScaleResult s{1.5, false, MotionConstraint::kStroke, x_at(3 * kMm), 2};
  const RangeDetail axis{kThetaZ, AxisRange{-0.5 * kDeg, 100 * kArcsec}, s};
  EXPECT_EQ(check_requirement_text(row_of(axis)),
            "range of motion theta_z alone, -1800 arcsec to +100.0 arcsec (largest scale that "
            "fits)");
  EXPECT_EQ(check_driver_text(row_of(axis)),
            std::string(motion_constraint_name(MotionConstraint::kStroke)) +
                " (leg 3) binds at x = +3.000 mm");
  const RangeDetail x{kX, AxisRange{-12.5 * kMm, 12.5 * kMm}, s};
  EXPECT_EQ(check_requirement_text(row_of(x)),
            "range of motion x alone, -12.50 mm to +12.50 mm (largest scale that fits)");
  s.capped = true;
  s.scale = 4;
  EXPECT_EQ(check_driver_text(row_of(RangeDetail{std::nullopt, {}, s})),
            "nothing binds up to 4 times the range");
  EXPECT_EQ(check_requirement_text(row_of(RangeDetail{std::nullopt, {}, s})),
            "range of motion, all axes together (largest scale)");
}

TEST(CheckRowText, ElasticRowsNameTheOrientationWithGammaWrapped) {
  const double g = units::kStandardGravity;
  DeflectionDetail d{kZ, Correction::kNone, 3000 * g, 60 * kDeg, -90 * kDeg};
  EXPECT_EQ(check_requirement_text(row_of(d)), "gravity deflection z from alignment");
  EXPECT_EQ(check_driver_text(row_of(d)),
            "leg compliance under 3000 kg, worst at theta 60.0 deg, gamma 270.0 deg (Section 5)");
  d.correction = Correction::kWithinRange;
  EXPECT_EQ(check_requirement_text(row_of(d)),
            "gravity deflection z from alignment (corrected: within the range of motion)");
  d.correction = Correction::kWithinCorrectionRange;
  EXPECT_EQ(check_requirement_text(row_of(d)),
            "gravity deflection z from alignment (corrected: within the correction range)");
  const FocusMoveDetail f{kThetaY, 10 * kMm, 0, 370 * kDeg};
  EXPECT_EQ(check_requirement_text(row_of(f)), "deflection change theta_y for a 10 mm focus move");
  EXPECT_EQ(check_driver_text(row_of(f)),
            "loads and lengths recomputed at the moved pose, worst at theta 0.0 deg, gamma 10.0 "
            "deg (Figure 9)");
  EXPECT_EQ(check_driver_text(row_of(FirstModeDetail{"twist theta_z (100%)", {}})),
            "twist theta_z (100%) (Appendix C; inertia given)");
  EXPECT_EQ(check_requirement_text(row_of(FirstModeDetail{})), "first eigenfrequency");
}

// A row not evaluated names its cause once, from data: a limit failing at the nominal pose (and
// the requirement that fails), or the design data that is missing.
TEST(CheckRowText, NotEvaluatedRowsSayWhy) {
  CheckRow row = row_of(RangeDetail{});
  EXPECT_EQ(not_evaluated_text(row), "");
  row.status = CheckStatus::kNotEvaluated;
  row.not_evaluated_because = FailsAtNominalPose{MotionConstraint::kLoad, "load"};
  EXPECT_EQ(not_evaluated_text(row), "the actuator load fails at the nominal pose (load)");
  EXPECT_EQ(check_driver_text(row),
            "not evaluated: the actuator load fails at the nominal pose (load)");
  row.not_evaluated_because = MissingDesignData{DesignDatum::kLegs};
  EXPECT_EQ(check_driver_text(row), "not evaluated: the design has no legs block");
  row.not_evaluated_because = MissingDesignData{DesignDatum::kPayloadMass};
  EXPECT_EQ(not_evaluated_text(row), "the design has no payload mass");
  EXPECT_EQ(std::string(check_status_text(CheckStatus::kNotEvaluated)), "NOT EVALUATED");
  EXPECT_EQ(std::string(check_status_text(CheckStatus::kFail)), "FAIL");
}

}  // namespace
}  // namespace hexapod::io::check_row_text_test
