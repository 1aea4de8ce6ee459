// `hexapod simulate-metrology` end to end: it writes the metrology CSV that calibrate
// reads and the as-built truth as a design that analyze accepts; the same seed writes the same
// files; a negative error size is bad input.
#include <gtest/gtest.h>

#include <filesystem>

#include "support/run_command.hpp"

namespace hexapod::support::simulate_metrology_cli_test {
namespace {

namespace fs = std::filesystem;

const std::string kDesign = std::string(HEXAPOD_SOURCE_DIR) + "/configs/decam-configuration-2.yaml";

fs::path simulated(const std::string& name, const std::string& options) {
  const fs::path dir =
      fs::temp_directory_path() / ("hexapod-simulate-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const CommandResult r =
      run_hexapod("simulate-metrology " + kDesign + " " + options + " --out " + dir.string());
  EXPECT_EQ(r.status, 0) << r.err << r.out;
  return dir;
}

TEST(SimulateMetrologyCli, WritesDataAndTruthThatLoad) {
  const fs::path a = simulated("a", "--poses 30 --seed 3"),
                 b = simulated("b", "--poses 30 --seed 3");
  const std::string csv = read_file(a / "data.csv");
  EXPECT_NE(csv.find("pose_id,x_mm,y_mm,z_mm,rx_deg,ry_deg,rz_deg,L1_mm"), std::string::npos)
      << csv.substr(0, 400);
  // The same bytes, but for the --out directory the recorded command line names.
  const auto file_as_a = [&](const std::string& name) {
    std::string text = read_file(b / name);
    const std::size_t at = text.find(b.string());
    if (at != std::string::npos) text.replace(at, b.string().size(), a.string());
    return text;
  };
  EXPECT_EQ(csv, file_as_a("data.csv"));
  EXPECT_EQ(read_file(a / "truth.yaml"), file_as_a("truth.yaml"));
  EXPECT_NE(read_file(a / "truth.yaml").find("readings:"), std::string::npos);
  const CommandResult analyze = run_hexapod("analyze " + (a / "truth.yaml").string());
  EXPECT_EQ(analyze.status, 0) << analyze.err;
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(SimulateMetrologyCli, NegativeSizesAreBadInput) {
  const CommandResult r =
      run_hexapod("simulate-metrology " + kDesign + " --noise=-1um --out /tmp/never-written");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--noise"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists("/tmp/never-written"));
}

}  // namespace
}  // namespace hexapod::support::simulate_metrology_cli_test
