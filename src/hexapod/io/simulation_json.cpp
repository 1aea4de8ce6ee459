#include "hexapod/io/simulation_json.hpp"

#include "hexapod/core/rotation.hpp"
#include "hexapod/core/units.hpp"
#include "hexapod/io/reading_units.hpp"
#include "hexapod/io/run_provenance.hpp"

namespace hexapod::io {
namespace {

nlohmann::json mm_vectors(const std::array<Vec3<double>, kLegs>& truth,
                          const std::array<Vec3<double>, kLegs>& nominal) {
  nlohmann::json out = nlohmann::json::array();
  for (int i = 0; i < kLegs; ++i) {
    const Vec3<double> d = truth[i] - nominal[i];
    out.push_back({d.x() / units::kMm, d.y() / units::kMm, d.z() / units::kMm});
  }
  return out;
}

nlohmann::json text_or_null(const std::string& text) {
  return text.empty() ? nlohmann::json(nullptr) : nlohmann::json(text);
}

// A frame as its x, y, z (mm) and rx, ry, rz (deg, R = Rx Ry Rz).
nlohmann::json frame_json(const Pose<double>& pose) {
  const Vec3<double> angles = tip_tilt_twist_angles(pose.rotation);
  return {{"position_mm",
           {pose.translation.x() / units::kMm, pose.translation.y() / units::kMm,
            pose.translation.z() / units::kMm}},
          {"rotation_deg",
           {angles.x() / units::kDeg, angles.y() / units::kDeg, angles.z() / units::kDeg}}};
}

nlohmann::json points_mm(const std::vector<Vec3<double>>& points) {
  nlohmann::json out = nlohmann::json::array();
  for (const Vec3<double>& p : points)
    out.push_back({p.x() / units::kMm, p.y() / units::kMm, p.z() / units::kMm});
  return out;
}

}  // namespace

nlohmann::json simulation_json(const Design& nominal, const SimulatedMetrology& simulation,
                               const SimulationContext& context, const std::string& dir) {
  const SimulationSettings& s = context.settings;
  nlohmann::json offsets = nlohmann::json::array(), gains = nlohmann::json::array();
  const ReadingUnit reading = simulation.truth_readings.unit;
  for (int i = 0; i < kLegs; ++i) {
    offsets.push_back(simulation.truth_readings.offset[i] / units::kMm);
    gains.push_back(simulation.truth_readings.gain[i] / gain_unit(reading).si_per_unit);
  }
  nlohmann::json files = {{"data", dir + "/data.csv"}, {"truth", dir + "/truth.yaml"}};
  if (simulation.target_form()) files["targets"] = dir + "/targets.yaml";
  return {
      {"design", {{"name", nominal.name}, {"file", context.design_origin}}},
      {"provenance", provenance_json(context.provenance)},
      {"settings",
       {{"seed", s.seed},
        {"pose_seed", s.pose_seed ? nlohmann::json(*s.pose_seed) : nlohmann::json(nullptr)},
        {"at", s.at.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.at)},
        {"translation", s.translation},
        {"rotation", s.rotation},
        {"reference", std::string(reference_point_name(s.about))},
        {"joint_error", s.joint_error},
        {"offset_error", s.offset_error},
        {"gain_error", s.gain_error},
        {"noise", s.noise},
        {"position_noise", s.position_noise},
        {"angle_noise", s.angle_noise},
        {"targets", s.targets},
        {"base_targets", s.base_targets},
        {"survey", text_or_null(s.survey)},
        {"target_noise", s.targets > 0 ? nlohmann::json(s.target_noise) : nlohmann::json(nullptr)},
        {"tracker_frame", text_or_null(s.tracker_frame)},
        {"metrology_frame", text_or_null(s.metrology_frame)},
        {"measured_frame", text_or_null(s.measured_frame)}}},
      {"poses", simulation.true_poses.size()},
      {"truth",
       {{"base_joint_errors_mm", mm_vectors(simulation.truth.a_base, nominal.geometry.a_base)},
        {"platform_joint_errors_mm",
         mm_vectors(simulation.truth.b_platform, nominal.geometry.b_platform)},
        {"reading_offsets_mm", offsets},
        {gains_key("reading_gains", reading), gains},
        {"frames",
         {{"base_T_metrology", frame_json(simulation.base_T_metrology)},
          {"platform_T_measured", frame_json(simulation.platform_T_measured)},
          {"base_T_tracker", frame_json(simulation.base_T_tracker)}}},
        {"targets_platform_mm", points_mm(simulation.survey.platform)},
        {"targets_base_mm", points_mm(simulation.survey.base)}}},
      {"files", files}};
}

}  // namespace hexapod::io
