// The five kinds of input file, and telling them apart, so that a file given where another kind
// is expected draws one short message saying what it is and where it goes ("this looks like a
// metrology CSV, not a design: give it to `calibrate` as DATA") instead of a flood of errors about
// its content. The YAML kinds are told apart by their top-level keys (each kind's list is here,
// the loaders check against it): a file is of a kind when every top-level key is one of that
// kind's and of no other kind's list alone. A metrology CSV is told by its header: three or more
// cells naming metrology columns.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace hexapod::io {

enum class FileKind { kDesign, kRequirements, kProblem, kMetrology, kTargetSurvey };

inline constexpr std::string_view kDesignKeys[] = {"name",    "source", "geometry",
                                                   "payload", "legs",   "readings"};
inline constexpr std::string_view kRequirementKeys[] = {
    "name",         "source",          "plane",      "orientations", "tolerances",
    "actuator",     "range_of_motion", "stroke",     "joint_cone",   "clearance",
    "conditioning", "deflection",      "focus_move", "first_mode",   "joint_binding"};
inline constexpr std::string_view kProblemKeys[] = {
    "name",      "description", "design", "requirements", "parametrization",   "variables",
    "objective", "constraints", "pareto", "solver",       "deflection_measure"};

inline constexpr std::string_view kTargetSurveyKeys[] = {"platform_targets", "base_targets"};

// "design", "requirement set", "problem", "metrology CSV", "target survey".
std::string_view file_kind_noun(FileKind kind);

// The top-level keys of a YAML kind (none for the metrology CSV).
std::span<const std::string_view> top_level_keys(FileKind kind);

// The one YAML kind whose list holds every key of `keys`; nullopt when none or several do (a file
// of only name and source could be a design or a requirement set).
std::optional<FileKind> yaml_kind_of(const std::vector<std::string>& keys);

// The top-level keys of YAML text in block style, read from the lines that start with `key:`.
std::vector<std::string> yaml_top_level_keys(std::string_view text);

// The 1-based line of a metrology CSV header in `text` (its first line that is not blank or a
// comment, when three or more of its cells are metrology column names), else nullopt.
std::optional<int> metrology_header_line(std::string_view text);

// "this looks like a requirement set, not a design: give it to `check --requirements`".
std::string wrong_kind_message(FileKind found, FileKind expected);

}  // namespace hexapod::io
