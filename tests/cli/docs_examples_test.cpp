// The worked examples in README.md, docs/check.md and docs/optimization.md are real output: each
// fenced block that starts with a command's first line must equal what that command prints now.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli/run_command.hpp"

namespace hexapod::testing {
namespace {

const std::string kSource = HEXAPOD_SOURCE_DIR;

// The fenced block of `doc` whose first line starts with `first_line`, or "" if there is none.
std::string block_starting_with(const std::string& doc, const std::string& first_line) {
  const std::size_t at = doc.find("```\n" + first_line);
  if (at == std::string::npos) return "";
  const std::size_t begin = at + 4;
  const std::size_t end = doc.find("```", begin);
  return doc.substr(begin, end - begin);
}

void expect_documented(const std::string& doc_name, const std::string& arguments,
                       const std::string& first_line) {
  const std::string doc = read_file(kSource + "/" + doc_name);
  const std::string block = block_starting_with(doc, first_line);
  ASSERT_FALSE(block.empty()) << doc_name << " has no example starting with: " << first_line;
  const CommandResult r = run_hexapod(arguments);
  EXPECT_EQ(block, r.out) << doc_name << " is out of date: regenerate the example of `hexapod "
                          << arguments << "`";
}

constexpr const char* kRubinArguments =
    "check configs/rubin-camera-hexapod.yaml --requirements "
    "configs/requirements/rubin-camera-hexapod.yaml";

TEST(DocsExamples, CheckOfTheDefault) {
  expect_documented("docs/check.md", "check", "hexapod check: DECam configuration 2");
}

TEST(DocsExamples, CheckOfTheRubinHexapod) {
  // The tests run in the source directory (gtest_discover_tests WORKING_DIRECTORY), so the file
  // names print as the docs show them.
  expect_documented("docs/check.md", kRubinArguments, "hexapod check: Rubin");
  expect_documented("README.md", kRubinArguments, "hexapod check: Rubin");
}

// optimize writes its results too: into a scratch directory, which does not change what it prints.
std::string optimize_arguments(const std::string& problem) {
  const std::string out = (std::filesystem::temp_directory_path() /
                           ("hexapod-docs-" + problem + "-" + std::to_string(::getpid())))
                              .string();
  return "optimize problems/" + problem + ".yaml --quiet --force --out " + out;
}

TEST(DocsExamples, OptimizeOfTheMinForceProblem) {
  expect_documented("docs/optimization.md", optimize_arguments("decam-min-force"),
                    "hexapod optimize: DECam: the smallest largest actuator load");
  expect_documented("README.md", optimize_arguments("decam-min-force"),
                    "hexapod optimize: DECam: the smallest largest actuator load");
}

TEST(DocsExamples, OptimizeParetoSweep) {
  expect_documented("docs/optimization.md", optimize_arguments("decam-pareto-step-mode"),
                    "hexapod optimize: DECam: the allowed actuator step");
}

}  // namespace
}  // namespace hexapod::testing
