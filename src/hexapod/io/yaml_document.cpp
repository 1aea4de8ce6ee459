#include "hexapod/io/yaml_document.hpp"

#include <algorithm>
#include <cctype>
#include <limits>
#include <sstream>

#include "hexapod/io/input_file.hpp"
#include "hexapod/io/quoted.hpp"
#include "hexapod/io/yaml_aliases.hpp"

namespace hexapod::io {
namespace {

// An unknown key this close to a known one is reported as a likely typo: at most two edits, and
// at most one per three characters of the longer name ("clearence" for "clearance", "rz_degg" for
// "rz_deg", but not "qw" for "L1").
constexpr std::size_t kTypoEditDistance = 2;
constexpr std::size_t kTypoLengthPerEdit = 3;
// No known name is this long.
constexpr std::size_t kMaxTypoLength = 64;

// The edit distance of a typo: single-character insertions, deletions, substitutions and
// transpositions of neighbours ("form" for "from" is one edit), each substring edited once
// (the optimal string alignment distance).
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min(
          {d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[a.size()][b.size()];
}

// The entries of a sequence node, each with its place.
std::vector<Value> entries_of(const Value& value) {
  std::vector<Value> items;
  for (std::size_t i = 0; i < value.node.size(); ++i) {
    const YAML::Node item = value.node[i];
    // An empty entry is marked at the next token: report it at the sequence.
    items.push_back(
        {item, {item_path(value.place.path, i), item.IsNull() ? value.place.mark : item.Mark()}});
  }
  return items;
}

}  // namespace

std::string join(Keys words) {
  std::string text;
  for (const std::string_view word : words) {
    if (!text.empty()) text += ", ";
    text += word;
  }
  return text;
}

std::optional<std::string_view> likely_typo_of(std::string_view name, Keys known) {
  // A name far longer than every known one is no typo of them (and its distances cost its length).
  if (name.size() > kMaxTypoLength) return std::nullopt;
  std::size_t best = std::numeric_limits<std::size_t>::max();
  std::string_view closest;
  for (const std::string_view candidate : known) {
    const std::size_t distance = edit_distance(name, candidate);
    if (distance < best) {
      best = distance;
      closest = candidate;
    }
  }
  // Two edits turn "L1" into "qw": a typo changes a small part of a name, not all of it.
  const std::size_t length = std::max(name.size(), closest.size());
  if (best > kTypoEditDistance || best * kTypoLengthPerEdit > length) return std::nullopt;
  return closest;
}

std::string did_you_mean(std::string_view name, Keys known) {
  const std::optional<std::string_view> closest = likely_typo_of(name, known);
  return closest ? ", did you mean '" + std::string(*closest) + "'?" : "";
}

std::string unknown_key_message(std::string_view key, Keys known) {
  return "unknown key" + did_you_mean(key, known) + " (known keys: " + join(known) + ")";
}

// "'612.5 mm'", "a sequence", ...: what a node is, for messages.
std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Scalar:
      return quote_value(node.Scalar());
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

std::string read_text(const Document& doc, const Value& value) {
  if (!value.node.IsScalar())
    doc.fail(value.place, "expected a string, got " + describe(value.node));
  return value.node.Scalar();
}

bool read_bool(const Document& doc, const Value& value) {
  const std::string text = read_text(doc, value);
  if (text == "true") return true;
  if (text == "false") return false;
  doc.fail(value.place, "expected true or false, got " + describe(value.node));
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

double read_positive(const Document& doc, const Value& value, Dimension dimension) {
  const double si = read_quantity(doc, value, dimension);
  if (!(si > 0)) doc.fail(value.place, "must be positive, got " + describe(value.node));
  return si;
}

double read_positive_length(const Document& doc, const Value& value) {
  const double length_m = read_quantity(doc, value, Dimension::kLength);
  if (!(length_m > 0)) doc.fail(value.place, "must be positive, got " + describe(value.node));
  return length_m;
}

std::vector<Value> read_sequence(const Document& doc, const Value& value, std::string_view noun) {
  if (!value.node.IsSequence())
    doc.fail(value.place,
             "expected a sequence of " + std::string(noun) + ", got " + describe(value.node));
  return entries_of(value);
}

// The `count` entries of a sequence of `noun` ("angles").
std::vector<Value> read_items(const Document& doc, const Value& value, std::size_t count,
                              std::string_view noun) {
  const std::string expected = "expected " + std::to_string(count) + " " + std::string(noun);
  if (!value.node.IsSequence())
    doc.fail(value.place, expected + " in a sequence, got " + describe(value.node));
  if (value.node.size() != count)
    doc.fail(value.place, expected + ", got " + std::to_string(value.node.size()));
  return entries_of(value);
}

Vec3<double> read_point_m(const Document& doc, const Value& value) {
  const std::array<double, 3> xyz_m =
      read_quantities<3>(doc, value, Dimension::kLength, "lengths [x, y, z]");
  return Vec3<double>(xyz_m[0], xyz_m[1], xyz_m[2]);
}

void read_name_and_source(const Document& doc, const Mapping& top, std::string* name,
                          std::string* source) {
  const Value name_value = top.required("name");
  *name = read_text(doc, name_value);
  if (name->empty()) doc.fail(name_value.place, "must not be empty");
  if (const std::optional<Value> source_value = top.optional("source"))
    *source = read_text(doc, *source_value);
}

namespace {

// The lines of `text` that hold YAML content: not blank, not only a comment, not a document
// marker (---, ...) or a directive (%), 1-based, with the column (1-based) of the first character.
struct ContentLine {
  int line, column;
  char first;
};
std::vector<ContentLine> content_lines(const std::string& text, std::vector<int>* markers) {
  std::vector<ContentLine> lines;
  std::istringstream in(text);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::size_t at = line.find_first_not_of(" \t\r");
    if (at == std::string::npos || line[at] == '#') continue;
    const bool marker = at == 0 && (line.rfind("---", 0) == 0 || line.rfind("...", 0) == 0) &&
                        (line.size() == 3 || std::isspace(static_cast<unsigned char>(line[3])));
    if (marker) {
      markers->push_back(number);
      const std::size_t rest = line.find_first_not_of(" \t\r", 3);
      if (rest != std::string::npos && line[rest] != '#')
        lines.push_back({number, static_cast<int>(rest) + 1, line[rest]});
      continue;
    }
    if (at == 0 && line[0] == '%') continue;
    lines.push_back({number, static_cast<int>(at) + 1, line[at]});
  }
  return lines;
}

// A top level of another kind of file: reported at its first key that `kind` does not know.
void check_kind(const YAML::Node& root, const std::string& display_name, FileKind kind) {
  const Keys known = top_level_keys(kind);
  std::vector<std::string> keys;
  std::optional<YAML::Mark> first_foreign;
  for (const auto& pair : root) {
    if (!pair.first.IsScalar()) return;  // a Mapping error
    keys.push_back(pair.first.Scalar());
    if (!first_foreign && std::find(known.begin(), known.end(), keys.back()) == known.end())
      first_foreign = pair.first.Mark();
  }
  if (!first_foreign) return;
  const std::optional<FileKind> found = yaml_kind_of(keys);
  if (found && *found != kind)
    throw InputError(position(display_name, *first_foreign) + ": " +
                     wrong_kind_message(*found, kind));
}

}  // namespace

YAML::Node load_mapping_document(const std::string& raw_text, const std::string& display_name,
                                 FileKind kind) {
  const std::string text = input_text(raw_text, display_name, TextFormat::kYaml);
  const std::string what(file_kind_noun(kind));
  const Keys keys = top_level_keys(kind);
  if (const std::optional<int> header = metrology_header_line(text))
    throw InputError(display_name + ":" + std::to_string(*header) + ": " +
                     wrong_kind_message(FileKind::kMetrology, kind));
  // YAML::Load, not YAML::LoadAll: yaml-cpp 0.7's LoadAll never returns on a document that
  // starts with ',' (found by tests/fuzz; it yields empty documents forever, and memory grows).
  // A second document is found from the document markers instead.
  std::vector<int> markers;
  const std::vector<ContentLine> content = content_lines(text, &markers);
  YAML::Node root;
  try {
    check_aliases(text, display_name);  // before the document is built and walked
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(position(display_name, e.mark) + ": YAML syntax error: " + e.msg);
  }
  const std::string expected = "expected a mapping with the keys " + join(keys);
  if (root.IsNull()) {
    if (content.empty())
      throw InputError(display_name + ": the " + what + " is empty: " + expected);
    // Content that yaml-cpp reads as no node at all, such as a ',' outside a flow collection.
    throw InputError(display_name + ":" + std::to_string(content[0].line) + ":" +
                     std::to_string(content[0].column) + ": YAML syntax error: '" +
                     std::string(1, content[0].first) + "' does not start a YAML node");
  }
  // A document marker after the first content line starts a second document; content after it
  // is an error (an empty second document, such as a trailing '---' or '...', is not).
  for (const int marker : markers) {
    if (marker <= content.front().line) continue;
    for (const ContentLine& c : content)
      if (c.line >= marker)
        throw InputError(display_name + ":" + std::to_string(c.line) + ":" +
                         std::to_string(c.column) + ": a second YAML document: a " + what +
                         " file holds one");
  }
  if (!root.IsMap())
    throw InputError(position(display_name, root.Mark()) + ": " + expected + ", got " +
                     describe(root));
  check_kind(root, display_name, kind);
  if (const std::optional<DuplicateKey> duplicate = find_duplicate_key(root, ""))
    throw InputError(position(display_name, duplicate->second) + ": " + clipped(duplicate->path) +
                     ": duplicate key (first given at line " +
                     std::to_string(duplicate->first.line + 1) + ")");
  return root;
}

}  // namespace hexapod::io
