#include "io/design_writer.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <sstream>

#include "core/units.hpp"
#include "io/input_error.hpp"

namespace hexapod::io {
namespace {

std::string length_text(double m) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6f mm", m / units::kMm);
  return buffer;
}

std::string angle_text(double rad) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.9f deg", rad / units::kDeg);
  return buffer;
}

YAML::Node angle_list(const std::array<double, kLegs>& angles) {
  YAML::Node list(YAML::NodeType::Sequence);
  for (double a : angles) list.push_back(angle_text(a));
  list.SetStyle(YAML::EmitterStyle::Flow);
  return list;
}

}  // namespace

std::string ring_design_yaml(const std::string& start_yaml, const std::string& name,
                             const std::string& source, const RingParameters<double>& rings,
                             const std::vector<std::string>& header) {
  YAML::Node start;
  try {
    start = YAML::Load(start_yaml);
  } catch (const YAML::Exception& e) {
    throw InputError(std::string("the starting design is not YAML: ") + e.what());
  }
  if (!start.IsMap()) throw InputError("the starting design is not a YAML mapping");
  YAML::Node geometry(YAML::NodeType::Map);
  geometry["type"] = "rings";
  geometry["motion_ring_radius"] = length_text(rings.motion_radius);
  geometry["fixed_ring_radius"] = length_text(rings.fixed_radius);
  geometry["plate_separation"] = length_text(rings.plate_separation);
  geometry["joint_plane_separation"] = length_text(rings.joint_separation);
  geometry["motion_ring_angles"] = angle_list(rings.alpha);
  geometry["fixed_ring_angles"] = angle_list(rings.beta);
  geometry["ring_rotation"] = angle_text(rings.delta0);
  geometry["cm_above_motion_plate"] = length_text(rings.cm_above_plate);
  geometry["focal_plane_above_cm"] = length_text(rings.focal_above_cm);

  YAML::Node out(YAML::NodeType::Map);
  out["name"] = name;
  out["source"] = source;
  out["geometry"] = geometry;
  for (const auto& entry : start) {
    const std::string key = entry.first.as<std::string>();
    if (key != "name" && key != "source" && key != "geometry") out[key] = entry.second;
  }
  YAML::Emitter emitter;
  emitter << out;
  std::ostringstream text;
  for (const std::string& line : header) text << "# " << line << "\n";
  text << emitter.c_str() << "\n";
  return text.str();
}

}  // namespace hexapod::io
