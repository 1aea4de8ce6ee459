#include "hexapod/io/metrology_csv.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <optional>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "hexapod/core/rotation.hpp"
#include "hexapod/core/units.hpp"
#include "hexapod/io/csv_reader.hpp"
#include "hexapod/io/format.hpp"
#include "hexapod/io/input_error.hpp"
#include "hexapod/io/input_file.hpp"
#include "hexapod/io/quoted.hpp"
#include "hexapod/io/reading_units.hpp"
#include "hexapod/io/run_provenance.hpp"
#include "hexapod/io/yaml_document.hpp"

namespace hexapod::io {
namespace {

// The largest magnitudes accepted. Lengths: a hexapod and its metrology volume are metres across,
// so 100 m only stops values in the wrong unit (612.5 written to an x_m column). Angles: one turn;
// a larger one is a unit slip. (Weights: io/csv_reader.hpp's CsvReader::weight.)
constexpr double kMaxLength_m = 100.0;
constexpr double kMaxAngle_rad = 2 * units::kPi;
// Fifteen significant digits: a decimal of 15 digits survives the trip through a double
// unchanged, so values read from a file are written back as they were.
constexpr int kRoundTripDigits = 15;

struct ColumnUnit {
  std::string_view suffix;  // "mm": the column name ends in "_mm"
  double si;                // SI units per unit (for a reading: reading units, m for a length)
  double max_si = 0;        // the largest magnitude of a value; 0: the group's
};

constexpr std::array<ColumnUnit, 3> kLengthUnits = {
    {{"mm", units::kMm}, {"m", 1.0}, {"um", units::kUm}}};
constexpr std::array<ColumnUnit, 3> kAngleUnits = {
    {{"deg", units::kDeg}, {"rad", 1.0}, {"arcsec", units::kArcsec}}};
// io/reading_units.hpp's, in its order.
constexpr std::array<ColumnUnit, kReadingUnitSymbols.size()> kReadingUnits = [] {
  std::array<ColumnUnit, kReadingUnitSymbols.size()> out{};
  for (std::size_t k = 0; k < out.size(); ++k) {
    const ReadingUnitSymbol& r = kReadingUnitSymbols[k];
    // A length's bound is the group's (0).
    out[k] = {r.symbol, r.per_symbol, max_reading_magnitude(r.unit, 0)};
  }
  return out;
}();

// The column families; the values index group_specs().
enum class Group { kPoseId = 0, kPosition, kAngles, kQuaternion, kReadings, kWeight, kEuler };
constexpr int kGroups = 7;

// A family of columns: its members' names before the unit ("x", "y", "z"), the units they may
// take (none: a member's name is the column's), how messages name it, and the largest magnitude
// of a value in SI (none for pose_id and weight, which CsvReader reads and checks).
struct GroupSpec {
  Group group;
  std::vector<std::string_view> members;
  std::span<const ColumnUnit> units;  // empty: the members' names are the columns'
  std::string_view what;
  double max_si;
};

double max_si(const GroupSpec& spec, const ColumnUnit* unit) {
  return unit != nullptr && unit->max_si > 0 ? unit->max_si : spec.max_si;
}

const std::array<GroupSpec, kGroups>& group_specs() {
  static const std::array<GroupSpec, kGroups> specs = {{
      {Group::kPoseId, {"pose_id"}, {}, "pose_id", 0},
      {Group::kPosition, {"x", "y", "z"}, kLengthUnits, "x, y and z", kMaxLength_m},
      {Group::kAngles, {"rx", "ry", "rz"}, kAngleUnits, "rx, ry and rz", kMaxAngle_rad},
      // |q| is checked as a whole: a component needs no bound of its own.
      {Group::kQuaternion, {"qw", "qx", "qy", "qz"}, {}, "qw, qx, qy and qz", HUGE_VAL},
      {Group::kReadings,
       {"L1", "L2", "L3", "L4", "L5", "L6"},
       kReadingUnits,
       "L1 to L6",
       kMaxLength_m},
      {Group::kWeight, {"weight"}, {}, "weight", 0},
      {Group::kEuler,
       {"phi", "theta", "gamma"},
       kAngleUnits,
       "phi, theta and gamma",
       kMaxAngle_rad},
  }};
  return specs;
}

const GroupSpec& spec_of(Group group) { return group_specs()[static_cast<int>(group)]; }

// What a header cell names.
struct ColumnKind {
  Group group;
  int member;              // index in the group's members
  const ColumnUnit* unit;  // null for a column without a unit
};

std::string column_name(std::string_view member, const ColumnUnit* unit) {
  std::string name(member);
  if (unit != nullptr) name.append("_").append(unit->suffix);
  return name;
}

std::optional<ColumnKind> column_kind(std::string_view name) {
  for (const GroupSpec& spec : group_specs()) {
    for (int m = 0; m < static_cast<int>(spec.members.size()); ++m) {
      if (spec.units.empty()) {
        if (name == spec.members[m]) return ColumnKind{spec.group, m, nullptr};
        continue;
      }
      for (const ColumnUnit& unit : spec.units)
        if (name == column_name(spec.members[m], &unit)) return ColumnKind{spec.group, m, &unit};
    }
  }
  return std::nullopt;
}

// Every accepted column name, for the did-you-mean.
const std::vector<std::string_view>& known_column_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> all;
    for (const GroupSpec& spec : group_specs()) {
      for (const std::string_view member : spec.members) {
        if (spec.units.empty()) {
          all.emplace_back(member);
          continue;
        }
        for (const ColumnUnit& unit : spec.units) all.push_back(column_name(member, &unit));
      }
    }
    return all;
  }();
  static const std::vector<std::string_view> views(names.begin(), names.end());
  return views;
}

constexpr std::string_view kKnownColumns =
    "known columns: pose_id; x_mm, y_mm, z_mm (or _m, _um); rx_deg, ry_deg, rz_deg (or _rad, "
    "_arcsec) or qw, qx, qy, qz or phi_deg, theta_deg, gamma_deg (or _rad, _arcsec); L1_mm to "
    "L6_mm (or _m, _um, _rev, _count); weight";

// "a, b and c" (or "a, b or c").
std::string listed(const std::vector<std::string>& names, std::string_view last = "and") {
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i)
    text += (i == 0 ? "" : i + 1 == names.size() ? " " + std::string(last) + " " : ", ") + names[i];
  return text;
}

// ", did you mean 'L1_mm'?" for a likely slip in a column name: another case, a unit left out,
// or a typo (io/yaml_document.hpp, did_you_mean); else "".
std::string column_suggestion(std::string_view name) {
  for (const std::string_view known : known_column_names())
    if (equal_ignoring_case(name, known)) return ", did you mean '" + std::string(known) + "'?";
  for (const GroupSpec& spec : group_specs()) {
    if (spec.units.empty()) continue;
    for (const std::string_view member : spec.members) {
      if (!equal_ignoring_case(name, member)) continue;
      std::vector<std::string> names;
      for (const ColumnUnit& unit : spec.units) names.push_back(column_name(member, &unit));
      return ", did you mean '" + names.front() +
             "'? (the name carries the unit: " + listed(names, "or") + ")";
    }
  }
  return did_you_mean(name, known_column_names());
}

// The orientation groups: how messages name each and its members, and its form.
struct OrientationGroup {
  Group group;
  OrientationForm form;
  std::string_view what;
  std::string_view members;
};

constexpr std::array<OrientationGroup, 3> kOrientationGroups = {{
    {Group::kAngles, OrientationForm::kAngles, "angles", "the angles are rx, ry and rz"},
    {Group::kQuaternion, OrientationForm::kQuaternion, "a quaternion",
     "the quaternion is qw, qx, qy, qz"},
    {Group::kEuler, OrientationForm::kEulerZyz, "Euler angles",
     "the Euler angles are phi, theta and gamma"},
}};

const OrientationGroup& orientation_group(Group group) {
  for (const OrientationGroup& o : kOrientationGroups)
    if (o.group == group) return o;
  return kOrientationGroups[0];
}

// Which column holds what, from the header row.
struct Layout {
  std::vector<std::string> names;  // the header cells
  std::vector<ColumnKind> kinds;   // one per column
  Group orientation = Group::kAngles;
  std::string orientation_columns;
  int first_reading = 0;  // 0-based: the first reading column, whose unit all six share
};

// The columns of one group that the header gives.
struct GroupColumns {
  std::vector<std::optional<int>> columns;  // per member, 0-based
  std::optional<int> first;                 // the group's first column: its unit is the group's

  // The names of the members not given, in the group's unit (its first unit if none is given).
  std::vector<std::string> missing(const GroupSpec& spec, const Layout& layout) const {
    const ColumnUnit* unit =
        first ? layout.kinds[*first].unit : (spec.units.empty() ? nullptr : &spec.units.front());
    std::vector<std::string> names;
    for (int m = 0; m < static_cast<int>(spec.members.size()); ++m)
      if (!columns[m]) names.push_back(column_name(spec.members[m], unit));
    return names;
  }
};

// " (or _m, _um)": the other units of a group.
std::string other_units(const GroupSpec& spec) {
  std::string text;
  for (std::size_t u = 1; u < spec.units.size(); ++u)
    text += (u == 1 ? " (or _" : ", _") + std::string(spec.units[u].suffix);
  return text + ")";
}

// The columns a required group lacks, as a header error.
void require_complete(const CsvReader& reader, const GroupSpec& spec, const GroupColumns& group,
                      const Layout& layout, const std::string& what) {
  const std::vector<std::string> names = group.missing(spec, layout);
  if (names.empty()) return;
  std::string message =
      (names.size() == 1 ? "missing column " : "missing columns ") + listed(names);
  if (!group.first && !spec.units.empty()) message += other_units(spec);
  reader.fail_line(message + " (" + what + ")");
}

Layout read_header(const CsvReader& reader, std::string_view line) {
  Layout layout;
  layout.names = reader.cells(line);
  std::array<GroupColumns, kGroups> found;
  for (const GroupSpec& spec : group_specs())
    found[static_cast<int>(spec.group)].columns.resize(spec.members.size());

  for (int k = 0; k < static_cast<int>(layout.names.size()); ++k) {
    const std::string& name = layout.names[k];
    if (name.empty()) reader.fail_line("column " + std::to_string(k + 1) + ": empty column name");
    const std::optional<ColumnKind> kind = column_kind(name);
    if (!kind)
      reader.fail_cell(
          k, name,
          "unknown column" + column_suggestion(name) + " (" + std::string(kKnownColumns) + ")");
    const GroupSpec& spec = spec_of(kind->group);
    GroupColumns& group = found[static_cast<int>(kind->group)];
    if (const std::optional<int> earlier = group.columns[kind->member]) {
      reader.fail_cell(k, name,
                       "duplicate column: column " + std::to_string(*earlier + 1) + " (" +
                           clipped(layout.names[*earlier]) + ") already gives " +
                           std::string(spec.members[kind->member]));
    }
    if (group.first && layout.kinds[*group.first].unit != kind->unit) {
      reader.fail_cell(k, name,
                       "unit " + std::string(kind->unit->suffix) + " differs from column " +
                           std::to_string(*group.first + 1) + " (" + layout.names[*group.first] +
                           "); " + std::string(spec.what) + " take one unit");
    }
    if (!group.first) group.first = k;
    group.columns[kind->member] = k;
    layout.kinds.push_back(*kind);
  }

  const auto group = [&](Group g) -> const GroupColumns& { return found[static_cast<int>(g)]; };
  require_complete(reader, spec_of(Group::kPosition), group(Group::kPosition), layout,
                   "the position needs x, y and z");
  // Exactly one orientation: angles, a quaternion or the Euler angles.
  std::optional<Group> orientation;
  for (const OrientationGroup& o : kOrientationGroups) {
    const GroupColumns& columns = group(o.group);
    if (!columns.first) continue;
    if (orientation) {
      const int earlier = *group(*orientation).first;
      reader.fail_line("two orientations: " + std::string(orientation_group(*orientation).what) +
                       " (column " + std::to_string(earlier + 1) + ", " + layout.names[earlier] +
                       ") and " + std::string(o.what) + " (column " +
                       std::to_string(*columns.first + 1) + ", " + layout.names[*columns.first] +
                       "); give one of them");
    }
    orientation = o.group;
  }
  if (!orientation) {
    reader.fail_line(
        "no orientation: give rx_deg, ry_deg, rz_deg (or _rad, _arcsec), qw, qx, qy, qz or "
        "phi_deg, theta_deg, gamma_deg (or _rad, _arcsec)");
  }
  layout.orientation = *orientation;
  const GroupColumns& given = group(layout.orientation);
  require_complete(reader, spec_of(layout.orientation), given, layout,
                   std::string(orientation_group(layout.orientation).members));
  for (const std::optional<int>& column : given.columns) {
    if (!layout.orientation_columns.empty()) layout.orientation_columns += ',';
    layout.orientation_columns += layout.names[*column];
  }
  require_complete(reader, spec_of(Group::kReadings), group(Group::kReadings), layout,
                   "the leg readings are L1 to L6");
  layout.first_reading = *group(Group::kReadings).first;
  return layout;
}

std::string general(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

MetrologyRow read_row(CsvReader& reader, const Layout& layout,
                      const std::vector<std::string>& cells) {
  MetrologyRow row;
  row.line = reader.line();
  row.pose_id = std::to_string(reader.data_row());
  Eigen::Vector3d angles_rad = Eigen::Vector3d::Zero();
  Eigen::Vector4d quaternion = Eigen::Vector4d::Zero();  // w, x, y, z
  for (int k = 0; k < static_cast<int>(cells.size()); ++k) {
    const ColumnKind& kind = layout.kinds[k];
    const std::string& name = layout.names[k];
    if (kind.group == Group::kPoseId) {
      row.pose_id = reader.pose_id(k, name, cells[k]);
      continue;
    }
    if (kind.group == Group::kWeight) {
      row.weight = reader.weight(k, name, cells[k]);
      continue;
    }
    const double value = reader.number(k, name, cells[k]);
    const double si = kind.unit != nullptr ? value * kind.unit->si : value;
    const GroupSpec& spec = spec_of(kind.group);
    const double max = max_si(spec, kind.unit);
    if (std::abs(si) > max) {
      std::string limit = kind.unit != nullptr
                              ? general(max / kind.unit->si) + " " + std::string(kind.unit->suffix)
                              : general(max);
      if (kind.group == Group::kAngles || kind.group == Group::kEuler) limit += " (one turn)";
      if (kind.group == Group::kPosition || kind.group == Group::kReadings) {
        if (kind.unit->si != 1.0) limit += " (" + general(max) + " m)";
      }
      reader.fail_cell(
          k, name,
          quote_value(cells[k]) + " is out of range: the magnitude may be at most " + limit);
    }
    switch (kind.group) {
      case Group::kPosition:
        row.base_T_platform.translation[kind.member] = si;
        break;
      case Group::kAngles:
      case Group::kEuler:
        angles_rad[kind.member] = si;
        break;
      case Group::kQuaternion:
        quaternion[kind.member] = si;
        break;
      case Group::kReadings:
        row.readings[kind.member] = si;
        break;
      case Group::kPoseId:
      case Group::kWeight:
        break;
    }
  }
  if (layout.orientation != Group::kQuaternion) {
    row.orientation_values << angles_rad, 0;
    row.base_T_platform.rotation = rotation_under(
        documented_convention(orientation_group(layout.orientation).form), row.orientation_values);
    return row;
  }
  const double norm = quaternion.stableNorm();
  if (!(std::abs(norm - 1) <= kUnitQuaternionTolerance)) {
    char text[128];
    std::snprintf(text, sizeof text, "the quaternion (qw, qx, qy, qz) has norm %.9g, not 1 (to %g)",
                  norm, kUnitQuaternionTolerance);
    reader.fail_line(text);
  }
  row.orientation_values = quaternion;
  row.base_T_platform.rotation =
      rotation_under(OrientationConvention::kQuaternionWxyz, row.orientation_values);
  return row;
}

}  // namespace

MetrologyData read_metrology_text(const std::string& raw_text, const std::string& display_name) {
  CsvReader reader(raw_text, display_name);
  const Layout layout = read_header(reader, reader.header_row());
  const int header_line = reader.line();
  MetrologyData data;
  data.source = display_name;
  data.orientation_columns = layout.orientation_columns;
  data.orientation_form = orientation_group(layout.orientation).form;
  const std::string_view reading_suffix = layout.kinds[layout.first_reading].unit->suffix;
  data.reading_unit = reading_unit_symbol(reading_suffix)->unit;
  data.reading_symbol = std::string(reading_suffix);
  data.reading_column = {layout.names[layout.first_reading], layout.first_reading + 1, header_line};
  std::vector<std::string> cells;
  while (reader.next_row(layout.names.size(), &cells))
    data.rows.push_back(read_row(reader, layout, cells));
  return data;
}

bool is_metrology_column(std::string_view name) { return column_kind(name).has_value(); }

MetrologyData read_metrology_file(const std::string& path) {
  return read_metrology_text(read_input_file(path, TextFormat::kCsv), path);
}

std::string metrology_csv(const MetrologyData& data,
                          const std::vector<std::string>& header_comments) {
  std::ostringstream out;
  out << comment_header(header_comments);
  const std::optional<ReadingUnitSymbol> reading = reading_unit_symbol(data.reading_symbol);
  if (!reading) throw std::invalid_argument("metrology_csv: unknown reading unit");
  const bool quaternion = data.orientation_form == OrientationForm::kQuaternion;
  out << "pose_id,x_mm,y_mm,z_mm,"
      << (quaternion                                            ? "qw,qx,qy,qz"
          : data.orientation_form == OrientationForm::kEulerZyz ? "phi_deg,theta_deg,gamma_deg"
                                                                : "rx_deg,ry_deg,rz_deg");
  for (int i = 1; i <= kLegs; ++i) out << ",L" << i << "_" << reading->symbol;
  out << ",weight\n";
  for (const MetrologyRow& row : data.rows) {
    const Eigen::Vector4d values =
        orientation_values(data.orientation_form, row.base_T_platform.rotation);
    out << csv_cell(row.pose_id);
    for (int k = 0; k < 3; ++k)
      out << ',' << significant(row.base_T_platform.translation[k] / units::kMm, kRoundTripDigits);
    for (int k = 0; k < (quaternion ? 4 : 3); ++k)
      out << ',' << significant(quaternion ? values[k] : values[k] / units::kDeg, kRoundTripDigits);
    for (int i = 0; i < kLegs; ++i)
      out << ',' << significant(row.readings[i] / reading->per_symbol, kRoundTripDigits);
    out << ',' << significant(row.weight, kRoundTripDigits) << '\n';
  }
  return out.str();
}

std::vector<Measurement> metrology_measurements(const MetrologyData& data) {
  std::vector<Measurement> measured;
  for (const MetrologyRow& row : data.rows)
    measured.push_back({row.base_T_platform, row.readings, row.weight});
  return measured;
}

std::vector<Measurement> measurements_under(const MetrologyData& data,
                                            OrientationConvention convention) {
  const std::vector<OrientationConvention> others = alternative_conventions(data.orientation_form);
  if (convention != documented_convention(data.orientation_form) &&
      std::find(others.begin(), others.end(), convention) == others.end())
    throw std::invalid_argument("measurements_under: " + convention_name(convention) +
                                " is not a convention of the data's orientation columns");
  std::vector<Measurement> measured = metrology_measurements(data);
  for (std::size_t k = 0; k < measured.size(); ++k)
    measured[k].base_T_platform.rotation =
        rotation_under(convention, data.rows[k].orientation_values);
  return measured;
}

std::vector<std::vector<Measurement>> alternative_measurements(const MetrologyData& data) {
  std::vector<std::vector<Measurement>> out;
  for (const OrientationConvention c : alternative_conventions(data.orientation_form))
    out.push_back(measurements_under(data, c));
  return out;
}

std::string generated_pose_id(std::size_t index) {
  return std::string("P").append(std::to_string(index + 1));
}

MetrologyData metrology_data(const std::string& source, const std::vector<Measurement>& measured,
                             const LegReadings& readings, OrientationForm form) {
  MetrologyData data;
  data.source = source;
  data.orientation_form = form;
  data.reading_unit = readings.unit;
  data.reading_symbol = std::string(reading_unit_symbol_of(readings));
  for (std::size_t n = 0; n < measured.size(); ++n) {
    MetrologyRow row;
    row.pose_id = generated_pose_id(n);
    row.line = 0;
    row.base_T_platform = measured[n].base_T_platform;
    row.orientation_values = orientation_values(form, row.base_T_platform.rotation);
    row.readings = measured[n].readings;
    row.weight = measured[n].weight;
    data.rows.push_back(row);
  }
  return data;
}

void check_reading_unit(const MetrologyData& data, const LegReadings& design_readings,
                        const std::string& design_origin) {
  if (data.reading_unit == design_readings.unit) return;
  const MetrologyColumn& c = data.reading_column;
  const std::string place = c.name.empty() ? data.source
                                           : data.source + ":" + std::to_string(c.line) +
                                                 ": column " + clipped(c.name) + " (column " +
                                                 std::to_string(c.column) + ")";
  const std::string design_symbol(reading_unit_symbol_of(design_readings));
  const DisplayUnit gain = gain_unit(data.reading_unit);
  throw InputError(
      place + ": readings in " + data.reading_symbol + " (" +
      std::string(reading_unit_words(data.reading_unit)) + "), but the design " + design_origin +
      " takes " + std::string(reading_unit_words(design_readings.unit)) + " (readings.unit " +
      design_symbol + "): give the readings as L1_" + design_symbol + " to L6_" + design_symbol +
      ", or the design readings.unit " + data.reading_symbol +
      (data.reading_unit == ReadingUnit::kLength ? " with bare-number gains"
                                                 : " with gains in " + std::string(gain.name)));
}

}  // namespace hexapod::io
