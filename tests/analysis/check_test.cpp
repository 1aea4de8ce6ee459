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
  const double achieved = reference.achieved;
  ASSERT_GT(achieved, 0) << id;
  const bool at_most = reference.sense == Sense::kAtMost;
  const CheckRow pass = with_limit(d, req, id, achieved, at_most ? 1 / kEdge : kEdge, set);
  const CheckRow fail = with_limit(d, req, id, achieved, at_most ? kEdge : 1 / kEdge, set);
  EXPECT_TRUE(pass.pass) << id;
  EXPECT_FALSE(fail.pass) << id;
  EXPECT_GT(pass.margin, 0) << id;
  EXPECT_LT(fail.margin, 0) << id;
  for (const CheckRow& x : {pass, fail}) {
    const double expected = at_most ? x.required - x.achieved : x.achieved - x.required;
    EXPECT_NEAR(x.margin, expected, kMarginRelativeTolerance * std::abs(x.achieved)) << id;
    EXPECT_NEAR(x.achieved, achieved, kMarginRelativeTolerance * achieved) << id;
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
  EXPECT_NEAR(x.achieved, r.nominal.steps.h_per_S_L[kThetaX] * kArcsec / kUm * 3 * kUm, 1e-15);
  expect_edge(configuration2(), req, "resolution.theta_x",
              [](Requirements& q, double h) { q.tolerances->half_width[kThetaX] = h / 2; });
}

TEST(Check, ResolutionIsTheWorstOverTheRange) {
  Requirements req = base();
  req.tolerances = ToleranceRequirement{assumed(), {}};
  req.tolerances->half_width[kX] = 25 * kUm;
  req.actuator = ActuatorRequirement{assumed(), 3 * kUm, std::nullopt};
  const double nominal = row(run_check(configuration2(), req, fast()), "resolution.x").achieved;
  req.range_of_motion = decam_box();
  const double over_range = row(run_check(configuration2(), req, fast()), "resolution.x").achieved;
  EXPECT_GT(over_range, nominal);
}

TEST(Check, LoadRating) {
  Requirements req = base();
  req.actuator = ActuatorRequirement{assumed(), std::nullopt, 30000.0};
  const CheckResult r = run_check(configuration2(), req, fast());
  // At the nominal pose: the note's max |F/w| times the weight.
  EXPECT_NEAR(row(r, "load").achieved,
              r.nominal.forces.max_abs_per_weight * 3000 * units::kStandardGravity, 1e-9);
  expect_edge(configuration2(), req, "load",
              [](Requirements& q, double f) { q.actuator->load_rating = f; });
  Design no_mass = configuration2();
  no_mass.payload = {};
  EXPECT_THROW(run_check(no_mass, req, fast()), DesignError);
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
  EXPECT_DOUBLE_EQ(box.achieved, r.range->box_scale.scale);
  EXPECT_DOUBLE_EQ(box.required, 1);
  EXPECT_TRUE(box.pass);
  EXPECT_DOUBLE_EQ(row(r, "range.z").achieved, r.range->axis_scale[kZ]->scale);
  // A stroke just over what the box needs at scale 1 but not at 1.5: the box fits at scale
  // between 1 and 1.5; halving the stroke makes it fail while z alone (2x margin) still fits.
  req.stroke->min.fill(-7.5 * kMm);
  req.stroke->max.fill(7.5 * kMm);
  const CheckResult tight = run_check(configuration2(), req, fast());
  EXPECT_FALSE(row(tight, "range.box").pass);
  EXPECT_TRUE(row(tight, "range.z").pass);
  EXPECT_TRUE(row(tight, "range.x").pass);
  EXPECT_FALSE(tight.pass);
}

TEST(Check, DeflectionAndItsCorrection) {
  Requirements req = base();
  req.deflection = DeflectionRequirement{assumed(), false, {}, 0, 0};
  req.deflection->limit[kX] = 1 * kMm;
  const Design d = configuration2();
  const CheckResult r = run_check(d, req, fast());
  // The largest |dx - dx(zenith)| over the orientations (Figure 8).
  EXPECT_DOUBLE_EQ(row(r, "deflection.x").achieved, r.elastic.gravity->from_alignment[kX].max_abs);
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
  EXPECT_TRUE(c.pass);
  req.range_of_motion->axes[kX] = AxisRange{-0.1 * kMm, 0.1 * kMm};
  EXPECT_FALSE(row(run_check(d, req, fast()), "correction.x").pass);
  Design no_legs = d;
  no_legs.legs.reset();
  EXPECT_THROW(run_check(no_legs, req, fast()), DesignError);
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
  EXPECT_DOUBLE_EQ(x.achieved, r.elastic.focus_move->absolute[kX].max_abs);
  expect_edge(d, req, "focus_move.x",
              [](Requirements& q, double x) { q.focus_move->limit[kX] = x; });
}

TEST(Check, FirstMode) {
  Requirements req = base();
  req.first_mode = FirstModeRequirement{assumed(), 20};
  const Design d = configuration2();
  const CheckResult r = run_check(d, req, fast());
  EXPECT_DOUBLE_EQ(row(r, "first_mode").achieved, r.elastic.modal->modes.frequencies_hz[0]);
  EXPECT_EQ(row(r, "first_mode").unit, "Hz");
  expect_edge(d, req, "first_mode",
              [](Requirements& q, double f) { q.first_mode->min_frequency = f; });
  Design no_inertia = d;
  no_inertia.payload.cylinder.reset();
  EXPECT_THROW(run_check(no_inertia, req, fast()), DesignError);
}

TEST(Check, VerdictIsTheConjunction) {
  Requirements req = base();
  EXPECT_TRUE(run_check(configuration2(), req, fast()).rows.empty());
  EXPECT_TRUE(run_check(configuration2(), req, fast()).pass);
  req.first_mode = FirstModeRequirement{assumed(), 1000};
  req.actuator = ActuatorRequirement{assumed(), std::nullopt, 1e6};
  const CheckResult r = run_check(configuration2(), req, fast());
  EXPECT_TRUE(row(r, "load").pass);
  EXPECT_FALSE(row(r, "first_mode").pass);
  EXPECT_FALSE(r.pass);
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
    EXPECT_TRUE(row(two, id).pass) << id;
    EXPECT_FALSE(row(one, id).pass) << id;
  }
  EXPECT_TRUE(two.pass);
  EXPECT_FALSE(one.pass);
  // Legs that share a joint touch: the gap is minus the diameter, and no scale of the box fits.
  EXPECT_NEAR(row(one, "clearance").achieved, -100 * kMm, 1e-9);
  EXPECT_EQ(row(one, "range.box").achieved, 0);
  EXPECT_EQ(one.range->box_scale.binding, MotionConstraint::kClearance);
}

}  // namespace
}  // namespace hexapod::check_test
