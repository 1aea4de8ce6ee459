// Tests of io/problem_loader.hpp: the shipped problem files and every form of the format load to
// exactly the ProblemSpec they state (SI), and every bad input is reported at its file, line,
// column and key path, with the design or requirement set named where the data is missing.
#include "hexapod/io/problem_loader.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "hexapod/core/units.hpp"
#include "hexapod/io/input_error.hpp"
#include "hexapod/io/input_limits.hpp"

namespace hexapod::io::problem_loader_test {
namespace {

namespace fs = std::filesystem;

constexpr double kDeg = units::kDeg;
constexpr double kMm = units::kMm;
constexpr double kUm = units::kUm;

const std::string kSourceDir = HEXAPOD_SOURCE_DIR;
const std::string kConfigs = kSourceDir + "/configs";
const std::string kProblems = kSourceDir + "/problems";

::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "'\ndoes not contain\n'" << part << "'";
}

LoadedProblem load(const std::string& yaml, const std::string& base_dir = kConfigs) {
  return load_problem_text(yaml, "p.yaml", base_dir);
}

// The message of the InputError that loading `yaml` (as "p.yaml") throws.
std::string error_of(const std::string& yaml, const std::string& base_dir = kConfigs) {
  try {
    load(yaml, base_dir);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for\n" << yaml;
  return "";
}

// Lines 1-3: the shipped start design and requirement set, relative to configs/.
const std::string kHead =
    "name: t\n"
    "design: decam-configuration-2.yaml\n"
    "requirements: requirements/decam-rfi.yaml\n";
// Lines 4-5.
const std::string kVariables =
    "variables:\n"
    "  motion_ring_radius: [450 mm, 700 mm]\n";
// Lines 6-7.
const std::string kObjective =
    "objective:\n"
    "  minimize: max_force_per_weight\n";
// Lines 1-7; a block added after it starts on line 8.
const std::string kBase = kHead + kVariables + kObjective;

// A fresh directory for design and requirement files, removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    path_ = fs::path(::testing::TempDir()) /
            ("problem-loader-" +
             std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  std::string file(const std::string& name) const { return (path_ / name).string(); }

  // Writes `name` and returns its path.
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(file(name), std::ios::binary) << text;
    return file(name);
  }

 private:
  fs::path path_;
};

// Configuration 2's rings without payload or legs.
const std::string kRings =
    "name: d\n"
    "geometry:\n"
    "  type: rings\n"
    "  motion_ring_radius: 612.5 mm\n"
    "  fixed_ring_radius: 715.0 mm\n"
    "  plate_separation: 697 mm\n"
    "  joint_plane_separation: 500 mm\n"
    "  motion_ring_angles: [10 deg, 110 deg, 130 deg, 230 deg, 250 deg, 350 deg]\n"
    "  fixed_ring_angles: [50 deg, 70 deg, 170 deg, 190 deg, 290 deg, 310 deg]\n"
    "  cm_above_motion_plate: 100 mm\n"
    "  focal_plane_above_cm: 578 mm\n";
const std::string kPayload =
    "payload:\n"
    "  mass: 3000 kg\n"
    "  cylinder: {diameter: 1.2 m, length: 1.5 m}\n";
const std::string kLegsBlock =
    "legs:\n"
    "  modulus: 200 GPa\n"
    "  diameter: 1 in\n";

// The head of a problem (lines 1-3) on the given design and requirement files.
std::string head(const std::string& design, const std::string& requirements) {
  return "name: t\ndesign: " + design + "\nrequirements: " + requirements + "\n";
}

std::string shipped_requirements() { return kConfigs + "/requirements/decam-rfi.yaml"; }

void expect_bound(const VariableBound& b, int index, double lower, double upper) {
  EXPECT_EQ(b.index, index);
  EXPECT_DOUBLE_EQ(b.lower, lower) << index;
  EXPECT_DOUBLE_EQ(b.upper, upper) << index;
}

void expect_default_solver(const SolverOptions& s) {
  const SolverOptions defaults;
  EXPECT_EQ(s.algorithm, defaults.algorithm);
  EXPECT_EQ(s.polish, defaults.polish);
  EXPECT_EQ(s.tolerance, defaults.tolerance);
  EXPECT_EQ(s.constraint_tolerance, defaults.constraint_tolerance);
  EXPECT_EQ(s.max_evaluations, defaults.max_evaluations);
  EXPECT_EQ(s.starts, defaults.starts);
  EXPECT_EQ(s.seed, defaults.seed);
  EXPECT_EQ(s.threads, defaults.threads);
}

// The symmetric variables of the shipped DECam problems, with their SI bounds.
void expect_decam_variables(const ProblemSpec& spec) {
  EXPECT_EQ(spec.parametrization, Parametrization::kSymmetric);
  ASSERT_EQ(spec.variables.size(), 5u);
  expect_bound(spec.variables[0], 0, 450 * kMm, 700 * kMm);
  expect_bound(spec.variables[1], 1, 500 * kMm, 760 * kMm);
  expect_bound(spec.variables[2], 3, 350 * kMm, 650 * kMm);
  expect_bound(spec.variables[3], 4, 3 * kDeg, 30 * kDeg);
  expect_bound(spec.variables[4], 5, 3 * kDeg, 30 * kDeg);
}

using enum ConstraintFamily;

// --- The shipped problem files ---------------------------------------------------------------

TEST(ProblemShippedTest, EveryShippedFileLoads) {
  int files = 0;
  for (const auto& entry : fs::directory_iterator(kProblems)) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    SCOPED_TRACE(entry.path().string());
    try {
      const LoadedProblem p = load_problem_file(entry.path().string());
      EXPECT_FALSE(p.spec.name.empty());
      EXPECT_FALSE(p.spec.variables.empty());
      EXPECT_FALSE(p.spec.objective.terms.empty());
      EXPECT_EQ(p.start_values, values_of_design(p.spec.parametrization, p.design));
    } catch (const InputError& e) {
      ADD_FAILURE() << e.what();
    }
  }
  EXPECT_GE(files, 4);
}

TEST(ProblemShippedTest, DecamMinForce) {
  const std::string path = kProblems + "/decam-min-force.yaml";
  const LoadedProblem p = load_problem_file(path);
  EXPECT_EQ(p.path, path);
  EXPECT_EQ(p.design_path, kSourceDir + "/configs/decam-configuration-2.yaml");  // normalized
  EXPECT_EQ(p.requirements_path, kSourceDir + "/configs/requirements/decam-rfi.yaml");
  EXPECT_EQ(p.design.name, "DECam configuration 2");
  EXPECT_EQ(p.requirements.name, "DECam RFI (Rev. 2, 2007) with stated assumptions");
  EXPECT_EQ(p.spec.name, "DECam: the smallest largest actuator load");
  EXPECT_TRUE(p.spec.description.starts_with("Configuration 2 as the start;"));
  expect_decam_variables(p.spec);
  EXPECT_FALSE(p.spec.objective.maximize);
  ASSERT_EQ(p.spec.objective.terms.size(), 1u);
  EXPECT_EQ(p.spec.objective.terms[0].metric, Metric::kMaxForcePerWeight);
  EXPECT_EQ(p.spec.objective.terms[0].weight, 1);
  EXPECT_EQ(p.spec.constraints,
            (std::vector<ConstraintChoice>{kResolution, kLoad, kStroke, kJointAngle, kClearance,
                                           kConditioning, kFirstMode}));
  EXPECT_TRUE(p.spec.metric_bounds.empty());
  EXPECT_FALSE(p.spec.pareto.has_value());
  EXPECT_EQ(p.solver.algorithm, Algorithm::kSlsqp);
  EXPECT_EQ(p.solver.starts, 1);
  ASSERT_EQ(p.start_values.size(), 10u);
  EXPECT_DOUBLE_EQ(p.start_values[0], 612.5 * kMm);
  EXPECT_DOUBLE_EQ(p.start_values[1], 715 * kMm);
  EXPECT_DOUBLE_EQ(p.start_values[2], 697 * kMm);
  EXPECT_DOUBLE_EQ(p.start_values[3], 500 * kMm);
  EXPECT_DOUBLE_EQ(p.start_values[4], 10 * kDeg);
  EXPECT_DOUBLE_EQ(p.start_values[5], 10 * kDeg);
  EXPECT_DOUBLE_EQ(p.start_values[6], 60 * kDeg);
}

TEST(ProblemShippedTest, DecamMaxStep) {
  const LoadedProblem p = load_problem_file(kProblems + "/decam-max-step.yaml");
  expect_decam_variables(p.spec);
  EXPECT_TRUE(p.spec.objective.maximize);
  ASSERT_EQ(p.spec.objective.terms.size(), 1u);
  EXPECT_EQ(p.spec.objective.terms[0].metric, Metric::kAllowedStep);
  EXPECT_EQ(p.spec.constraints,
            (std::vector<ConstraintChoice>{kLoad, kStroke, kJointAngle, kClearance, kConditioning,
                                           kFirstMode}));
  EXPECT_TRUE(p.spec.metric_bounds.empty());
  EXPECT_FALSE(p.spec.pareto.has_value());
}

TEST(ProblemShippedTest, DecamMaxFirstMode) {
  const LoadedProblem p = load_problem_file(kProblems + "/decam-max-first-mode.yaml");
  expect_decam_variables(p.spec);
  EXPECT_TRUE(p.spec.objective.maximize);
  ASSERT_EQ(p.spec.objective.terms.size(), 1u);
  EXPECT_EQ(p.spec.objective.terms[0].metric, Metric::kFirstMode);
  EXPECT_EQ(p.spec.constraints,
            (std::vector<ConstraintChoice>{kResolution, kLoad, kStroke, kJointAngle, kClearance,
                                           kConditioning}));
  ASSERT_EQ(p.spec.metric_bounds.size(), 1u);
  EXPECT_EQ(p.spec.metric_bounds[0].metric, Metric::kMaxForcePerWeight);
  EXPECT_FALSE(p.spec.metric_bounds[0].min.has_value());
  EXPECT_EQ(p.spec.metric_bounds[0].max, 0.6);
}

TEST(ProblemShippedTest, DecamParetoStepMode) {
  const LoadedProblem p = load_problem_file(kProblems + "/decam-pareto-step-mode.yaml");
  expect_decam_variables(p.spec);
  EXPECT_TRUE(p.spec.objective.maximize);
  EXPECT_EQ(p.spec.objective.terms[0].metric, Metric::kAllowedStep);
  ASSERT_TRUE(p.spec.pareto.has_value());
  EXPECT_EQ(p.spec.pareto->metric, Metric::kFirstMode);
  EXPECT_EQ(p.spec.pareto->from, 25);
  EXPECT_EQ(p.spec.pareto->to, 45);
  EXPECT_EQ(p.spec.pareto->points, 6);
}

TEST(ProblemShippedTest, DecamMinDeflection) {
  const LoadedProblem p = load_problem_file(kProblems + "/decam-min-deflection.yaml");
  expect_decam_variables(p.spec);
  EXPECT_FALSE(p.spec.objective.maximize);
  ASSERT_EQ(p.spec.objective.terms.size(), 1u);
  EXPECT_EQ(p.spec.objective.terms[0].metric, Metric::kMaxDeflection);
  EXPECT_EQ(p.spec.deflection.axes, DeflectionAxes::kLateral);
  EXPECT_FALSE(p.spec.deflection.absolute);
  EXPECT_EQ(p.spec.constraints,
            (std::vector<ConstraintChoice>{kResolution, kLoad, kStroke, kJointAngle, kClearance,
                                           kConditioning, kFirstMode, kCorrection, kFocusMove}));
}

TEST(ProblemShippedTest, DecamParetoDeflectionForce) {
  const LoadedProblem p = load_problem_file(kProblems + "/decam-pareto-deflection-force.yaml");
  expect_decam_variables(p.spec);
  EXPECT_EQ(p.spec.objective.terms[0].metric, Metric::kMaxForcePerWeight);
  ASSERT_TRUE(p.spec.pareto.has_value());
  EXPECT_EQ(p.spec.pareto->metric, Metric::kMaxDeflection);
  EXPECT_DOUBLE_EQ(p.spec.pareto->from, 125 * kUm);
  EXPECT_DOUBLE_EQ(p.spec.pareto->to, 102 * kUm);
  EXPECT_EQ(p.solver.algorithm, Algorithm::kIpopt);
}

// --- The deflection measure -------------------------------------------------------------------

// kBase with max_deflection minimized; `measure` (from line 8) and `rest` after it.
std::string measured(const std::string& measure, const std::string& rest = "") {
  return kHead + kVariables + "objective:\n  minimize: max_deflection\n" + measure + rest;
}

TEST(ProblemLoaderTest, DeflectionMeasureForms) {
  EXPECT_EQ(load(measured("")).spec.deflection.axes, DeflectionAxes::kLateral);
  const DeflectionMeasure tilt =
      load(measured("deflection_measure: {axes: tilt, absolute: true}\n")).spec.deflection;
  EXPECT_EQ(tilt.axes, DeflectionAxes::kTilt);
  EXPECT_TRUE(tilt.absolute);
  EXPECT_TRUE(tilt.rotational());
  const DeflectionMeasure z = load(measured("deflection_measure: {axes: z}\n")).spec.deflection;
  EXPECT_EQ(z.axes, DeflectionAxes::kWeighted);
  EXPECT_EQ(z.weights, (std::array<double, 6>{0, 0, 1, 0, 0, 0}));
  const DeflectionMeasure weighted =
      load(measured("deflection_measure: {axes: {theta_x: 1, theta_z: 0.5}}\n")).spec.deflection;
  EXPECT_EQ(weighted.weights, (std::array<double, 6>{0, 0, 0, 1, 0, 0.5}));
  EXPECT_TRUE(weighted.rotational());
  // A bound on a rotational measure is an angle.
  const LoadedProblem bounded =
      load(kHead + kVariables + kObjective + "deflection_measure: {axes: tilt}\n" +
           "constraints: [{metric: max_deflection, max: 10 arcsec}]\n");
  EXPECT_DOUBLE_EQ(*bounded.spec.metric_bounds[0].max, 10 * units::kArcsec);
}

TEST(ProblemLoaderErrorTest, BadDeflectionMeasure) {
  EXPECT_EQ(error_of(measured("deflection_measure: {axes: lateal}\n")),
            "p.yaml:8:28: deflection_measure.axes: unknown deflection axes 'lateal', did you mean "
            "'lateral'? (lateral, tilt, an axis or {axis: weight}: lateral, tilt, x, y, z, "
            "theta_x, theta_y, theta_z)");
  EXPECT_EQ(error_of(measured("deflection_measure: {axes: {x: 1, theta_y: 1}}\n")),
            "p.yaml:8:22: deflection_measure.axes: the weights mix translations (x, y, z) and "
            "rotations (theta_x, theta_y, theta_z), whose deflections have different units: "
            "weight one kind");
  EXPECT_EQ(error_of(measured("deflection_measure: {axes: {x: -1}}\n")),
            "p.yaml:8:32: deflection_measure.axes.x: a weight must be positive, got '-1'");
  EXPECT_EQ(error_of(measured("deflection_measure: {axes: {ex: 1}}\n")),
            "p.yaml:8:29: deflection_measure.axes.ex: unknown axis 'ex' (axes: x, y, z, theta_x, "
            "theta_y, theta_z)");
  EXPECT_EQ(error_of(measured("deflection_measure: {axes: {}}\n")),
            "p.yaml:8:22: deflection_measure.axes: give at least one axis weight (x, y, z, "
            "theta_x, theta_y, theta_z)");
  EXPECT_EQ(error_of(measured("deflection_measure: {absolute: maybe}\n")),
            "p.yaml:8:32: deflection_measure.absolute: expected true or false, got 'maybe'");
  EXPECT_TRUE(Contains(error_of(measured("deflection_measure: {axis: x}\n")),
                       "p.yaml:8:22: deflection_measure.axis: unknown key, did you mean 'axes'?"));
  EXPECT_EQ(error_of(kBase + "deflection_measure: {axes: tilt}\n"),
            "p.yaml:8:1: deflection_measure: deflection_measure is given but nothing uses it: it "
            "says what max_deflection and focus_move_change measure, and neither is in the "
            "objective, the constraints or the pareto sweep");
  // A length bound on an angle measure.
  EXPECT_TRUE(Contains(error_of(kBase + "deflection_measure: {axes: tilt}\n" +
                                "constraints: [{metric: max_deflection, max: 10 um}]\n"),
                       "p.yaml:9:45: constraints[1].max: unit 'um' is a length, not an angle"));
}

// --- Every form of the format ----------------------------------------------------------------

TEST(ProblemLoaderTest, MinimalProblemTakesTheDefaults) {
  const LoadedProblem p = load(kBase);
  EXPECT_EQ(p.path, "p.yaml");
  EXPECT_EQ(p.design_path, kConfigs + "/decam-configuration-2.yaml");
  EXPECT_EQ(p.requirements_path, kConfigs + "/requirements/decam-rfi.yaml");
  EXPECT_EQ(p.spec.name, "t");
  EXPECT_EQ(p.spec.description, "");
  EXPECT_EQ(p.spec.parametrization, Parametrization::kSymmetric);
  ASSERT_EQ(p.spec.variables.size(), 1u);
  expect_bound(p.spec.variables[0], 0, 450 * kMm, 700 * kMm);
  EXPECT_FALSE(p.spec.objective.maximize);
  ASSERT_EQ(p.spec.objective.terms.size(), 1u);
  EXPECT_EQ(p.spec.objective.terms[0].metric, Metric::kMaxForcePerWeight);
  EXPECT_EQ(p.spec.objective.terms[0].weight, 1);
  EXPECT_TRUE(p.spec.constraints.empty());
  EXPECT_TRUE(p.spec.metric_bounds.empty());
  EXPECT_FALSE(p.spec.pareto.has_value());
  expect_default_solver(p.solver);
  EXPECT_EQ(p.start_values, values_from_rings(Parametrization::kSymmetric, *p.design.rings));
}

TEST(ProblemLoaderTest, EveryFieldInSi) {
  const LoadedProblem p = load(kHead +
                               "description: every field\n"
                               "parametrization: free\n"
                               "variables:\n"
                               "  plate_separation: [0.6 m, 80 cm]\n"
                               "  motion_ring_angles[3]: [100 deg, 140 deg]\n"
                               "  fixed_ring_angles[6]: [5.3 rad, 5.5 rad]\n"
                               "  cm_above_motion_plate: [-50 mm, 150 mm]\n"
                               "objective:\n"
                               "  maximize:\n"
                               "    - {metric: allowed_step, weight: 2}\n"
                               "    - metric: first_mode\n"
                               "constraints:\n"
                               "  - load\n"
                               "  - {metric: allowed_step, min: 3 um}\n"
                               "  - {metric: first_mode, min: 20 Hz, max: 1 kHz}\n"
                               "  - {metric: stroke_use, max: 0.9}\n"
                               "pareto: {metric: max_force_per_weight, from: 0.7, to: 0.4, "
                               "points: 4}\n"
                               "solver:\n"
                               "  algorithm: isres\n"
                               "  polish: cobyla\n"
                               "  starts: 1\n"
                               "  seed: 42\n"
                               "  tolerance: 1e-10\n"
                               "  constraint_tolerance: 1e-7\n"
                               "  max_evaluations: 5000\n"
                               "  threads: 3\n");
  const ProblemSpec& s = p.spec;
  EXPECT_EQ(s.description, "every field");
  EXPECT_EQ(s.parametrization, Parametrization::kFree);
  ASSERT_EQ(s.variables.size(), 4u);
  expect_bound(s.variables[0], 2, 0.6, 0.8);
  expect_bound(s.variables[1], 6, 100 * kDeg, 140 * kDeg);
  expect_bound(s.variables[2], 15, 5.3, 5.5);
  expect_bound(s.variables[3], 17, -50 * kMm, 150 * kMm);
  EXPECT_TRUE(s.objective.maximize);
  ASSERT_EQ(s.objective.terms.size(), 2u);
  EXPECT_EQ(s.objective.terms[0].metric, Metric::kAllowedStep);
  EXPECT_EQ(s.objective.terms[0].weight, 2);
  EXPECT_EQ(s.objective.terms[1].metric, Metric::kFirstMode);
  EXPECT_EQ(s.objective.terms[1].weight, 1);
  EXPECT_EQ(s.constraints, std::vector<ConstraintChoice>{kLoad});
  ASSERT_EQ(s.metric_bounds.size(), 3u);
  EXPECT_EQ(s.metric_bounds[0].metric, Metric::kAllowedStep);
  EXPECT_DOUBLE_EQ(*s.metric_bounds[0].min, 3 * kUm);
  EXPECT_FALSE(s.metric_bounds[0].max.has_value());
  EXPECT_EQ(s.metric_bounds[1].metric, Metric::kFirstMode);
  EXPECT_EQ(s.metric_bounds[1].min, 20);
  EXPECT_EQ(s.metric_bounds[1].max, 1000);
  EXPECT_EQ(s.metric_bounds[2].metric, Metric::kStrokeUse);
  EXPECT_FALSE(s.metric_bounds[2].min.has_value());
  EXPECT_EQ(s.metric_bounds[2].max, 0.9);
  ASSERT_TRUE(s.pareto.has_value());
  EXPECT_EQ(s.pareto->metric, Metric::kMaxForcePerWeight);
  EXPECT_EQ(s.pareto->from, 0.7);
  EXPECT_EQ(s.pareto->to, 0.4);
  EXPECT_EQ(s.pareto->points, 4);
  EXPECT_EQ(p.solver.algorithm, Algorithm::kIsres);
  EXPECT_EQ(p.solver.polish, Algorithm::kCobyla);
  EXPECT_EQ(p.solver.starts, 1);
  EXPECT_EQ(p.solver.seed, 42u);
  EXPECT_EQ(p.solver.tolerance, 1e-10);
  EXPECT_EQ(p.solver.constraint_tolerance, 1e-7);
  EXPECT_EQ(p.solver.max_evaluations, 5000);
  EXPECT_EQ(p.solver.threads, 3);
  ASSERT_EQ(p.start_values.size(), 19u);
  EXPECT_DOUBLE_EQ(p.start_values[6], 130 * kDeg);
  EXPECT_DOUBLE_EQ(p.start_values[15], 310 * kDeg);
}

// The joint forms: any design (here an explicit-joint one), groups of variables freed within a
// box about the design's values, single coordinates with absolute bounds.
TEST(ProblemLoaderTest, JointVariablesByGroupAndByName) {
  const std::string head =
      "name: t\ndesign: rubin-camera-hexapod.yaml\n"
      "requirements: requirements/rubin-camera-hexapod.yaml\n";
  const LoadedProblem p = load(head +
                               "parametrization: joints\n"
                               "variables:\n"
                               "  platform_joints[2]: 10 mm\n"
                               "  base_joints[4].z: [-5 mm, 20 mm]\n"
                               "  platform_pose.translation.z: 1 cm\n"
                               "objective: {minimize: stroke_use}\n");
  EXPECT_EQ(p.spec.parametrization, Parametrization::kJoints);
  ASSERT_EQ(p.start_values.size(), 39u);
  ASSERT_EQ(p.spec.variables.size(), 5u);
  // platform_joints[2].x|y|z are values 21-23, at (472.917, 512.146, 0) mm.
  expect_bound(p.spec.variables[0], 21, 462.917 * kMm, 482.917 * kMm);
  expect_bound(p.spec.variables[2], 23, -10 * kMm, 10 * kMm);
  expect_bound(p.spec.variables[3], 11, -5 * kMm, 20 * kMm);
  expect_bound(p.spec.variables[4], 38, 393.918 * kMm, 413.918 * kMm);

  const LoadedProblem all =
      load(head + "parametrization: symmetric_joints\nvariables: {joints: 5 mm}\n" +
           "objective: {minimize: stroke_use}\n");
  EXPECT_EQ(all.spec.variables.size(), 12u) << "both joint sides of legs 1-2, not the height";

  // A box on a ring variable is the same as its bounds written out.
  const LoadedProblem ring = load(kHead + "variables:\n  motion_ring_radius: 20 mm\n" + kObjective);
  expect_bound(ring.spec.variables[0], 0, ring.start_values[0] - 20 * kMm,
               ring.start_values[0] + 20 * kMm);
}

TEST(ProblemLoaderTest, BadJointVariablesSayWhy) {
  const std::string head =
      "name: t\ndesign: rubin-camera-hexapod.yaml\n"
      "requirements: requirements/rubin-camera-hexapod.yaml\n";
  const std::string objective = "objective: {minimize: stroke_use}\n";
  EXPECT_TRUE(Contains(error_of(head + "variables: {plate_separation: 1 mm}\n" + objective),
                       "p.yaml:2:9: design: the symmetric parametrization needs a ring design"));
  EXPECT_TRUE(Contains(
      error_of(head + "parametrization: joints\nvariables:\n  base_joints: [1 mm, 2 mm]\n" +
               objective),
      "base_joints names 18 variables: give a half-width"));
  EXPECT_TRUE(Contains(error_of(head +
                                "parametrization: joints\nvariables:\n  base_joints: 5 mm\n"
                                "  base_joints[2].y: 1 mm\n" +
                                objective),
                       "p.yaml:7:3: variables.base_joints[2].y: base_joints[2].y is already freed "
                       "by 'base_joints'"));
  EXPECT_TRUE(Contains(
      error_of(head + "parametrization: symmetric_joints\nvariables:\n  base_joints[3].x: 5 mm\n" +
               objective),
      "base_joints[3].x is a variable of the joints parametrization (this problem's is "
      "symmetric_joints)"));
  EXPECT_TRUE(Contains(
      error_of(head + "parametrization: joints\nvariables:\n  base_joint[1].x: 5 mm\n" + objective),
      "unknown variable 'base_joint[1].x', did you mean 'base_joints[1].x'?"));
  EXPECT_TRUE(Contains(
      error_of(head + "parametrization: joints\nvariables:\n  base_joints: -5 mm\n" + objective),
      "base_joints"));
}

TEST(ProblemLoaderTest, EveryAlgorithmAndParametrizationByName) {
  const std::vector<std::pair<std::string, Algorithm>> algorithms = {
      {"ipopt", Algorithm::kIpopt},   {"slsqp", Algorithm::kSlsqp},   {"mma", Algorithm::kMma},
      {"cobyla", Algorithm::kCobyla}, {"bobyqa", Algorithm::kBobyqa}, {"isres", Algorithm::kIsres}};
  for (const auto& [name, algorithm] : algorithms)
    EXPECT_EQ(load(kBase + "solver: {algorithm: " + name + "}\n").solver.algorithm, algorithm)
        << name;
  EXPECT_EQ(
      load(kHead + "parametrization: symmetric\n" + kVariables + kObjective).spec.parametrization,
      Parametrization::kSymmetric);
  // A largest-value metric minimized without a sum: isotropy_defect.
  EXPECT_EQ(load(kHead + kVariables + "objective: {minimize: isotropy_defect}\n")
                .spec.objective.terms[0]
                .metric,
            Metric::kIsotropyDefect);
}

// The symmetric half angles are computed from the ring angles, so that a bound written as the
// design's value may miss it by rounding: the start is within the bounds all the same.
TEST(ProblemLoaderTest, StartOnABoundLoads) {
  const auto check = [](const std::string& bounds) {
    SCOPED_TRACE(bounds);
    const LoadedProblem p = load(kHead +
                                 "variables:\n"
                                 "  motion_ring_radius: [612.5 mm, 700 mm]\n"
                                 "  fixed_pair_half_angle: " +
                                 bounds + "\n" + kObjective);
    EXPECT_EQ(p.start_values[0], p.spec.variables[0].lower);
    EXPECT_DOUBLE_EQ(p.start_values[5], 10 * kDeg);
    EXPECT_GE(p.start_values[5], p.spec.variables[1].lower);
    EXPECT_LE(p.start_values[5], p.spec.variables[1].upper);
  };
  check("[5 deg, 10 deg]");
  check("[10 deg, 20 deg]");
}

TEST(ProblemLoaderTest, FileRelativeToItsDirectory) {
  const TempDir dir;
  const std::string problem =
      dir.write("problem.yaml", head("design.yaml", "req.yaml") + kVariables + kObjective);
  dir.write("design.yaml", kRings);
  dir.write("req.yaml", "name: r\n");
  const LoadedProblem p = load_problem_file(problem);
  EXPECT_EQ(p.path, problem);
  EXPECT_EQ(p.design_path, (fs::path(problem).parent_path() / "design.yaml").string());
  EXPECT_EQ(p.requirements_path, (fs::path(problem).parent_path() / "req.yaml").string());
  EXPECT_EQ(p.design.name, "d");
  EXPECT_EQ(p.requirements.name, "r");
}

TEST(ProblemLoaderTest, EmptyBaseDirIsTheWorkingDirectory) {
  const LoadedProblem p =
      load(head("configs/decam-configuration-2.yaml", "configs/requirements/decam-rfi.yaml") +
               kVariables + kObjective,
           "");
  EXPECT_EQ(p.design_path, "configs/decam-configuration-2.yaml");
}

// --- Errors: the document and its keys --------------------------------------------------------

TEST(ProblemLoaderErrorTest, MissingProblemFile) {
  try {
    load_problem_file(kProblems + "/no-such-problem.yaml");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              kProblems + "/no-such-problem.yaml: cannot open: No such file or directory");
  }
}

TEST(ProblemLoaderErrorTest, EmptyDocument) {
  EXPECT_TRUE(Contains(error_of("# nothing\n"),
                       "p.yaml: the problem is empty: expected a mapping "
                       "with the keys name, description, design"));
}

TEST(ProblemLoaderErrorTest, UnknownKeysEverywhere) {
  EXPECT_TRUE(Contains(error_of(kBase + "constraint:\n  - load\n"),
                       "p.yaml:8:1: constraint: unknown key, did you mean 'constraints'?"));
  EXPECT_TRUE(Contains(error_of(kHead + kVariables + "objective:\n  minimise: first_mode\n"),
                       "p.yaml:7:3: objective.minimise: unknown key, did you mean 'minimize'?"));
  EXPECT_TRUE(Contains(error_of(kBase + "constraints:\n  - {metric: first_mode, mn: 20 Hz}\n"),
                       "p.yaml:9:26: constraints[1].mn: unknown key, did you mean 'min'?"));
  EXPECT_TRUE(
      Contains(error_of(kHead + kVariables + "objective:\n  maximize: [{metrik: first_mode}]\n"),
               "p.yaml:7:15: objective.maximize[1].metrik: unknown key, did you mean 'metric'?"));
  EXPECT_TRUE(Contains(error_of(kBase + "pareto: {metric: first_mode, form: 20 Hz}\n"),
                       "p.yaml:8:30: pareto.form: unknown key, did you mean 'from'?"));
  EXPECT_TRUE(Contains(error_of(kBase + "solver:\n  start: 2\n"),
                       "p.yaml:9:3: solver.start: unknown key, did you mean 'starts'?"));
}

TEST(ProblemLoaderErrorTest, MissingRequiredKeys) {
  EXPECT_TRUE(Contains(error_of("design: x.yaml\n"), "p.yaml:1:1: missing required key 'name'"));
  EXPECT_TRUE(Contains(error_of("name: t\n"), "p.yaml:1:1: missing required key 'design'"));
  EXPECT_TRUE(Contains(error_of("name: t\ndesign: decam-configuration-2.yaml\n"),
                       "p.yaml:1:1: missing required key 'requirements'"));
  EXPECT_TRUE(
      Contains(error_of(kHead + kObjective), "p.yaml:1:1: missing required key 'variables'"));
  EXPECT_TRUE(
      Contains(error_of(kHead + kVariables), "p.yaml:1:1: missing required key 'objective'"));
  EXPECT_TRUE(Contains(error_of(kBase + "pareto:\n  metric: first_mode\n  from: 20 Hz\n"),
                       "p.yaml:8:1: pareto: missing required key 'to'"));
  EXPECT_TRUE(Contains(error_of(kBase + "constraints:\n  - {max: 0.5}\n"),
                       "p.yaml:9:5: constraints[1]: missing required key 'metric'"));
}

TEST(ProblemLoaderErrorTest, WrongTypes) {
  EXPECT_TRUE(Contains(error_of("name: [t]\ndesign: x\nrequirements: y\n"),
                       "p.yaml:1:7: name: expected a string, got a sequence"));
  EXPECT_TRUE(Contains(error_of("name: ''\ndesign: x\nrequirements: y\n"),
                       "p.yaml:1:7: name: must not be empty"));
  EXPECT_TRUE(Contains(error_of("name: t\ndesign: ''\nrequirements: y\n"),
                       "p.yaml:2:9: design: must not be empty"));
  EXPECT_TRUE(Contains(error_of(kHead + "variables: motion_ring_radius\n" + kObjective),
                       "p.yaml:4:12: variables: expected a mapping, got 'motion_ring_radius'"));
  EXPECT_TRUE(Contains(error_of(kHead + kVariables + "objective: max_force_per_weight\n"),
                       "p.yaml:6:12: objective: expected a mapping, got 'max_force_per_weight'"));
  EXPECT_TRUE(
      Contains(error_of(kBase + "constraints:\n  load: true\n"),
               "p.yaml:8:1: constraints: expected a sequence of constraints, got a mapping"));
  EXPECT_TRUE(Contains(error_of(kBase + "constraints:\n  - [load]\n"),
                       "p.yaml:9:5: constraints[1]: expected a string, got a sequence"));
  EXPECT_TRUE(Contains(error_of(kBase + "pareto: first_mode\n"),
                       "p.yaml:8:9: pareto: expected a mapping, got 'first_mode'"));
  EXPECT_TRUE(Contains(error_of(kBase + "solver: slsqp\n"),
                       "p.yaml:8:9: solver: expected a mapping, got 'slsqp'"));
}

// --- Errors: the design and the requirement set -----------------------------------------------

TEST(ProblemLoaderErrorTest, MissingDesignFileIsReportedAtItsKey) {
  EXPECT_EQ(error_of("name: t\ndesign: no-such-design.yaml\nrequirements: y\n"),
            "p.yaml:2:9: design: cannot load the design: " + kConfigs +
                "/no-such-design.yaml: cannot open: No such file or directory");
}

TEST(ProblemLoaderErrorTest, MissingRequirementsFileIsReportedAtItsKey) {
  EXPECT_EQ(error_of("name: t\ndesign: decam-configuration-2.yaml\nrequirements: none.yaml\n"),
            "p.yaml:3:15: requirements: cannot load the requirement set: " + kConfigs +
                "/none.yaml: cannot open: No such file or directory");
}

TEST(ProblemLoaderErrorTest, ErrorInsideTheDesignNamesBothPlaces) {
  const TempDir dir;
  const std::string design = dir.write("design.yaml", kRings + "colour: red\n");
  EXPECT_EQ(error_of(head(design, shipped_requirements()) + kVariables + kObjective),
            "p.yaml:2:9: design: cannot load the design: " + design +
                ":12:1: colour: unknown key (known keys: name, source, geometry, payload, legs, "
                "readings)");
}

TEST(ProblemLoaderErrorTest, ExplicitJointsNeedAJointParametrization) {
  EXPECT_EQ(error_of("name: t\ndesign: decam-configuration-2-joints.yaml\n"
                     "requirements: requirements/decam-rfi.yaml\n" +
                     kVariables + kObjective),
            "p.yaml:2:9: design: the symmetric parametrization needs a ring design "
            "(geometry.type: rings); " +
                kConfigs +
                "/decam-configuration-2-joints.yaml gives explicit joints (parametrization: "
                "joints or symmetric_joints frees the joint coordinates of any design)");
}

TEST(ProblemLoaderErrorTest, DesignThatBreaksTheSymmetricPattern) {
  const TempDir dir;
  std::string rings = kRings;
  rings.replace(rings.find("170 deg"), 7, "171 deg");
  const std::string design = dir.write("design.yaml", rings);
  const std::string problem_head = head(design, shipped_requirements());
  EXPECT_EQ(error_of(problem_head + "parametrization: symmetric\n" + kVariables + kObjective),
            "p.yaml:4:18: parametrization: the design does not fit: fixed_ring_angles[3] breaks "
            "the three-fold symmetric pattern (parametrization: free frees every ring angle, "
            "joints every "
            "joint coordinate)");
  EXPECT_TRUE(Contains(error_of(problem_head + kVariables + kObjective),
                       "p.yaml:2:9: design: the design does not fit the default symmetric "
                       "parametrization: fixed_ring_angles[3] breaks the three-fold symmetric "
                       "pattern (give parametrization: free)"));
  // The free parametrization takes it.
  EXPECT_EQ(
      load(problem_head + "parametrization: free\n" + kVariables + kObjective).start_values[12],
      171 * kDeg);
}

TEST(ProblemLoaderErrorTest, UnknownParametrization) {
  EXPECT_TRUE(
      Contains(error_of(kHead + "parametrization: symetric\n" + kVariables + kObjective),
               "p.yaml:4:18: parametrization: unknown parametrization 'symetric', did you "
               "mean 'symmetric'? (parametrizations: symmetric, free, joints, symmetric_joints)"));
}

// --- Errors: variables ------------------------------------------------------------------------

TEST(ProblemLoaderErrorTest, UnknownVariable) {
  EXPECT_TRUE(Contains(
      error_of(kHead + "variables:\n  motion_ring_radus: [450 mm, 700 mm]\n" + kObjective),
      "p.yaml:5:3: variables.motion_ring_radus: unknown variable 'motion_ring_radus', did you "
      "mean 'motion_ring_radius'? (variables of the symmetric parametrization: "
      "motion_ring_radius, fixed_ring_radius,"));
  EXPECT_TRUE(Contains(error_of(kHead + "variables:\n  wheels: [1 mm, 2 mm]\n" + kObjective),
                       "p.yaml:5:3: variables.wheels: unknown variable 'wheels' (variables of"));
}

TEST(ProblemLoaderErrorTest, VariableOfTheOtherParametrization) {
  EXPECT_EQ(
      error_of(kHead + "variables:\n  motion_ring_angles[3]: [100 deg, 140 deg]\n" + kObjective),
      "p.yaml:5:3: variables.motion_ring_angles[3]: motion_ring_angles[3] is a variable of "
      "the free parametrization (this problem's is symmetric)");
  EXPECT_EQ(error_of(kHead +
                     "parametrization: free\nvariables:\n"
                     "  motion_pair_half_angle: [3 deg, 30 deg]\n" +
                     kObjective),
            "p.yaml:6:3: variables.motion_pair_half_angle: motion_pair_half_angle is a variable "
            "of the symmetric parametrization (this problem's is free)");
}

TEST(ProblemLoaderErrorTest, VariableListedTwice) {
  EXPECT_TRUE(Contains(
      error_of(kHead + kVariables + "  motion_ring_radius: [500 mm, 600 mm]\n" + kObjective),
      "p.yaml:6:3: variables.motion_ring_radius: duplicate key (first given at "
      "line 5)"));
}

TEST(ProblemLoaderErrorTest, NoVariables) {
  EXPECT_TRUE(Contains(error_of(kHead + "variables: {}\n" + kObjective),
                       "p.yaml:4:1: variables: give at least one variable or group to free "
                       "(motion_ring_radius,"));
}

TEST(ProblemLoaderErrorTest, BoundsOfTheWrongForm) {
  const auto with = [](const std::string& line) {
    return error_of(kHead + "variables:\n" + line + kObjective);
  };
  EXPECT_TRUE(Contains(with("  motion_ring_radius: [10 deg, 20 deg]\n"),
                       "p.yaml:5:24: variables.motion_ring_radius[1]: unit 'deg' is an angle, not "
                       "a length"));
  EXPECT_TRUE(Contains(with("  motion_pair_half_angle: [3 deg, 30 mm]\n"),
                       "p.yaml:5:35: variables.motion_pair_half_angle[2]: unit 'mm' is a length, "
                       "not an angle"));
  EXPECT_TRUE(Contains(with("  motion_ring_radius: [450, 700 mm]\n"),
                       "p.yaml:5:24: variables.motion_ring_radius[1]: missing unit: expected a "
                       "length"));
  EXPECT_TRUE(Contains(with("  motion_ring_radius: [450 mm]\n"),
                       "p.yaml:5:23: variables.motion_ring_radius: expected 2 bounds [lower, "
                       "upper], got 1"));
  EXPECT_TRUE(Contains(with("  motion_ring_radius: 700 mm\n"),
                       "p.yaml:5:23: variables.motion_ring_radius: motion_ring_radius must stay "
                       "positive: the lower bound -87.5 mm must be above 0 (the box is +-700 mm "
                       "about the design's 612.5 mm)"));
  EXPECT_TRUE(Contains(with("  motion_ring_radius: {lower: 450 mm}\n"),
                       "p.yaml:5:3: variables.motion_ring_radius: expected 2 bounds [lower, "
                       "upper] in a sequence, got a mapping"));
}

TEST(ProblemLoaderErrorTest, LowerAboveUpper) {
  EXPECT_EQ(error_of(kHead + "variables:\n  motion_ring_radius: [700 mm, 450 mm]\n" + kObjective),
            "p.yaml:5:23: variables.motion_ring_radius: lower bound 700 mm is above the upper "
            "bound 450 mm");
}

TEST(ProblemLoaderErrorTest, EqualBoundsAreAFixedVariable) {
  EXPECT_EQ(
      error_of(kHead + "variables:\n  motion_ring_radius: [612.5 mm, 0.6125 m]\n" + kObjective),
      "p.yaml:5:23: variables.motion_ring_radius: lower and upper bound are both 612.5 mm: "
      "a fixed variable: leave it out of variables");
}

TEST(ProblemLoaderErrorTest, RadiusMustStayPositive) {
  EXPECT_EQ(error_of(kHead + "variables:\n  fixed_ring_radius: [0 mm, 800 mm]\n" + kObjective),
            "p.yaml:5:23: variables.fixed_ring_radius[1]: fixed_ring_radius must stay positive: "
            "the lower bound must be above 0");
}

TEST(ProblemLoaderErrorTest, StartOutsideTheBounds) {
  EXPECT_EQ(error_of(kHead + "variables:\n  motion_ring_radius: [450 mm, 600 mm]\n" + kObjective),
            "p.yaml:5:23: variables.motion_ring_radius: motion_ring_radius starts at 612.5 mm "
            "(the design's value), outside the bounds [450 mm, 600 mm]");
  EXPECT_EQ(error_of(kHead + "variables:\n  fixed_pair_offset: [0 deg, 30 deg]\n" + kObjective),
            "p.yaml:5:22: variables.fixed_pair_offset: fixed_pair_offset starts at 60 deg (the "
            "design's value), outside the bounds [0 deg, 30 deg]");
}

// --- Errors: the objective --------------------------------------------------------------------

TEST(ProblemLoaderErrorTest, UnknownMetric) {
  EXPECT_EQ(error_of(kHead + kVariables + "objective:\n  maximize: first_mod\n"),
            "p.yaml:7:13: objective.maximize: unknown metric 'first_mod', did you mean "
            "'first_mode'? (metrics: max_force_per_weight, allowed_step, first_mode, stroke_use, "
            "isotropy_defect, max_deflection, focus_move_change, conditioning, mode_spacing, "
            "max_leg_length, h_per_S_L.<axis>, sigma_per_sigma_L.<axis>, mode_frequency.<1-6>)");
  EXPECT_TRUE(Contains(error_of(kHead + kVariables + "objective:\n  minimize: h_per_S_L.theta\n"),
                       "p.yaml:7:13: objective.minimize: unknown metric 'h_per_S_L.theta', did "
                       "you mean 'h_per_S_L.theta_x'?"));
  EXPECT_TRUE(
      Contains(error_of(kHead + kVariables + "objective:\n  maximize: mode_frequency.7\n"),
               "p.yaml:7:13: objective.maximize: unknown metric 'mode_frequency.7', did you mean "
               "'mode_frequency.1'?"));
}

// --- The metrics and constraints of one axis or one mode --------------------------------------

TEST(ProblemLoaderTest, AxisAndModeMetricsInEveryPlace) {
  const LoadedProblem p = load(kHead + kVariables +
                               "objective:\n  minimize: h_per_S_L.theta_x\n"
                               "constraints:\n"
                               "  - {metric: sigma_per_sigma_L.z, max: 0.8}\n"
                               "  - {metric: h_per_S_L.theta_y, max: 2 arcsec/um}\n"
                               "  - {metric: mode_frequency.2, min: 30 Hz}\n"
                               "  - {metric: mode_spacing, min: 0.01}\n"
                               "  - {metric: max_leg_length, max: 900 mm}\n"
                               "pareto: {metric: mode_frequency.6, from: 80 Hz, to: 90 Hz, "
                               "points: 2}\n");
  const ProblemSpec& s = p.spec;
  EXPECT_EQ(s.objective.terms.front().metric, Metric::h_per_step(3));
  ASSERT_EQ(s.metric_bounds.size(), 5u);
  EXPECT_EQ(s.metric_bounds[0].metric, Metric::sigma_per_step(2));
  EXPECT_EQ(s.metric_bounds[0].max, 0.8);
  EXPECT_EQ(s.metric_bounds[1].metric, Metric::h_per_step(4));
  EXPECT_DOUBLE_EQ(*s.metric_bounds[1].max, 2 * units::kArcsec / units::kUm);  // rad/m
  EXPECT_EQ(s.metric_bounds[2].metric, Metric::mode_frequency(1));
  EXPECT_EQ(s.metric_bounds[2].min, 30);
  EXPECT_EQ(s.metric_bounds[3].metric, Metric::kModeSpacing);
  EXPECT_EQ(s.metric_bounds[4].metric, Metric::kMaxLegLength);
  EXPECT_DOUBLE_EQ(*s.metric_bounds[4].max, 0.9);
  EXPECT_EQ(s.pareto->metric, Metric::mode_frequency(5));
}

TEST(ProblemLoaderTest, ConstraintsOfOneAxisOrOneMode) {
  const LoadedProblem p =
      load(kBase +
           "constraints:\n  - resolution.theta_x\n  - resolution.z\n  - first_mode.2\n"
           "  - load\n");
  EXPECT_EQ(p.spec.constraints, (std::vector<ConstraintChoice>{{ConstraintFamily::kResolution, 3},
                                                               {ConstraintFamily::kResolution, 2},
                                                               {ConstraintFamily::kFirstMode, 1},
                                                               ConstraintFamily::kLoad}));
  EXPECT_EQ(constraint_name(p.spec.constraints[0]), "resolution.theta_x");
  EXPECT_EQ(constraint_name(p.spec.constraints[2]), "first_mode.2");
}

TEST(ProblemLoaderErrorTest, BadAxisAndModeConstraints) {
  // DECam's requirement set tolerances x, y, z, theta_x and theta_y, not theta_z.
  EXPECT_EQ(error_of(kBase + "constraints:\n  - resolution.theta_z\n"),
            "p.yaml:9:5: constraints[1]: resolution.theta_z needs a tolerance on theta_z in the "
            "requirement set " +
                kConfigs +
                "/requirements/decam-rfi.yaml (its tolerances give x, y, z, theta_x, "
                "theta_y)");
  EXPECT_TRUE(Contains(error_of(kBase + "constraints:\n  - resolution.theta\n"),
                       "p.yaml:9:5: constraints[1]: unknown constraint family "
                       "'resolution.theta', did you mean 'resolution.theta_x'? (families: "
                       "resolution, load,"));
  EXPECT_TRUE(Contains(error_of(kBase + "constraints:\n  - load.x\n"),
                       "unknown constraint family 'load.x', did you mean 'load'?"));
  EXPECT_TRUE(Contains(error_of(kBase + "constraints:\n  - first_mode.0\n"),
                       "unknown constraint family 'first_mode.0', did you mean 'first_mode.1'?"));
  EXPECT_EQ(error_of(kBase + "constraints:\n  - resolution.x\n  - resolution.x\n"),
            "p.yaml:10:5: constraints[2]: resolution.x is listed twice (first at line 9)");
  EXPECT_EQ(error_of(kBase + "constraints:\n  - first_mode.1\n  - first_mode\n"),
            "p.yaml:10:5: constraints[2]: first_mode and first_mode.1 overlap (first at line 9): "
            "first_mode keeps every part; list it alone or only its parts");
  EXPECT_EQ(error_of(kBase + "constraints:\n  - h_per_S_L.x\n"),
            "p.yaml:9:5: constraints[1]: h_per_S_L.x is a metric, not a constraint family: bound "
            "it as {metric: h_per_S_L.x, min: ..., max: ...}");
  EXPECT_TRUE(Contains(
      error_of(kBase + "constraints:\n  - {metric: h_per_S_L.theta_x, max: 2 arcsec}\n"),
      "p.yaml:9:38: constraints[1].max: unit 'arcsec' is an angle, not an angle per length "
      "(units: rad/m, urad/um, arcsec/um)"));
  EXPECT_TRUE(Contains(error_of(kHead + kVariables + "objective:\n  minimize: mode_frequency.1\n"),
                       "mode_frequency.1 is a lowest value: it can only be maximized"));
}

TEST(ProblemLoaderErrorTest, BothOrNeitherDirection) {
  EXPECT_TRUE(Contains(error_of(kHead + kVariables +
                                "objective:\n  minimize: max_force_per_weight\n"
                                "  maximize: first_mode\n"),
                       "p.yaml:8:13: objective.maximize: give either minimize or maximize, not "
                       "both"));
  EXPECT_TRUE(Contains(error_of(kHead + kVariables + "objective: {}\n"),
                       "p.yaml:6:1: objective: missing required key 'minimize' (or maximize)"));
}

TEST(ProblemLoaderErrorTest, DirectionAgainstTheAggregate) {
  EXPECT_EQ(error_of(kHead + kVariables + "objective:\n  minimize: first_mode\n"),
            "p.yaml:7:13: objective.minimize: first_mode is a lowest value: it can only be "
            "maximized");
  EXPECT_EQ(error_of(kHead + kVariables + "objective:\n  maximize: max_force_per_weight\n"),
            "p.yaml:7:13: objective.maximize: max_force_per_weight is a largest value: it can only "
            "be minimized");
  EXPECT_TRUE(Contains(error_of(kHead + kVariables +
                                "objective:\n  maximize:\n    - {metric: allowed_step}\n"
                                "    - {metric: stroke_use}\n"),
                       "p.yaml:9:16: objective.maximize[2].metric: stroke_use is a largest value: "
                       "it can only be minimized"));
}

TEST(ProblemLoaderErrorTest, BadWeights) {
  const auto with = [](const std::string& weight) {
    return error_of(kHead + kVariables +
                    "objective:\n  maximize: [{metric: first_mode, weight: " + weight + "}]\n");
  };
  EXPECT_TRUE(Contains(with("0"),
                       "p.yaml:7:43: objective.maximize[1].weight: a weight must be "
                       "positive, got '0'"));
  EXPECT_TRUE(Contains(with("-1"),
                       "p.yaml:7:43: objective.maximize[1].weight: a weight must be "
                       "positive, got '-1'"));
  EXPECT_TRUE(
      Contains(with("inf"), "p.yaml:7:43: objective.maximize[1].weight: value is not finite"));
  EXPECT_TRUE(
      Contains(with("nan"), "p.yaml:7:43: objective.maximize[1].weight: value is not finite"));
  EXPECT_TRUE(Contains(with("1 Hz"),
                       "p.yaml:7:43: objective.maximize[1].weight: unit 'Hz' is a frequency, "
                       "not a bare number"));
}

TEST(ProblemLoaderErrorTest, BadWeightedSums) {
  EXPECT_TRUE(Contains(error_of(kHead + kVariables + "objective:\n  maximize: []\n"),
                       "p.yaml:7:13: objective.maximize: give a metric or at least one {metric, "
                       "weight} term"));
  EXPECT_TRUE(Contains(error_of(kHead + kVariables +
                                "objective:\n  maximize: [{metric: first_mode}, "
                                "{metric: first_mode, weight: 2}]\n"),
                       "p.yaml:7:45: objective.maximize[2].metric: first_mode is in the sum "
                       "twice: give it one weight"));
  EXPECT_TRUE(Contains(error_of(kHead + kVariables + "objective:\n  maximize: [first_mode]\n"),
                       "p.yaml:7:14: objective.maximize[1]: expected a mapping, got "
                       "'first_mode'"));
}

// --- Errors: constraints ----------------------------------------------------------------------

TEST(ProblemLoaderErrorTest, UnknownConstraintFamily) {
  EXPECT_TRUE(Contains(error_of(kBase + "constraints:\n  - load\n  - resolutoin\n"),
                       "p.yaml:10:5: constraints[2]: unknown constraint family 'resolutoin', did "
                       "you mean 'resolution'? (families: resolution, load, stroke, joint_angle, "
                       "clearance, conditioning, first_mode, deflection, correction, focus_move; "
                       "resolution.<axis> and first_mode.<1-6> keep one part; or a metric bound"));
  EXPECT_EQ(error_of(kBase + "constraints:\n  - max_force_per_weight\n"),
            "p.yaml:9:5: constraints[1]: max_force_per_weight is a metric, not a constraint "
            "family: bound it as {metric: max_force_per_weight, min: ..., max: ...}");
}

TEST(ProblemLoaderErrorTest, FamilyListedTwice) {
  EXPECT_EQ(error_of(kBase + "constraints:\n  - load\n  - stroke\n  - load\n"),
            "p.yaml:11:5: constraints[3]: load is listed twice (first at line 9)");
}

TEST(ProblemLoaderErrorTest, BadMetricBounds) {
  EXPECT_TRUE(Contains(error_of(kBase + "constraints:\n  - {metric: first_mode}\n"),
                       "p.yaml:9:5: constraints[1]: missing required key 'min' (or max, or "
                       "both)"));
  EXPECT_EQ(error_of(kBase + "constraints:\n  - {metric: first_mode, min: 30 Hz, max: 20 Hz}\n"),
            "p.yaml:9:43: constraints[1].max: min 30 Hz is above max 20 Hz");
  EXPECT_TRUE(Contains(error_of(kBase + "constraints:\n  - {metric: frst_mode, min: 30 Hz}\n"),
                       "p.yaml:9:14: constraints[1].metric: unknown metric 'frst_mode', did you "
                       "mean 'first_mode'?"));
  EXPECT_TRUE(Contains(error_of(kBase + "constraints:\n"
                                        "  - {metric: first_mode, min: 20 Hz}\n"
                                        "  - {metric: first_mode, max: 90 Hz}\n"),
                       "p.yaml:10:5: constraints[2]: first_mode is bounded twice (first at line "
                       "9): give min and max in one entry"));
}

TEST(ProblemLoaderErrorTest, MetricBoundInTheMetricsUnit) {
  EXPECT_TRUE(Contains(error_of(kBase + "constraints:\n  - {metric: first_mode, min: 20}\n"),
                       "p.yaml:9:31: constraints[1].min: missing unit: expected a frequency"));
  EXPECT_TRUE(Contains(error_of(kBase + "constraints:\n  - {metric: allowed_step, min: 3 Hz}\n"),
                       "p.yaml:9:33: constraints[1].min: unit 'Hz' is a frequency, not a length"));
  EXPECT_TRUE(
      Contains(error_of(kBase + "constraints:\n  - {metric: max_force_per_weight, max: 0.5 N}\n"),
               "p.yaml:9:41: constraints[1].max: unit 'N' is a force, not a bare number (or a "
               "ratio in %, ppm)"));
}

// --- Errors: what the constraints and metrics need ---------------------------------------------

// A problem on the design (kRings plus `design_extra`) and the requirement set `requirements`,
// written to a temporary directory; its lines 1-7 are as kBase's, a block added starts on line 8.
class NeedsTest : public ::testing::Test {
 protected:
  std::string error_with(const std::string& design_extra, const std::string& requirements,
                         const std::string& rest) const {
    dir_.write("design.yaml", kRings + design_extra);
    dir_.write("req.yaml", "name: r\n" + requirements);
    return error_of(head(design_, requirements_) + kVariables + kObjective + rest);
  }
  std::string in_requirements(const std::string& what) const {
    return " needs " + what + " in the requirement set " + requirements_;
  }
  std::string in_design(const std::string& what) const {
    return " needs " + what + " in the design " + design_;
  }

  const TempDir dir_;
  const std::string design_ = dir_.file("design.yaml");
  const std::string requirements_ = dir_.file("req.yaml");
};

const std::string kTolerances = "tolerances: {source: rfi, basis: b, x: 25 um}\n";
const std::string kRange = "range_of_motion: {source: rfi, basis: b, x: 5 mm}\n";
const std::string kFullDesign = kPayload + kLegsBlock;

TEST_F(NeedsTest, Resolution) {
  EXPECT_EQ(
      error_with(kFullDesign, "", "constraints: [resolution]\n"),
      "p.yaml:8:15: constraints[1]: the resolution constraint" + in_requirements("tolerances"));
  EXPECT_EQ(
      error_with(kFullDesign, kTolerances, "constraints: [resolution]\n"),
      "p.yaml:8:15: constraints[1]: the resolution constraint" + in_requirements("actuator.step"));
}

TEST_F(NeedsTest, Load) {
  EXPECT_EQ(
      error_with(kFullDesign, "actuator: {source: rfi, basis: b, step: 3 um}\n" + kTolerances,
                 "constraints: [load]\n"),
      "p.yaml:8:15: constraints[1]: the load constraint" + in_requirements("actuator.load_rating"));
  EXPECT_EQ(error_with("", "actuator: {source: rfi, basis: b, load_rating: 25 kN}\n",
                       "constraints: [load]\n"),
            "p.yaml:8:15: constraints[1]: the load constraint" + in_design("payload.mass"));
}

TEST_F(NeedsTest, RangeFamilies) {
  EXPECT_EQ(error_with(kFullDesign, kRange, "constraints: [stroke]\n"),
            "p.yaml:8:15: constraints[1]: the stroke constraint" + in_requirements("stroke"));
  EXPECT_EQ(
      error_with(kFullDesign, kRange, "constraints: [joint_angle]\n"),
      "p.yaml:8:15: constraints[1]: the joint_angle constraint" + in_requirements("joint_cone"));
  EXPECT_EQ(error_with(kFullDesign, kRange, "constraints: [clearance]\n"),
            "p.yaml:8:15: constraints[1]: the clearance constraint" + in_requirements("clearance"));
  EXPECT_EQ(
      error_with(kFullDesign, "", "constraints: [conditioning]\n"),
      "p.yaml:8:15: constraints[1]: the conditioning constraint" + in_requirements("conditioning"));
}

TEST_F(NeedsTest, FirstModeFamily) {
  const std::string mode = "first_mode: {source: rfi, basis: b, min_frequency: 20 Hz}\n";
  EXPECT_EQ(
      error_with(kFullDesign, "", "constraints: [first_mode]\n"),
      "p.yaml:8:15: constraints[1]: the first_mode constraint" + in_requirements("first_mode"));
  EXPECT_EQ(error_with(kLegsBlock, mode, "constraints: [first_mode]\n"),
            "p.yaml:8:15: constraints[1]: the first_mode constraint" + in_design("payload.mass"));
  EXPECT_EQ(
      error_with("payload: {mass: 3000 kg}\n" + kLegsBlock, mode, "constraints: [first_mode]\n"),
      "p.yaml:8:15: constraints[1]: the first_mode constraint" +
          in_design("payload.inertia (or payload.cylinder)"));
  EXPECT_EQ(error_with(kPayload, mode, "constraints: [first_mode]\n"),
            "p.yaml:8:15: constraints[1]: the first_mode constraint" + in_design("legs"));
}

TEST_F(NeedsTest, DeflectionFamilies) {
  const std::string corrected =
      "deflection: {source: rfi, basis: b, corrected: true, max: {x: 5 mm}}\n";
  const std::string uncorrected = "deflection: {source: rfi, basis: b, max: {x: 100 um}}\n";
  EXPECT_EQ(error_with(kFullDesign, corrected, "constraints: [deflection]\n"),
            "p.yaml:8:15: constraints[1]: the deflection constraint" +
                in_requirements("deflection (without corrected: true; a corrected one is the "
                                "correction constraint)"));
  EXPECT_EQ(error_with(kFullDesign, uncorrected, "constraints: [correction]\n"),
            "p.yaml:8:15: constraints[1]: the correction constraint" +
                in_requirements("deflection with corrected: true (an uncorrected one is the "
                                "deflection constraint)"));
  EXPECT_EQ(error_with(kLegsBlock, uncorrected, "constraints: [deflection]\n"),
            "p.yaml:8:15: constraints[1]: the deflection constraint" + in_design("payload.mass"));
  EXPECT_EQ(
      error_with(kPayload, "", "constraints: [focus_move]\n"),
      "p.yaml:8:15: constraints[1]: the focus_move constraint" + in_requirements("focus_move"));
  EXPECT_EQ(error_with(kPayload, "", "constraints: [{metric: max_deflection, max: 1 mm}]\n"),
            "p.yaml:8:24: constraints[1].metric: the metric max_deflection" + in_design("legs"));
}

TEST_F(NeedsTest, MetricsInTheObjectiveBoundsAndPareto) {
  EXPECT_EQ(error_with(kPayload, "", "constraints: [{metric: first_mode, min: 20 Hz}]\n"),
            "p.yaml:8:24: constraints[1].metric: the metric first_mode" + in_design("legs"));
  EXPECT_EQ(error_with(kFullDesign, kRange,
                       "pareto: {metric: stroke_use, from: 0.5, to: 0.9, points: 3}\n"),
            "p.yaml:8:18: pareto.metric: the metric stroke_use" + in_requirements("stroke"));
  dir_.write("design.yaml", kRings + kFullDesign);
  dir_.write("req.yaml", "name: r\n");
  EXPECT_EQ(
      error_of(head(design_, requirements_) + kVariables +
               "objective:\n  maximize: allowed_step\n"),
      "p.yaml:7:13: objective.maximize: the metric allowed_step" + in_requirements("tolerances"));
  // max_force_per_weight and isotropy_defect need nothing.
  EXPECT_NO_THROW(load(head(design_, requirements_) + kVariables +
                       "objective: {minimize: [{metric: max_force_per_weight}, "
                       "{metric: isotropy_defect}]}\n"));
}

// --- Errors: pareto ---------------------------------------------------------------------------

TEST(ProblemLoaderErrorTest, BadPareto) {
  const auto with = [](const std::string& sweep) { return error_of(kBase + "pareto:\n" + sweep); };
  EXPECT_TRUE(Contains(with("  metric: first_modes\n  from: 20 Hz\n  to: 30 Hz\n  points: 3\n"),
                       "p.yaml:9:11: pareto.metric: unknown metric 'first_modes', did you mean "
                       "'first_mode'?"));
  EXPECT_EQ(with("  metric: first_mode\n  from: 20 Hz\n  to: 30 Hz\n  points: 1\n"),
            "p.yaml:12:11: pareto.points: must be at least 2, got '1'");
  EXPECT_EQ(with("  metric: first_mode\n  from: 20 Hz\n  to: 30 Hz\n  points: 1001\n"),
            "p.yaml:12:11: pareto.points: must be at most 1000, got '1001'");
  EXPECT_EQ(with("  metric: first_mode\n  from: 20 Hz\n  to: 30 Hz\n  points: 2.5\n"),
            "p.yaml:12:11: pareto.points: expected an integer, got '2.5'");
  EXPECT_EQ(with("  metric: first_mode\n  from: 20 Hz\n  to: 20 Hz\n  points: 3\n"),
            "p.yaml:11:7: pareto.to: from and to are equal: a sweep needs a range");
  EXPECT_TRUE(Contains(with("  metric: first_mode\n  from: 20 mm\n  to: 30 Hz\n  points: 3\n"),
                       "p.yaml:10:9: pareto.from: unit 'mm' is a length, not a frequency"));
  EXPECT_EQ(with("  metric: max_force_per_weight\n  from: 0.5\n  to: 0.4\n  points: 3\n"),
            "p.yaml:9:11: pareto.metric: max_force_per_weight is in the objective: sweep another "
            "metric");
  EXPECT_EQ(error_of(kBase + "constraints: [{metric: first_mode, min: 20 Hz}]\n"
                             "pareto: {metric: first_mode, from: 20 Hz, to: 30 Hz, points: 3}\n"),
            "p.yaml:9:18: pareto.metric: first_mode is bounded in constraints: the sweep sets its "
            "bound, leave that out");
}

// --- Errors: the solver -----------------------------------------------------------------------

TEST(ProblemLoaderErrorTest, UnknownAlgorithm) {
  EXPECT_EQ(error_of(kBase + "solver:\n  algorithm: slsqq\n"),
            "p.yaml:9:14: solver.algorithm: unknown algorithm 'slsqq', did you mean 'slsqp'? "
            "(algorithms: ipopt, slsqp, mma, cobyla, bobyqa, isres)");
}

TEST(ProblemLoaderErrorTest, BobyqaTakesBoundsOnly) {
  const std::string message =
      "solver.algorithm: bobyqa takes bounds only; this problem has constraints";
  EXPECT_TRUE(Contains(error_of(kBase + "constraints: [load]\nsolver:\n  algorithm: bobyqa\n"),
                       "p.yaml:10:14: " + message));
  EXPECT_TRUE(Contains(error_of(kBase + "constraints: [{metric: first_mode, min: 20 Hz}]\n"
                                        "solver: {algorithm: bobyqa}\n"),
                       "p.yaml:9:21: " + message));
  EXPECT_TRUE(
      Contains(error_of(kBase + "pareto: {metric: first_mode, from: 20 Hz, to: 30 Hz, points: 3}\n"
                                "solver: {algorithm: bobyqa}\n"),
               "p.yaml:9:21: " + message));
  EXPECT_EQ(load(kBase + "constraints: []\nsolver: {algorithm: bobyqa}\n").solver.algorithm,
            Algorithm::kBobyqa);
}

TEST(ProblemLoaderErrorTest, IsresTakesOneStart) {
  EXPECT_EQ(error_of(kBase + "solver:\n  algorithm: isres\n  starts: 4\n"),
            "p.yaml:10:11: solver.starts: isres is global and runs once: give starts: 1 (or a "
            "local algorithm for a multistart)");
  EXPECT_EQ(load(kBase + "solver: {algorithm: slsqp, starts: 4}\n").solver.starts, 4);
}

TEST(ProblemLoaderErrorTest, Polish) {
  EXPECT_EQ(error_of(kBase + "solver:\n  algorithm: slsqp\n  polish: cobyla\n"),
            "p.yaml:10:11: solver.polish: only a global algorithm (isres) is polished; slsqp is "
            "local");
  EXPECT_EQ(error_of(kBase + "solver:\n  polish: slsqp\n"),
            "p.yaml:9:11: solver.polish: only a global algorithm (isres) is polished; ipopt is "
            "local");
  EXPECT_EQ(error_of(kBase + "solver:\n  algorithm: isres\n  polish: isres\n"),
            "p.yaml:10:11: solver.polish: the polish must be a local algorithm, not isres");
  EXPECT_TRUE(Contains(error_of(kBase + "constraints: [load]\n"
                                        "solver:\n  algorithm: isres\n  polish: bobyqa\n"),
                       "p.yaml:11:11: solver.polish: bobyqa takes bounds only; this problem has "
                       "constraints"));
  EXPECT_EQ(load(kBase + "solver: {algorithm: isres, polish: bobyqa}\n").solver.polish,
            Algorithm::kBobyqa);
}

TEST(ProblemLoaderErrorTest, BadSolverNumbers) {
  const auto with = [](const std::string& line) { return error_of(kBase + "solver:\n" + line); };
  EXPECT_EQ(with("  starts: 0\n"), "p.yaml:9:11: solver.starts: must be at least 1, got '0'");
  EXPECT_EQ(with("  starts: two\n"), "p.yaml:9:11: solver.starts: expected an integer, got 'two'");
  // Every count is bounded as its CLI option is (io/input_limits.hpp).
  EXPECT_EQ(with("  starts: 99999999999\n"),
            "p.yaml:9:11: solver.starts: must be at most 100000, got '99999999999'");
  EXPECT_EQ(with("  starts: " + std::to_string(kMaxStarts + 1) + "\n"),
            "p.yaml:9:11: solver.starts: must be at most 100000, got '100001'");
  EXPECT_EQ(load(kBase + "solver: {starts: " + std::to_string(kMaxStarts) + "}\n").solver.starts,
            kMaxStarts);
  EXPECT_EQ(with("  threads: 1025\n"),
            "p.yaml:9:12: solver.threads: must be at most 1024, got '1025'");
  EXPECT_EQ(with("  max_evaluations: 1000001\n"),
            "p.yaml:9:20: solver.max_evaluations: must be at most 1000000, got '1000001'");
  EXPECT_EQ(with("  seed: -1\n"), "p.yaml:9:9: solver.seed: must be at least 0, got '-1'");
  EXPECT_EQ(with("  seed: 1.5\n"), "p.yaml:9:9: solver.seed: expected an integer, got '1.5'");
  EXPECT_EQ(with("  max_evaluations: 0\n"),
            "p.yaml:9:20: solver.max_evaluations: must be at least 1, got '0'");
  EXPECT_EQ(with("  max_evaluations: 1e3\n"),
            "p.yaml:9:20: solver.max_evaluations: expected an integer, got '1e3'");
  EXPECT_EQ(with("  threads: -2\n"), "p.yaml:9:12: solver.threads: must be at least 0, got '-2'");
  EXPECT_EQ(with("  tolerance: 0\n"), "p.yaml:9:14: solver.tolerance: must be positive, got '0'");
  EXPECT_EQ(with("  constraint_tolerance: -1e-6\n"),
            "p.yaml:9:25: solver.constraint_tolerance: must be positive, got '-1e-6'");
  EXPECT_EQ(load(kBase + "solver: {seed: 0, threads: 0}\n").solver.seed, 0u);
}

}  // namespace
}  // namespace hexapod::io::problem_loader_test
