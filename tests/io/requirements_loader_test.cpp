// Tests of io/requirements_loader.hpp: the shipped requirement sets load with their values in SI
// and their provenance, every block's forms read as documented, and every bad input is reported
// at its file, line, column and key path.
#include "hexapod/io/requirements_loader.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "hexapod/core/units.hpp"
#include "hexapod/io/input_error.hpp"

namespace hexapod::io::requirements_loader_test {
namespace {

constexpr double kDeg = units::kDeg;
constexpr double kArcsec = units::kArcsec;
constexpr double kMm = units::kMm;
constexpr double kUm = units::kUm;

const std::string kRequirementsDir = std::string(HEXAPOD_SOURCE_DIR) + "/configs/requirements";

::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "'\ndoes not contain\n'" << part << "'";
}

Requirements load(const std::string& yaml) { return load_requirements_text(yaml, "req.yaml"); }

// The message of the InputError that loading `yaml` (as "req.yaml") throws.
std::string error_of(const std::string& yaml) {
  try {
    load(yaml);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for\n" << yaml;
  return "";
}

// A range of motion, lines 2-4, for the blocks that are checked over it.
const std::string kWithRange =
    "name: t\n"
    "range_of_motion:\n"
    "  source: assumption\n  basis: b\n"
    "  x: 5 mm\n";

void expect_axis(const std::optional<double>& actual, double expected, const char* axis) {
  ASSERT_TRUE(actual.has_value()) << axis;
  EXPECT_DOUBLE_EQ(*actual, expected) << axis;
}

void expect_range(const std::optional<AxisRange>& actual, double min, double max,
                  const char* axis) {
  ASSERT_TRUE(actual.has_value()) << axis;
  EXPECT_DOUBLE_EQ(actual->min, min) << axis;
  EXPECT_DOUBLE_EQ(actual->max, max) << axis;
}

bool none_set(const AxisValues& values) {
  for (const std::optional<double>& v : values) {
    if (v) return false;
  }
  return true;
}

// --- The shipped files -----------------------------------------------------------------------

TEST(RequirementsShippedTest, DecamRfiValuesInSi) {
  const Requirements r = load_requirements_file(kRequirementsDir + "/decam-rfi.yaml");
  EXPECT_EQ(r.name, "DECam RFI (Rev. 2, 2007) with stated assumptions");
  EXPECT_EQ(r.source, "Gutierrez & Stefanik (2008), Sections 3-5, quoting the DECam RFI Rev. 2");
  EXPECT_EQ(r.plane, ReferencePoint::kFocalPlane);

  EXPECT_EQ(r.orientations.provenance.kind, SourceKind::kNote);
  EXPECT_TRUE(r.orientations.provenance.basis.starts_with("Section 3: rotated 0-90 deg"));
  EXPECT_DOUBLE_EQ(r.orientations.range.theta_min, 0);
  EXPECT_DOUBLE_EQ(r.orientations.range.theta_max, 90 * kDeg);
  EXPECT_DOUBLE_EQ(r.orientations.range.gamma_min, 0);
  EXPECT_DOUBLE_EQ(r.orientations.range.gamma_max, 360 * kDeg);
  EXPECT_TRUE(r.orientations.range.full_rotation());

  ASSERT_TRUE(r.tolerances.has_value());
  EXPECT_EQ(r.tolerances->provenance.kind, SourceKind::kRfi);
  EXPECT_TRUE(r.tolerances->provenance.basis.starts_with("RFI Rev. 2 via the note, Section 4"));
  const AxisValues& t = r.tolerances->half_width;
  expect_axis(t[0], 25 * kUm, "x");
  expect_axis(t[1], 25 * kUm, "y");
  expect_axis(t[2], 5 * kUm, "z");
  expect_axis(t[3], 1 * kArcsec, "theta_x");
  expect_axis(t[4], 1 * kArcsec, "theta_y");
  EXPECT_FALSE(t[5].has_value());

  ASSERT_TRUE(r.actuator.has_value());
  EXPECT_EQ(r.actuator->provenance.kind, SourceKind::kAssumption);
  EXPECT_TRUE(r.actuator->provenance.basis.starts_with("step: the note's conclusion"));
  expect_axis(r.actuator->step, 3 * kUm, "step");
  expect_axis(r.actuator->load_rating, 25e3, "load_rating");

  ASSERT_TRUE(r.range_of_motion.has_value());
  EXPECT_EQ(r.range_of_motion->provenance.kind, SourceKind::kAssumption);
  const auto& axes = r.range_of_motion->axes;
  expect_range(axes[0], -5 * kMm, 5 * kMm, "x");
  expect_range(axes[1], -5 * kMm, 5 * kMm, "y");
  expect_range(axes[2], -10 * kMm, 10 * kMm, "z");
  expect_range(axes[3], -400 * kArcsec, 400 * kArcsec, "theta_x");
  expect_range(axes[4], -400 * kArcsec, 400 * kArcsec, "theta_y");
  EXPECT_FALSE(axes[5].has_value());

  ASSERT_TRUE(r.stroke.has_value());
  EXPECT_EQ(r.stroke->provenance.kind, SourceKind::kAssumption);
  EXPECT_TRUE(r.stroke->relative_to_nominal);
  for (int i = 0; i < kLegs; ++i) {
    EXPECT_DOUBLE_EQ(r.stroke->min[i], -15 * kMm) << i;
    EXPECT_DOUBLE_EQ(r.stroke->max[i], 15 * kMm) << i;
  }

  ASSERT_TRUE(r.joint_cone.has_value());
  EXPECT_EQ(r.joint_cone->provenance.kind, SourceKind::kAssumption);
  EXPECT_DOUBLE_EQ(r.joint_cone->half_angle, 3 * kDeg);
  EXPECT_EQ(r.joint_cone->axes, JointAxes::kNominalLeg);

  ASSERT_TRUE(r.clearance.has_value());
  EXPECT_EQ(r.clearance->provenance.kind, SourceKind::kAssumption);
  for (int i = 0; i < kLegs; ++i) EXPECT_DOUBLE_EQ(r.clearance->leg_diameter[i], 100 * kMm) << i;
  EXPECT_DOUBLE_EQ(r.clearance->min_gap, 10 * kMm);

  ASSERT_TRUE(r.conditioning.has_value());
  EXPECT_EQ(r.conditioning->provenance.kind, SourceKind::kAssumption);
  EXPECT_EQ(r.conditioning->max_condition, 50);
  EXPECT_FALSE(r.conditioning->length_scale.has_value());

  ASSERT_TRUE(r.deflection.has_value());
  EXPECT_EQ(r.deflection->provenance.kind, SourceKind::kNote);
  EXPECT_TRUE(r.deflection->provenance.basis.starts_with("Section 5: the deflection exceeds"));
  EXPECT_TRUE(r.deflection->corrected);
  EXPECT_TRUE(none_set(r.deflection->limit));
  EXPECT_EQ(r.deflection->aligned_theta, 0);
  EXPECT_EQ(r.deflection->aligned_gamma, 0);

  ASSERT_TRUE(r.focus_move.has_value());
  EXPECT_EQ(r.focus_move->provenance.kind, SourceKind::kNote);
  EXPECT_DOUBLE_EQ(r.focus_move->distance, 10 * kMm);
  EXPECT_TRUE(none_set(r.focus_move->limit));

  ASSERT_TRUE(r.first_mode.has_value());
  EXPECT_EQ(r.first_mode->provenance.kind, SourceKind::kAssumption);
  EXPECT_DOUBLE_EQ(r.first_mode->min_frequency, 20);
}

TEST(RequirementsShippedTest, EveryShippedFileLoads) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kRequirementsDir)) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    SCOPED_TRACE(entry.path().string());
    try {
      const Requirements r = load_requirements_file(entry.path().string());
      EXPECT_FALSE(r.name.empty());
    } catch (const InputError& e) {
      ADD_FAILURE() << e.what();
    }
  }
  EXPECT_GE(files, 1);
}

// --- Defaults and the forms of every block ---------------------------------------------------

TEST(RequirementsLoaderTest, NameAloneTakesTheDefaults) {
  const Requirements r = load("name: minimal\n");
  EXPECT_EQ(r.name, "minimal");
  EXPECT_EQ(r.source, "");
  EXPECT_EQ(r.plane, ReferencePoint::kFocalPlane);
  EXPECT_EQ(r.orientations.provenance.kind, SourceKind::kNote);
  EXPECT_FALSE(r.orientations.provenance.basis.empty());
  const OrientationRange defaults;
  EXPECT_EQ(r.orientations.range.theta_min, defaults.theta_min);
  EXPECT_EQ(r.orientations.range.theta_max, defaults.theta_max);
  EXPECT_EQ(r.orientations.range.gamma_min, defaults.gamma_min);
  EXPECT_EQ(r.orientations.range.gamma_max, defaults.gamma_max);
  EXPECT_FALSE(r.tolerances.has_value());
  EXPECT_FALSE(r.actuator.has_value());
  EXPECT_FALSE(r.range_of_motion.has_value());
  EXPECT_FALSE(r.stroke.has_value());
  EXPECT_FALSE(r.joint_cone.has_value());
  EXPECT_FALSE(r.clearance.has_value());
  EXPECT_FALSE(r.conditioning.has_value());
  EXPECT_FALSE(r.deflection.has_value());
  EXPECT_FALSE(r.focus_move.has_value());
  EXPECT_FALSE(r.first_mode.has_value());
}

TEST(RequirementsLoaderTest, EveryPlane) {
  EXPECT_EQ(load("name: t\nplane: motion_plate\n").plane, ReferencePoint::kMotionPlate);
  EXPECT_EQ(load("name: t\nplane: centre_of_mass\n").plane, ReferencePoint::kCentreOfMass);
  EXPECT_EQ(load("name: t\nplane: focal_plane\n").plane, ReferencePoint::kFocalPlane);
}

TEST(RequirementsLoaderTest, RangeAxisSymmetricAndAsymmetric) {
  const Requirements r = load(
      "name: t\n"
      "range_of_motion:\n"
      "  source: rfi\n"
      "  basis: \"the RFI\"\n"
      "  x: 5 mm\n"
      "  z: [0 mm, 8 mm]\n"
      "  theta_z: [-2 deg, 1 deg]\n");
  ASSERT_TRUE(r.range_of_motion.has_value());
  EXPECT_EQ(r.range_of_motion->provenance.kind, SourceKind::kRfi);
  EXPECT_EQ(r.range_of_motion->provenance.basis, "the RFI");
  const auto& axes = r.range_of_motion->axes;
  expect_range(axes[0], -5 * kMm, 5 * kMm, "x");
  EXPECT_FALSE(axes[1].has_value());
  expect_range(axes[2], 0, 8 * kMm, "z");
  EXPECT_FALSE(axes[3].has_value());
  EXPECT_FALSE(axes[4].has_value());
  expect_range(axes[5], -2 * kDeg, 1 * kDeg, "theta_z");
}

TEST(RequirementsLoaderTest, EverySourceKind) {
  const auto kind = [](const std::string& source) {
    return load("name: t\nfirst_mode:\n  source: " + source +
                "\n  basis: b\n  min_frequency: 1 Hz\n")
        .first_mode->provenance.kind;
  };
  EXPECT_EQ(kind("rfi"), SourceKind::kRfi);
  EXPECT_EQ(kind("spec"), SourceKind::kSpec);
  EXPECT_EQ(kind("note"), SourceKind::kNote);
  EXPECT_EQ(kind("assumption"), SourceKind::kAssumption);
}

TEST(RequirementsLoaderTest, SourceInAnyCaseAsTheReportsPrintIt) {
  const Requirements r =
      load("name: t\nfirst_mode:\n  source: RFI\n  basis: b\n  min_frequency: 12.5 Hz\n");
  ASSERT_TRUE(r.first_mode.has_value());
  EXPECT_EQ(r.first_mode->provenance.kind, SourceKind::kRfi);
  EXPECT_EQ(std::string(source_kind_name(r.first_mode->provenance.kind)), "RFI");
  EXPECT_EQ(load("name: t\nfirst_mode:\n  source: Assumption\n  basis: b\n  min_frequency: 1 Hz\n")
                .first_mode->provenance.kind,
            SourceKind::kAssumption);
}

TEST(RequirementsErrorTest, EveryBlockSaysItsBasis) {
  EXPECT_EQ(error_of("name: t\nfirst_mode:\n  source: note\n  min_frequency: 12.5 Hz\n"),
            "req.yaml:2:1: first_mode: missing required key 'basis'");
  EXPECT_EQ(
      error_of("name: t\nfirst_mode:\n  source: note\n  basis: \" \"\n  min_frequency: 1 Hz\n"),
      "req.yaml:4:10: first_mode.basis: must not be empty: say where the values come from or "
      "why");
}

TEST(RequirementsLoaderTest, StrokeAsAbsoluteLength) {
  const Requirements r =
      load(kWithRange + "stroke:\n  source: assumption\n  basis: b\n  length: [650 mm, 720 mm]\n");
  ASSERT_TRUE(r.stroke.has_value());
  EXPECT_FALSE(r.stroke->relative_to_nominal);
  for (int i = 0; i < kLegs; ++i) {
    EXPECT_DOUBLE_EQ(r.stroke->min[i], 650 * kMm) << i;
    EXPECT_DOUBLE_EQ(r.stroke->max[i], 720 * kMm) << i;
  }
}

TEST(RequirementsLoaderTest, StrokeAsSixPerLegPairs) {
  const Requirements change = load(kWithRange +
                                   "stroke:\n"
                                   "  source: assumption\n  basis: b\n"
                                   "  change: [[-1 mm, 1 mm], [-2 mm, 2 mm], [-3 mm, 3 mm],\n"
                                   "           [-4 mm, 4 mm], [-5 mm, 5 mm], [0 mm, 6 mm]]\n");
  ASSERT_TRUE(change.stroke.has_value());
  EXPECT_TRUE(change.stroke->relative_to_nominal);
  for (int i = 0; i < kLegs - 1; ++i) {
    EXPECT_DOUBLE_EQ(change.stroke->min[i], -(i + 1) * kMm) << i;
    EXPECT_DOUBLE_EQ(change.stroke->max[i], (i + 1) * kMm) << i;
  }
  EXPECT_EQ(change.stroke->min[5], 0);
  EXPECT_DOUBLE_EQ(change.stroke->max[5], 6 * kMm);

  const Requirements length = load(kWithRange +
                                   "stroke:\n"
                                   "  source: assumption\n  basis: b\n"
                                   "  length:\n"
                                   "    - [650 mm, 720 mm]\n"
                                   "    - [651 mm, 721 mm]\n"
                                   "    - [652 mm, 722 mm]\n"
                                   "    - [653 mm, 723 mm]\n"
                                   "    - [654 mm, 724 mm]\n"
                                   "    - [655 mm, 725 mm]\n");
  ASSERT_TRUE(length.stroke.has_value());
  EXPECT_FALSE(length.stroke->relative_to_nominal);
  for (int i = 0; i < kLegs; ++i) {
    EXPECT_DOUBLE_EQ(length.stroke->min[i], (650 + i) * kMm) << i;
    EXPECT_DOUBLE_EQ(length.stroke->max[i], (720 + i) * kMm) << i;
  }
}

TEST(RequirementsLoaderTest, ClearanceWithSixDiameters) {
  const Requirements r = load(kWithRange +
                              "clearance:\n"
                              "  source: assumption\n  basis: b\n"
                              "  leg_diameter: [90 mm, 91 mm, 92 mm, 93 mm, 94 mm, 95 mm]\n"
                              "  min_gap: 0 mm\n");
  ASSERT_TRUE(r.clearance.has_value());
  for (int i = 0; i < kLegs; ++i)
    EXPECT_DOUBLE_EQ(r.clearance->leg_diameter[i], (90 + i) * kMm) << i;
  EXPECT_EQ(r.clearance->min_gap, 0);
}

TEST(RequirementsLoaderTest, JointConeAxes) {
  const std::string cone =
      kWithRange + "joint_cone:\n  source: assumption\n  basis: b\n  half_angle: 89 deg\n";
  const Requirements by_default = load(cone);
  ASSERT_TRUE(by_default.joint_cone.has_value());
  EXPECT_DOUBLE_EQ(by_default.joint_cone->half_angle, 89 * kDeg);
  EXPECT_EQ(by_default.joint_cone->axes, JointAxes::kNominalLeg);
  const Requirements normal = load(cone + "  axes: plate_normal\n");
  EXPECT_EQ(normal.joint_cone->axes, JointAxes::kPlateNormal);
}

TEST(RequirementsLoaderTest, ConditioningLengthScale) {
  const Requirements r = load(
      "name: t\nconditioning:\n  source: note\n  basis: b\n  max_condition: 1\n  length_scale: 900 "
      "mm\n");
  ASSERT_TRUE(r.conditioning.has_value());
  EXPECT_EQ(r.conditioning->max_condition, 1);
  expect_axis(r.conditioning->length_scale, 900 * kMm, "length_scale");
}

// The actuator step the one-step force needs (and the tolerances the step needs); lines 1-4.
const std::string kWithStep =
    "name: t\ntolerances: {source: rfi, basis: b, x: 25 um}\n"
    "actuator: {source: rfi, basis: b, step: 3 um}\njoint_binding:\n";

TEST(RequirementsLoaderTest, JointBindingAsAForceOrATorqueAtALeverArm) {
  const Requirements force =
      load(kWithStep + "  source: assumption\n  basis: b\n  breakaway_force: 0.3 kN\n");
  ASSERT_TRUE(force.joint_binding.has_value());
  EXPECT_DOUBLE_EQ(force.joint_binding->breakaway_force, 300);
  EXPECT_FALSE(force.joint_binding->torque.has_value());
  const Requirements torque = load(
      kWithStep + "  source: spec\n  basis: b\n  breakaway_torque: 15 N m\n  lever_arm: 50 mm\n");
  EXPECT_DOUBLE_EQ(torque.joint_binding->breakaway_force, 300);
  EXPECT_DOUBLE_EQ(*torque.joint_binding->torque, 15);
  EXPECT_DOUBLE_EQ(*torque.joint_binding->lever_arm, 0.05);
  EXPECT_DOUBLE_EQ(
      load(kWithStep + "  source: spec\n  basis: b\n  breakaway_torque: 15000 N*mm\n  lever_arm: "
                       "50 mm\n")
          .joint_binding->breakaway_force,
      300);
}

TEST(RequirementsErrorTest, JointBindingNeedsOneBreakawayAndTheStep) {
  const std::string head = kWithStep + "  source: spec\n  basis: b\n";
  EXPECT_EQ(error_of(head + "  breakaway_force: 300 N\n  breakaway_torque: 15 N m\n"),
            "req.yaml:8:21: joint_binding.breakaway_torque: give either breakaway_force or "
            "breakaway_torque with its lever_arm, not both");
  EXPECT_EQ(error_of(head + "  breakaway_torque: 15 N m\n"),
            "req.yaml:7:21: joint_binding.breakaway_torque: a breakaway_torque needs its "
            "lever_arm (a length)");
  EXPECT_EQ(error_of(head + "  lever_arm: 5 cm\n"),
            "req.yaml:4:1: joint_binding: a lever_arm needs its breakaway_torque");
  EXPECT_TRUE(Contains(error_of(head + "  breakaway_force: 15 N m\n"),
                       "req.yaml:7:20: joint_binding.breakaway_force: unit 'N m' is a torque, "
                       "not a force"));
  EXPECT_TRUE(Contains(error_of(head + "  breakaway_force: -1 N\n"), "must be positive"));
  EXPECT_EQ(error_of("name: t\njoint_binding: {source: spec, basis: b, breakaway_force: 1 N}\n"),
            "req.yaml:2:1: joint_binding: the one-step force is the actuator step times the "
            "leg stiffness: give actuator.step");
}

TEST(RequirementsLoaderTest, DeflectionWithMaxAndAlignment) {
  const Requirements r = load(
      "name: t\n"
      "deflection:\n"
      "  source: rfi\n  basis: b\n"
      "  max: {x: 25 um, theta_y: 2 arcsec}\n"
      "  aligned_at: [30 deg, 45 deg]\n");
  ASSERT_TRUE(r.deflection.has_value());
  EXPECT_FALSE(r.deflection->corrected);
  const AxisValues& m = r.deflection->limit;
  expect_axis(m[0], 25 * kUm, "x");
  expect_axis(m[4], 2 * kArcsec, "theta_y");
  EXPECT_FALSE(m[1] || m[2] || m[3] || m[5]);
  EXPECT_DOUBLE_EQ(r.deflection->aligned_theta, 30 * kDeg);
  EXPECT_DOUBLE_EQ(r.deflection->aligned_gamma, 45 * kDeg);
}

TEST(RequirementsLoaderTest, CorrectedDeflectionWithACorrectionRange) {
  const Requirements r = load(
      "name: t\n"
      "deflection:\n"
      "  source: note\n  basis: b\n"
      "  corrected: true\n"
      "  max:\n"
      "    z: 1 mm\n");
  ASSERT_TRUE(r.deflection.has_value());
  EXPECT_TRUE(r.deflection->corrected);
  expect_axis(r.deflection->limit[2], 1 * kMm, "z");
}

TEST(RequirementsLoaderTest, FocusMoveWithExplicitMaxNeedsNoTolerances) {
  const Requirements r = load(
      "name: t\n"
      "focus_move:\n"
      "  source: note\n  basis: b\n"
      "  max:\n"
      "    x: 30 um\n"
      "    theta_x: 1.5 arcsec\n");
  ASSERT_TRUE(r.focus_move.has_value());
  EXPECT_DOUBLE_EQ(r.focus_move->distance, 10 * kMm);  // the default
  expect_axis(r.focus_move->limit[0], 30 * kUm, "x");
  expect_axis(r.focus_move->limit[3], 1.5 * kArcsec, "theta_x");
  EXPECT_FALSE(r.focus_move->limit[2].has_value());
  const Requirements moved = load(
      "name: t\ntolerances:\n  source: rfi\n  basis: b\n  z: 5 um\n"
      "focus_move:\n  source: note\n  basis: b\n  distance: 2 mm\n");
  EXPECT_DOUBLE_EQ(moved.focus_move->distance, 2 * kMm);
  EXPECT_TRUE(none_set(moved.focus_move->limit));
}

TEST(RequirementsLoaderTest, ActuatorLoadRatingAloneNeedsNoTolerances) {
  const Requirements r =
      load("name: t\nactuator:\n  source: assumption\n  basis: b\n  load_rating: 4 kN\n");
  ASSERT_TRUE(r.actuator.has_value());
  EXPECT_FALSE(r.actuator->step.has_value());
  expect_axis(r.actuator->load_rating, 4e3, "load_rating");
}

TEST(RequirementsLoaderTest, RestrictedOrientations) {
  const Requirements r = load(
      "name: t\n"
      "orientations:\n"
      "  source: assumption\n"
      "  basis: \"a low-elevation limit\"\n"
      "  zenith_angle: [10 deg, 60 deg]\n"
      "  rotation: [-90 deg, 90 deg]\n");
  EXPECT_EQ(r.orientations.provenance.kind, SourceKind::kAssumption);
  EXPECT_EQ(r.orientations.provenance.basis, "a low-elevation limit");
  EXPECT_DOUBLE_EQ(r.orientations.range.theta_min, 10 * kDeg);
  EXPECT_DOUBLE_EQ(r.orientations.range.theta_max, 60 * kDeg);
  EXPECT_DOUBLE_EQ(r.orientations.range.gamma_min, -90 * kDeg);
  EXPECT_DOUBLE_EQ(r.orientations.range.gamma_max, 90 * kDeg);
  EXPECT_FALSE(r.orientations.range.full_rotation());

  // The limits themselves are allowed; one key alone keeps the other's default.
  const Requirements edge = load(
      "name: t\norientations:\n  source: note\n  basis: b\n  zenith_angle: [0 deg, 180 deg]\n");
  EXPECT_DOUBLE_EQ(edge.orientations.range.theta_max, 180 * kDeg);
  EXPECT_DOUBLE_EQ(edge.orientations.range.gamma_max, 360 * kDeg);
  const Requirements turn =
      load("name: t\norientations:\n  source: note\n  basis: b\n  rotation: [-180 deg, 180 deg]\n");
  EXPECT_TRUE(turn.orientations.range.full_rotation());
  EXPECT_DOUBLE_EQ(turn.orientations.range.theta_max, 90 * kDeg);
}

// --- Bad input: the place and the message ----------------------------------------------------

TEST(RequirementsErrorTest, MissingName) {
  EXPECT_EQ(error_of("plane: focal_plane\n"), "req.yaml:1:1: missing required key 'name'");
  EXPECT_EQ(error_of("name: \"\"\n"), "req.yaml:1:7: name: must not be empty");
}

TEST(RequirementsErrorTest, MissingSource) {
  EXPECT_EQ(error_of("name: t\ntolerances:\n  x: 25 um\n"),
            "req.yaml:2:1: tolerances: missing required key 'source'");
}

TEST(RequirementsErrorTest, UnknownSourceKind) {
  EXPECT_EQ(
      error_of("name: t\ntolerances:\n  source: guess\n  basis: b\n  x: 25 um\n"),
      "req.yaml:3:11: tolerances.source: unknown source 'guess' (rfi, spec, note, assumption)");
}

TEST(RequirementsErrorTest, UnknownTopLevelKeyWithDidYouMean) {
  EXPECT_TRUE(Contains(error_of("name: t\ntolerance:\n  source: rfi\n  basis: b\n  x: 25 um\n"),
                       "req.yaml:2:1: tolerance: unknown key, did you mean 'tolerances'? (known "
                       "keys: name, source, plane, orientations, tolerances, actuator, "));
}

TEST(RequirementsErrorTest, UnknownKeyInsideABlock) {
  EXPECT_TRUE(Contains(
      error_of("name: t\nfirst_mode:\n  source: note\n  basis: b\n  min_frequncy: 20 Hz\n"),
      "req.yaml:5:3: first_mode.min_frequncy: unknown key, did you mean 'min_frequency'?"));
  const std::string far = error_of(kWithRange +
                                   "clearance:\n"
                                   "  source: assumption\n  basis: b\n"
                                   "  leg_diameter: 90 mm\n"
                                   "  min_gap: 10 mm\n"
                                   "  colour: red\n");
  EXPECT_EQ(
      far,
      "req.yaml:11:3: clearance.colour: unknown key (known keys: source, basis, leg_diameter, "
      "min_gap)");
  // The axis mappings of deflection and focus_move have no source or basis.
  EXPECT_TRUE(Contains(
      error_of("name: t\ndeflection:\n  source: note\n  basis: b\n  max:\n    source: rfi\n"),
      "req.yaml:6:5: deflection.max.source: unknown key (known keys: x, y, z, "));
}

TEST(RequirementsErrorTest, LengthWithoutUnit) {
  EXPECT_TRUE(Contains(error_of("name: t\ntolerances:\n  source: rfi\n  basis: b\n  x: 25\n"),
                       "req.yaml:5:6: tolerances.x: missing unit: expected a length such as "));
}

TEST(RequirementsErrorTest, WrongDimension) {
  EXPECT_TRUE(Contains(error_of("name: t\n"
                                "tolerances:\n"
                                "  source: rfi\n  basis: b\n"
                                "  x: 25 um\n"
                                "actuator:\n"
                                "  source: assumption\n  basis: b\n"
                                "  step: 3 deg\n"),
                       "req.yaml:9:9: actuator.step: unit 'deg' is an angle, not a length"));
  EXPECT_TRUE(
      Contains(error_of("name: t\ntolerances:\n  source: rfi\n  basis: b\n  theta_x: 1 um\n"),
               "req.yaml:5:12: tolerances.theta_x: unit 'um' is a length, not an angle"));
  EXPECT_TRUE(Contains(
      error_of("name: t\nconditioning:\n  source: note\n  basis: b\n  max_condition: 50 mm\n"),
      "req.yaml:5:18: conditioning.max_condition: unit 'mm' is a length, not a bare number"));
}

TEST(RequirementsErrorTest, NotFinite) {
  EXPECT_EQ(error_of("name: t\ntolerances:\n  source: rfi\n  basis: b\n  x: nan um\n"),
            "req.yaml:5:6: tolerances.x: value is not finite: 'nan'");
  EXPECT_EQ(error_of("name: t\ntolerances:\n  source: rfi\n  basis: b\n  theta_x: inf arcsec\n"),
            "req.yaml:5:12: tolerances.theta_x: value is not finite: 'inf'");
  EXPECT_TRUE(Contains(
      error_of("name: t\nconditioning:\n  source: note\n  basis: b\n  max_condition: nan\n"),
      "req.yaml:5:18: conditioning.max_condition: value is not finite"));
  EXPECT_TRUE(Contains(
      error_of("name: t\nfirst_mode:\n  source: note\n  basis: b\n  min_frequency: .inf\n"),
      "req.yaml:5:18: first_mode.min_frequency: "));
}

TEST(RequirementsErrorTest, NegativeOrZeroTolerance) {
  EXPECT_EQ(error_of("name: t\ntolerances:\n  source: rfi\n  basis: b\n  z: -5 um\n"),
            "req.yaml:5:6: tolerances.z: must be positive, got '-5 um'");
  EXPECT_EQ(error_of("name: t\ntolerances:\n  source: rfi\n  basis: b\n  z: 0 um\n"),
            "req.yaml:5:6: tolerances.z: must be positive, got '0 um'");
}

TEST(RequirementsErrorTest, TolerancesWithoutAnAxis) {
  // Else the actuator step and a focus move without max would check nothing.
  EXPECT_EQ(error_of("name: t\ntolerances:\n  source: rfi\n  basis: b\n"),
            "req.yaml:2:1: tolerances: give the tolerance of at least one axis (x, y, z, theta_x, "
            "theta_y, theta_z)");
}

TEST(RequirementsErrorTest, RangeNotContainingZero) {
  EXPECT_EQ(
      error_of("name: t\nrange_of_motion:\n  source: assumption\n  basis: b\n  x: [5 mm, 10 mm]\n"),
      "req.yaml:5:6: range_of_motion.x: the range must contain 0 (the nominal pose), got "
      "'5 mm' to '10 mm'");
}

TEST(RequirementsErrorTest, RangeMinAboveMax) {
  EXPECT_EQ(
      error_of("name: t\nrange_of_motion:\n  source: assumption\n  basis: b\n  z: [5 mm, -5 mm]\n"),
      "req.yaml:5:6: range_of_motion.z: expected min < max, got '5 mm' and '-5 mm'");
}

TEST(RequirementsErrorTest, RangeWithoutAnAxis) {
  EXPECT_TRUE(Contains(error_of("name: t\nrange_of_motion:\n  source: assumption\n  basis: b\n"),
                       "req.yaml:2:1: range_of_motion: give the range of at least one axis"));
}

TEST(RequirementsErrorTest, RangeEntryOfTheWrongCount) {
  EXPECT_EQ(error_of("name: t\nrange_of_motion:\n  source: assumption\n  basis: b\n  y: [-1 mm, 0 "
                     "mm, 1 mm]\n"),
            "req.yaml:5:6: range_of_motion.y: expected 2 values [min, max], got 3");
}

TEST(RequirementsErrorTest, StrokeWithChangeAndLength) {
  EXPECT_EQ(error_of(kWithRange + "stroke:\n"
                                  "  source: assumption\n  basis: b\n"
                                  "  change: [-15 mm, 15 mm]\n"
                                  "  length: [650 mm, 720 mm]\n"),
            "req.yaml:10:11: stroke.length: give either change (about the nominal lengths) or "
            "length, not both");
}

TEST(RequirementsErrorTest, StrokeWithNeitherChangeNorLength) {
  EXPECT_EQ(error_of(kWithRange + "stroke:\n  source: assumption\n  basis: b\n"),
            "req.yaml:6:1: stroke: missing required key 'change' (or length)");
}

TEST(RequirementsErrorTest, StrokeChangeNotContainingZero) {
  EXPECT_EQ(
      error_of(kWithRange + "stroke:\n  source: assumption\n  basis: b\n  change: [1 mm, 5 mm]\n"),
      "req.yaml:9:11: stroke.change: the change must contain 0 (the nominal length)");
}

TEST(RequirementsErrorTest, StrokeLengthNotPositive) {
  EXPECT_EQ(
      error_of(kWithRange + "stroke:\n  source: assumption\n  basis: b\n  length: [-1 mm, 5 mm]\n"),
      "req.yaml:9:11: stroke.length: leg lengths must be positive");
}

TEST(RequirementsErrorTest, StrokePerLegPairIsPlaced) {
  EXPECT_EQ(error_of(kWithRange + "stroke:\n"
                                  "  source: assumption\n  basis: b\n"
                                  "  change:\n"
                                  "    - [-1 mm, 1 mm]\n"
                                  "    - [-1 mm, 1 mm]\n"
                                  "    - [-1 mm, 1 mm]\n"
                                  "    - [-1 mm, 1 mm]\n"
                                  "    - [-1 mm, 1 mm]\n"
                                  "    - [2 mm, 1 mm]\n"),
            "req.yaml:15:7: stroke.change[6]: expected min < max, got '2 mm' and '1 mm'");
}

TEST(RequirementsErrorTest, BlocksCheckedOverTheRangeNeedIt) {
  EXPECT_EQ(
      error_of("name: t\nstroke:\n  source: assumption\n  basis: b\n  change: [-15 mm, 15 mm]\n"),
      "req.yaml:2:1: stroke: is checked over the range of motion: add a 'range_of_motion' "
      "block");
  EXPECT_TRUE(Contains(
      error_of("name: t\njoint_cone:\n  source: assumption\n  basis: b\n  half_angle: 3 deg\n"),
      "req.yaml:2:1: joint_cone: is checked over the range of motion"));
  EXPECT_TRUE(Contains(error_of("name: t\nclearance:\n  source: assumption\n  basis: b\n  "
                                "leg_diameter: 90 mm\n  min_gap: 1 mm\n"),
                       "req.yaml:2:1: clearance: is checked over the range of motion"));
}

TEST(RequirementsErrorTest, JointConeOfNinetyDegrees) {
  EXPECT_EQ(error_of(kWithRange +
                     "joint_cone:\n  source: assumption\n  basis: b\n  half_angle: 90 deg\n"),
            "req.yaml:9:15: joint_cone.half_angle: a joint cone half-angle must be less than 90 "
            "deg");
}

TEST(RequirementsErrorTest, UnknownJointAxes) {
  EXPECT_EQ(
      error_of(
          kWithRange +
          "joint_cone:\n  source: assumption\n  basis: b\n  half_angle: 3 deg\n  axes: normal\n"),
      "req.yaml:10:9: joint_cone.axes: unknown joint axes 'normal' (nominal_leg, "
      "plate_normal)");
}

TEST(RequirementsErrorTest, ConditionBelowOne) {
  EXPECT_EQ(
      error_of("name: t\nconditioning:\n  source: assumption\n  basis: b\n  max_condition: 0.5\n"),
      "req.yaml:5:18: conditioning.max_condition: a condition number is at least 1, got "
      "'0.5'");
}

TEST(RequirementsErrorTest, DeflectionWithoutMaxNotCorrected) {
  const std::string expected =
      "req.yaml:2:1: deflection: missing required key 'max' (or corrected: true, when an active "
      "loop corrects the deflection)";
  EXPECT_EQ(error_of("name: t\ndeflection:\n  source: note\n  basis: b\n"), expected);
  EXPECT_EQ(error_of("name: t\ndeflection:\n  source: note\n  basis: b\n  corrected: false\n"),
            expected);
}

TEST(RequirementsErrorTest, CorrectedDeflectionWithoutMaxNeedsTheRange) {
  // The correction is then checked within the range of motion: without it, nothing would be.
  EXPECT_EQ(error_of("name: t\ndeflection:\n  source: note\n  basis: b\n  corrected: true\n"),
            "req.yaml:2:1: deflection: a corrected deflection without 'max' is checked within the "
            "range of motion: add a 'range_of_motion' block (or 'max')");
  EXPECT_NO_THROW(
      load(kWithRange + "deflection:\n  source: note\n  basis: b\n  corrected: true\n"));
}

TEST(RequirementsErrorTest, DeflectionLimitMappingWithoutAnAxis) {
  EXPECT_TRUE(Contains(error_of("name: t\ndeflection:\n  source: note\n  basis: b\n  max: {}\n"),
                       "req.yaml:5:3: deflection.max: give a limit for at least one axis"));
}

TEST(RequirementsErrorTest, FocusMoveWithoutMaxOrTolerances) {
  EXPECT_EQ(error_of("name: t\nfocus_move:\n  source: note\n  basis: b\n  distance: 10 mm\n"),
            "req.yaml:2:1: focus_move: missing required key 'max' (there are no tolerances to "
            "default to)");
}

TEST(RequirementsErrorTest, ActuatorStepWithoutTolerances) {
  EXPECT_EQ(error_of("name: t\nactuator:\n  source: assumption\n  basis: b\n  step: 3 um\n"),
            "req.yaml:2:1: actuator: the actuator step is checked against the tolerances: add a "
            "'tolerances' block");
}

TEST(RequirementsErrorTest, ActuatorWithNeitherStepNorRating) {
  EXPECT_EQ(error_of("name: t\nactuator:\n  source: assumption\n  basis: b\n"),
            "req.yaml:2:1: actuator: missing required key 'step' (or load_rating)");
}

TEST(RequirementsErrorTest, OrientationsWithNeitherRange) {
  EXPECT_EQ(error_of("name: t\norientations:\n  source: note\n  basis: b\n"),
            "req.yaml:2:1: orientations: give zenith_angle, rotation or both (or leave the block "
            "out)");
}

TEST(RequirementsErrorTest, AlignedAtOutOfBounds) {
  EXPECT_EQ(error_of("name: t\ndeflection:\n  source: note\n  basis: b\n  max: {x: 1 mm}\n"
                     "  aligned_at: [190 deg, 0 deg]\n"),
            "req.yaml:6:15: deflection.aligned_at: the zenith angle theta must lie in [0 deg, "
            "180 deg]");
}

TEST(RequirementsErrorTest, OrientationsOutOfBounds) {
  EXPECT_EQ(
      error_of(
          "name: t\norientations:\n  source: note\n  basis: b\n  zenith_angle: [0 deg, 200 deg]\n"),
      "req.yaml:5:17: orientations.zenith_angle: the zenith angle must lie in [0 deg, 180 "
      "deg]");
  EXPECT_EQ(
      error_of(
          "name: t\norientations:\n  source: note\n  basis: b\n  rotation: [0 deg, 361 deg]\n"),
      "req.yaml:5:13: orientations.rotation: the rotation range must not exceed 360 deg");
}

TEST(RequirementsErrorTest, EmptyFile) {
  const std::string expected =
      "req.yaml: the requirement set is empty: expected a mapping with the keys name, source, "
      "plane, orientations, ";
  EXPECT_TRUE(Contains(error_of(""), expected));
  EXPECT_TRUE(Contains(error_of("# nothing here\n"), expected));
}

TEST(RequirementsErrorTest, SecondDocument) {
  EXPECT_EQ(error_of("name: t\n---\nname: u\n"),
            "req.yaml:3:1: a second YAML document: a requirement set file holds one");
  EXPECT_NO_THROW(load("name: t\n---\n"));  // an empty second document is nothing
}

TEST(RequirementsErrorTest, YamlSyntaxError) {
  EXPECT_TRUE(Contains(error_of("name: t\ntolerances:\n  source: rfi\n  basis: b\n  x: [25 um\n"),
                       "req.yaml:6:1: YAML syntax error: "));
}

TEST(RequirementsErrorTest, DuplicateKey) {
  EXPECT_EQ(error_of("name: t\ntolerances:\n  source: rfi\n  basis: b\n  x: 25 um\n  x: 30 um\n"),
            "req.yaml:6:3: tolerances.x: duplicate key (first given at line 5)");
}

TEST(RequirementsErrorTest, SequenceOrScalarWhereAMappingIsExpected) {
  EXPECT_EQ(error_of("name: t\ntolerances: [25 um, 5 um]\n"),
            "req.yaml:2:13: tolerances: expected a mapping, got a sequence");
  EXPECT_EQ(error_of("name: t\ndeflection: corrected\n"),
            "req.yaml:2:13: deflection: expected a mapping, got 'corrected'");
  EXPECT_EQ(error_of("name: t\nfirst_mode:\n"),
            "req.yaml:2:1: first_mode: expected a mapping, got nothing");
  EXPECT_EQ(error_of("name: t\nfocus_move:\n  source: note\n  basis: b\n  max: [25 um]\n"),
            "req.yaml:5:8: focus_move.max: expected a mapping, got a sequence");
  EXPECT_EQ(error_of("- name: t\n"),
            "req.yaml:1:1: expected a mapping with the keys name, source, plane, orientations, "
            "tolerances, actuator, range_of_motion, stroke, joint_cone, clearance, conditioning, "
            "deflection, focus_move, first_mode, joint_binding, got a sequence");
}

TEST(RequirementsErrorTest, UnknownPlane) {
  EXPECT_EQ(error_of("name: t\nplane: focal\n"),
            "req.yaml:2:8: plane: unknown plane 'focal' (motion_plate, centre_of_mass, "
            "focal_plane)");
}

TEST(RequirementsErrorTest, FiveLegDiameters) {
  EXPECT_EQ(error_of(kWithRange + "clearance:\n"
                                  "  source: assumption\n  basis: b\n"
                                  "  leg_diameter: [90 mm, 90 mm, 90 mm, 90 mm, 90 mm]\n"
                                  "  min_gap: 10 mm\n"),
            "req.yaml:9:17: clearance.leg_diameter: expected 6 diameters, one per leg, got 5");
}

TEST(RequirementsErrorTest, NegativeGap) {
  EXPECT_EQ(error_of(kWithRange + "clearance:\n  source: assumption\n  basis: b\n  leg_diameter: "
                                  "90 mm\n  min_gap: -1 mm\n"),
            "req.yaml:10:12: clearance.min_gap: must not be negative, got '-1 mm'");
}

TEST(RequirementsErrorTest, CorrectedThatIsNotABool) {
  EXPECT_EQ(error_of("name: t\ndeflection:\n  source: note\n  basis: b\n  corrected: maybe\n"),
            "req.yaml:5:14: deflection.corrected: expected true or false, got 'maybe'");
}

// --- Files on disk ---------------------------------------------------------------------------

TEST(RequirementsFileTest, MissingFile) {
  const std::string path = ::testing::TempDir() + "no-such-requirements.yaml";
  try {
    load_requirements_file(path);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": cannot open: No such file or directory");
  }
}

TEST(RequirementsFileTest, DirectoryIsNotARequirementSet) {
  try {
    load_requirements_file(kRequirementsDir);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), kRequirementsDir + ": not a regular file (a directory)");
  }
}

TEST(RequirementsFileTest, MessagesNameTheFileAsGiven) {
  const std::string path = ::testing::TempDir() + "requirements-bad-plane.yaml";
  {
    std::ofstream out(path);
    out << "name: t\nplane: focal\n";
  }
  try {
    load_requirements_file(path);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_TRUE(Contains(e.what(), path + ":2:8: plane: unknown plane 'focal'"));
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace hexapod::io::requirements_loader_test
