// The provenance of a run, recorded in every output it writes: each input file it read with the
// SHA-256 of the exact bytes read (a built-in default named as built in and hashed over its
// compiled-in bytes), every --set override as given, the command line (argv as given), the
// project version and the git revision the binary was built from. io words it four ways: header
// lines for the terminal (a 12-digit hash, at most 100 columns), "# " comment lines for YAML and
// CSV, a "Computed from" Markdown section, and the `provenance` object of every --json output
// (docs/formats.md, "Provenance"). A record with neither a command nor an input (a writer called
// without a run, as a library) is written as nothing, and as the JSON object of its empty fields.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace hexapod::io {

struct InputRecord {
  std::string role;  // what the file is to the run: "design", "requirements", "problem", "data"
  std::string path;  // as given, or "built-in: configs/..." for a built-in default
  std::string sha256;
  bool built_in = false;
  // A built-in default only: how to give an edited copy instead ("" for the command's positional
  // argument, or an option such as "--requirements") and the shipped file it is a copy of.
  std::string option;
  std::string shipped_path;
};

struct RunProvenance {
  std::vector<std::string> command;  // argv as given; command[1] is the subcommand
  std::vector<InputRecord> inputs;
  std::vector<std::string> overrides;  // every --set KEY=VALUE as given, in order
  std::string version;
  std::string revision;
};

// `command` with this binary's version (HEXAPOD_VERSION) and revision (io/build_revision.hpp).
RunProvenance run_provenance(std::vector<std::string> command);

InputRecord file_input(const std::string& role, const std::string& path, const std::string& bytes);
// `shipped_path` is the file the compiled-in `bytes` were copied from at build time.
InputRecord built_in_input(const std::string& role, const std::string& shipped_path,
                           const std::string& bytes, const std::string& option);

// The digits of the hash the terminal shows.
inline constexpr std::size_t kShortHashDigits = 12;

// The terminal header: one line per input ("design: FILE (sha256 1a2b3c4d5e6f)"; a built-in one
// says so and how to give an edited copy), "overrides: --set K=V ..." when there are any, and
// "hexapod VERSION, revision REV"; each line starts with `indent`, continuations with two more
// spaces, and none is longer than 100 columns (a path or an override longer than a line is not
// broken).
std::string provenance_text(const RunProvenance& provenance, const std::string& indent);

// The lines of a "# " comment header (full hashes, the command): "command: ...",
// "design: FILE sha256 HASH", "overrides: ...", "hexapod VERSION, revision REV".
std::vector<std::string> provenance_comment_lines(const RunProvenance& provenance);

// `header` followed by provenance_comment_lines: the comment header of a written YAML or CSV file.
std::vector<std::string> with_provenance(std::vector<std::string> header,
                                         const RunProvenance& provenance);

// Each of `comments` as '#' lines, "# " and its text: the comment header the metrology CSV and
// survey writers put first. A comment of several lines gives several; an empty line is "#".
std::string comment_header(const std::vector<std::string>& comments);

// provenance_comment_lines as "# " lines: the first lines of a CSV file.
std::string provenance_comment_block(const RunProvenance& provenance);

// "## Computed from", a blank line, a bullet list of the comment lines' content and a blank line,
// for report.md (and through it report.html).
std::string provenance_markdown(const RunProvenance& provenance);

// {"command": [...], "inputs": [{"role", "path", "sha256", "built_in"}...], "overrides": [...],
//  "version", "revision"}.
nlohmann::json provenance_json(const RunProvenance& provenance);

}  // namespace hexapod::io
