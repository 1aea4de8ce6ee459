// Hostile and mistaken input files through the command line, made by the test rather than
// committed: devices, a directory and a FIFO, a file over the size cap, binary data, a YAML
// "billion laughs" and a 1 MiB cell. Each run exits with status 2 within kFastSeconds, names the
// file and says what is wrong in a short message, and prints nothing on standard output.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/run_command.hpp"

namespace hexapod::support::bad_input_files_cli_test {
namespace {

namespace fs = std::filesystem;

// Well under the seconds an unbounded read took (gigabytes from /dev/zero, minutes of alias
// expansion): a run of the binary on a loaded machine takes about 0.3 s.
constexpr double kFastSeconds = 2.5;
// A message of a line or two.
constexpr std::size_t kShortMessage = 400;

const std::string kDesign = "configs/decam-configuration-2.yaml";

// The commands that read each kind of file, with FILE where it goes.
const std::string kAsDesign = "analyze FILE";
const std::string kAsRequirements = "check " + kDesign + " --requirements FILE";
const std::string kAsProblem = "optimize FILE --quiet";
const std::string kAsMetrology = "calibrate " + kDesign + " FILE";

fs::path scratch(const std::string& name) {
  return fs::temp_directory_path() /
         ("hexapod-bad-files-" + std::to_string(::getpid()) + "-" + name);
}

fs::path write(const std::string& name, const std::string& text) {
  const fs::path path = scratch(name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string with_file(std::string command, const std::string& file) {
  return command.replace(command.find("FILE"), 4, file);
}

// Runs `command` on `file` and checks the exit status, the time, that the message names the file
// and holds `fragment`, and that it is short.
void expect_rejected(const std::string& command, const std::string& file,
                     const std::string& fragment) {
  SCOPED_TRACE(with_file(command, file));
  const auto start = std::chrono::steady_clock::now();
  const CommandResult r = run_hexapod(with_file(command, file));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_LT(seconds, kFastSeconds);
  EXPECT_NE(r.err.find("hexapod: error: " + file), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(fragment), std::string::npos) << r.err;
  EXPECT_LT(r.err.size(), kShortMessage) << r.err;
}

TEST(BadInputFilesCli, DevicesAreNotRegularFiles) {
  for (const std::string& command : {kAsDesign, kAsRequirements, kAsProblem, kAsMetrology})
    expect_rejected(command, "/dev/zero", "/dev/zero: not a regular file (a character device)");
  expect_rejected("check FILE", "/dev/urandom", "not a regular file (a character device)");
}

TEST(BadInputFilesCli, ADirectoryAndAFifoAreNotRegularFiles) {
  const fs::path dir = scratch("dir");
  fs::create_directory(dir);
  expect_rejected(kAsDesign, dir.string(), "not a regular file (a directory)");
  fs::remove(dir);
  const fs::path fifo = scratch("fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_rejected(kAsMetrology, fifo.string(), "not a regular file (a FIFO)");
  expect_rejected(kAsProblem, fifo.string(), "not a regular file (a FIFO)");
  fs::remove(fifo);
}

TEST(BadInputFilesCli, FilesOverTheCapAreTooLarge) {
  const fs::path yaml = write("big.yaml", "name: " + std::string(2 << 20, 'a') + "\n");
  expect_rejected(kAsDesign, yaml.string(), "too large: more than 1 MiB");
  expect_rejected(kAsRequirements, yaml.string(), "too large: more than 1 MiB");
  fs::remove(yaml);
  // A sparse file of 65 MiB: refused before it is read.
  const fs::path csv = scratch("big.csv");
  std::ofstream(csv).put('x');
  fs::resize_file(csv, std::uintmax_t{65} << 20);
  expect_rejected(kAsMetrology, csv.string(), "too large: more than 64 MiB");
  fs::remove(csv);
}

TEST(BadInputFilesCli, BinaryDataIsNotText) {
  std::string bytes = "name: x\n";
  for (int i = 0; i < 256; ++i) bytes += static_cast<char>(i);
  const fs::path file = write("binary.yaml", bytes);
  expect_rejected(kAsDesign, file.string(), ":2: not a text file");
  expect_rejected(kAsMetrology, file.string(), ":2: not a text file");
  fs::remove(file);
}

TEST(BadInputFilesCli, ABillionLaughsStopsAtOnceInEveryYamlLoader) {
  std::string text = "name: bomb\nl0: &l0 [lol]\n";
  for (int level = 1; level <= 10; ++level) {
    text += "l" + std::to_string(level) + ": &l" + std::to_string(level) + " [";
    for (int i = 0; i < 9; ++i) text += (i ? ", *l" : "*l") + std::to_string(level - 1);
    text += "]\n";
  }
  const fs::path file = write("bomb.yaml", text);
  for (const std::string& command : {kAsDesign, kAsRequirements, kAsProblem})
    expect_rejected(command, file.string(), ":6:35: too many aliases");
  fs::remove(file);
}

TEST(BadInputFilesCli, AHugeCellIsCutInTheMessage) {
  const std::string cell(1 << 20, 'a');
  const fs::path csv =
      write("cell.csv", "pose_id,x_mm,y_mm,z_mm,rx_deg,ry_deg,rz_deg," + cell + ",L1_mm\n");
  expect_rejected(kAsMetrology, csv.string(), "\u2026 (1048576 characters) (column 8)");
  fs::remove(csv);
  // The YAML cap leaves room for a value of half a MiB.
  const std::string value(1 << 19, 'a');
  const fs::path yaml = write("cell.yaml", "name: x\ngeometry:\n  type: " + value + "\n");
  expect_rejected(kAsDesign, yaml.string(),
                  "unknown geometry type '" + std::string(60, 'a') + "\u2026' (524288 characters)");
  fs::remove(yaml);
}

TEST(BadInputFilesCli, CrOnlyLineEndsReadLikeAnyOthers) {
  std::string text = read_file(fs::path(HEXAPOD_SOURCE_DIR) / kDesign);
  const CommandResult lf = run_hexapod("analyze " + kDesign);
  for (char& c : text)
    if (c == '\n') c = '\r';
  const fs::path file = write("cr.yaml", text);
  const CommandResult cr = run_hexapod("analyze " + file.string());
  fs::remove(file);
  EXPECT_EQ(cr.status, 0) << cr.err;
  // The same report but for the file's name and the hash of its bytes, which differ.
  std::string expected = lf.out;
  expected.replace(expected.find(kDesign), kDesign.size(), file.string());
  const std::string hash_lead = "(sha256 ";
  const std::size_t at = expected.find(hash_lead) + hash_lead.size();
  ASSERT_EQ(cr.out.size(), expected.size());
  EXPECT_NE(cr.out.substr(at, 12), expected.substr(at, 12));
  expected.replace(at, 12, cr.out.substr(at, 12));
  EXPECT_EQ(cr.out, expected);
}

}  // namespace
}  // namespace hexapod::support::bad_input_files_cli_test
