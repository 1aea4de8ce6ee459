#include "hexapod/io/target_report.hpp"

#include <cmath>
#include <sstream>
#include <vector>

#include "hexapod/calibration/calibration_run.hpp"
#include "hexapod/core/rotation.hpp"
#include "hexapod/core/units.hpp"
#include "hexapod/io/display_columns.hpp"
#include "hexapod/io/display_units.hpp"
#include "hexapod/io/format.hpp"
#include "hexapod/io/text_wrap.hpp"

namespace hexapod::io {
namespace {

constexpr int kTargetColumnWidth = 14;

std::string target_name(char kind, std::size_t index) {
  return std::string(1, kind) + std::to_string(index + 1);
}

// "pose P51 (line 53)", or "pose P51" for data not read from a file.
std::string pose_words(const TargetData& data, int pose) {
  const TargetRow& row = data.rows[pose];
  return "pose " + row.pose_id + (row.line > 0 ? " (line " + std::to_string(row.line) + ")" : "");
}

// The residual table: a row per target, platform then base.
void residual_table(const TargetData& data, const TargetBundle& b, std::ostream& out) {
  std::vector<const TargetResiduals*> rows;
  std::vector<std::string> names;
  for (std::size_t j = 0; j < b.platform_residuals.size(); ++j) {
    rows.push_back(&b.platform_residuals[j]);
    names.push_back(target_name('T', j));
  }
  for (std::size_t c = 0; c < b.base_residuals.size(); ++c) {
    rows.push_back(&b.base_residuals[c]);
    names.push_back(target_name('B', c));
  }
  std::vector<double> rms, max;
  for (const TargetResiduals* r : rows) {
    rms.push_back(r->rms);
    max.push_back(r->max);
  }
  const DisplayColumn rms_unit = length_column(rms), max_unit = length_column(max);
  out << "target" << pad_left("sightings", kTargetColumnWidth)
      << pad_left("rms [" + std::string(rms_unit.unit.name) + "]", kTargetColumnWidth)
      << pad_left("max [" + std::string(max_unit.unit.name) + "]", kTargetColumnWidth)
      << "   down-weighted\n";
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const TargetResiduals& t = *rows[r];
    out << "  " << pad_right(names[r], 4) << pad_left(std::to_string(t.seen), kTargetColumnWidth)
        << pad_left(rms_unit.text(t.rms), kTargetColumnWidth)
        << pad_left(max_unit.text(t.max), kTargetColumnWidth) << "   " << t.down_weighted;
    if (t.down_weighted > 0) out << ", from " << pose_words(data, t.first_down_weighted);
    out << "\n";
  }
}

std::vector<std::string> moved_lines(const TargetData& data, const TargetBundle& b) {
  std::vector<std::string> lines;
  const auto add = [&](const std::vector<TargetResiduals>& residuals, char kind) {
    for (std::size_t j = 0; j < residuals.size(); ++j) {
      const TargetResiduals& r = residuals[j];
      if (r.down_weighted == 0) continue;
      lines.push_back(target_name(kind, j) + ": " + std::to_string(r.down_weighted) + " of " +
                      std::to_string(r.seen) + " sightings down-weighted, the first at " +
                      pose_words(data, r.first_down_weighted) + "; residual rms " +
                      length_text(r.rms));
    }
  };
  add(b.platform_residuals, 'T');
  add(b.base_residuals, 'B');
  return lines;
}

// The estimated targets' positions (mm) and their 1 sigma, one unit per sigma column.
void estimated_table(const TargetBundle& b, std::ostream& out) {
  std::vector<double> sigmas;
  for (const Vec3<double>& s : b.target_sigmas)
    for (int a = 0; a < 3; ++a) sigmas.push_back(s[a]);
  const DisplayColumn sigma = length_column(sigmas);
  out << wrap_text(
             "the targets' positions as estimated (platform frame: that of the fitted platform "
             "joints' rigid fit onto the nominal ones), 1 sigma in " +
                 std::string(sigma.unit.name) + ":",
             "", "  ")
      << "target" << pad_left("x [mm]", 12) << pad_left("y [mm]", 12) << pad_left("z [mm]", 12)
      << pad_left("sigma x", 12) << pad_left("sigma y", 12) << pad_left("sigma z", 12) << "\n";
  for (std::size_t j = 0; j < b.targets_platform.size(); ++j) {
    out << "  " << pad_right(target_name('T', j), 4);
    for (int a = 0; a < 3; ++a)
      out << pad_left(fixed(b.targets_platform[j][a] / units::kMm, 3), 12);
    for (int a = 0; a < 3; ++a) out << pad_left(sigma.text(b.target_sigmas[j][a]), 12);
    out << "\n";
  }
}

constexpr int kFrameCellWidth = 16;

// The tracker frame as a small table: x, y, z (mm, to 1 nm) and rx, ry, rz (deg, R = Rx Ry Rz)
// over their 1 sigma in units that read well.
void frame_table(const TargetBundle& b, std::ostream& out) {
  const char* names[] = {"x", "y", "z", "rx", "ry", "rz"};
  const Vec3<double> angles = tip_tilt_twist_angles(b.base_T_tracker.rotation);
  out << "  ";
  for (const char* name : names) out << pad_left(name, kFrameCellWidth);
  out << "\n  ";
  for (int a = 0; a < 3; ++a)
    out << pad_left(fixed(b.base_T_tracker.translation[a] / units::kMm, 6) + " mm",
                    kFrameCellWidth);
  for (int a = 0; a < 3; ++a)
    out << pad_left(fixed(angles[a] / units::kDeg, 6) + " deg", kFrameCellWidth);
  out << "\n  ";
  for (int a = 0; a < 6; ++a)
    out << pad_left("+-" + (a < 3 ? length_text(b.frame_sigma[a]) : angle_text(b.frame_sigma[a])),
                    kFrameCellWidth);
  out << "\n";
}

nlohmann::json variance_factor_json(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nullptr;
}

nlohmann::json triple(const Vec3<double>& v, double unit) {
  return {v[0] / unit, v[1] / unit, v[2] / unit};
}

nlohmann::json pose_json(const Pose<double>& pose, const Vec6<double>& sigma) {
  return {{"position_mm", triple(pose.translation, units::kMm)},
          {"rotation_deg", triple(tip_tilt_twist_angles(pose.rotation), units::kDeg)},
          {"sigma_position_um", triple(sigma.head<3>(), units::kUm)},
          {"sigma_rotation_arcsec", triple(sigma.tail<3>(), units::kArcsec)}};
}

nlohmann::json residuals_json(const TargetData& data, const TargetResiduals& r,
                              const std::string& name) {
  return {{"target", name},
          {"sightings", r.seen},
          {"residual_rms_um", r.rms / units::kUm},
          {"residual_max_um", r.max / units::kUm},
          {"down_weighted", r.down_weighted},
          {"first_down_weighted_pose",
           r.down_weighted > 0 ? nlohmann::json(data.rows[r.first_down_weighted].pose_id)
                               : nlohmann::json(nullptr)}};
}

}  // namespace

std::string target_text(const TargetData& data, const TargetBundle& b,
                        const TargetContext& context) {
  std::ostringstream out;
  const std::string platform = std::to_string(b.targets_platform.size()) + " on the platform";
  const std::string base = b.base_residuals.empty()
                               ? ""
                               : ", " + std::to_string(b.base_residuals.size()) + " on the base";
  const std::string targets =
      b.targets_estimated ? platform + ", positions estimated" +
                                (base.empty() ? "" : base + " from the survey " + context.survey)
                          : platform + base + ", positions from the survey " + context.survey;
  out << wrap_text("laser-tracker targets: " + targets + "; noise " + context.target_noise +
                       " per coordinate; residuals are the lengths of sighted minus modelled "
                       "positions:",
                   "", "  ");
  residual_table(data, b, out);
  out << "\n";
  const std::vector<std::string> moved = moved_lines(data, b);
  if (!moved.empty()) {
    out << wrap_text(
        "WARNING: targets whose sightings the robust stage down-weights (a Cauchy "
        "loss bending at " +
            fixed(kTargetLossScale, 0) + " sigmas, weight < " + fixed(kOutlierWeight, 1) +
            "): moved on their nests or knocked off them? Re-seat and re-survey "
            "them, or leave them out:",
        "", "  ");
    for (const std::string& line : moved) out << wrap_text(line, "  ", "    ");
    out << "\n";
  }
  if (b.targets_estimated) {
    estimated_table(b, out);
    out << "\n";
  }
  out << wrap_text(std::string("tracker frame (base_T_tracker, R = Rx Ry Rz) and its 1 sigma, ") +
                       (b.frame_from_base_targets
                            ? "fixed by the base targets:"
                            : "fitted with the legs (the base frame is that of the fitted base "
                              "joints' rigid fit onto the nominal ones):"),
                   "", "  ");
  frame_table(b, out);
  Vec6<double> largest = Vec6<double>::Zero();
  for (const TrackedPose& p : b.poses) largest = largest.cwiseMax(p.sigma);
  out << wrap_text(std::to_string(b.poses.size()) +
                       " poses estimated (base frame); 1 sigma at most " +
                       length_text(largest.head<3>().maxCoeff()) + " (position) and " +
                       angle_text(largest.tail<3>().maxCoeff()) + " (turn)",
                   "", "  ")
      << wrap_text("bundle: " + std::to_string(b.unknowns) + " unknowns (" +
                       std::to_string(b.gauge) + " of them the gauge), " +
                       std::to_string(b.residual_rows) + " residuals, variance factor " +
                       (std::isfinite(b.variance_factor) ? fixed(b.variance_factor, 3) : "n/a") +
                       "; robust stage " + (b.robust ? "run" : "not needed") +
                       (b.covariance_full_rank ? ""
                                               : "; the covariance leaves out directions the "
                                                 "data cannot determine"),
                   "", "  ")
      << "\n";
  return out.str();
}

nlohmann::json target_json(const TargetData& data, const TargetBundle& b,
                           const TargetContext& context) {
  nlohmann::json platform = nlohmann::json::array(), base = nlohmann::json::array(),
                 moved = nlohmann::json::array(), poses = nlohmann::json::array();
  for (std::size_t j = 0; j < b.platform_residuals.size(); ++j) {
    nlohmann::json t = residuals_json(data, b.platform_residuals[j], target_name('T', j));
    t["position_mm"] = triple(b.targets_platform[j], units::kMm);
    t["sigma_um"] =
        b.targets_estimated ? triple(b.target_sigmas[j], units::kUm) : nlohmann::json(nullptr);
    platform.push_back(t);
    if (b.platform_residuals[j].down_weighted > 0) moved.push_back(target_name('T', j));
  }
  for (std::size_t c = 0; c < b.base_residuals.size(); ++c) {
    base.push_back(residuals_json(data, b.base_residuals[c], target_name('B', c)));
    if (b.base_residuals[c].down_weighted > 0) moved.push_back(target_name('B', c));
  }
  for (std::size_t k = 0; k < b.poses.size(); ++k) {
    nlohmann::json p = pose_json(b.poses[k].base_T_platform, b.poses[k].sigma);
    p["pose_id"] = data.rows[k].pose_id;
    poses.push_back(p);
  }
  nlohmann::json frame = pose_json(b.base_T_tracker, b.frame_sigma);
  frame["from_base_targets"] = b.frame_from_base_targets;
  return {
      {"survey", context.survey.empty() ? nlohmann::json(nullptr) : nlohmann::json(context.survey)},
      {"target_noise", context.target_noise},
      {"targets_estimated", b.targets_estimated},
      {"platform_targets", platform},
      {"base_targets", base},
      {"moved_targets", moved},
      {"tracker_frame", frame},
      {"poses", poses},
      {"unknowns", b.unknowns},
      {"gauge", b.gauge},
      {"residuals", b.residual_rows},
      {"variance_factor", variance_factor_json(b.variance_factor)},
      {"robust_stage", b.robust},
      {"covariance_full_rank", b.covariance_full_rank}};
}

}  // namespace hexapod::io
