#include "hexapod/io/design_loader.hpp"

#include <yaml-cpp/yaml.h>

#include <Eigen/Eigenvalues>
#include <array>
#include <charconv>
#include <optional>
#include <string_view>
#include <utility>
#include <variant>

#include "hexapod/analysis/errors.hpp"
#include "hexapod/analysis/geometry_checks.hpp"
#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/rotation.hpp"
#include "hexapod/core/units.hpp"
#include "hexapod/io/format.hpp"
#include "hexapod/io/input_error.hpp"
#include "hexapod/io/input_file.hpp"
#include "hexapod/io/quantity.hpp"
#include "hexapod/io/quoted.hpp"
#include "hexapod/io/reading_units.hpp"

namespace hexapod::io {
namespace {

constexpr std::string_view kReadingKeys[] = {"unit", "offset", "gain"};
constexpr std::string_view kPayloadKeys[] = {"mass", "inertia", "cylinder"};
constexpr std::string_view kInertiaKeys[] = {"xx", "yy", "zz", "xy", "xz", "yz"};
constexpr std::string_view kCylinderKeys[] = {"diameter", "length"};
constexpr std::string_view kLegKeys[] = {
    "modulus", "diameter", "area", "axial_stiffness", "joint_stiffness", "actuator_stiffness"};
constexpr std::string_view kRingKeys[] = {"type",
                                          "motion_ring_radius",
                                          "fixed_ring_radius",
                                          "plate_separation",
                                          "joint_plane_separation",
                                          "motion_ring_angles",
                                          "fixed_ring_angles",
                                          "ring_rotation",
                                          "cm_above_motion_plate",
                                          "focal_plane_above_cm"};
constexpr std::string_view kJointKeys[] = {"type", "base_joints", "platform_joints",
                                           "platform_pose", "reference_points"};
constexpr std::string_view kPoseKeys[] = {"translation", "rotation"};
constexpr std::array<std::string_view, kReferencePoints> kReferenceKeys = {
    reference_point_name(ReferencePoint::kMotionPlate),
    reference_point_name(ReferencePoint::kCentreOfMass),
    reference_point_name(ReferencePoint::kFocalPlane)};

std::array<Vec3<double>, kLegs> read_joints_m(const Document& doc, const Value& value) {
  const std::vector<Value> items = read_items(doc, value, kLegs, "joints");
  std::array<Vec3<double>, kLegs> joints_m;
  for (int i = 0; i < kLegs; ++i) joints_m[i] = read_point_m(doc, items[i]);
  return joints_m;
}

RingParameters<double> read_rings(const Document& doc, const Mapping& geometry) {
  RingParameters<double> p;
  p.motion_radius = read_positive_length(doc, geometry.required("motion_ring_radius"));
  p.fixed_radius = read_positive_length(doc, geometry.required("fixed_ring_radius"));
  p.plate_separation = read_positive_length(doc, geometry.required("plate_separation"));
  p.joint_separation = read_positive_length(doc, geometry.required("joint_plane_separation"));
  p.alpha = read_quantities<kLegs>(doc, geometry.required("motion_ring_angles"), Dimension::kAngle,
                                   "angles");
  p.beta = read_quantities<kLegs>(doc, geometry.required("fixed_ring_angles"), Dimension::kAngle,
                                  "angles");
  const std::optional<Value> rotation = geometry.optional("ring_rotation");
  p.delta0 = rotation ? read_quantity(doc, *rotation, Dimension::kAngle) : 0.0;
  p.cm_above_plate =
      read_quantity(doc, geometry.required("cm_above_motion_plate"), Dimension::kLength);
  p.focal_above_cm =
      read_quantity(doc, geometry.required("focal_plane_above_cm"), Dimension::kLength);
  return p;
}

Pose<double> read_pose(const Document& doc, const Value& value) {
  const Mapping pose_map(doc, value);
  pose_map.check_known(kPoseKeys);
  Pose<double> pose;
  pose.translation = read_point_m(doc, pose_map.required("translation"));
  if (const std::optional<Value> rotation = pose_map.optional("rotation")) {
    const std::array<double, 3> angles_rad =
        read_quantities<3>(doc, *rotation, Dimension::kAngle, "angles [theta_x, theta_y, theta_z]");
    pose.rotation = tip_tilt_twist(angles_rad[0], angles_rad[1], angles_rad[2]);
  }
  return pose;
}

// The joints, the nominal pose (the identity when not given) and the reference points (each the
// platform frame's origin when `reference_points` is not given: *references_given false).
Geometry<double> read_joint_geometry(const Document& doc, const Mapping& geometry,
                                     bool* references_given) {
  Geometry<double> g;
  g.a_base = read_joints_m(doc, geometry.required("base_joints"));
  g.b_platform = read_joints_m(doc, geometry.required("platform_joints"));
  if (const std::optional<Value> pose = geometry.optional("platform_pose"))
    g.base_T_platform_nominal = read_pose(doc, *pose);
  g.reference_platform.fill(Vec3<double>::Zero());
  const std::optional<Value> references_value = geometry.optional("reference_points");
  *references_given = references_value.has_value();
  if (!references_value) return g;
  const Mapping references(doc, *references_value);
  references.check_known(kReferenceKeys);
  for (int k = 0; k < kReferencePoints; ++k)
    g.reference_platform[k] = read_point_m(doc, references.required(kReferenceKeys[k]));
  return g;
}

// Whether check_geometry's failure of joints at the identity pose is one a platform pose can
// cure (a singular Jacobian or a leg of zero length there), not finite joints whose lengths
// overflow or two legs on the same two joints.
bool pose_can_cure(const Geometry<double>& g) {
  if (!leg_lengths(g, g.base_T_platform_nominal).allFinite()) return false;
  for (int i = 0; i < kLegs; ++i)
    for (int j = i + 1; j < kLegs; ++j)
      if (g.a_base[i] == g.a_base[j] && g.b_platform[i] == g.b_platform[j]) return false;
  return true;
}

// A joints design without platform_pose whose joints fail check_geometry at the identity pose:
// the pose is what is missing (the joints are given in frames that are apart).
[[noreturn]] void missing_platform_pose(const Document& doc, const Value& geometry) {
  doc.fail(geometry.place,
           "no platform_pose: at the identity pose, which stands in for it, these joints do not "
           "make a hexapod that holds its platform; give geometry.platform_pose, the nominal "
           "pose of the platform frame in the base frame (translation: [x, y, z] and, if it is "
           "turned, rotation: [theta_x, theta_y, theta_z])" +
               doc.overrides_inside(geometry.place.path));
}

// A quantity for every leg, positive unless `signed_values`: one value for all six, or a sequence
// of six.
std::array<double, kLegs> read_per_leg(const Document& doc, const Value& value, Dimension dimension,
                                       bool signed_values = false) {
  const auto read_one = [&](const Value& v) {
    return signed_values ? read_quantity(doc, v, dimension) : read_positive(doc, v, dimension);
  };
  std::array<double, kLegs> per_leg;
  if (!value.node.IsSequence()) {
    per_leg.fill(read_one(value));
    return per_leg;
  }
  const std::vector<Value> items = read_items(
      doc, value, kLegs, std::string(dimension_name(dimension)) + " values, one per leg");
  for (int i = 0; i < kLegs; ++i) per_leg[i] = read_one(items[i]);
  return per_leg;
}

// A positive gain in the unit `readings.unit` calls for; a gain of the wrong kind says which unit
// the readings are in.
double read_gain(const Document& doc, const Value& value, const LegReadings& readings) {
  const Dimension dimension = gain_dimension(readings.unit);
  const std::string unit_note =
      " (readings.unit is " + std::string(reading_unit_symbol_of(readings)) +
      ": the readings are " + std::string(reading_unit_words(readings.unit)) + ")";
  if (!value.node.IsScalar() && !value.node.IsNull())
    doc.fail(value.place, "expected " + std::string(dimension_name(dimension)) + ", got " +
                              describe(value.node));
  double gain = 0;
  try {
    gain = parse_quantity(value.node.Scalar(), dimension);
  } catch (const QuantityError& e) {
    doc.fail(value.place, e.what() + unit_note);
  }
  if (!(gain > 0)) doc.fail(value.place, "must be positive, got " + describe(value.node));
  return gain;
}

LegReadings read_readings(const Document& doc, const Value& value) {
  const Mapping readings_map(doc, value);
  readings_map.check_known(kReadingKeys);
  LegReadings readings;
  if (const std::optional<Value> unit = readings_map.optional("unit")) {
    const std::string symbol = read_text(doc, *unit);
    if (!reading_unit_symbol(symbol))
      doc.fail(unit->place, "unknown reading unit " + quote_value(symbol) +
                                " (units: " + reading_unit_symbols() + ")");
    set_reading_unit(symbol, &readings);
  }
  if (const std::optional<Value> offset = readings_map.optional("offset"))
    readings.offset = read_per_leg(doc, *offset, Dimension::kLength, true);
  const std::optional<Value> gain = readings_map.optional("gain");
  if (!gain && readings.unit != ReadingUnit::kLength)
    doc.fail(value.place, "missing required key 'gain': readings in " +
                              std::string(reading_unit_symbol_of(readings)) + " need their gain, " +
                              std::string(dimension_name(gain_dimension(readings.unit))) +
                              " such as '" +
                              std::string(quantity_example(gain_dimension(readings.unit))) + "'");
  if (gain && !gain->node.IsSequence()) {
    readings.gain.fill(read_gain(doc, *gain, readings));
  } else if (gain) {
    const std::vector<Value> items = read_items(doc, *gain, kLegs, "gains, one per leg");
    for (int i = 0; i < kLegs; ++i) readings.gain[i] = read_gain(doc, items[i], readings);
  }
  return readings;
}

Payload read_payload(const Document& doc, const Value& value) {
  const Mapping payload_map(doc, value);
  payload_map.check_known(kPayloadKeys);
  Payload payload;
  if (const std::optional<Value> mass = payload_map.optional("mass"))
    payload.mass = read_positive(doc, *mass, Dimension::kMass);
  const std::optional<Value> inertia = payload_map.optional("inertia");
  const std::optional<Value> cylinder = payload_map.optional("cylinder");
  if (inertia && cylinder)
    doc.fail(cylinder->place,
             "give either the inertia or a cylinder to estimate it from, not both");
  if ((inertia || cylinder) && !payload.mass)
    doc.fail(value.place, "missing required key 'mass' (the inertia needs it)");
  if (inertia) {
    const Mapping tensor(doc, *inertia);
    tensor.check_known(kInertiaKeys);
    Mat3<double> i_cm = Mat3<double>::Zero();
    for (int k = 0; k < 3; ++k)
      i_cm(k, k) = read_positive(doc, tensor.required(kInertiaKeys[k]), Dimension::kInertia);
    const int rows[3] = {0, 0, 1}, cols[3] = {1, 2, 2};
    for (int k = 0; k < 3; ++k) {
      if (const std::optional<Value> product = tensor.optional(kInertiaKeys[3 + k]))
        i_cm(rows[k], cols[k]) = i_cm(cols[k], rows[k]) =
            read_quantity(doc, *product, Dimension::kInertia);
    }
    const Eigen::SelfAdjointEigenSolver<Mat3<double>> eigen(i_cm);
    if (!(eigen.eigenvalues().minCoeff() > 0))
      doc.fail(inertia->place, "is not positive definite: no rigid body has this inertia tensor");
    payload.inertia_cm = i_cm;
  }
  if (cylinder) {
    const Mapping size(doc, *cylinder);
    size.check_known(kCylinderKeys);
    payload.cylinder = {{read_positive_length(doc, size.required("diameter")) / 2,
                         read_positive_length(doc, size.required("length"))}};
  }
  return payload;
}

std::array<LegCompliance<double>, kLegs> read_legs(const Document& doc, const Value& value) {
  const Mapping legs_map(doc, value);
  legs_map.check_known(kLegKeys);
  std::array<LegCompliance<double>, kLegs> legs{};
  const std::optional<Value> modulus = legs_map.optional("modulus");
  const std::optional<Value> diameter = legs_map.optional("diameter");
  const std::optional<Value> area = legs_map.optional("area");
  const std::optional<Value> axial = legs_map.optional("axial_stiffness");
  if (axial) {
    for (const std::optional<Value>& other : {modulus, diameter, area})
      if (other)
        doc.fail(other->place,
                 "give either axial_stiffness or the modulus and section of the legs, not both");
    const std::array<double, kLegs> k = read_per_leg(doc, *axial, Dimension::kStiffness);
    for (int i = 0; i < kLegs; ++i) legs[i].axial_stiffness = k[i];
  } else {
    if (!modulus) doc.fail(value.place, "missing required key 'modulus' (or axial_stiffness)");
    if (diameter && area) doc.fail(area->place, "give either diameter or area, not both");
    if (!diameter && !area) doc.fail(value.place, "missing required key 'diameter' (or area)");
    const std::array<double, kLegs> e = read_per_leg(doc, *modulus, Dimension::kPressure);
    std::array<double, kLegs> a;
    if (diameter) {
      const std::array<double, kLegs> d = read_per_leg(doc, *diameter, Dimension::kLength);
      for (int i = 0; i < kLegs; ++i) a[i] = units::kPi * d[i] * d[i] / 4;
    } else {
      a = read_per_leg(doc, *area, Dimension::kArea);
    }
    for (int i = 0; i < kLegs; ++i) {
      legs[i].modulus = e[i];
      legs[i].area = a[i];
    }
  }
  if (const std::optional<Value> joint = legs_map.optional("joint_stiffness")) {
    const std::array<double, kLegs> k = read_per_leg(doc, *joint, Dimension::kStiffness);
    for (int i = 0; i < kLegs; ++i) legs[i].joint_compliance = 1 / k[i];
  }
  if (const std::optional<Value> actuator = legs_map.optional("actuator_stiffness")) {
    const std::array<double, kLegs> k = read_per_leg(doc, *actuator, Dimension::kStiffness);
    for (int i = 0; i < kLegs; ++i) legs[i].actuator_compliance = 1 / k[i];
  }
  return legs;
}

Design read_design(const Document& doc, const YAML::Node& root) {
  const Mapping design_map(doc, {root, {"", root.Mark()}});
  design_map.check_known(kDesignKeys);
  Design design;
  read_name_and_source(doc, design_map, &design.name, &design.source);

  const Value geometry_value = design_map.required("geometry");
  const Mapping geometry(doc, geometry_value);
  const Value type = geometry.required("type");
  const std::string type_name = read_text(doc, type);
  if (type_name == "rings") {
    geometry.check_known(kRingKeys);
    design.rings = read_rings(doc, geometry);
    design.geometry = ring_geometry(*design.rings);
  } else if (type_name == "joints") {
    geometry.check_known(kJointKeys);
    design.geometry = read_joint_geometry(doc, geometry, &design.reference_points_given);
  } else {
    doc.fail(type.place,
             "unknown geometry type " + quote_value(type_name) + " (types: rings, joints)");
  }
  if (const std::optional<Value> payload = design_map.optional("payload"))
    design.payload = read_payload(doc, *payload);
  if (const std::optional<Value> legs = design_map.optional("legs"))
    design.legs = read_legs(doc, *legs);
  if (const std::optional<Value> readings = design_map.optional("readings"))
    design.readings = read_readings(doc, *readings);
  try {
    check_geometry(design.geometry);
  } catch (const DesignError& e) {
    if (type_name == "joints" && !geometry.optional("platform_pose") &&
        pose_can_cure(design.geometry))
      missing_platform_pose(doc, geometry_value);
    doc.fail(geometry_value.place, e.what() + doc.overrides_inside(geometry_value.place.path));
  }
  return design;
}

[[noreturn]] void override_error(const Override& o, const std::string& message) {
  throw InputError("--set " + o.text + ": " + message);
}

// One step of an override path: a mapping key, or a 1-based sequence index.
using PathStep = std::variant<std::string, std::size_t>;

// "geometry.motion_ring_angles[3]" -> geometry, motion_ring_angles, 3.
std::vector<PathStep> parse_path(const Override& o) {
  const std::string& path = o.path;
  std::vector<PathStep> steps;
  std::size_t at = 0;
  while (true) {
    const std::size_t key_end = std::min(path.find_first_of(".[", at), path.size());
    if (key_end == at) override_error(o, "empty key in the path '" + path + "'");
    steps.emplace_back(path.substr(at, key_end - at));
    at = key_end;
    while (at < path.size() && path[at] == '[') {
      const std::size_t close = path.find(']', at);
      if (close == std::string::npos) override_error(o, "missing ']' in the path '" + path + "'");
      std::size_t index = 0;
      const char* const first = path.data() + at + 1;
      const char* const last = path.data() + close;
      const auto [end, error] = std::from_chars(first, last, index);
      if (error != std::errc{} || end != last || index == 0)
        override_error(o, std::string("'")
                              .append(path, at, close + 1 - at)
                              .append("' is not an entry number (the first entry is [1])"));
      steps.emplace_back(index);
      at = close + 1;
    }
    if (at == path.size()) return steps;
    if (path[at] != '.')
      override_error(o, "expected '.' or '[' after ']' in the path '" + path + "'");
    ++at;
  }
}

YAML::Node load_value(const Override& o) {
  try {
    return YAML::Load(o.value);
  } catch (const YAML::ParserException& e) {
    override_error(o, "YAML syntax error in the value: " + e.msg);
  }
}

// Writes the override's value into the tree. A Node is rebound with reset(), never with
// operator=, which would overwrite the node it refers to.
void apply_override(YAML::Node& root, const Override& o) {
  const std::vector<PathStep> steps = parse_path(o);
  const YAML::Node value = load_value(o);
  if (const std::optional<DuplicateKey> duplicate = find_duplicate_key(value, o.path))
    override_error(o, duplicate->path + ": duplicate key");
  YAML::Node node;
  node.reset(root);
  std::string path;
  for (std::size_t s = 0; s < steps.size(); ++s) {
    const bool last = s + 1 == steps.size();
    if (const std::string* key = std::get_if<std::string>(&steps[s])) {
      if (!node.IsMap()) override_error(o, "'" + path + "' is not a mapping");
      path = child_path(path, *key);
      if (last) {
        node[*key] = value;
        return;
      }
      const YAML::Node child = std::as_const(node)[*key];
      if (!child.IsDefined())
        override_error(o, "'" + path + "' is not in the design (set the mapping around it)");
      node.reset(child);
    } else {
      const std::size_t index = std::get<std::size_t>(steps[s]);
      if (!node.IsSequence()) override_error(o, "'" + path + "' is not a sequence");
      if (index > node.size())
        override_error(o, "'" + path + "' has " + std::to_string(node.size()) + " entries, not " +
                              std::to_string(index));
      path = item_path(path, index - 1);
      if (last) {
        node[index - 1] = value;
        return;
      }
      node.reset(std::as_const(node)[index - 1]);
    }
  }
}

}  // namespace

Override parse_override(const std::string& text) {
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos)
    throw InputError("--set " + text +
                     ": expected KEY=VALUE, such as geometry.plate_separation=460mm");
  const std::string path(trim(std::string_view(text).substr(0, equals)));
  if (path.empty()) throw InputError("--set " + text + ": the key before '=' is empty");
  return {path, text.substr(equals + 1), text};
}

Design load_design_text(const std::string& yaml_text, const std::string& display_name,
                        const std::vector<Override>& overrides) {
  YAML::Node root = load_mapping_document(yaml_text, display_name, FileKind::kDesign);
  for (const Override& o : overrides) apply_override(root, o);
  return read_design(Document(display_name, overrides), root);
}

std::string design_text_with_overrides(const std::string& yaml_text,
                                       const std::string& display_name,
                                       const std::vector<Override>& overrides) {
  if (overrides.empty()) return yaml_text;
  YAML::Node root = load_mapping_document(yaml_text, display_name, FileKind::kDesign);
  for (const Override& o : overrides) apply_override(root, o);
  YAML::Emitter out;
  out << root;
  return std::string(out.c_str()) + "\n";
}

Design load_design_file(const std::string& path, const std::vector<Override>& overrides) {
  return load_design_text(read_input_file(path, TextFormat::kYaml), path, overrides);
}

}  // namespace hexapod::io
