#include "hexapod/io/file_kinds.hpp"

#include <algorithm>
#include <array>
#include <cctype>

#include "hexapod/io/format.hpp"
#include "hexapod/io/metrology_csv.hpp"

namespace hexapod::io {
namespace {

constexpr std::array<FileKind, 4> kYamlKinds = {FileKind::kDesign, FileKind::kRequirements,
                                                FileKind::kProblem, FileKind::kTargetSurvey};

// A metrology header names at least this many known columns (a real one names ten or more).
constexpr int kMetrologyHeaderColumns = 3;

// Where a file of the kind is given.
std::string_view where_it_goes(FileKind kind) {
  switch (kind) {
    case FileKind::kDesign:
      return "give it as the CONFIG of `analyze`, `check` or `calibrate` (or as `design:` in a "
             "problem)";
    case FileKind::kRequirements:
      return "give it to `check --requirements` (or as `requirements:` in a problem)";
    case FileKind::kProblem:
      return "give it to `optimize`";
    case FileKind::kMetrology:
      return "give it to `calibrate` as DATA";
    case FileKind::kTargetSurvey:
      return "give it to `calibrate --targets`";
  }
  return "";
}

bool key_character(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

}  // namespace

std::string_view file_kind_noun(FileKind kind) {
  switch (kind) {
    case FileKind::kDesign:
      return "design";
    case FileKind::kRequirements:
      return "requirement set";
    case FileKind::kProblem:
      return "problem";
    case FileKind::kMetrology:
      return "metrology CSV";
    case FileKind::kTargetSurvey:
      return "target survey";
  }
  return "";
}

std::span<const std::string_view> top_level_keys(FileKind kind) {
  switch (kind) {
    case FileKind::kDesign:
      return kDesignKeys;
    case FileKind::kRequirements:
      return kRequirementKeys;
    case FileKind::kProblem:
      return kProblemKeys;
    case FileKind::kTargetSurvey:
      return kTargetSurveyKeys;
    case FileKind::kMetrology:
      break;
  }
  return {};
}

std::optional<FileKind> yaml_kind_of(const std::vector<std::string>& keys) {
  if (keys.empty()) return std::nullopt;
  std::optional<FileKind> found;
  for (const FileKind kind : kYamlKinds) {
    const std::span<const std::string_view> known = top_level_keys(kind);
    const bool all = std::all_of(keys.begin(), keys.end(), [&](const std::string& key) {
      return std::find(known.begin(), known.end(), key) != known.end();
    });
    if (!all) continue;
    if (found) return std::nullopt;
    found = kind;
  }
  return found;
}

std::vector<std::string> yaml_top_level_keys(std::string_view text) {
  std::vector<std::string> keys;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    const std::string_view line = text.substr(at, end - at);
    at = end + 1;
    std::size_t k = 0;
    while (k < line.size() && key_character(line[k])) ++k;
    if (k > 0 && k < line.size() && line[k] == ':' &&
        (k + 1 == line.size() || line[k + 1] == ' ' || line[k + 1] == '\t'))
      keys.emplace_back(line.substr(0, k));
  }
  return keys;
}

std::optional<int> metrology_header_line(std::string_view text) {
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
  std::size_t at = 0;
  for (int number = 1; at < text.size(); ++number) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    const std::string_view line = trim(text.substr(at, end - at));
    at = end + 1;
    if (line.empty() || line.starts_with('#')) continue;
    int columns = 0;
    for (std::size_t cell = 0; cell <= line.size();) {
      const std::size_t comma = std::min(line.find(',', cell), line.size());
      std::string_view name = trim(line.substr(cell, comma - cell));
      if (name.size() >= 2 && name.front() == '"' && name.back() == '"')
        name = name.substr(1, name.size() - 2);
      if (is_metrology_column(name)) ++columns;
      cell = comma + 1;
    }
    if (columns >= kMetrologyHeaderColumns) return number;
    return std::nullopt;
  }
  return std::nullopt;
}

std::string wrong_kind_message(FileKind found, FileKind expected) {
  return "this looks like a " + std::string(file_kind_noun(found)) + ", not a " +
         std::string(file_kind_noun(expected)) + ": " + std::string(where_it_goes(found));
}

}  // namespace hexapod::io
