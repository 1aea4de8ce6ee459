// The executable's entry point (src/hexapod/cli/main.cpp): the top-level help lists every
// subcommand and --version names the release and the source revision.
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
  // And the source revision it was built from (git describe, or "unknown" outside a checkout).
  const std::string lead = "hexapod " HEXAPOD_VERSION ", revision ";
  EXPECT_EQ(r.out.rfind(lead, 0), 0u) << r.out;
  EXPECT_GT(r.out.size(), lead.size() + 1) << r.out;
  EXPECT_EQ(r.out.find('\n'), r.out.size() - 1) << r.out;
}

}  // namespace
}  // namespace hexapod::support::main_cli_test
