#include "io/design_loader.hpp"

#include <yaml-cpp/yaml.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <optional>
#include <span>
#include <sstream>
#include <string_view>
#include <utility>
#include <variant>

#include "analysis/errors.hpp"
#include "analysis/geometry_checks.hpp"
#include "core/rotation.hpp"
#include "core/units.hpp"
#include "io/input_error.hpp"
#include "io/quantity.hpp"

namespace hexapod::io {
namespace {

using Keys = std::span<const std::string_view>;

constexpr std::string_view kDesignKeys[] = {"name", "source", "geometry", "payload", "legs"};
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

// An unknown key this close to a known one is reported as a likely typo.
constexpr std::size_t kTypoEditDistance = 2;

std::string join(Keys words) {
  std::string text;
  for (const std::string_view word : words) {
    if (!text.empty()) text += ", ";
    text += word;
  }
  return text;
}

// The Levenshtein distance: single-character insertions, deletions and substitutions.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string unknown_key_message(std::string_view key, Keys known) {
  std::string message = "unknown key";
  const auto closest = std::min_element(known.begin(), known.end(), [&](auto a, auto b) {
    return edit_distance(key, a) < edit_distance(key, b);
  });
  if (edit_distance(key, *closest) <= kTypoEditDistance)
    message += ", did you mean '" + std::string(*closest) + "'?";
  return message + " (known keys: " + join(known) + ")";
}

// "'612.5 mm'", "a sequence", ...: what a node is, for messages.
std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Scalar:
      return "'" + node.Scalar() + "'";
    case YAML::NodeType::Sequence:
      return "a sequence";
    case YAML::NodeType::Map:
      return "a mapping";
    default:
      return "nothing";
  }
}

std::string child_path(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

std::string item_path(const std::string& parent, std::size_t index) {
  return parent + "[" + std::to_string(index + 1) + "]";
}

// True if `path` is `outer` or lies inside it: "a.b[2]" is inside "a.b" and "a", not "a.bc".
bool inside(std::string_view path, std::string_view outer) {
  return path.starts_with(outer) &&
         (path.size() == outer.size() || path[outer.size()] == '.' || path[outer.size()] == '[');
}

// "FILE:LINE:COLUMN" (1-based), or "FILE" when yaml-cpp has no mark.
std::string position(const std::string& file, const YAML::Mark& mark) {
  if (mark.is_null()) return file;
  return file + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

// A key given twice in one mapping (yaml-cpp keeps both pairs): its path and both marks.
struct DuplicateKey {
  std::string path;
  YAML::Mark first;
  YAML::Mark second;
};

// The first duplicate key in `node` or below it; `path` is the node's key path.
std::optional<DuplicateKey> find_duplicate_key(const YAML::Node& node, const std::string& path) {
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      if (auto duplicate = find_duplicate_key(node[i], item_path(path, i))) return duplicate;
    }
  } else if (node.IsMap()) {
    std::vector<std::pair<std::string, YAML::Mark>> keys;
    for (const auto& pair : node) {
      if (!pair.first.IsScalar()) continue;  // a Mapping error
      const std::string& key = pair.first.Scalar();
      const std::string key_path = child_path(path, key);
      for (const auto& [seen, mark] : keys) {
        if (seen == key) return DuplicateKey{key_path, mark, pair.first.Mark()};
      }
      keys.emplace_back(key, pair.first.Mark());
      if (auto duplicate = find_duplicate_key(pair.second, key_path)) return duplicate;
    }
  }
  return std::nullopt;
}

// Where a node sits: its key path and the mark to report.
struct Place {
  std::string path;
  YAML::Mark mark;
};

struct Value {
  YAML::Node node;
  Place place;
};

// The document being read, after the overrides: where a message about a place points, in the file
// or at the --set option that wrote the value.
class Document {
 public:
  Document(std::string file, const std::vector<Override>& overrides)
      : file_(std::move(file)), overrides_(overrides) {}

  [[noreturn]] void fail(const Place& place, const std::string& message) const {
    throw InputError(where(place) + ": " + message);
  }

  // " (with --set X, --set Y)": the overrides that changed something inside `path`.
  std::string overrides_inside(const std::string& path) const {
    std::string list;
    for (const Override& o : overrides_) {
      if (o.path == path || !inside(o.path, path)) continue;
      list += (list.empty() ? " (with --set " : ", --set ") + o.text;
    }
    return list.empty() ? list : list + ")";
  }

 private:
  // The last override that wrote the node at `path` or a node around it, or nullptr if the node
  // is from the file.
  const Override* origin(const std::string& path) const {
    for (auto it = overrides_.rbegin(); it != overrides_.rend(); ++it) {
      if (inside(path, it->path)) return &*it;
    }
    return nullptr;
  }

  std::string where(const Place& place) const {
    if (const Override* o = origin(place.path)) {
      const std::string set = "--set " + o->text;
      return place.path == o->path ? set : set + ": " + place.path;
    }
    const std::string at = position(file_, place.mark);
    return place.path.empty() ? at : at + ": " + place.path;
  }

  std::string file_;
  const std::vector<Override>& overrides_;
};

// A mapping of the document, each key a plain name (duplicates are rejected before, by
// find_duplicate_key).
class Mapping {
 public:
  Mapping(const Document& doc, const Value& value) : doc_(doc), place_(value.place) {
    if (!value.node.IsMap()) doc.fail(place_, "expected a mapping, got " + describe(value.node));
    // By value: the pairs are temporaries (it->first would dangle).
    for (const auto& pair : value.node) {
      const YAML::Node& key = pair.first;
      const YAML::Node& child = pair.second;
      if (!key.IsScalar())
        doc.fail({place_.path, key.Mark()}, "expected a key name, got " + describe(key));
      const std::string path = child_path(place_.path, key.Scalar());
      // yaml-cpp marks an empty value at the next token, and a block mapping at its first key:
      // report those at their key.
      const YAML::Mark mark = child.IsMap() || child.IsNull() ? key.Mark() : child.Mark();
      entries_.push_back({key.Scalar(), key.Mark(), {child, {path, mark}}});
    }
  }

  // Rejects any key not in `known`.
  void check_known(Keys known) const {
    for (const Entry& entry : entries_) {
      if (std::find(known.begin(), known.end(), entry.key) == known.end())
        doc_.fail({entry.value.place.path, entry.key_mark}, unknown_key_message(entry.key, known));
    }
  }

  std::optional<Value> optional(std::string_view key) const {
    for (const Entry& entry : entries_) {
      if (entry.key == key) return entry.value;
    }
    return std::nullopt;
  }

  Value required(std::string_view key) const {
    if (std::optional<Value> value = optional(key)) return *value;
    doc_.fail(place_, "missing required key '" + std::string(key) + "'");
  }

 private:
  struct Entry {
    std::string key;
    YAML::Mark key_mark;
    Value value;
  };

  const Document& doc_;
  Place place_;
  std::vector<Entry> entries_;
};

std::string read_text(const Document& doc, const Value& value) {
  if (!value.node.IsScalar())
    doc.fail(value.place, "expected a string, got " + describe(value.node));
  return value.node.Scalar();
}

double read_quantity(const Document& doc, const Value& value, Dimension dimension) {
  if (!value.node.IsScalar() && !value.node.IsNull())
    doc.fail(value.place, "expected " + std::string(dimension_name(dimension)) + ", got " +
                              describe(value.node));
  try {
    return parse_quantity(value.node.Scalar(), dimension);
  } catch (const QuantityError& e) {
    doc.fail(value.place, e.what());
  }
}

double read_positive_length(const Document& doc, const Value& value) {
  const double length_m = read_quantity(doc, value, Dimension::kLength);
  if (!(length_m > 0)) doc.fail(value.place, "must be positive, got " + describe(value.node));
  return length_m;
}

// The `count` entries of a sequence of `noun` ("angles").
std::vector<Value> read_items(const Document& doc, const Value& value, std::size_t count,
                              std::string_view noun) {
  const std::string expected = "expected " + std::to_string(count) + " " + std::string(noun);
  if (!value.node.IsSequence())
    doc.fail(value.place, expected + " in a sequence, got " + describe(value.node));
  if (value.node.size() != count)
    doc.fail(value.place, expected + ", got " + std::to_string(value.node.size()));
  std::vector<Value> items;
  for (std::size_t i = 0; i < count; ++i) {
    const YAML::Node item = value.node[i];
    // An empty entry is marked at the next token: report it at the sequence.
    items.push_back(
        {item, {item_path(value.place.path, i), item.IsNull() ? value.place.mark : item.Mark()}});
  }
  return items;
}

template <std::size_t N>
std::array<double, N> read_quantities(const Document& doc, const Value& value, Dimension dimension,
                                      std::string_view noun) {
  const std::vector<Value> items = read_items(doc, value, N, noun);
  std::array<double, N> quantities;
  for (std::size_t i = 0; i < N; ++i) quantities[i] = read_quantity(doc, items[i], dimension);
  return quantities;
}

Vec3<double> read_point_m(const Document& doc, const Value& value) {
  const std::array<double, 3> xyz_m =
      read_quantities<3>(doc, value, Dimension::kLength, "lengths [x, y, z]");
  return Vec3<double>(xyz_m[0], xyz_m[1], xyz_m[2]);
}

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

Geometry<double> read_joint_geometry(const Document& doc, const Mapping& geometry) {
  Geometry<double> g;
  g.a_base = read_joints_m(doc, geometry.required("base_joints"));
  g.b_platform = read_joints_m(doc, geometry.required("platform_joints"));
  if (const std::optional<Value> pose = geometry.optional("platform_pose"))
    g.base_T_platform_nominal = read_pose(doc, *pose);
  const Mapping references(doc, geometry.required("reference_points"));
  references.check_known(kReferenceKeys);
  for (int k = 0; k < kReferencePoints; ++k)
    g.reference_platform[k] = read_point_m(doc, references.required(kReferenceKeys[k]));
  return g;
}

double read_positive(const Document& doc, const Value& value, Dimension dimension) {
  const double si = read_quantity(doc, value, dimension);
  if (!(si > 0)) doc.fail(value.place, "must be positive, got " + describe(value.node));
  return si;
}

// A positive quantity for every leg: one value for all six, or a sequence of six.
std::array<double, kLegs> read_per_leg(const Document& doc, const Value& value,
                                       Dimension dimension) {
  std::array<double, kLegs> per_leg;
  if (!value.node.IsSequence()) {
    per_leg.fill(read_positive(doc, value, dimension));
    return per_leg;
  }
  const std::vector<Value> items = read_items(
      doc, value, kLegs, std::string(dimension_name(dimension)) + " values, one per leg");
  for (int i = 0; i < kLegs; ++i) per_leg[i] = read_positive(doc, items[i], dimension);
  return per_leg;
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
  const Value name = design_map.required("name");
  design.name = read_text(doc, name);
  if (design.name.empty()) doc.fail(name.place, "must not be empty");
  if (const std::optional<Value> source = design_map.optional("source"))
    design.source = read_text(doc, *source);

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
    design.geometry = read_joint_geometry(doc, geometry);
  } else {
    doc.fail(type.place, "unknown geometry type '" + type_name + "' (types: rings, joints)");
  }
  if (const std::optional<Value> payload = design_map.optional("payload"))
    design.payload = read_payload(doc, *payload);
  if (const std::optional<Value> legs = design_map.optional("legs"))
    design.legs = read_legs(doc, *legs);
  try {
    check_geometry(design.geometry);
  } catch (const DesignError& e) {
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
        override_error(o, "'" + path.substr(at, close + 1 - at) +
                              "' is not an entry number (the first entry is [1])");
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
  const std::string key = text.substr(0, equals);
  const std::size_t first = key.find_first_not_of(" \t");
  if (first == std::string::npos)
    throw InputError("--set " + text + ": the key before '=' is empty");
  const std::string path = key.substr(first, key.find_last_not_of(" \t") - first + 1);
  return {path, text.substr(equals + 1), text};
}

Design load_design_text(const std::string& yaml_text, const std::string& display_name,
                        const std::vector<Override>& overrides) {
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw InputError(position(display_name, e.mark) + ": YAML syntax error: " + e.msg);
  }
  if (documents.empty() || documents[0].IsNull())
    throw InputError(display_name + ": the design is empty: expected a mapping with the keys " +
                     join(kDesignKeys));
  for (std::size_t i = 1; i < documents.size(); ++i) {
    if (!documents[i].IsNull())
      throw InputError(position(display_name, documents[i].Mark()) +
                       ": a second YAML document: a design file holds one");
  }
  YAML::Node root = documents[0];
  if (!root.IsMap())
    throw InputError(position(display_name, root.Mark()) + ": expected a mapping with the keys " +
                     join(kDesignKeys) + ", got " + describe(root));
  if (const std::optional<DuplicateKey> duplicate = find_duplicate_key(root, ""))
    throw InputError(position(display_name, duplicate->second) + ": " + duplicate->path +
                     ": duplicate key (first given at line " +
                     std::to_string(duplicate->first.line + 1) + ")");
  for (const Override& o : overrides) apply_override(root, o);
  return read_design(Document(display_name, overrides), root);
}

Design load_design_file(const std::string& path, const std::vector<Override>& overrides) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error))
    throw InputError(path + ": cannot open: " + std::strerror(EISDIR));
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open: " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path + ": cannot read: " + std::strerror(errno));
  return load_design_text(text.str(), path, overrides);
}

}  // namespace hexapod::io
