// The worked examples in README.md (check, optimize, ik), docs/check.md, docs/optimization.md and
// docs/calibration.md are real output: each fenced block that starts with a command's first line
// must equal what that command prints now.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <utility>

#include "support/run_command.hpp"

namespace hexapod::support::docs_examples_test {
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

// `from` replaced by `to` everywhere in `text`.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at))
    text.replace(at, from.size(), to), at += to.size();
  return text;
}

// `rename` maps a scratch directory back to the one the doc shows (commands that read files
// another documented command wrote).
void expect_documented(const std::string& doc_name, const std::string& arguments,
                       const std::string& first_line,
                       const std::pair<std::string, std::string>& rename = {}) {
  const std::string doc = read_file(kSource + "/" + doc_name);
  const std::string block = block_starting_with(doc, first_line);
  ASSERT_FALSE(block.empty()) << doc_name << " has no example starting with: " << first_line;
  const CommandResult r = run_hexapod(arguments);
  const std::string out =
      rename.first.empty() ? r.out : replaced(r.out, rename.first, rename.second);
  EXPECT_EQ(block, out) << doc_name << " is out of date: regenerate the example of `hexapod "
                        << arguments << "`";
}

constexpr const char* kRubinArguments =
    "check configs/rubin-camera-hexapod.yaml --requirements "
    "configs/requirements/rubin-camera-hexapod.yaml";

TEST(DocsExamples, IkBeyondTheStroke) {
  expect_documented("README.md", "ik --z 500mm --requirements configs/requirements/decam-rfi.yaml",
                    "hexapod ik: DECam configuration 2");
}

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

TEST(DocsExamples, CalibrateOnSimulatedMetrology) {
  // The doc's results/ directories, written here into a scratch directory instead.
  const std::filesystem::path scratch =
      std::filesystem::temp_directory_path() / ("hexapod-docs-cal-" + std::to_string(::getpid()));
  std::filesystem::remove_all(scratch);
  std::filesystem::create_directories(scratch);
  const std::string dir = scratch.string();
  const std::string design = "configs/decam-configuration-2.yaml";
  ASSERT_EQ(run_hexapod("simulate-metrology " + design + " --poses 200 --seed 11 --out " + dir +
                        "/sim-fit")
                .status,
            0);
  ASSERT_EQ(run_hexapod("simulate-metrology " + design +
                        " --poses 50 --seed 11 --pose-seed 12 "
                        "--out " +
                        dir + "/sim-fresh")
                .status,
            0);
  expect_documented("docs/calibration.md",
                    "calibrate " + design + " " + dir + "/sim-fit/data.csv --validate " + dir +
                        "/sim-fresh/data.csv",
                    "hexapod calibrate: DECam configuration 2", {dir, "results"});
  expect_documented("docs/calibration.md", "plan-calibration " + design + " --poses 30",
                    "hexapod plan-calibration: 30 poses");
  std::filesystem::remove_all(scratch);
}

}  // namespace
}  // namespace hexapod::support::docs_examples_test
