// The provenance of every output, end to end: the --json of every subcommand that has one carries
// the SHA-256 of each input file (checked against coreutils' sha256sum run on the same file), the
// --set overrides as given, the built-in flag of a built-in default, the command line, the version
// and the revision; the text header names the inputs with short hashes; report.md, the CSV series,
// data.csv and truth.yaml carry it in their headers (and calibrate still reads that data.csv);
// an edited copy of the configuration has a different hash.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/run_command.hpp"

namespace hexapod::support::provenance_cli_test {
namespace {

namespace fs = std::filesystem;

const std::string kDesign = "configs/decam-configuration-1.yaml";
const std::string kBuiltInDesign = "configs/decam-configuration-2.yaml";
const std::string kBuiltInRequirements = "configs/requirements/decam-rfi.yaml";

// The digest sha256sum prints for `path`, independent of the tool's own SHA-256.
std::string sha256sum(const std::string& path) {
  FILE* pipe = ::popen(("sha256sum '" + path + "'").c_str(), "r");
  EXPECT_NE(pipe, nullptr);
  if (!pipe) return "";
  char digest[65] = {};
  const std::size_t read = std::fread(digest, 1, 64, pipe);
  ::pclose(pipe);
  EXPECT_EQ(read, 64u) << "sha256sum " << path;
  return std::string(digest, read);
}

fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("hexapod-provenance-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

nlohmann::json provenance_of(const std::string& arguments, int status = 0) {
  const CommandResult r = run_hexapod(arguments);
  EXPECT_EQ(r.status, status) << arguments << "\n" << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out, nullptr, false);
  EXPECT_FALSE(j.is_discarded()) << arguments << "\n" << r.out;
  EXPECT_TRUE(j.contains("provenance")) << arguments;
  return j.is_discarded() ? nlohmann::json() : j.value("provenance", nlohmann::json());
}

// The input of `role` in a provenance object (null when missing).
nlohmann::json input(const nlohmann::json& provenance, const std::string& role) {
  for (const nlohmann::json& in : provenance["inputs"])
    if (in["role"] == role) return in;
  ADD_FAILURE() << "no input " << role << " in " << provenance.dump();
  return nlohmann::json();
}

void expect_file_input(const nlohmann::json& provenance, const std::string& role,
                       const std::string& path) {
  const nlohmann::json in = input(provenance, role);
  EXPECT_EQ(in.value("path", ""), path);
  EXPECT_EQ(in.value("sha256", ""), sha256sum(path));
  EXPECT_EQ(in.value("built_in", true), false);
}

void expect_built_in(const nlohmann::json& provenance, const std::string& role,
                     const std::string& shipped) {
  const nlohmann::json in = input(provenance, role);
  EXPECT_EQ(in.value("path", ""), "built-in: " + shipped);
  // The shipped file is what the build compiled in.
  EXPECT_EQ(in.value("sha256", ""), sha256sum(shipped));
  EXPECT_EQ(in.value("built_in", false), true);
}

void expect_build(const nlohmann::json& provenance) {
  EXPECT_EQ(provenance.value("version", ""), HEXAPOD_VERSION);
  const std::string version_line = run_hexapod("--version").out;
  EXPECT_EQ(version_line,
            "hexapod " HEXAPOD_VERSION ", revision " + provenance.value("revision", "") + "\n");
  ASSERT_TRUE(provenance["command"].is_array());
  EXPECT_EQ(provenance["command"][0], HEXAPOD_EXE);
}

TEST(ProvenanceCli, AnalyzeOfTheBuiltInWithAnOverride) {
  const nlohmann::json p = provenance_of("analyze --set payload.mass=4500kg --json");
  expect_built_in(p, "design", kBuiltInDesign);
  EXPECT_EQ(p["overrides"], nlohmann::json::array({"payload.mass=4500kg"}));
  EXPECT_EQ(p["command"], nlohmann::json::array(
                              {HEXAPOD_EXE, "analyze", "--set", "payload.mass=4500kg", "--json"}));
  expect_build(p);
  const std::string text = run_hexapod("analyze --set payload.mass=4500kg").out;
  EXPECT_NE(text.find("  design: built-in copy of " + kBuiltInDesign + " (sha256 " +
                      sha256sum(kBuiltInDesign).substr(0, 12) + "); to use an"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("hexapod analyze " + kBuiltInDesign + "\n"), std::string::npos) << text;
  EXPECT_NE(text.find("  overrides: --set payload.mass=4500kg\n"), std::string::npos) << text;
}

TEST(ProvenanceCli, CheckOfAFileAgainstTheBuiltInRequirements) {
  // Configuration 1 fails the RFI (exit 1); the JSON is written all the same.
  const nlohmann::json p = provenance_of("check " + kDesign + " --json", 1);
  expect_file_input(p, "design", kDesign);
  expect_built_in(p, "requirements", kBuiltInRequirements);
  EXPECT_EQ(p["overrides"], nlohmann::json::array());
  const std::string text = run_hexapod("check " + kDesign).out;
  EXPECT_NE(
      text.find("\ndesign: " + kDesign + " (sha256 " + sha256sum(kDesign).substr(0, 12) + ")\n"),
      std::string::npos)
      << text;
  EXPECT_NE(text.find("hexapod check --requirements " + kBuiltInRequirements), std::string::npos)
      << text;
}

TEST(ProvenanceCli, KinematicsAndPlan) {
  const nlohmann::json ik = provenance_of("ik " + kDesign + " --x 25um --json");
  expect_file_input(ik, "design", kDesign);
  const nlohmann::json fk =
      provenance_of("fk --set payload.mass=300kg --changes 0um,0um,0um,0um,0um,1um --json");
  expect_built_in(fk, "design", kBuiltInDesign);
  EXPECT_EQ(fk["overrides"], nlohmann::json::array({"payload.mass=300kg"}));
  const nlohmann::json plan =
      provenance_of("plan-calibration " + kBuiltInDesign + " --poses 8 --candidates 200 --json");
  expect_file_input(plan, "design", kBuiltInDesign);
  expect_built_in(plan, "requirements", kBuiltInRequirements);
}

TEST(ProvenanceCli, WrittenFilesCarryItAndCalibrateReadsTheDataBack) {
  const fs::path sim = scratch("sim");
  ASSERT_EQ(
      run_hexapod("simulate-metrology " + kBuiltInDesign + " --poses 40 --out " + sim.string())
          .status,
      0);
  const std::string hash = sha256sum(kBuiltInDesign);
  const std::string design_line = "# design: " + kBuiltInDesign + " sha256 " + hash + "\n";
  EXPECT_NE(read_file(sim / "data.csv").find(design_line), std::string::npos);
  EXPECT_NE(read_file(sim / "truth.yaml").find(design_line), std::string::npos);
  EXPECT_NE(read_file(sim / "truth.yaml").find("# hexapod " HEXAPOD_VERSION ", revision "),
            std::string::npos);

  const std::string data = (sim / "data.csv").string();
  const nlohmann::json p = provenance_of("calibrate " + kBuiltInDesign + " " + data + " --json");
  expect_file_input(p, "design", kBuiltInDesign);
  expect_file_input(p, "data", data);

  const fs::path check = scratch("check");
  // Passing or failing the requirements (exit 0 or 1), the report is written.
  ASSERT_NE(run_hexapod("check --set payload.mass=4500kg --out " + check.string()).status, 2);
  const std::string report = read_file(check / "report.md");
  EXPECT_NE(report.find("## Computed from\n"), std::string::npos) << report;
  EXPECT_NE(report.find("- design: `built-in: " + kBuiltInDesign + "`, sha256 `" + hash + "`"),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("- overrides: `--set payload.mass=4500kg`"), std::string::npos) << report;
  EXPECT_NE(read_file(check / "report.html").find(hash), std::string::npos);

  const fs::path analysis = scratch("analyze");
  ASSERT_EQ(run_hexapod("analyze --set payload.mass=4500kg --out " + analysis.string()).status, 0);
  const std::string csv = read_file(analysis / "forces_vs_gamma.csv");
  EXPECT_NE(csv.find("# design: built-in: " + kBuiltInDesign + " sha256 " + hash + "\n"),
            std::string::npos)
      << csv;
  EXPECT_NE(csv.find("# overrides: --set payload.mass=4500kg\n"), std::string::npos) << csv;
  for (const fs::path& dir : {sim, check, analysis}) fs::remove_all(dir);
}

TEST(ProvenanceCli, AnEditedCopyHasItsOwnHash) {
  const fs::path dir = scratch("edited");
  fs::create_directories(dir);
  const fs::path copy = dir / "edited.yaml";
  fs::copy_file(kBuiltInDesign, copy);
  std::ofstream(copy, std::ios::app) << "# edited\n";
  const nlohmann::json p = provenance_of("analyze " + copy.string() + " --json");
  expect_file_input(p, "design", copy.string());
  EXPECT_NE(input(p, "design").value("sha256", ""), sha256sum(kBuiltInDesign));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hexapod::support::provenance_cli_test
