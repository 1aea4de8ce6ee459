#include "hexapod/cli/argument_checks.hpp"

#include <charconv>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hexapod/io/input_error.hpp"
#include "hexapod/io/quantity.hpp"
#include "hexapod/io/yaml_document.hpp"

namespace hexapod::cli {
namespace {

// "--x", "--set", ... of `command` and of the app above it (--help, --version).
std::vector<std::string> long_options(const CLI::App& command) {
  std::vector<std::string> names;
  for (const CLI::App* app = &command; app != nullptr; app = app->get_parent())
    for (const CLI::Option* option : app->get_options())
      for (const std::string& name : option->get_lnames()) names.push_back("--" + name);
  return names;
}

// "unknown WHAT 'name'[ WHERE]; did you mean 'x'?" or "unknown WHAT 'name'[ WHERE] OTHERWISE".
std::string unknown_message(const std::string& what, const std::string& name,
                            const std::string& where, const std::vector<std::string>& known,
                            const std::string& otherwise) {
  const std::vector<std::string_view> views(known.begin(), known.end());
  const std::optional<std::string_view> closest = io::likely_typo_of(name, views);
  return "unknown " + what + " '" + name + "'" + where +
         (closest ? "; did you mean '" + std::string(*closest) + "'?" : " " + otherwise);
}

bool is_number(std::string_view text) {
  double value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return !text.empty() && error == std::errc() && end == text.data() + text.size();
}

// Whether "NUMBER" then "UNIT" as two arguments make one quantity of some dimension, a ratio in %
// or ppm included (joined with a space, so that "20" "5" are not read as "205").
bool makes_quantity(std::string_view number, std::string_view unit) {
  if (!is_number(number) || unit.empty() || unit[0] == '-') return false;
  for (int d = 0; d <= static_cast<int>(io::Dimension::kDimensionless); ++d) {
    try {
      io::parse_quantity(std::string(number) + " " + std::string(unit),
                         static_cast<io::Dimension>(d));
      return true;
    } catch (const io::QuantityError&) {
    }
  }
  return false;
}

// `value` is the option's argument ("25", or "key=25" for --set), `next` the argument after it.
void check_split(const std::string& option, const std::string& value, const char* next) {
  if (next == nullptr) return;
  const std::size_t equals = value.rfind('=');
  const std::string number = equals == std::string::npos ? value : value.substr(equals + 1);
  if (!makes_quantity(number, next)) return;
  throw io::InputError("the value of " + option + " is split over two arguments ('" + value +
                       "' '" + next + "'): write " + option + " " + value + next + " or " + option +
                       " '" + value + " " + next + "'");
}

}  // namespace

void check_arguments(const CLI::App& app, int argc, const char* const* argv) {
  if (argc < 2 || argv[1][0] == '-') return;
  const std::string name = argv[1];
  const CLI::App* command = nullptr;
  std::vector<std::string> commands;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    commands.push_back(sub->get_name());
    if (sub->get_name() == name) command = sub;
  }
  if (command == nullptr) {
    std::string list;
    for (const std::string& c : commands) list += (list.empty() ? "" : ", ") + c;
    throw io::InputError(
        unknown_message("command", name, "", commands, "(commands: " + list + ")"));
  }
  const std::vector<std::string> options = long_options(*command);
  for (int k = 2; k < argc; ++k) {
    const std::string argument = argv[k];
    if (argument == "--") break;
    if (argument.rfind("--", 0) != 0) continue;
    const std::size_t equals = argument.find('=');
    const std::string option = argument.substr(0, equals);
    bool known = false;
    for (const std::string& o : options) known = known || o == option;
    if (!known)
      throw io::InputError(unknown_message("option", option, " for 'hexapod " + name + "'", options,
                                           "(see hexapod " + name + " --help)"));
    if (equals != std::string::npos)
      check_split(option, argument.substr(equals + 1), k + 1 < argc ? argv[k + 1] : nullptr);
    else if (k + 1 < argc)
      check_split(option, argv[k + 1], k + 2 < argc ? argv[k + 2] : nullptr);
  }
}

}  // namespace hexapod::cli
