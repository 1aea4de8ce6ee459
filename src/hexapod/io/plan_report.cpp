#include "hexapod/io/plan_report.hpp"

#include <algorithm>
#include <array>
#include <sstream>
#include <utility>
#include <vector>

#include "hexapod/core/units.hpp"
#include "hexapod/io/display_columns.hpp"
#include "hexapod/io/format.hpp"
#include "hexapod/io/metrology_csv.hpp"
#include "hexapod/io/null_direction_text.hpp"
#include "hexapod/io/text_wrap.hpp"

namespace hexapod::io {
namespace {

constexpr int kSigmaWidth = 9;  // the sigma table's parameter columns
constexpr int kPoseWidth = 13;  // the planned poses' columns: "  rx [arcsec]"

// A predicted 1 sigma in the JSON's units: um for lengths, ppm of the nominal gain for the gain
// (whose sigma the fit gives relative to it).
double sigma_display(int p, double sigma) { return p == kGain ? sigma * 1e6 : sigma / units::kUm; }

double singular_value_ratio(const LegUncertainty& leg) {
  if (leg.singular_values.size() == 0) return 0;
  return leg.singular_values[leg.singular_values.size() - 1] / leg.singular_values[0];
}

// "the stroke, joint-angle and clearance limits of FILE" or "" (none).
std::string limits_text(const PlanContext& context) {
  if (context.limits_origin.empty()) return "";
  return "the stroke, joint-angle and clearance limits of " + context.limits_origin;
}

std::string candidates_line(const CalibrationPlanRequest& request, const CalibrationPlanRun& run,
                            const PlanContext& context) {
  const CalibrationCandidates& c = run.candidates;
  std::ostringstream out;
  out << "candidates: " << c.generated << " poses in +-" << context.translation << ", +-"
      << context.rotation << " about the " << reference_point_words(request.about)
      << " (corners, axis ends and " << request.candidates << " Sobol points); "
      << (context.limits_origin.empty()
              ? "all kept (--no-limits)"
              : std::to_string(c.poses.size()) + " inside " + limits_text(context));
  std::vector<std::string> dropped;
  for (int k = 0; k < kMotionConstraints; ++k)
    if (c.dropped[k] > 0)
      dropped.push_back(std::to_string(c.dropped[k]) + " " +
                        motion_constraint_name(static_cast<MotionConstraint>(k)));
  if (c.unreachable > 0) dropped.push_back(std::to_string(c.unreachable) + " singular");
  if (!dropped.empty()) {
    out << " (dropped:";
    for (std::size_t k = 0; k < dropped.size(); ++k) out << (k ? ", " : " ") << dropped[k];
    out << ")";
  }
  return out.str();
}

// The parameters free on any leg: the columns of the sigma table.
std::vector<int> sigma_columns(const CalibrationPlanRun& run) {
  std::vector<int> columns;
  for (int p = 0; p < kLegParameters; ++p) {
    bool any = false;
    for (const LegUncertainty& leg : run.plan.predicted) any = any || leg.free[p];
    if (any) columns.push_back(p);
  }
  return columns;
}

// The planned and the random rows of each leg.
std::array<std::pair<const char*, const LegUncertainty*>, 2> leg_rows(const CalibrationPlanRun& run,
                                                                      int i) {
  return {{{"planned", &run.plan.predicted[i]}, {"random", &run.baseline[i]}}};
}

// The predicted sigmas, a column per parameter in one unit (um or mm; ppm or % of the nominal
// gain for the gain) for the planned and the random rows alike, and the conditioning of each
// leg's problem, explained below.
void sigma_table(const CalibrationPlanRun& run, const PlanContext& context, std::ostream& out) {
  const std::vector<int> columns = sigma_columns(run);
  const auto shown = [](int, const LegUncertainty& u, int p) { return u.sigma[p]; };
  std::vector<DisplayColumn> unit;
  for (const int p : columns) {
    std::vector<double> values;
    for (int i = 0; i < kLegs; ++i)
      for (const auto& [name, u] : leg_rows(run, i))
        if (u->free[p]) values.push_back(shown(i, *u, p));
    unit.push_back(p == kGain ? ratio_column(values) : length_column(values));
  }
  out << wrap_text("predicted 1 sigma of each parameter for " + context.noise + " noise:", "", "  ")
      << "leg  poses   ";
  for (const int p : columns) out << pad_left(leg_parameter_name(p), kSigmaWidth);
  out << pad_left("sv ratio", 10) << "\n" << std::string(13, ' ');
  for (const DisplayColumn& u : unit) out << pad_left(u.unit.name, kSigmaWidth);
  out << pad_left("(1)", 10) << "\n";
  for (int i = 0; i < kLegs; ++i) {
    for (const auto& [name, u] : leg_rows(run, i)) {
      out << (name[0] == 'p' ? "  " + std::to_string(i + 1) + "  " : std::string(5, ' '))
          << pad_right(name, 8);
      for (std::size_t c = 0; c < columns.size(); ++c)
        out << pad_left(u->free[columns[c]] ? unit[c].text(shown(i, *u, columns[c])) : "held",
                        kSigmaWidth);
      out << pad_left(scientific(singular_value_ratio(*u), 2), 10) << "\n";
    }
  }
  out << wrap_text(
      "(1) the smallest over the largest singular value of the leg's weighted "
      "Jacobian: how well its least determined combination of parameters is seen; "
      "below " +
          significant(kIdentifiableRatio, 3) + " it counts as undetermined",
      "", "    ");
  if (std::find(columns.begin(), columns.end(), kGain) != columns.end())
    out << wrap_text("gain: relative to the nominal gain", "", "  ");
  out << "\n";
}

std::vector<std::string> plan_undetermined_lines(const CalibrationPlanRun& run) {
  std::vector<std::string> lines;
  for (const std::vector<NullDirection>& leg : run.undetermined)
    for (const std::string& line : undetermined_directions(leg)) lines.push_back(line);
  return lines;
}

}  // namespace

std::string plan_text(const Design& nominal, const CalibrationPlanRequest& request,
                      const CalibrationPlanRun& run, const PlanContext& context) {
  std::ostringstream out;
  out << wrap_text("hexapod plan-calibration: " + std::to_string(request.poses) + " poses for " +
                       nominal.name,
                   "", "  ")
      << provenance_text(context.provenance, "") << wrap_text("model: " + context.model, "", "  ")
      << wrap_text(candidates_line(request, run, context), "", "  ")
      << wrap_text("plan: D-optimal, the " + std::to_string(request.poses) +
                       " candidates that together determine the parameters best",
                   "", "  ")
      << "  (the largest log det of the Fisher information, summed over the legs)\n"
      << wrap_text("baseline: " + std::to_string(request.poses) +
                       " of the same candidates at random (--seed " + std::to_string(request.seed) +
                       "), for comparison",
                   "", "  ")
      << "\n";
  sigma_table(run, context, out);
  const std::vector<std::string> warnings = plan_undetermined_lines(run);
  if (!warnings.empty()) {
    out << "WARNING: even the planned poses cannot determine every parameter:\n";
    for (const std::string& s : warnings) out << wrap_text(s, "  ", "    ");
    out << wrap_text(
               "widen the box (--translation, --rotation), or add priors (--joint-prior, "
               "--offset-prior), or hold parameters (--hold)",
               "  ", "    ")
        << "\n";
  }
  std::array<std::vector<double>, 6> displacement;
  for (const int chosen : run.plan.chosen)
    for (int c = 0; c < 6; ++c) displacement[c].push_back(run.candidates.displacements[chosen][c]);
  std::array<DisplayColumn, 6> unit;
  for (int c = 0; c < 6; ++c) unit[c] = motion_column(c, displacement[c]);
  const char* names[] = {"x", "y", "z", "rx", "ry", "rz"};
  out << "planned poses (displacements about the " << reference_point_words(request.about)
      << "):\npose ";
  for (int c = 0; c < 6; ++c)
    out << pad_left(std::string(names[c]) + " [" + unit[c].unit.name + "]", kPoseWidth);
  out << "\n";
  for (std::size_t k = 0; k < run.plan.chosen.size(); ++k) {
    out << pad_right(generated_pose_id(k), 5);
    for (int c = 0; c < 6; ++c) out << pad_left(unit[c].text(displacement[c][k]), kPoseWidth);
    out << "\n";
  }
  out << "\n";
  return out.str();
}

nlohmann::json plan_json(const Design& nominal, const CalibrationPlanRequest& request,
                         const CalibrationPlanRun& run, const PlanContext& context) {
  const std::vector<int> columns = sigma_columns(run);
  nlohmann::json legs = nlohmann::json::array();
  for (int i = 0; i < kLegs; ++i) {
    nlohmann::json leg;
    for (const auto& [name, u] : leg_rows(run, i)) {
      nlohmann::json sigma = nlohmann::json::object();
      for (const int p : columns)
        if (u->free[p])
          sigma[std::string(leg_parameter_name(p)) + (p == kGain ? "_ppm" : "_um")] =
              sigma_display(p, u->sigma[p]);
      leg[name] = {{"sigma", sigma},
                   {"smallest_over_largest_singular_value", singular_value_ratio(*u)}};
    }
    legs.push_back(leg);
  }
  nlohmann::json poses = nlohmann::json::array();
  for (std::size_t k = 0; k < run.plan.chosen.size(); ++k) {
    const Vec6<double>& d = run.candidates.displacements[run.plan.chosen[k]];
    poses.push_back(
        {{"pose_id", generated_pose_id(k)},
         {"displacement_mm", {d[0] / units::kMm, d[1] / units::kMm, d[2] / units::kMm}},
         {"rotation_deg", {d[3] / units::kDeg, d[4] / units::kDeg, d[5] / units::kDeg}}});
  }
  nlohmann::json json;
  json["design"] = nominal.name;
  json["poses"] = request.poses;
  json["provenance"] = provenance_json(context.provenance);
  json["candidates"] = {{"generated", run.candidates.generated},
                        {"inside_limits", static_cast<int>(run.candidates.poses.size())}};
  json["reference"] = std::string(reference_point_name(request.about));
  json["noise"] = context.noise;
  json["exchanges"] = run.plan.exchanges;
  json["converged"] = run.plan.converged;
  json["log_det_information"] = {{"planned", run.plan.log_det}, {"random", run.baseline_log_det}};
  json["worst_sigma_random_over_planned"] = run.worst_sigma_random_over_planned;
  json["legs"] = legs;
  json["undetermined"] = plan_undetermined_lines(run);
  json["planned_poses"] = poses;
  return json;
}

std::string plan_poses_csv(const Design& nominal, const CalibrationPlanRequest& request,
                           const CalibrationPlanRun& run, const PlanContext& context) {
  return metrology_csv(
      metrology_data("hexapod plan-calibration", run.expected, nominal.readings),
      with_provenance(
          {"Planned by hexapod plan-calibration for " + nominal.name + " (" +
               context.design_origin + "): " + std::to_string(request.poses) +
               " D-optimal poses in +-" + context.translation + ", +-" + context.rotation +
               " about the " + std::string(reference_point_words(request.about)),
           "L1..L6: the nominal design's readings at each pose (what to expect), not measurements; "
           "measure them, or simulate with simulate-metrology --at"},
          context.provenance));
}

}  // namespace hexapod::io
