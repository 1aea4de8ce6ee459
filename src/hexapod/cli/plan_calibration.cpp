// hexapod plan-calibration [CONFIG] --poses N: which N poses to measure for `calibrate`
// (calibration/plan.hpp, D-optimal by greedy selection and Fedorov exchange) among
// candidates that fill a box about a reference point and respect the stroke, joint-angle and
// clearance limits of a requirement set (calibration/candidate_poses.hpp); the predicted 1-sigma
// of every parameter for a given metrology noise, beside the same number of poses picked at
// random from the same candidates, and the directions the plan still cannot determine. --json
// for machines; --out DIR writes poses.csv (the planned poses in the metrology CSV format, with
// the nominal design's readings there, ready for `simulate-metrology --at`), plan.txt and
// plan.json.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "hexapod/calibration/candidate_poses.hpp"
#include "hexapod/calibration/plan.hpp"
#include "hexapod/cli/calibration_options.hpp"
#include "hexapod/cli/commands.hpp"
#include "hexapod/cli/design_options.hpp"
#include "hexapod/core/rotation.hpp"
#include "hexapod/core/units.hpp"
#include "hexapod/io/format.hpp"
#include "hexapod/io/input_error.hpp"
#include "hexapod/io/metrology_csv.hpp"
#include "hexapod/io/output_dir.hpp"
#include "hexapod/io/quantity.hpp"

namespace hexapod::cli {
namespace {

struct PlanOptions {
  DesignOptions design;
  int poses = 30;
  int candidates = 2000;
  std::uint64_t seed = 1;
  std::string translation = "20 mm", rotation = "1 deg";
  std::string reference = "motion_plate";
  std::string requirements;
  bool no_limits = false;
  CalibrationModelOptions model;
  bool json = false;
  OutputOptions output;
};

// A sigma in its unit: um for lengths, ppm for the gain.
double sigma_value(int p, double sigma) { return p == kGain ? sigma * 1e6 : sigma / units::kUm; }

// `count` distinct indices below n, by a partial Fisher-Yates shuffle on std::mt19937_64 (whose
// output the standard fixes), so a seed gives the same baseline everywhere.
std::vector<int> random_subset(int n, int count, std::uint64_t seed) {
  std::mt19937_64 engine(seed);
  std::vector<int> order(n);
  for (int k = 0; k < n; ++k) order[k] = k;
  for (int k = 0; k < count; ++k) {
    const int pick = k + static_cast<int>(engine() % static_cast<std::uint64_t>(n - k));
    std::swap(order[k], order[pick]);
  }
  order.resize(count);
  std::sort(order.begin(), order.end());
  return order;
}

double worst_sigma_ratio(const LegUncertainty& leg) {
  if (leg.singular_values.size() == 0) return 0;
  return leg.singular_values[leg.singular_values.size() - 1] / leg.singular_values[0];
}

int run_plan(const PlanOptions& o) {
  const LoadedDesign loaded = load_design(o.design);
  const Design& design = loaded.design;
  const CalibrationOptions model = calibration_options(o.model);
  const double translation =
      option_quantity("--translation", o.translation, static_cast<int>(io::Dimension::kLength));
  const double rotation =
      option_quantity("--rotation", o.rotation, static_cast<int>(io::Dimension::kAngle));
  if (!(translation >= 0) || !(rotation >= 0) || translation + rotation == 0)
    throw io::InputError("--translation and --rotation must not be negative, nor both zero");
  const ReferencePoint about = reference_point(o.reference);
  RangeOfMotionRequirement box;
  for (int k = 0; k < 6; ++k) {
    const double half = k < 3 ? translation : rotation;
    if (half > 0) box.axes[k] = AxisRange{-half, half};
  }
  std::optional<MotionLimits> limits;
  std::string limits_text;  // empty: --no-limits
  if (!o.no_limits) {
    const LoadedRequirements req = load_requirements(o.requirements);
    limits = calibration_limits(design.geometry, req.requirements);
    limits_text = "the stroke, joint-angle and clearance limits of " + req.origin;
  }
  const CalibrationCandidates candidates =
      calibration_candidates(design.geometry, about, box, o.candidates, limits);
  const int n = static_cast<int>(candidates.poses.size());
  const CalibrationPlan plan =
      plan_calibration(design.geometry, design.readings.offset, design.readings.gain,
                       candidates.poses, o.poses, model);
  std::vector<Pose<double>> random;
  for (const int k : random_subset(n, o.poses, o.seed)) random.push_back(candidates.poses[k]);
  const std::array<LegUncertainty, kLegs> baseline = predict_calibration(
      design.geometry, design.readings.offset, design.readings.gain, random, model);

  std::ostringstream out;
  nlohmann::json json;
  const std::string about_words(reference_point_words(about));
  out << "hexapod plan-calibration: " << o.poses << " poses for " << design.name << " ("
      << loaded.origin << ")\n"
      << "model: " << calibration_model_text(o.model) << "\n"
      << "candidates: " << candidates.generated << " poses in +-" << o.translation << ", +-"
      << o.rotation << " about the " << about_words << " (corners, axis ends and " << o.candidates
      << " Sobol points); "
      << (limits_text.empty() ? "all kept (--no-limits)"
                              : std::to_string(n) + " inside " + limits_text);
  std::vector<std::string> dropped;
  for (int c = 0; c < kMotionConstraints; ++c)
    if (candidates.dropped[c] > 0)
      dropped.push_back(std::to_string(candidates.dropped[c]) + " " +
                        motion_constraint_name(static_cast<MotionConstraint>(c)));
  if (candidates.unreachable > 0)
    dropped.push_back(std::to_string(candidates.unreachable) + " singular");
  if (!dropped.empty()) {
    out << " (dropped:";
    for (std::size_t k = 0; k < dropped.size(); ++k) out << (k ? ", " : " ") << dropped[k];
    out << ")";
  }
  out << "\n"
      << "plan: D-optimal (the largest sum over the legs of log det of the information), greedy "
         "then "
      << plan.exchanges << (plan.exchanges == 1 ? " exchange" : " exchanges")
      << (plan.converged ? " (no swap improves it)" : "") << "\n"
      << "baseline: " << o.poses << " of the same candidates at random (--seed " << o.seed
      << ")\n\n";

  std::vector<int> columns;  // the parameters free on any leg
  for (int p = 0; p < kLegParameters; ++p) {
    bool any = false;
    for (int i = 0; i < kLegs; ++i) any = any || free_parameters(model, i)[p];
    if (any) columns.push_back(p);
  }
  out << "predicted 1 sigma for " << o.model.noise << " noise (um; gain in ppm):\n"
      << "leg  poses   ";
  for (const int p : columns) out << io::pad_left(leg_parameter_name(p), 10);
  out << "  smallest/largest singular value\n";
  nlohmann::json legs = nlohmann::json::array();
  std::vector<std::string> warnings;
  double worst_gain = 0;
  for (int i = 0; i < kLegs; ++i) {
    nlohmann::json leg_json;
    for (const auto& [name, u] :
         {std::pair<const char*, const LegUncertainty*>{"planned", &plan.predicted[i]},
          {"random", &baseline[i]}}) {
      out << (name[0] == 'p' ? "  " + std::to_string(i + 1) + "  " : std::string(5, ' '))
          << io::pad_right(name, 8);
      nlohmann::json sigma = nlohmann::json::object();
      for (const int p : columns) {
        const bool free = u->free[p];
        out << io::pad_left(free ? io::fixed(sigma_value(p, u->sigma[p]), 2) : "held", 10);
        if (free)
          sigma[std::string(leg_parameter_name(p)) + (p == kGain ? "_ppm" : "_um")] =
              sigma_value(p, u->sigma[p]);
      }
      out << "  " << io::scientific(worst_sigma_ratio(*u), 2) << "\n";
      leg_json[name] = {{"sigma", sigma},
                        {"smallest_over_largest_singular_value", worst_sigma_ratio(*u)}};
    }
    const double planned =
        *std::max_element(plan.predicted[i].sigma.begin(), plan.predicted[i].sigma.end());
    const double random_worst =
        *std::max_element(baseline[i].sigma.begin(), baseline[i].sigma.end());
    if (planned > 0) worst_gain = std::max(worst_gain, random_worst / planned);
    legs.push_back(leg_json);
    for (const std::string& d : undetermined_directions(i, plan.predicted[i], design.geometry))
      warnings.push_back(d);
  }
  out << "\n";
  if (!warnings.empty()) {
    out << "WARNING: even the planned poses cannot determine every parameter (singular values "
           "below "
        << kIdentifiableRatio << " of the largest):\n";
    for (const std::string& s : warnings) out << "  " << s << "\n";
    out << "  widen the box (--translation, --rotation), or add priors (--joint-prior, "
           "--offset-prior), or hold parameters (--hold)\n\n";
  }

  out << "planned poses (displacements about the " << about_words << "):\n"
      << "pose     x (mm)     y (mm)     z (mm)   rx (deg)   ry (deg)   rz (deg)\n";
  io::MetrologyData poses_csv;
  poses_csv.source = "hexapod plan-calibration";
  nlohmann::json poses_json = nlohmann::json::array();
  std::vector<Pose<double>> planned;
  for (const int c : plan.chosen) planned.push_back(candidates.poses[c]);
  const std::vector<Measurement> expected =
      nominal_measurements(design.geometry, design.readings.offset, design.readings.gain, planned);
  for (std::size_t k = 0; k < plan.chosen.size(); ++k) {
    const Vec6<double>& d = candidates.displacements[plan.chosen[k]];
    const std::string id = "P" + std::to_string(k + 1);
    out << io::pad_right(id, 5);
    for (int c = 0; c < 6; ++c)
      out << io::pad_left(
          c < 3 ? io::fixed(d[c] / units::kMm, 3) : io::fixed(d[c] / units::kDeg, 4), 11);
    out << "\n";
    poses_json.push_back(
        {{"pose_id", id},
         {"displacement_mm", {d[0] / units::kMm, d[1] / units::kMm, d[2] / units::kMm}},
         {"rotation_deg", {d[3] / units::kDeg, d[4] / units::kDeg, d[5] / units::kDeg}}});
    io::MetrologyRow row;
    row.pose_id = id;
    row.base_T_platform = expected[k].base_T_platform;
    row.readings = expected[k].readings;
    poses_csv.rows.push_back(row);
  }
  out << "\n";

  json["design"] = design.name;
  json["poses"] = o.poses;
  json["candidates"] = {{"generated", candidates.generated}, {"inside_limits", n}};
  json["reference"] = std::string(reference_point_name(about));
  json["noise"] = o.model.noise;
  json["exchanges"] = plan.exchanges;
  json["converged"] = plan.converged;
  json["log_det_information"] = {{"planned", plan.log_det},
                                 {"random", log_det_information(baseline)}};
  json["worst_sigma_random_over_planned"] = worst_gain;
  json["legs"] = legs;
  json["undetermined"] = warnings;
  json["planned_poses"] = poses_json;

  const std::string text = out.str();
  const std::string json_text = json.dump(2) + "\n";
  if (!o.output.dir.empty()) {
    io::OutputDirectory dir(o.output.dir, o.output.force);
    dir.write(
        "poses.csv",
        io::metrology_csv(poses_csv, {"Planned by hexapod plan-calibration for " + design.name +
                                          " (" + loaded.origin + "): " + std::to_string(o.poses) +
                                          " D-optimal poses in +-" + o.translation + ", +-" +
                                          o.rotation + " about the " + about_words,
                                      "L1..L6: the nominal design's readings at each pose (what to "
                                      "expect), not measurements; measure them, or simulate with "
                                      "simulate-metrology --at"}));
    dir.write("plan.txt", text);
    dir.write("plan.json", json_text);
    dir.commit();
    std::cerr << "hexapod: wrote " << o.output.dir << "/\n";
  }
  std::cout << (o.json ? json_text : text);
  return 0;
}

int run_plan_checked(const PlanOptions& o) {
  try {
    return run_plan(o);
  } catch (const std::invalid_argument& e) {
    throw io::InputError(e.what());
  }
}

}  // namespace

void setup_plan_calibration(CLI::App& app, Command* command) {
  auto options = std::make_shared<PlanOptions>();
  CLI::App* sub = app.add_subcommand(
      "plan-calibration",
      "Choose the poses to measure for a calibration: N D-optimal poses in a box about a "
      "reference point, inside the stroke, joint-angle and clearance limits of a requirement "
      "set, with the predicted 1-sigma of every parameter against N random poses.\nExample: "
      "hexapod plan-calibration configs/decam-configuration-2.yaml --poses 30 --noise 1um --out "
      "results/plan");
  add_design_options(*sub, options->design);
  sub->add_option("--poses", options->poses, "number of poses to plan")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  sub->add_option("--candidates", options->candidates,
                  "Sobol points of the box to choose from (besides its corners and axis ends)")
      ->check(CLI::Range(0, 200000))
      ->capture_default_str();
  sub->add_option("--translation", options->translation, "box +- on x, y, z")
      ->capture_default_str();
  sub->add_option("--rotation", options->rotation, "box +- on each angle")->capture_default_str();
  add_reference_option(*sub, options->reference);
  sub->add_option("--requirements", options->requirements,
                  "requirement set whose stroke, joint cone and clearance the poses respect "
                  "(default: the built-in DECam RFI)");
  sub->add_flag("--no-limits", options->no_limits, "use the whole box, ignoring any limits");
  sub->add_option("--seed", options->seed, "seed of the random baseline")->capture_default_str();
  add_calibration_model_options(*sub, options->model);
  sub->add_flag("--json", options->json, "print the result as JSON");
  add_output_options(*sub, options->output, "poses.csv, plan.txt and plan.json");
  sub->callback(
      [options, command] { *command = [options] { return run_plan_checked(*options); }; });
}

}  // namespace hexapod::cli
