// The options the subcommands share (cli/design_options.hpp), through the executable: the built-in
// requirement set is the shipped file, --reference and option quantities are validated with the
// option named, and --out/--force refuse and replace an existing directory.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "support/run_command.hpp"

namespace hexapod::support::design_options_cli_test {
namespace {

namespace fs = std::filesystem;

TEST(DesignOptionsCli, TheBuiltInRequirementsAreTheShippedFile) {
  const std::string file = std::string(HEXAPOD_SOURCE_DIR) + "/configs/requirements/decam-rfi.yaml";
  const CommandResult builtin = run_hexapod("check --json");
  const CommandResult shipped = run_hexapod("check --json --requirements " + file);
  ASSERT_EQ(builtin.status, 0) << builtin.err;
  ASSERT_EQ(shipped.status, 0) << shipped.err;
  nlohmann::json from_builtin = nlohmann::json::parse(builtin.out);
  nlohmann::json from_shipped = nlohmann::json::parse(shipped.out);
  // The same bytes: the built-in copy's hash is the shipped file's.
  const nlohmann::json& builtin_input = from_builtin["provenance"]["inputs"][1];
  const nlohmann::json& shipped_input = from_shipped["provenance"]["inputs"][1];
  EXPECT_EQ(builtin_input["path"], "built-in: configs/requirements/decam-rfi.yaml");
  EXPECT_EQ(builtin_input["built_in"], true);
  EXPECT_EQ(shipped_input["path"], file);
  EXPECT_EQ(builtin_input["sha256"], shipped_input["sha256"]);
  // The same numbers; only the origin (and the provenance, the command line) differs.
  from_builtin.erase("provenance");
  from_shipped.erase("provenance");
  from_shipped["requirement_set"]["file"] =
      "built-in default (configs/requirements/decam-rfi.yaml)";
  EXPECT_EQ(from_builtin, from_shipped);
}

TEST(DesignOptionsCli, BadOptionValuesNameTheOption) {
  const CommandResult reference = run_hexapod("ik --reference nowhere");
  EXPECT_EQ(reference.status, 2);
  const CommandResult quantity = run_hexapod("analyze --focus-move 10");
  EXPECT_EQ(quantity.status, 2);
  EXPECT_NE(quantity.err.find("--focus-move 10"), std::string::npos) << quantity.err;
  EXPECT_TRUE(quantity.out.empty());
}

TEST(DesignOptionsCli, OutRefusesAnExistingDirectoryUnlessForced) {
  const fs::path out =
      fs::temp_directory_path() / ("hexapod-output-options-" + std::to_string(getpid()));
  fs::remove_all(out);
  fs::create_directories(out);
  const CommandResult refused = run_hexapod("check --samples 10 --out " + out.string());
  EXPECT_EQ(refused.status, 2);
  EXPECT_FALSE(fs::exists(out / "report.md"));
  const CommandResult forced = run_hexapod("check --samples 10 --force --out " + out.string());
  EXPECT_EQ(forced.status, 0) << forced.err;
  EXPECT_TRUE(fs::exists(out / "report.md"));
  fs::remove_all(out);
}

}  // namespace
}  // namespace hexapod::support::design_options_cli_test
