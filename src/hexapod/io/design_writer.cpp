#include "hexapod/io/design_writer.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "hexapod/core/rotation.hpp"
#include "hexapod/core/units.hpp"
#include "hexapod/io/input_error.hpp"
#include "hexapod/io/reading_units.hpp"

namespace hexapod::io {
namespace {

// `value` with `decimals` decimals and `unit`; a value that rounds to zero is written 0, not -0.
std::string fixed_yaml_text(double value, int decimals, const char* unit) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f %s", decimals, value, unit);
  std::string text = buffer;
  if (text[0] == '-' && text.find_first_not_of("0.", 1) == text.find(' ')) text.erase(0, 1);
  return text;
}

std::string yaml_length_text(double m) { return fixed_yaml_text(m / units::kMm, 6, "mm"); }

// Joint coordinates and offsets: 9 decimals in mm (1 pm), below any calibration's uncertainty.
std::string fine_yaml_length_text(double m) { return fixed_yaml_text(m / units::kMm, 9, "mm"); }

std::string yaml_angle_text(double rad) { return fixed_yaml_text(rad / units::kDeg, 9, "deg"); }

YAML::Node angle_list(const std::array<double, kLegs>& angles) {
  YAML::Node list(YAML::NodeType::Sequence);
  for (double a : angles) list.push_back(yaml_angle_text(a));
  list.SetStyle(YAML::EmitterStyle::Flow);
  return list;
}

// The design file: name, source, geometry, then the start's other blocks, with `extra` blocks
// replacing the start's of the same key.
std::string design_yaml(const std::string& start_yaml, const std::string& name,
                        const std::string& source, const YAML::Node& geometry,
                        const std::vector<std::pair<std::string, YAML::Node>>& extra,
                        const std::vector<std::string>& header) {
  YAML::Node start;
  try {
    start = YAML::Load(start_yaml);
  } catch (const YAML::Exception& e) {
    throw InputError(std::string("the starting design is not YAML: ") + e.what());
  }
  if (!start.IsMap()) throw InputError("the starting design is not a YAML mapping");
  YAML::Node out(YAML::NodeType::Map);
  out["name"] = name;
  out["source"] = source;
  out["geometry"] = geometry;
  for (const auto& entry : start) {
    const std::string key = entry.first.as<std::string>();
    const bool replaced =
        std::any_of(extra.begin(), extra.end(), [&](const auto& e) { return e.first == key; });
    if (key != "name" && key != "source" && key != "geometry" && !replaced) out[key] = entry.second;
  }
  for (const auto& [key, node] : extra) out[key] = node;
  YAML::Emitter emitter;
  emitter << out;
  std::ostringstream text;
  for (const std::string& line : header) text << "# " << line << "\n";
  text << emitter.c_str() << "\n";
  return text.str();
}

YAML::Node point_mm(const Vec3<double>& p) {
  YAML::Node list(YAML::NodeType::Sequence);
  for (int k = 0; k < 3; ++k) list.push_back(fine_yaml_length_text(p[k]));
  list.SetStyle(YAML::EmitterStyle::Flow);
  return list;
}

}  // namespace

std::string ring_design_yaml(const std::string& start_yaml, const std::string& name,
                             const std::string& source, const RingParameters<double>& rings,
                             const std::vector<std::string>& header) {
  YAML::Node geometry(YAML::NodeType::Map);
  geometry["type"] = "rings";
  geometry["motion_ring_radius"] = yaml_length_text(rings.motion_radius);
  geometry["fixed_ring_radius"] = yaml_length_text(rings.fixed_radius);
  geometry["plate_separation"] = yaml_length_text(rings.plate_separation);
  geometry["joint_plane_separation"] = yaml_length_text(rings.joint_separation);
  geometry["motion_ring_angles"] = angle_list(rings.alpha);
  geometry["fixed_ring_angles"] = angle_list(rings.beta);
  geometry["ring_rotation"] = yaml_angle_text(rings.delta0);
  geometry["cm_above_motion_plate"] = yaml_length_text(rings.cm_above_plate);
  geometry["focal_plane_above_cm"] = yaml_length_text(rings.focal_above_cm);
  return design_yaml(start_yaml, name, source, geometry, {}, header);
}

std::string joints_design_yaml(const std::string& start_yaml, const std::string& name,
                               const std::string& source, const Geometry<double>& g,
                               const LegReadings& readings, const std::vector<std::string>& header,
                               bool with_reference_points) {
  YAML::Node geometry(YAML::NodeType::Map);
  geometry["type"] = "joints";
  YAML::Node base(YAML::NodeType::Sequence), platform(YAML::NodeType::Sequence);
  for (int i = 0; i < kLegs; ++i) {
    base.push_back(point_mm(g.a_base[i]));
    platform.push_back(point_mm(g.b_platform[i]));
  }
  geometry["base_joints"] = base;
  geometry["platform_joints"] = platform;
  YAML::Node pose(YAML::NodeType::Map);
  pose["translation"] = point_mm(g.base_T_platform_nominal.translation);
  const Vec3<double> angles = tip_tilt_twist_angles(g.base_T_platform_nominal.rotation);
  std::array<double, 3> rotation = {angles[0], angles[1], angles[2]};
  YAML::Node rotation_node(YAML::NodeType::Sequence);
  for (double a : rotation) rotation_node.push_back(yaml_angle_text(a));
  rotation_node.SetStyle(YAML::EmitterStyle::Flow);
  pose["rotation"] = rotation_node;
  geometry["platform_pose"] = pose;
  if (with_reference_points) {
    YAML::Node references(YAML::NodeType::Map);
    for (int k = 0; k < kReferencePoints; ++k)
      references[std::string(reference_point_name(static_cast<ReferencePoint>(k)))] =
          point_mm(g.reference_platform[k]);
    geometry["reference_points"] = references;
  }

  YAML::Node offsets(YAML::NodeType::Sequence), gains(YAML::NodeType::Sequence);
  for (int i = 0; i < kLegs; ++i) {
    offsets.push_back(fine_yaml_length_text(readings.offset[i]));
    gains.push_back(gain_text(readings.gain[i], readings.unit));
  }
  offsets.SetStyle(YAML::EmitterStyle::Flow);
  gains.SetStyle(YAML::EmitterStyle::Flow);
  YAML::Node readings_node(YAML::NodeType::Map);
  const std::string_view unit = reading_unit_symbol_of(readings);
  if (unit != kReadingUnitSymbols.front().symbol) readings_node["unit"] = std::string(unit);
  readings_node["offset"] = offsets;
  readings_node["gain"] = gains;
  return design_yaml(start_yaml, name, source, geometry, {{"readings", readings_node}}, header);
}

}  // namespace hexapod::io
