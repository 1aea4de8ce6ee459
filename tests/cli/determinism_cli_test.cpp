// Same inputs, same outputs (issue 7): every file that analyze, check, optimize and
// plan-calibration write with --out, and what they print, is byte for byte the same on a second
// run; and a results directory that exists is not replaced without --force.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "cli/run_command.hpp"

namespace hexapod::testing {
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

TEST(DeterminismCli, TwoRunsWriteTheSameBytes) {
  for (const std::string& command : {std::string("analyze"), std::string("check"),
                                     std::string("optimize problems/decam-min-force.yaml --quiet"),
                                     std::string("plan-calibration --poses 20")}) {
    const fs::path a = scratch("a"), b = scratch("b");
    const CommandResult first = run_hexapod(command + " --out " + a.string());
    const CommandResult second = run_hexapod(command + " --out " + b.string());
    ASSERT_EQ(first.status, second.status) << command;
    EXPECT_EQ(first.out, second.out) << command;
    const std::map<std::string, std::string> files_a = files_under(a), files_b = files_under(b);
    EXPECT_FALSE(files_a.empty()) << command;
    ASSERT_EQ(files_a.size(), files_b.size()) << command;
    for (const auto& [name, bytes] : files_a) {
      ASSERT_TRUE(files_b.count(name)) << command << ": " << name;
      EXPECT_TRUE(bytes == files_b.at(name)) << command << ": " << name << " differs";
    }
    fs::remove_all(a);
    fs::remove_all(b);
  }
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
}  // namespace hexapod::testing
