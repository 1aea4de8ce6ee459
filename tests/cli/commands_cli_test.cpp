// The subcommands of the executable (cli/commands.hpp): each one's --help shows an example, and the
// exit statuses are 0 (success), 1 (a check that fails) and 2 (bad input).
#include <gtest/gtest.h>

#include "cli/run_command.hpp"

namespace hexapod::testing {
namespace {

TEST(CommandsCli, EverySubcommandHelpHasAnExample) {
  for (const char* command : {"analyze", "check", "optimize", "calibrate", "simulate-metrology",
                              "ik", "fk", "reproduce"}) {
    const CommandResult r = run_hexapod(std::string(command) + " --help");
    EXPECT_EQ(r.status, 0) << command;
    EXPECT_NE(r.out.find("Example: hexapod " + std::string(command)), std::string::npos)
        << command << ":\n"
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
}  // namespace hexapod::testing
