// The executable's entry point (src/hexapod/cli/main.cpp): the top-level help lists every
// subcommand and --version names the release.
#include <gtest/gtest.h>

#include "support/run_command.hpp"

namespace hexapod::support::main_cli_test {
namespace {

TEST(MainCli, HelpListsEverySubcommand) {
  const CommandResult r = run_hexapod("--help");
  EXPECT_EQ(r.status, 0);
  for (const char* command :
       {"analyze", "check", "optimize", "calibrate", "simulate-metrology", "ik", "fk", "reproduce"})
    EXPECT_NE(r.out.find(std::string("  ") + command), std::string::npos) << command << r.out;
}

TEST(MainCli, VersionNamesTheRelease) {
  const CommandResult r = run_hexapod("--version");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, "hexapod " HEXAPOD_VERSION "\n");
}

}  // namespace
}  // namespace hexapod::support::main_cli_test
