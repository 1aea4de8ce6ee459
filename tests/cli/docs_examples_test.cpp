// The worked examples in README.md (check, optimize, ik, ik --step), docs/check.md,
// docs/optimization.md and docs/calibration.md are real output: each fenced block that starts with
// a command's first line must equal what that command prints now, but for one word: the header's
// "revision REV" names the commit the binary was built from, which changes with every commit, so
// the docs show "revision <rev>" and the binary's own revision (from `hexapod --version`) is
// replaced by that placeholder here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "hexapod/io/run_provenance.hpp"
#include "hexapod/io/sha256.hpp"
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

// The revision this binary was built from: "hexapod VERSION, revision REV" from --version.
std::string binary_revision() {
  const std::string version = run_hexapod("--version").out;
  const std::string lead = ", revision ";
  const std::size_t at = version.find(lead);
  if (at == std::string::npos) return "";
  return version.substr(at + lead.size(), version.find('\n') - at - lead.size());
}

// `renames` map what differs from run to run back to what the doc shows: a scratch directory to
// the one the doc names (commands that read files another documented command wrote), and the
// hashes of such files, which record the command that wrote them and so its paths, to a
// placeholder.
void expect_documented(const std::string& doc_name, const std::string& arguments,
                       const std::string& first_line,
                       const std::vector<std::pair<std::string, std::string>>& renames = {}) {
  const std::string doc = read_file(kSource + "/" + doc_name);
  const std::string block = block_starting_with(doc, first_line);
  ASSERT_FALSE(block.empty()) << doc_name << " has no example starting with: " << first_line;
  const CommandResult r = run_hexapod(arguments);
  const std::string revision = binary_revision();
  ASSERT_FALSE(revision.empty()) << "hexapod --version names no revision";
  std::string out = replaced(r.out, "revision " + revision + "\n", "revision <rev>\n");
  for (const auto& [from, to] : renames) out = replaced(out, from, to);
  if (block != out && std::getenv("HEXAPOD_REGENERATE_DOCS")) {
    // Writes the example as the command prints it now (a maintainer's step: the diff is reviewed).
    std::string updated = doc;
    updated.replace(doc.find("```\n" + first_line) + 4, block.size(), out);
    std::ofstream(kSource + "/" + doc_name, std::ios::binary) << updated;
    return;
  }
  EXPECT_EQ(block, out) << doc_name << " is out of date: regenerate the example of `hexapod "
                        << arguments << "` (HEXAPOD_REGENERATE_DOCS=1 rewrites it)";
}

constexpr const char* kRubinArguments =
    "check configs/rubin-camera-hexapod.yaml --requirements "
    "configs/requirements/rubin-camera-hexapod.yaml";

TEST(DocsExamples, IkBeyondTheStroke) {
  expect_documented("README.md", "ik --z 500mm --requirements configs/requirements/decam-rfi.yaml",
                    "hexapod ik: DECam configuration 2");
}

TEST(DocsExamples, IkInWholeSteps) {
  expect_documented("README.md", "ik configs/decam-configuration-1.yaml --x 10um --step 1um",
                    "hexapod ik: DECam configuration 1");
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

// The short hash the text header shows for a file.
std::string short_hash(const std::filesystem::path& file) {
  return io::sha256_hex(read_file(file)).substr(0, io::kShortHashDigits);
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

TEST(DocsExamples, OptimizeDeflectionForceFront) {
  expect_documented("docs/optimization.md", optimize_arguments("decam-pareto-deflection-force"),
                    "hexapod optimize: DECam: the lateral gravity deflection");
}

// A scratch directory for the doc's results/, empty, whose name has one length whatever the
// process id (at most 7 digits), so that the report wraps its paths as the doc shows them.
std::filesystem::path fixed_length_scratch(const std::string& tag) {
  std::string pid = std::to_string(::getpid());
  pid.insert(0, 7 - std::min<std::size_t>(7, pid.size()), '0');
  const std::filesystem::path scratch =
      std::filesystem::temp_directory_path() / ("hexapod-docs-" + tag + "-" + pid);
  std::filesystem::remove_all(scratch);
  std::filesystem::create_directories(scratch);
  return scratch;
}

TEST(DocsExamples, CalibrateOnSimulatedMetrology) {
  // The doc's results/ directories, written here into a scratch directory instead.
  const std::filesystem::path scratch = fixed_length_scratch("cal");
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
                    "hexapod calibrate: DECam configuration 2",
                    {{dir, "results"},
                     {short_hash(scratch / "sim-fit/data.csv"), "<hash>"},
                     {short_hash(scratch / "sim-fresh/data.csv"), "<hash>"}});
  expect_documented("docs/calibration.md", "plan-calibration " + design + " --poses 30",
                    "hexapod plan-calibration: 30 poses");
  std::filesystem::remove_all(scratch);
}

TEST(DocsExamples, CalibrateOnSimulatedTrackerData) {
  const std::filesystem::path scratch = fixed_length_scratch("trk");
  const std::string dir = scratch.string();
  const std::string design = "configs/decam-configuration-2.yaml";
  const std::string tracker =
      " --targets 4 --base-targets 3 --tracker-frame \"2500 mm, -800 mm, 400 mm, 0 deg, 0 deg, "
      "30 deg\"";
  ASSERT_EQ(run_hexapod("simulate-metrology " + design + " --poses 200 --seed 11" + tracker +
                        " --out " + dir + "/sim-tracker")
                .status,
            0);
  ASSERT_EQ(run_hexapod("simulate-metrology " + design + " --poses 50 --seed 11 --pose-seed 12" +
                        tracker + " --out " + dir + "/sim-tracker-fresh")
                .status,
            0);
  expect_documented("docs/calibration.md",
                    "calibrate " + design + " " + dir + "/sim-tracker/data.csv --targets " + dir +
                        "/sim-tracker/targets.yaml --validate " + dir +
                        "/sim-tracker-fresh/data.csv",
                    "hexapod calibrate: DECam configuration 2 from\n  results/sim-tracker",
                    {{dir, "results"},
                     {short_hash(scratch / "sim-tracker/data.csv"), "<hash>"},
                     {short_hash(scratch / "sim-tracker/targets.yaml"), "<hash>"},
                     {short_hash(scratch / "sim-tracker-fresh/data.csv"), "<hash>"}});
  std::filesystem::remove_all(scratch);
}

TEST(DocsExamples, CalibrateWithTheMetrologysFrames) {
  const std::filesystem::path scratch = fixed_length_scratch("frm");
  const std::string dir = scratch.string();
  const std::string design = "configs/decam-configuration-2-rev.yaml";
  const std::string frames =
      " --gain-error 0.1% --metrology-frame \"12 mm, -5 mm, 30 mm, 0.2 deg, -0.1 deg, 0.5 deg\" "
      "--measured-frame \"0 mm, 0 mm, 100 mm, 0 deg, 0 deg, 90 deg\"";
  ASSERT_EQ(run_hexapod("simulate-metrology " + design + " --poses 200 --seed 11" + frames +
                        " --out " + dir + "/sim-frames")
                .status,
            0);
  ASSERT_EQ(run_hexapod("simulate-metrology " + design + " --poses 50 --seed 11 --pose-seed 12" +
                        frames + " --out " + dir + "/sim-frames-fresh")
                .status,
            0);
  expect_documented("docs/calibration.md",
                    "calibrate " + design + " " + dir + "/sim-frames/data.csv --fit-frames " +
                        "--fit-gains --validate " + dir + "/sim-frames-fresh/data.csv",
                    "hexapod calibrate: DECam configuration 2 (readings in revolutions)",
                    {{dir, "results"},
                     {short_hash(scratch / "sim-frames/data.csv"), "<hash>"},
                     {short_hash(scratch / "sim-frames-fresh/data.csv"), "<hash>"}});
  std::filesystem::remove_all(scratch);
}

}  // namespace
}  // namespace hexapod::support::docs_examples_test
