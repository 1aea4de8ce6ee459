// The YAML reading every input file shares (designs, requirements, problems): a Document names
// the file and any --set overrides, so that every message points at its place,
// "FILE:LINE:COLUMN: key.path: message" (1-based; key paths dotted, sequence entries as 1-based
// [i]) or "--set TEXT: message"; a Mapping rejects unknown keys with a did-you-mean; quantities
// carry units (io/quantity.hpp); a value or key path quoted in a message is cut (io/quoted.hpp).
// Every error is an InputError.
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "hexapod/core/types.hpp"
#include "hexapod/io/file_kinds.hpp"
#include "hexapod/io/input_error.hpp"
#include "hexapod/io/quantity.hpp"
#include "hexapod/io/quoted.hpp"

namespace hexapod::io {

using Keys = std::span<const std::string_view>;

// A --set option: `path` names a key ("geometry.plate_separation") or a sequence entry
// ("geometry.motion_ring_angles[3]", 1-based); `value` is YAML ("460mm", "[10 deg, ...]").
struct Override {
  std::string path;
  std::string value;
  std::string text;  // the option as given: "path=value"
};

// A document read without --set options.
inline const std::vector<Override> kNoOverrides;

// "a, b, c".
std::string join(Keys words);

// The one of `known` that `name` is a likely typo of (within 2 single-character edits), if any;
// shared by the YAML readers and the command line (subcommands and options).
std::optional<std::string_view> likely_typo_of(std::string_view name, Keys known);

// ", did you mean 'x'?" when `name` is a likely typo of one of `known`, else "".
std::string did_you_mean(std::string_view name, Keys known);

// "unknown key, did you mean 'x'? (known keys: ...)".
std::string unknown_key_message(std::string_view key, Keys known);

// "'612.5 mm'", "a sequence", ...: what a node is, for messages.
std::string describe(const YAML::Node& node);

std::string child_path(const std::string& parent, std::string_view key);
std::string item_path(const std::string& parent, std::size_t index);

// True if `path` is `outer` or lies inside it: "a.b[2]" is inside "a.b" and "a", not "a.bc".
bool inside(std::string_view path, std::string_view outer);

// "FILE:LINE:COLUMN" (1-based), or "FILE" when yaml-cpp has no mark.
std::string position(const std::string& file, const YAML::Mark& mark);

// A key given twice in one mapping (yaml-cpp keeps both pairs): its path and both marks.
struct DuplicateKey {
  std::string path;
  YAML::Mark first;
  YAML::Mark second;
};

// The first duplicate key in `node` or below it; `path` is the node's key path.
std::optional<DuplicateKey> find_duplicate_key(const YAML::Node& node, const std::string& path);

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
    return place.path.empty() ? at : at + ": " + clipped(place.path);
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

  struct Entry {
    std::string key;
    YAML::Mark key_mark;
    Value value;
  };

  // Every key in file order, for a mapping whose keys are names the caller checks itself.
  const std::vector<Entry>& entries() const { return entries_; }

 private:
  const Document& doc_;
  Place place_;
  std::vector<Entry> entries_;
};

std::string read_text(const Document& doc, const Value& value);
bool read_bool(const Document& doc, const Value& value);  // true or false
double read_quantity(const Document& doc, const Value& value, Dimension dimension);
double read_positive(const Document& doc, const Value& value, Dimension dimension);
double read_positive_length(const Document& doc, const Value& value);

// The entries of a sequence of `noun` ("constraints"), however many.
std::vector<Value> read_sequence(const Document& doc, const Value& value, std::string_view noun);

// The `count` entries of a sequence of `noun` ("angles").
std::vector<Value> read_items(const Document& doc, const Value& value, std::size_t count,
                              std::string_view noun);

template <std::size_t N>
std::array<double, N> read_quantities(const Document& doc, const Value& value, Dimension dimension,
                                      std::string_view noun) {
  const std::vector<Value> items = read_items(doc, value, N, noun);
  std::array<double, N> quantities;
  for (std::size_t i = 0; i < N; ++i) quantities[i] = read_quantity(doc, items[i], dimension);
  return quantities;
}

Vec3<double> read_point_m(const Document& doc, const Value& value);

// A document's `name` (required, not empty) and `source` (optional, else left as it is).
void read_name_and_source(const Document& doc, const Mapping& top, std::string* name,
                          std::string* source);

// The one YAML document of `kind` in `text`, checked by input_text (io/input_file.hpp) and
// check_aliases (io/yaml_aliases.hpp): a mapping without duplicate keys, and not the top level of
// another kind of file (io/file_kinds.hpp). Throws InputError.
YAML::Node load_mapping_document(const std::string& text, const std::string& display_name,
                                 FileKind kind);

}  // namespace hexapod::io
