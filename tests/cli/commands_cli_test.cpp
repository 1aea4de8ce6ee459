// The subcommands of the executable (cli/commands.hpp): each one's --help shows an example, and the
// exit statuses are 0 (success), 1 (a check that fails) and 2 (bad input).
#include <gtest/gtest.h>

#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "support/run_command.hpp"

namespace hexapod::support::commands_cli_test {
namespace {

// The subcommands `hexapod --help` lists (the lines of its Subcommands section that start with
// two spaces and a name), so that a new subcommand cannot be left out of the test below.
std::vector<std::string> listed_subcommands() {
  const std::string help = run_hexapod("--help").out;
  std::vector<std::string> names;
  const std::size_t section = help.find("Subcommands:\n");
  if (section == std::string::npos) return names;
  const std::regex entry(R"(^  ([a-z][a-z-]*) )");
  std::istringstream lines(help.substr(section));
  std::string line;
  std::smatch m;
  while (std::getline(lines, line))
    if (std::regex_search(line, m, entry)) names.push_back(m[1]);
  return names;
}

TEST(CommandsCli, EverySubcommandHelpHasAnExample) {
  const std::vector<std::string> commands = listed_subcommands();
  EXPECT_EQ(commands.size(), 9u);  // analyze ... reproduce: a new one adds to the count
  for (const std::string& command : commands) {
    const CommandResult r = run_hexapod(command + " --help");
    EXPECT_EQ(r.status, 0) << command;
    EXPECT_NE(r.out.find("Example: hexapod " + command), std::string::npos) << command << ":\n"
                                                                            << r.out;
  }
}

TEST(CommandsCli, ExitStatuses) {
  const std::string source = HEXAPOD_SOURCE_DIR;
  EXPECT_EQ(run_hexapod("analyze").status, 0);
  EXPECT_EQ(run_hexapod("check").status, 0);
  EXPECT_EQ(run_hexapod("check " + source + "/configs/rubin-camera-hexapod.yaml --requirements " +
                        source + "/configs/requirements/rubin-camera-hexapod.yaml")
                .status,
            1);
  EXPECT_EQ(run_hexapod("check /nonexistent.yaml").status, 2);
  EXPECT_EQ(run_hexapod("").status, 2);  // a subcommand is required
}

}  // namespace
}  // namespace hexapod::support::commands_cli_test
