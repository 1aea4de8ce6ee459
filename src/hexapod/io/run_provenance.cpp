#include "hexapod/io/run_provenance.hpp"

#include <sstream>
#include <utility>

#include "hexapod/io/build_revision.hpp"
#include "hexapod/io/sha256.hpp"

namespace hexapod::io {
namespace {

constexpr std::size_t kTextColumns = 100;

// An argument as a shell would need it: quoted when it holds white space or a quote.
std::string shell_word(const std::string& word) {
  if (!word.empty() && word.find_first_of(" \t\n'\"\\$`") == std::string::npos) return word;
  std::string quoted = "'";
  for (const char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::string command_line(const std::vector<std::string>& words) {
  std::string line;
  for (const std::string& w : words) {
    if (!line.empty()) line += ' ';
    line += shell_word(w);
  }
  return line;
}

std::string overrides_line(const std::vector<std::string>& overrides) {
  std::string line;
  for (const std::string& o : overrides) {
    if (!line.empty()) line += ' ';
    line += "--set " + shell_word(o);
  }
  return line;
}

std::string subcommand(const RunProvenance& p) { return p.command.size() > 1 ? p.command[1] : ""; }

// `text` broken at spaces into lines of at most kTextColumns, the first led by `indent`, the
// others by `indent` and two spaces.
void wrap(std::ostringstream& out, const std::string& text, const std::string& indent) {
  std::istringstream words(text);
  std::string word, line = indent;
  bool first = true;
  while (words >> word) {
    if (!first && line.size() + 1 + word.size() > kTextColumns) {
      out << line << '\n';
      line = indent + "  " + word;
    } else {
      line += (first ? "" : " ") + word;
    }
    first = false;
  }
  out << line << '\n';
}

// A writer called with a default-constructed record (no run: a library caller) writes none.
bool recorded(const RunProvenance& p) { return !p.command.empty() || !p.inputs.empty(); }

std::string version_line(const RunProvenance& p) {
  return "hexapod " + p.version + ", revision " + p.revision;
}

}  // namespace

RunProvenance run_provenance(std::vector<std::string> command) {
  return {std::move(command), {}, {}, HEXAPOD_VERSION, build_revision()};
}

InputRecord file_input(const std::string& role, const std::string& path, const std::string& bytes) {
  return {role, path, sha256_hex(bytes), false, "", ""};
}

InputRecord built_in_input(const std::string& role, const std::string& shipped_path,
                           const std::string& bytes, const std::string& option) {
  return {role, "built-in: " + shipped_path, sha256_hex(bytes), true, option, shipped_path};
}

std::string provenance_text(const RunProvenance& p, const std::string& indent) {
  std::ostringstream out;
  if (!recorded(p)) return "";
  for (const InputRecord& in : p.inputs) {
    const std::string hash = "(sha256 " + in.sha256.substr(0, kShortHashDigits) + ")";
    if (!in.built_in) {
      wrap(out, in.role + ": " + in.path + " " + hash, indent);
      continue;
    }
    const std::string given =
        in.option.empty() ? in.shipped_path : in.option + " " + in.shipped_path;
    wrap(out,
         in.role + ": built-in copy of " + in.shipped_path + " " + hash +
             "; to use an edited copy: hexapod " + subcommand(p) + " " + given,
         indent);
  }
  if (!p.overrides.empty()) wrap(out, "overrides: " + overrides_line(p.overrides), indent);
  out << indent << version_line(p) << '\n';
  return out.str();
}

std::vector<std::string> provenance_comment_lines(const RunProvenance& p) {
  if (!recorded(p)) return {};
  std::vector<std::string> lines = {"command: " + command_line(p.command)};
  for (const InputRecord& in : p.inputs)
    lines.push_back(in.role + ": " + in.path + " sha256 " + in.sha256);
  if (!p.overrides.empty()) lines.push_back("overrides: " + overrides_line(p.overrides));
  lines.push_back(version_line(p));
  return lines;
}

std::vector<std::string> with_provenance(std::vector<std::string> header, const RunProvenance& p) {
  for (std::string& line : provenance_comment_lines(p)) header.push_back(std::move(line));
  return header;
}

std::string comment_header(const std::vector<std::string>& comments) {
  std::string header;
  for (const std::string& comment : comments) {
    std::istringstream lines(comment);
    for (std::string line; std::getline(lines, line);)
      header += (line.empty() ? "#" : "# " + line) + "\n";
  }
  return header;
}

std::string provenance_comment_block(const RunProvenance& p) {
  std::string block;
  for (const std::string& line : provenance_comment_lines(p)) block += "# " + line + "\n";
  return block;
}

std::string provenance_markdown(const RunProvenance& p) {
  std::ostringstream out;
  if (!recorded(p)) return "";
  out << "## Computed from\n\n- command: `" << command_line(p.command) << "`\n";
  for (const InputRecord& in : p.inputs)
    out << "- " << in.role << ": `" << in.path << "`, sha256 `" << in.sha256 << "`\n";
  if (!p.overrides.empty()) out << "- overrides: `" << overrides_line(p.overrides) << "`\n";
  out << "- hexapod " << p.version << ", revision `" << p.revision << "`\n\n";
  return out.str();
}

nlohmann::json provenance_json(const RunProvenance& p) {
  nlohmann::json inputs = nlohmann::json::array();
  for (const InputRecord& in : p.inputs)
    inputs.push_back(
        {{"role", in.role}, {"path", in.path}, {"sha256", in.sha256}, {"built_in", in.built_in}});
  return {{"command", p.command},
          {"inputs", inputs},
          {"overrides", p.overrides},
          {"version", p.version},
          {"revision", p.revision}};
}

}  // namespace hexapod::io
