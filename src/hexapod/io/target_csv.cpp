#include "hexapod/io/target_csv.hpp"

#include <array>
#include <cctype>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "hexapod/core/units.hpp"
#include "hexapod/io/csv_reader.hpp"
#include "hexapod/io/format.hpp"
#include "hexapod/io/input_error.hpp"
#include "hexapod/io/input_file.hpp"
#include "hexapod/io/input_limits.hpp"
#include "hexapod/io/quoted.hpp"
#include "hexapod/io/reading_units.hpp"
#include "hexapod/io/run_provenance.hpp"

namespace hexapod::io {
namespace {

// As the pose form: 100 m stops only values in the wrong unit.
constexpr double kTargetMaxLength_m = 100.0;
constexpr int kTargetRoundTripDigits = 15;  // a 15-digit decimal survives a double unchanged

struct TargetUnit {
  std::string_view suffix;
  double si;
  double max_si;  // the largest magnitude of a value, in SI (rev and count: themselves)
};
constexpr std::array<TargetUnit, 3> kTargetUnits = {{{"mm", units::kMm, kTargetMaxLength_m},
                                                     {"m", 1.0, kTargetMaxLength_m},
                                                     {"um", units::kUm, kTargetMaxLength_m}}};
// The readings' units: io/reading_units.hpp's, in its order.
constexpr std::array<TargetUnit, kReadingUnitSymbols.size()> kTargetReadingUnits = [] {
  std::array<TargetUnit, kReadingUnitSymbols.size()> out{};
  for (std::size_t k = 0; k < out.size(); ++k) {
    const ReadingUnitSymbol& r = kReadingUnitSymbols[k];
    out[k] = {r.symbol, r.per_symbol, max_reading_magnitude(r.unit, kTargetMaxLength_m)};
  }
  return out;
}();
constexpr std::array<char, 3> kTargetAxes = {'x', 'y', 'z'};

enum class TargetColumnKind { kPoseId, kWeight, kReading, kPlatform, kBase };

// What a header cell names: a leg's reading (index 0..5), a target's coordinate (index 0-based,
// axis 0..2), with its unit (an index into kTargetReadingUnits for a reading, kTargetUnits for a
// target; -1 without one).
struct TargetColumn {
  TargetColumnKind kind = TargetColumnKind::kPoseId;
  int index = 0, axis = 0, unit = -1;
};

// The unit suffix of `units` ("_mm", ...) at the end of `name`, its index; removes it.
template <std::size_t N>
std::optional<int> take_unit(std::string_view* name, const std::array<TargetUnit, N>& units) {
  for (int u = 0; u < static_cast<int>(N); ++u) {
    const std::string suffix = "_" + std::string(units[u].suffix);
    if (name->size() > suffix.size() && name->ends_with(suffix)) {
      name->remove_suffix(suffix.size());
      return u;
    }
  }
  return std::nullopt;
}

// A 1-based number without leading zeros, up to six digits, as written after T, B or L.
std::optional<int> take_number(std::string_view* name) {
  std::size_t n = 0;
  while (n < name->size() && n < 7 && std::isdigit(static_cast<unsigned char>((*name)[n]))) ++n;
  if (n == 0 || n > 6 || (*name)[0] == '0') return std::nullopt;
  const int value = std::stoi(std::string(name->substr(0, n)));
  name->remove_prefix(n);
  return value;
}

std::optional<TargetColumn> target_column(std::string_view name) {
  if (name == "pose_id") return TargetColumn{TargetColumnKind::kPoseId};
  if (name == "weight") return TargetColumn{TargetColumnKind::kWeight};
  std::string_view rest = name;
  if (rest.empty()) return std::nullopt;
  const char kind = rest[0];
  const std::optional<int> unit =
      kind == 'L' ? take_unit(&rest, kTargetReadingUnits) : take_unit(&rest, kTargetUnits);
  if (!unit || rest.size() < 2) return std::nullopt;
  rest.remove_prefix(1);
  const std::optional<int> number = take_number(&rest);
  if (!number) return std::nullopt;
  if (kind == 'L') {
    if (!rest.empty() || *number > kLegs) return std::nullopt;
    return TargetColumn{TargetColumnKind::kReading, *number - 1, 0, *unit};
  }
  if ((kind != 'T' && kind != 'B') || rest.size() != 2 || rest[0] != '_') return std::nullopt;
  for (int a = 0; a < 3; ++a)
    if (rest[1] == kTargetAxes[a])
      return TargetColumn{kind == 'T' ? TargetColumnKind::kPlatform : TargetColumnKind::kBase,
                          *number - 1, a, *unit};
  return std::nullopt;
}

std::string target_column_name(char kind, int index, int axis, int unit) {
  return std::string(1, kind) + std::to_string(index + 1) + "_" + kTargetAxes[axis] + "_" +
         std::string(kTargetUnits[unit].suffix);
}

std::string reading_column_name(int leg, int unit) {
  return "L" + std::to_string(leg + 1) + "_" + std::string(kTargetReadingUnits[unit].suffix);
}

constexpr std::string_view kTargetKnownColumns =
    "known columns: pose_id; T1_x_mm, T1_y_mm, T1_z_mm, T2_x_mm, ... (or _m, _um) for the "
    "platform targets; B1_x_mm, ... for base targets; L1_mm to L6_mm (or _m, _um, _rev, "
    "_count); weight";

// What is likely meant by an unknown column, as ", did you mean ..." or a sentence; else the
// known columns.
std::string target_column_advice(std::string_view name) {
  for (const std::string_view plain : {"pose_id", "weight"})
    if (equal_ignoring_case(name, plain))
      return "unknown column, did you mean '" + std::string(plain) + "'?";
  // Another case: the kind letter upper, the rest lower.
  std::string canonical(name);
  for (std::size_t c = 0; c < canonical.size(); ++c)
    canonical[c] =
        static_cast<char>(c == 0 ? std::toupper(static_cast<unsigned char>(canonical[c]))
                                 : std::tolower(static_cast<unsigned char>(canonical[c])));
  if (canonical != name && target_column(canonical))
    return "unknown column, did you mean '" + canonical + "'?";
  // The unit left out.
  if (target_column(std::string(name) + "_mm")) {
    const std::string n(name);
    return "unknown column, did you mean '" + n + "_mm'? (the name carries the unit: " + n +
           "_mm, " + n + "_m or " + n + "_um)";
  }
  if (is_metrology_column(name))
    return "a column of the pose form: a metrology CSV gives either the measured poses (x_mm, "
           "..., rx_deg or qw, ...) or the sighted targets (T1_x_mm, ...), not both";
  return "unknown column (" + std::string(kTargetKnownColumns) + ")";
}

// Which column holds what, from the header row.
struct TargetLayout {
  std::vector<std::string> names;
  std::vector<TargetColumn> columns;
  std::vector<std::array<int, 3>> platform, base;  // column per target and axis
  int targets_unit = -1, readings_unit = -1;
  int first_reading = -1;  // 0-based: the first reading column
};

// The columns of targets 0..n-1 of one kind, each with x, y and z: n, or a header error.
int complete_targets(const CsvReader& reader, const std::vector<std::array<int, 3>>& found,
                     char kind, int unit) {
  const int n = static_cast<int>(found.size());
  for (int j = 0; j < n; ++j) {
    std::vector<std::string> missing;
    for (int a = 0; a < 3; ++a)
      if (found[j][a] < 0) missing.push_back(target_column_name(kind, j, a, unit));
    if (missing.empty()) continue;
    std::string list;
    for (std::size_t m = 0; m < missing.size(); ++m)
      list += (m == 0 ? "" : m + 1 == missing.size() ? " and " : ", ") + missing[m];
    reader.fail_line(std::string(missing.size() == 1 ? "missing column " : "missing columns ") +
                     list + " (each target needs x, y and z; targets are numbered " + kind +
                     "1 to " + kind + std::to_string(n) + " without gaps)");
  }
  return n;
}

TargetLayout read_target_header(const CsvReader& reader, std::string_view line) {
  TargetLayout layout;
  layout.names = reader.cells(line);
  std::array<int, kLegs> readings;
  readings.fill(-1);
  std::map<std::string, int> seen;
  for (int k = 0; k < static_cast<int>(layout.names.size()); ++k) {
    const std::string& name = layout.names[k];
    if (name.empty()) reader.fail_line("column " + std::to_string(k + 1) + ": empty column name");
    const std::optional<TargetColumn> column = target_column(name);
    if (!column) reader.fail_cell(k, name, target_column_advice(name));
    if (const auto [earlier, added] = seen.emplace(name, k); !added)
      reader.fail_cell(
          k, name,
          "duplicate column: column " + std::to_string(earlier->second + 1) + " has the same name");
    const bool target =
        column->kind == TargetColumnKind::kPlatform || column->kind == TargetColumnKind::kBase;
    if (target && column->index >= kMaxTargets)
      reader.fail_cell(k, name, "at most " + std::to_string(kMaxTargets) + " targets of each kind");
    int& unit = target ? layout.targets_unit : layout.readings_unit;
    if (column->unit >= 0) {
      const auto suffix = [&](int u) {
        return std::string(target ? kTargetUnits[u].suffix : kTargetReadingUnits[u].suffix);
      };
      if (unit >= 0 && unit != column->unit)
        reader.fail_cell(
            k, name,
            "unit " + suffix(column->unit) + " differs from the " +
                (target ? "targets'" : "readings'") + " " + suffix(unit) +
                (target ? "; every target coordinate takes one unit" : "; L1 to L6 take one unit"));
      if (unit < 0 && !target) layout.first_reading = k;
      unit = column->unit;
    }
    if (target) {
      std::vector<std::array<int, 3>>& list =
          column->kind == TargetColumnKind::kPlatform ? layout.platform : layout.base;
      while (static_cast<int>(list.size()) <= column->index) list.push_back({-1, -1, -1});
      list[column->index][column->axis] = k;
    }
    if (column->kind == TargetColumnKind::kReading) readings[column->index] = k;
    layout.columns.push_back(*column);
  }
  if (layout.platform.empty())
    reader.fail_line(
        "no platform target columns (T1_x_mm, ...): a target-form metrology CSV sights targets "
        "T1, T2, ... on the platform");
  const int n = complete_targets(reader, layout.platform, 'T', layout.targets_unit);
  if (n < 3)
    reader.fail_line("the header names " + std::to_string(n) +
                     " platform targets; a pose needs at least three (T1 to T3)");
  const int m = complete_targets(reader, layout.base, 'B', layout.targets_unit);
  if (m > 0 && m < 3)
    reader.fail_line("the header names " + std::to_string(m) +
                     " base targets; they fix the tracker frame only from three on (B1 to B3)");
  std::vector<std::string> missing;
  for (int i = 0; i < kLegs; ++i)
    if (readings[i] < 0)
      missing.push_back(reading_column_name(i, std::max(layout.readings_unit, 0)));
  if (!missing.empty()) {
    std::string list;
    for (std::size_t c = 0; c < missing.size(); ++c)
      list += (c == 0 ? "" : c + 1 == missing.size() ? " and " : ", ") + missing[c];
    reader.fail_line(std::string(missing.size() == 1 ? "missing column " : "missing columns ") +
                     list + " (the leg readings are L1 to L6" +
                     (layout.readings_unit < 0 ? "; or _m, _um, _rev, _count)" : ")"));
  }
  return layout;
}

std::string target_limit_text(const TargetUnit& unit, bool length) {
  std::ostringstream out;
  out << unit.max_si / unit.si << " " << unit.suffix;
  if (length && unit.si != 1.0) out << " (" << unit.max_si << " m)";
  return out.str();
}

// One data row: its targets (all three cells of a target, or none), readings, weight.
TargetMeasurement read_target_row(CsvReader& reader, const TargetLayout& layout,
                                  const std::vector<std::string>& cells, TargetRow* row) {
  row->line = reader.line();
  row->pose_id = std::to_string(reader.data_row());
  TargetMeasurement m;
  m.platform_tracker.resize(layout.platform.size());
  m.base_tracker.resize(layout.base.size());
  const auto value = [&](int k, const TargetUnit& unit, bool length) {
    const double si = reader.number(k, layout.names[k], cells[k]) * unit.si;
    if (std::abs(si) > unit.max_si)
      reader.fail_cell(k, layout.names[k],
                       quote_value(cells[k]) + " is out of range: the magnitude may be at most " +
                           target_limit_text(unit, length));
    return si;
  };
  const auto length = [&](int k, int unit) { return value(k, kTargetUnits[unit], true); };
  const auto target = [&](const std::array<int, 3>& columns) -> std::optional<Vec3<double>> {
    int empty = 0;
    for (const int k : columns) empty += cells[k].empty() ? 1 : 0;
    if (empty == 3) return std::nullopt;
    int given = columns[0];
    for (const int k : columns)
      if (!cells[k].empty()) given = k;
    for (const int k : columns) {
      if (!cells[k].empty()) continue;
      reader.fail_cell(k, layout.names[k],
                       "empty cell, but " + layout.names[given] +
                           " is given: leave all three of a target's cells empty where it was "
                           "not sighted");
    }
    return Vec3<double>(length(columns[0], layout.targets_unit),
                        length(columns[1], layout.targets_unit),
                        length(columns[2], layout.targets_unit));
  };
  for (std::size_t j = 0; j < layout.platform.size(); ++j)
    m.platform_tracker[j] = target(layout.platform[j]);
  for (std::size_t c = 0; c < layout.base.size(); ++c) m.base_tracker[c] = target(layout.base[c]);
  for (int k = 0; k < static_cast<int>(cells.size()); ++k) {
    const TargetColumn& column = layout.columns[k];
    const std::string& name = layout.names[k];
    if (column.kind == TargetColumnKind::kPoseId) {
      row->pose_id = reader.pose_id(k, name, cells[k]);
    } else if (column.kind == TargetColumnKind::kReading) {
      const TargetUnit& unit = kTargetReadingUnits[column.unit];
      m.readings[column.index] =
          value(k, unit, reading_unit_symbol(unit.suffix)->unit == ReadingUnit::kLength);
    } else if (column.kind == TargetColumnKind::kWeight) {
      m.weight = reader.weight(k, name, cells[k]);
    }
  }
  std::vector<std::string> sighted;
  for (std::size_t j = 0; j < m.platform_tracker.size(); ++j)
    if (m.platform_tracker[j]) sighted.push_back("T" + std::to_string(j + 1));
  if (sighted.size() < 3) {
    std::string list;
    for (std::size_t s = 0; s < sighted.size(); ++s) list += (s == 0 ? "" : ", ") + sighted[s];
    reader.fail_line("pose " + quote_value(row->pose_id) + " sights " +
                     std::to_string(sighted.size()) + " platform targets" +
                     (sighted.empty() ? "" : " (" + list + ")") + "; a pose needs at least three");
  }
  return m;
}

}  // namespace

bool is_target_csv(std::string_view text) {
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    const std::string_view line = trim(text.substr(at, end - at));
    at = end + 1;
    if (line.empty() || line.starts_with('#')) continue;
    for (std::size_t cell = 0; cell <= line.size();) {
      const std::size_t comma = std::min(line.find(',', cell), line.size());
      std::string_view name = trim(line.substr(cell, comma - cell));
      if (name.size() >= 2 && name.front() == '"' && name.back() == '"')
        name = name.substr(1, name.size() - 2);
      const std::optional<TargetColumn> column = target_column(name);
      if (column &&
          (column->kind == TargetColumnKind::kPlatform || column->kind == TargetColumnKind::kBase))
        return true;
      cell = comma + 1;
    }
    return false;
  }
  return false;
}

TargetData read_target_text(const std::string& raw_text, const std::string& display_name) {
  CsvReader reader(raw_text, display_name);
  const TargetLayout layout = read_target_header(reader, reader.header_row());
  const int header_line = reader.line();
  TargetData data;
  data.source = display_name;
  data.platform_targets = static_cast<int>(layout.platform.size());
  data.base_targets = static_cast<int>(layout.base.size());
  data.reading_symbol = std::string(kTargetReadingUnits[layout.readings_unit].suffix);
  data.reading_unit = reading_unit_symbol(data.reading_symbol)->unit;
  data.reading_column = {layout.names[layout.first_reading], layout.first_reading + 1, header_line};
  std::vector<std::string> cells;
  while (reader.next_row(layout.names.size(), &cells)) {
    TargetRow row;
    data.measurements.push_back(read_target_row(reader, layout, cells, &row));
    data.rows.push_back(row);
  }
  for (const char kind : {'T', 'B'}) {
    const int count = kind == 'T' ? data.platform_targets : data.base_targets;
    for (int j = 0; j < count; ++j) {
      bool sighted = false;
      for (const TargetMeasurement& m : data.measurements)
        sighted = sighted || (kind == 'T' ? m.platform_tracker[j] : m.base_tracker[j]).has_value();
      if (!sighted)
        reader.fail_file(std::string(kind == 'T' ? "target " : "base target ") + kind +
                         std::to_string(j + 1) +
                         " is not sighted at any pose (its cells are all "
                         "empty)");
    }
  }
  return data;
}

TargetData read_target_file(const std::string& path) {
  return read_target_text(read_input_file(path, TextFormat::kCsv), path);
}

std::string target_csv(const TargetData& data, const std::vector<std::string>& header_comments) {
  std::ostringstream out;
  out << comment_header(header_comments);
  constexpr int kMm = 0;
  out << "pose_id";
  for (int j = 0; j < data.platform_targets; ++j)
    for (int a = 0; a < 3; ++a) out << ',' << target_column_name('T', j, a, kMm);
  for (int c = 0; c < data.base_targets; ++c)
    for (int a = 0; a < 3; ++a) out << ',' << target_column_name('B', c, a, kMm);
  const std::optional<ReadingUnitSymbol> reading = reading_unit_symbol(data.reading_symbol);
  if (!reading) throw std::invalid_argument("target_csv: unknown reading unit");
  for (int i = 0; i < kLegs; ++i) out << ",L" << i + 1 << "_" << reading->symbol;
  out << ",weight\n";
  const auto mm = [](double m) { return significant(m / units::kMm, kTargetRoundTripDigits); };
  const auto triple = [&](const std::optional<Vec3<double>>& p) {
    for (int a = 0; a < 3; ++a) out << ',' << (p ? mm((*p)[a]) : "");
  };
  for (std::size_t k = 0; k < data.rows.size(); ++k) {
    const TargetMeasurement& m = data.measurements[k];
    out << csv_cell(data.rows[k].pose_id);
    for (const std::optional<Vec3<double>>& p : m.platform_tracker) triple(p);
    for (const std::optional<Vec3<double>>& p : m.base_tracker) triple(p);
    for (int i = 0; i < kLegs; ++i)
      out << ',' << significant(m.readings[i] / reading->per_symbol, kTargetRoundTripDigits);
    out << ',' << significant(m.weight, kTargetRoundTripDigits) << '\n';
  }
  return out.str();
}

TargetData target_data(const std::string& source, const std::vector<TargetMeasurement>& measured,
                       const LegReadings& readings) {
  TargetData data;
  data.source = source;
  data.reading_unit = readings.unit;
  data.reading_symbol = std::string(reading_unit_symbol_of(readings));
  data.measurements = measured;
  for (std::size_t k = 0; k < measured.size(); ++k) data.rows.push_back({generated_pose_id(k), 0});
  if (!measured.empty()) {
    data.platform_targets = static_cast<int>(measured[0].platform_tracker.size());
    data.base_targets = static_cast<int>(measured[0].base_tracker.size());
  }
  return data;
}

MetrologyData tracked_metrology_data(const TargetData& data,
                                     const std::vector<Pose<double>>& base_T_platform) {
  MetrologyData out;
  out.source = data.source;
  out.reading_unit = data.reading_unit;
  out.reading_symbol = data.reading_symbol;
  out.reading_column = data.reading_column;
  out.poses_from_targets = true;
  for (std::size_t k = 0; k < data.rows.size(); ++k) {
    MetrologyRow row;
    row.pose_id = data.rows[k].pose_id;
    row.line = data.rows[k].line;
    row.base_T_platform = base_T_platform[k];
    row.readings = data.measurements[k].readings;
    row.weight = data.measurements[k].weight;
    out.rows.push_back(row);
  }
  return out;
}

void check_reading_unit(const TargetData& data, const LegReadings& design_readings,
                        const std::string& design_origin) {
  MetrologyData columns;  // the pose form's check, on the same columns
  columns.source = data.source;
  columns.reading_unit = data.reading_unit;
  columns.reading_symbol = data.reading_symbol;
  columns.reading_column = data.reading_column;
  check_reading_unit(columns, design_readings, design_origin);
}

}  // namespace hexapod::io
