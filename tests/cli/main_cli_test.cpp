// The executable's entry point (src/hexapod/cli/main.cpp): the top-level help lists every
// subcommand, --version names the release and the source revision, and a mistyped subcommand or
// option gets the closest known one (exit status 2).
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

TEST(MainCli, AMistypedCommandGetsDidYouMean) {
  for (const auto& [typed, meant] : {std::pair{"analyse", "analyze"}, std::pair{"chek", "check"}}) {
    const CommandResult r = run_hexapod(typed);
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err, std::string("hexapod: error: unknown command '") + typed +
                         "'; did you mean '" + meant + "'?\n");
  }
  const CommandResult far = run_hexapod("frobnicate");
  EXPECT_EQ(far.status, 2);
  EXPECT_NE(far.err.find("unknown command 'frobnicate' (commands: analyze, check"),
            std::string::npos)
      << far.err;
}

TEST(MainCli, AMistypedOptionGetsDidYouMean) {
  const CommandResult r = run_hexapod("check --requirement configs/requirements/decam-rfi.yaml");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err,
            "hexapod: error: unknown option '--requirement' for 'hexapod check'; did you mean "
            "'--requirements'?\n");
  const CommandResult far = run_hexapod("ik --frobnicate 1");
  EXPECT_EQ(far.status, 2);
  EXPECT_NE(far.err.find("unknown option '--frobnicate' for 'hexapod ik' (see hexapod ik --help)"),
            std::string::npos)
      << far.err;
}

}  // namespace
}  // namespace hexapod::support::main_cli_test
