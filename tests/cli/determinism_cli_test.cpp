// Same inputs, same outputs: every file that analyze, check, optimize,
// plan-calibration, simulate-metrology and calibrate write with --out, and what they print, is
// byte for byte the same on a second run; and a results directory that exists is not replaced
// without --force.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "support/run_command.hpp"

namespace hexapod::support::determinism_cli_test {
namespace {

namespace fs = std::filesystem;

// Every regular file under `dir`, by its path relative to `dir`.
std::map<std::string, std::string> files_under(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.is_regular_file())
      files[fs::relative(entry.path(), dir).generic_string()] = read_file(entry.path());
  return files;
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() /
                       ("hexapod-determinism-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

// `text` with every occurrence of `dir` written as "OUT".
std::string without_dir(std::string text, const fs::path& dir) {
  const std::string name = dir.string();
  for (std::size_t at = text.find(name); at != std::string::npos; at = text.find(name, at))
    text.replace(at, name.size(), "OUT");
  return text;
}

// Runs `command --out DIR` twice into two new directories and expects the same status, the same
// standard output and the same files with the same bytes, up to the name of DIR where they give
// it (simulate-metrology's output, and the command line each written file's provenance records).
void expect_two_runs_alike(const std::string& command) {
  const fs::path a = scratch("a"), b = scratch("b");
  const CommandResult first = run_hexapod(command + " --out " + a.string());
  const CommandResult second = run_hexapod(command + " --out " + b.string());
  ASSERT_EQ(first.status, second.status) << command;
  EXPECT_EQ(without_dir(first.out, a), without_dir(second.out, b)) << command;
  const std::map<std::string, std::string> files_a = files_under(a), files_b = files_under(b);
  EXPECT_FALSE(files_a.empty()) << command;
  ASSERT_EQ(files_a.size(), files_b.size()) << command;
  for (const auto& [name, bytes] : files_a) {
    ASSERT_TRUE(files_b.count(name)) << command << ": " << name;
    EXPECT_TRUE(without_dir(bytes, a) == without_dir(files_b.at(name), b))
        << command << ": " << name << " differs";
  }
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(DeterminismCli, TwoRunsWriteTheSameBytes) {
  for (const std::string& command :
       {std::string("analyze"), std::string("check"),
        std::string("optimize problems/decam-min-force.yaml --quiet"),
        std::string("plan-calibration --poses 20"),
        std::string("simulate-metrology --poses 60 --seed 3 --gain-error 1e-4"),
        std::string("simulate-metrology --poses 20 --targets 4 --base-targets 3 "
                    "--tracker-frame '2 m, 0 m, 0.3 m, 0 deg, 1 deg, 30 deg'")})
    expect_two_runs_alike(command);
}

TEST(DeterminismCli, CalibrateTwiceOnTheSameDataWritesTheSameBytes) {
  const fs::path data = scratch("data");
  const CommandResult simulated =
      run_hexapod("simulate-metrology --poses 60 --seed 3 --out " + data.string());
  ASSERT_EQ(simulated.status, 0) << simulated.err;
  const fs::path validation = scratch("validation");
  ASSERT_EQ(run_hexapod("simulate-metrology --poses 30 --seed 3 --pose-seed 4 --out " +
                        validation.string())
                .status,
            0);
  expect_two_runs_alike("calibrate configs/decam-configuration-2.yaml " +
                        (data / "data.csv").string() + " --validate " +
                        (validation / "data.csv").string() + " --fit-gains --loss huber");
  fs::remove_all(data);
  fs::remove_all(validation);
}

TEST(DeterminismCli, CalibrateTwiceOnTheSameTrackerDataWritesTheSameBytes) {
  const fs::path data = scratch("targets");
  ASSERT_EQ(run_hexapod("simulate-metrology --poses 40 --seed 3 --targets 4 --out " + data.string())
                .status,
            0);
  expect_two_runs_alike("calibrate configs/decam-configuration-2.yaml " +
                        (data / "data.csv").string() + " --targets " +
                        (data / "targets.yaml").string());
  fs::remove_all(data);
}

TEST(DeterminismCli, AnExistingResultsDirectoryIsKeptWithoutForce) {
  const fs::path dir = scratch("existing");
  fs::create_directories(dir);
  std::ofstream(dir / "mine.txt") << "keep me";
  const CommandResult r = run_hexapod("analyze --out " + dir.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(read_file(dir / "mine.txt"), "keep me");
  EXPECT_EQ(files_under(dir).size(), 1u);
  const CommandResult forced = run_hexapod("analyze --out " + dir.string() + " --force");
  EXPECT_EQ(forced.status, 0) << forced.err;
  EXPECT_FALSE(fs::exists(dir / "mine.txt"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hexapod::support::determinism_cli_test
