// The check of a design against requirements: every requirement type passes with a
// limit beyond what the design achieves and fails with one just inside it, with the margin's sign
// and size right; what a requirement needs from the design is asked for.
#include "hexapod/analysis/check.hpp"

#include <gtest/gtest.h>

#include <functional>

#include "hexapod/analysis/errors.hpp"
#include "hexapod/analysis/note_values.hpp"
#include "hexapod/core/units.hpp"
#include "support/requirement_fixtures.hpp"

namespace hexapod::check_test {
namespace {

using support::assumed;
using support::decam_box;

constexpr double kMm = units::kMm;
constexpr double kUm = units::kUm;
constexpr double kArcsec = units::kArcsec;
// Margins are formed as a difference of the two stored values: exact up to rounding.
constexpr double kMarginRelativeTolerance = 1e-12;
// Tightening a limit to this fraction of the achieved value (or loosening it by its inverse) must
// flip the result: far from the check's rounding, close enough to show the edge.
constexpr double kEdge = 0.99;

Design configuration2() {
  Design d = note::design(2);
  d.payload.cylinder = {{0.6, 1.5}};
  return d;
}

const CheckRow& row(const CheckResult& r, const std::string& id) {
  for (const CheckRow& x : r.rows)
    if (x.id == id) return x;
  ADD_FAILURE() << "no row " << id;
  static const CheckRow none{};
  return none;
}

CheckOptions fast() {
  CheckOptions o;
  o.range.samples = 100;
  return o;
}

// Sets the limit of row `id` to the achieved value scaled by `factor` through `set`, checks, and
// returns the row.
CheckRow with_limit(const Design& d, Requirements req, const std::string& id, double achieved,
                    double factor, const std::function<void(Requirements&, double)>& set) {
  set(req, achieved * factor);
  const CheckResult r = run_check(d, req, fast());
  return row(r, id);
}

// The row passes with the limit loosened past the achieved value, fails tightened within it, and
// its margin is required - achieved (at most) or achieved - required (at least).
void expect_edge(const Design& d, const Requirements& req, const std::string& id,
                 const std::function<void(Requirements&, double)>& set) {
  const CheckResult first = run_check(d, req, fast());
  const CheckRow& reference = row(first, id);
  const double achieved = reference.achieved.value();
  ASSERT_GT(achieved, 0) << id;
  const bool at_most = reference.sense == Sense::kAtMost;
  const CheckRow pass = with_limit(d, req, id, achieved, at_most ? 1 / kEdge : kEdge, set);
  const CheckRow fail = with_limit(d, req, id, achieved, at_most ? kEdge : 1 / kEdge, set);
  EXPECT_EQ(pass.status, CheckStatus::kPass) << id;
  EXPECT_EQ(fail.status, CheckStatus::kFail) << id;
  EXPECT_GT(pass.margin.value(), 0) << id;
  EXPECT_LT(fail.margin.value(), 0) << id;
  for (const CheckRow& x : {pass, fail}) {
    const double expected =
        at_most ? x.required - x.achieved.value() : x.achieved.value() - x.required;
    EXPECT_NEAR(x.margin.value(), expected, kMarginRelativeTolerance * std::abs(x.achieved.value()))
        << id;
    EXPECT_NEAR(x.achieved.value(), achieved, kMarginRelativeTolerance * achieved) << id;
  }
}

Requirements base() {
  Requirements req;
  req.name = "test";
  return req;
}

TEST(Check, ResolutionAtTheActuatorStep) {
  Requirements req = base();
  req.tolerances = ToleranceRequirement{assumed(), {}};
  req.tolerances->half_width[kThetaX] = 1 * kArcsec;
  req.actuator = ActuatorRequirement{assumed(), 3 * kUm, std::nullopt};
  const CheckResult r = run_check(configuration2(), req, fast());
  const CheckRow& x = row(r, "resolution.theta_x");
  EXPECT_EQ(x.unit, "arcsec");
  EXPECT_DOUBLE_EQ(x.required, 2 * kArcsec);  // the full width of +-1 arcsec
  // h = (h/S_L) S_L at the nominal pose with no range of motion (Eq. 11).
  EXPECT_NEAR(x.achieved.value(), r.nominal.steps.h_per_S_L[kThetaX] * kArcsec / kUm * 3 * kUm,
              1e-15);
  expect_edge(configuration2(), req, "resolution.theta_x",
              [](Requirements& q, double h) { q.tolerances->half_width[kThetaX] = h / 2; });
}

TEST(Check, ResolutionIsTheWorstOverTheRange) {
  Requirements req = base();
  req.tolerances = ToleranceRequirement{assumed(), {}};
  req.tolerances->half_width[kX] = 25 * kUm;
  req.actuator = ActuatorRequirement{assumed(), 3 * kUm, std::nullopt};
  const double nominal =
      row(run_check(configuration2(), req, fast()), "resolution.x").achieved.value();
  req.range_of_motion = decam_box();
  const double over_range =
      row(run_check(configuration2(), req, fast()), "resolution.x").achieved.value();
  EXPECT_GT(over_range, nominal);
}

TEST(Check, LoadRating) {
  Requirements req = base();
  req.actuator = ActuatorRequirement{assumed(), std::nullopt, 30000.0};
  const CheckResult r = run_check(configuration2(), req, fast());
  // At the nominal pose: the note's max |F/w| times the weight.
  EXPECT_NEAR(row(r, "load").achieved.value(),
              r.nominal.forces.max_abs_per_weight * 3000 * units::kStandardGravity, 1e-9);
  expect_edge(configuration2(), req, "load",
              [](Requirements& q, double f) { q.actuator->load_rating = f; });
  Design no_mass = configuration2();
  no_mass.payload = {};
  const CheckResult without = run_check(no_mass, req, fast());
  EXPECT_EQ(row(without, "load").status, CheckStatus::kNotEvaluated);
  EXPECT_EQ(without.verdict, CheckVerdict::kIncomplete);
}

TEST(Check, StrokeJointAngleClearanceAndConditioningOverTheBox) {
  Requirements req = base();
  req.range_of_motion = decam_box();
  req.stroke = StrokeRequirement{assumed(), true, {}, {}};
  req.stroke->min.fill(-40 * kMm);
  req.stroke->max.fill(40 * kMm);
  req.joint_cone = JointConeRequirement{assumed(), 10 * units::kDeg, JointAxes::kNominalLeg};
  req.clearance = ClearanceRequirement{assumed(), {}, 1 * kMm};
  req.clearance->leg_diameter.fill(100 * kMm);
  req.conditioning = ConditioningRequirement{assumed(), 100, std::nullopt};
  const Design d = configuration2();
  expect_edge(d, req, "stroke", [](Requirements& q, double change) {
    q.stroke->max.fill(change);
    q.stroke->min.fill(-2 * change);  // the longest leg binds, not the shortest
  });
  expect_edge(d, req, "joint_angle",
              [](Requirements& q, double a) { q.joint_cone->half_angle = a; });
  expect_edge(d, req, "clearance", [](Requirements& q, double g) { q.clearance->min_gap = g; });
  expect_edge(d, req, "conditioning",
              [](Requirements& q, double k) { q.conditioning->max_condition = k; });
}

TEST(Check, RangeRowsAreTheLargestScales) {
  Requirements req = base();
  req.range_of_motion = decam_box();
  req.stroke = StrokeRequirement{assumed(), true, {}, {}};
  req.stroke->min.fill(-15 * kMm);
  req.stroke->max.fill(15 * kMm);
  const CheckResult r = run_check(configuration2(), req, fast());
  const CheckRow& box = row(r, "range.box");
  EXPECT_DOUBLE_EQ(box.achieved.value(), r.range->box_scale.scale);
  EXPECT_DOUBLE_EQ(box.required, 1);
  EXPECT_EQ(box.status, CheckStatus::kPass);
  EXPECT_DOUBLE_EQ(row(r, "range.z").achieved.value(), r.range->axis_scale[kZ]->scale);
  // A stroke just over what the box needs at scale 1 but not at 1.5: the box fits at scale
  // between 1 and 1.5; halving the stroke makes it fail while z alone (2x margin) still fits.
  req.stroke->min.fill(-7.5 * kMm);
  req.stroke->max.fill(7.5 * kMm);
  const CheckResult tight = run_check(configuration2(), req, fast());
  EXPECT_EQ(row(tight, "range.box").status, CheckStatus::kFail);
  EXPECT_EQ(row(tight, "range.z").status, CheckStatus::kPass);
  EXPECT_EQ(row(tight, "range.x").status, CheckStatus::kPass);
  EXPECT_EQ(tight.verdict, CheckVerdict::kFail);
}

TEST(Check, DeflectionAndItsCorrection) {
  Requirements req = base();
  req.deflection = DeflectionRequirement{assumed(), false, {}, 0, 0};
  req.deflection->limit[kX] = 1 * kMm;
  const Design d = configuration2();
  const CheckResult r = run_check(d, req, fast());
  // The largest |dx - dx(zenith)| over the orientations (Figure 8).
  EXPECT_DOUBLE_EQ(row(r, "deflection.x").achieved.value(),
                   r.elastic.gravity->from_alignment[kX].max_abs);
  expect_edge(d, req, "deflection.x",
              [](Requirements& q, double x) { q.deflection->limit[kX] = x; });
  // Corrected by a loop without a stated correction range: the range of motion is the limit.
  req.deflection->corrected = true;
  req.deflection->limit[kX].reset();
  req.range_of_motion = decam_box();
  const CheckResult corrected = run_check(d, req, fast());
  const CheckRow& c = row(corrected, "correction.x");
  EXPECT_DOUBLE_EQ(c.required, 5 * kMm);
  EXPECT_EQ(c.unit, "mm");
  EXPECT_EQ(c.status, CheckStatus::kPass);
  req.range_of_motion->axes[kX] = AxisRange{-0.1 * kMm, 0.1 * kMm};
  EXPECT_EQ(row(run_check(d, req, fast()), "correction.x").status, CheckStatus::kFail);
  // Without legs the row is not evaluated, saying so; the rest of the set is still checked.
  Design no_legs = d;
  no_legs.legs.reset();
  const CheckResult legless = run_check(no_legs, req, fast());
  const CheckRow& n = row(legless, "correction.x");
  EXPECT_EQ(n.status, CheckStatus::kNotEvaluated);
  EXPECT_FALSE(n.achieved.has_value());
  EXPECT_FALSE(n.margin.has_value());
  ASSERT_TRUE(n.not_evaluated_because.has_value());
  EXPECT_EQ(std::get<MissingDesignData>(*n.not_evaluated_because).datum, DesignDatum::kLegs);
  EXPECT_EQ(legless.verdict, CheckVerdict::kIncomplete);
}

TEST(Check, FocusMoveDefaultsToTheTolerances) {
  Requirements req = base();
  req.tolerances = ToleranceRequirement{{SourceKind::kRfi, "RFI"}, {}};
  req.tolerances->half_width[kX] = 25 * kUm;
  req.focus_move = FocusMoveRequirement{assumed(), 10 * kMm, {}};
  const Design d = configuration2();
  const CheckResult r = run_check(d, req, fast());
  const CheckRow& x = row(r, "focus_move.x");
  EXPECT_DOUBLE_EQ(x.required, 25 * kUm);
  EXPECT_EQ(x.provenance.kind, SourceKind::kRfi);  // the limit is the tolerance's
  EXPECT_DOUBLE_EQ(x.achieved.value(), r.elastic.focus_move->absolute[kX].max_abs);
  expect_edge(d, req, "focus_move.x",
              [](Requirements& q, double x) { q.focus_move->limit[kX] = x; });
}

TEST(Check, FirstMode) {
  Requirements req = base();
  req.first_mode = FirstModeRequirement{assumed(), 20};
  const Design d = configuration2();
  const CheckResult r = run_check(d, req, fast());
  EXPECT_DOUBLE_EQ(row(r, "first_mode").achieved.value(), r.elastic.modal->modes.frequencies_hz[0]);
  EXPECT_EQ(row(r, "first_mode").unit, "Hz");
  expect_edge(d, req, "first_mode",
              [](Requirements& q, double f) { q.first_mode->min_frequency = f; });
  Design no_inertia = d;
  no_inertia.payload.cylinder.reset();
  const CheckResult without = run_check(no_inertia, req, fast());
  const CheckRow& n = row(without, "first_mode");
  EXPECT_EQ(n.status, CheckStatus::kNotEvaluated);
  EXPECT_EQ(std::get<MissingDesignData>(n.not_evaluated_because.value()).datum,
            DesignDatum::kPayloadInertia);
}

TEST(Check, JointBindingAgainstTheOneStepForce) {
  Requirements req = base();
  req.actuator = ActuatorRequirement{assumed(), 3 * kUm, std::nullopt};
  req.joint_binding = JointBindingRequirement{assumed(), 300, std::nullopt, std::nullopt};
  const Design d = configuration2();
  const CheckResult r = run_check(d, req, fast());
  const CheckRow& b = row(r, "joint_binding");
  // A bare steel bar: k = E A / L, the one-step force k S_L (configuration 2: 446 N).
  const double area = units::kPi * note::kLegDiameter * note::kLegDiameter / 4;
  const Vec6<double> lengths = r.nominal.leg_lengths;
  EXPECT_NEAR(b.achieved.value(), note::kLegModulus * area / lengths.maxCoeff() * 3 * kUm,
              1e-9 * b.achieved.value());
  EXPECT_EQ(b.unit, "N");
  EXPECT_EQ(b.sense, Sense::kAtLeast);
  expect_edge(d, req, "joint_binding",
              [](Requirements& q, double f) { q.joint_binding->breakaway_force = f; });
  Design no_legs = d;
  no_legs.legs.reset();
  const CheckResult without = run_check(no_legs, req, fast());
  const CheckRow& n = row(without, "joint_binding");
  EXPECT_EQ(n.status, CheckStatus::kNotEvaluated);
  EXPECT_EQ(std::get<MissingDesignData>(n.not_evaluated_because.value()).datum, DesignDatum::kLegs);
}

TEST(Check, VerdictIsTheConjunction) {
  Requirements req = base();
  EXPECT_TRUE(run_check(configuration2(), req, fast()).rows.empty());
  EXPECT_EQ(run_check(configuration2(), req, fast()).verdict, CheckVerdict::kPass);
  req.first_mode = FirstModeRequirement{assumed(), 1000};
  req.actuator = ActuatorRequirement{assumed(), std::nullopt, 1e6};
  const CheckResult r = run_check(configuration2(), req, fast());
  EXPECT_EQ(row(r, "load").status, CheckStatus::kPass);
  EXPECT_EQ(row(r, "first_mode").status, CheckStatus::kFail);
  EXPECT_EQ(r.verdict, CheckVerdict::kFail);
}

// The same requirements, two designs: configuration 1 puts two legs on each joint (the note's
// "difficult (or impossible) to build") and needs a finer step for tip; configuration 2 meets both.
TEST(Check, ConfigurationOneFailsWhereConfigurationTwoPasses) {
  Requirements req = base();
  req.tolerances = ToleranceRequirement{assumed(), {}};
  req.tolerances->half_width[kThetaX] = 1 * kArcsec;
  req.actuator = ActuatorRequirement{assumed(), 3 * kUm, std::nullopt};
  req.range_of_motion = decam_box();
  req.clearance = ClearanceRequirement{assumed(), {}, 10 * kMm};
  req.clearance->leg_diameter.fill(100 * kMm);
  const CheckResult two = run_check(configuration2(), req, fast());
  Design one_design = note::design(1);
  one_design.payload.cylinder = {{0.6, 1.5}};
  const CheckResult one = run_check(one_design, req, fast());
  for (const char* id : {"resolution.theta_x", "clearance", "range.box"}) {
    EXPECT_EQ(row(two, id).status, CheckStatus::kPass) << id;
    EXPECT_NE(row(one, id).status, CheckStatus::kPass) << id;
  }
  EXPECT_EQ(two.verdict, CheckVerdict::kPass);
  EXPECT_EQ(one.verdict, CheckVerdict::kFail);
  // Legs that share a joint touch: the gap is minus the diameter, so no scale of the box fits and
  // the range rows are not evaluated, because of the clearance (one cause, counted once).
  EXPECT_NEAR(row(one, "clearance").achieved.value(), -100 * kMm, 1e-9);
  EXPECT_EQ(row(one, "clearance").status, CheckStatus::kFail);
  EXPECT_EQ(one.range->box_scale.binding, MotionConstraint::kClearance);
  EXPECT_TRUE(one.range->box_scale.fails_at_nominal);
  for (const char* id : {"range.x", "range.theta_y", "range.box"}) {
    const CheckRow& x = row(one, id);
    EXPECT_EQ(x.status, CheckStatus::kNotEvaluated) << id;
    EXPECT_FALSE(x.achieved.has_value()) << id;
    const auto& cause = std::get<FailsAtNominalPose>(x.not_evaluated_because.value());
    EXPECT_EQ(cause.constraint, MotionConstraint::kClearance) << id;
    EXPECT_EQ(cause.requirement_id, "clearance") << id;
  }
  EXPECT_EQ(row(two, "range.box").not_evaluated_because, std::nullopt);
}

// A load rating the nominal pose already exceeds: the load fails, and the range rows (whose limits
// include the load) are not evaluated because of it; without the payload mass the load cannot be
// computed, so neither it nor the range rows are evaluated, and the verdict is incomplete.
TEST(Check, RowsThatCannotBeEvaluatedSayWhy) {
  Requirements req = base();
  req.range_of_motion = decam_box();
  const Design d = configuration2();
  req.actuator = ActuatorRequirement{assumed(), std::nullopt, 1000.0};
  const CheckResult r = run_check(d, req, fast());
  EXPECT_EQ(row(r, "load").status, CheckStatus::kFail);
  for (const char* id : {"range.x", "range.z", "range.box"}) {
    const CheckRow& x = row(r, id);
    EXPECT_EQ(x.status, CheckStatus::kNotEvaluated) << id;
    EXPECT_EQ(std::get<FailsAtNominalPose>(x.not_evaluated_because.value()).requirement_id, "load")
        << id;
  }
  EXPECT_EQ(r.verdict, CheckVerdict::kFail);

  Design massless = d;
  massless.payload.mass.reset();
  massless.payload.cylinder.reset();
  const CheckResult unknown = run_check(massless, req, fast());
  for (const char* id : {"load", "range.x", "range.box"}) {
    const CheckRow& x = row(unknown, id);
    EXPECT_EQ(x.status, CheckStatus::kNotEvaluated) << id;
    EXPECT_EQ(std::get<MissingDesignData>(x.not_evaluated_because.value()).datum,
              DesignDatum::kPayloadMass)
        << id;
  }
  EXPECT_EQ(unknown.verdict, CheckVerdict::kIncomplete);
  // A generous rating: everything is evaluated and passes.
  req.actuator->load_rating = 1e6;
  EXPECT_EQ(run_check(d, req, fast()).verdict, CheckVerdict::kPass);
}

// The allowed actuator step is one definition (core/resolution.hpp): the check's, over the range,
// is analyze's at the nominal pose wherever the nominal pose is the worst, and never larger.
TEST(Check, AllowedStepIsTheAnalysisDefinitionOverTheRange) {
  Requirements req = base();
  req.tolerances = ToleranceRequirement{assumed(), {}};
  req.tolerances->half_width[kThetaX] = 1 * kArcsec;
  req.actuator = ActuatorRequirement{assumed(), 3 * kUm, std::nullopt};
  const CheckResult nominal = run_check(configuration2(), req, fast());
  const auto step_of = [](const CheckResult& r) {
    return std::get<ResolutionDetail>(row(r, "resolution.theta_x").detail).allowed_step;
  };
  EXPECT_NEAR(step_of(nominal), *nominal.nominal.steps.allowed_step[kThetaX], 1e-15);
  req.range_of_motion = decam_box();
  const CheckResult ranged = run_check(configuration2(), req, fast());
  EXPECT_LT(step_of(ranged), *ranged.nominal.steps.allowed_step[kThetaX]);
}

}  // namespace
}  // namespace hexapod::check_test
