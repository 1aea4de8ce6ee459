// The default terminal output of analyze (with each of its options), calibrate, plan-calibration,
// simulate-metrology and reproduce fits 100 columns on every shipped configuration
// (configs/*.yaml): a long label, file name or note continues on an indented line instead.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "support/run_command.hpp"
#include "support/text_lines.hpp"

namespace hexapod::support::terminal_width_cli_test {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 100;

// The shipped configurations (the tests run in the source directory).
std::vector<std::string> shipped_configs() {
  std::vector<std::string> configs;
  for (const fs::directory_entry& e : fs::directory_iterator("configs"))
    if (e.path().extension() == ".yaml")
      configs.push_back("configs/" + e.path().filename().string());
  return configs;
}

fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("hexapod-width-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

// Runs `arguments`, which must succeed, and expects every line of what it prints to fit.
void expect_fits(const std::string& arguments) {
  const CommandResult r = run_hexapod(arguments);
  ASSERT_EQ(r.status, 0) << arguments << "\n" << r.err;
  EXPECT_FALSE(r.out.empty()) << arguments;
  EXPECT_EQ(line_wider_than(r.out, kWidth), "") << "hexapod " << arguments;
}

TEST(TerminalWidth, ThereAreShippedConfigs) { EXPECT_GE(shipped_configs().size(), 4u); }

TEST(TerminalWidth, AnalyzeWithEachOption) {
  for (const std::string& config : shipped_configs()) {
    expect_fits("analyze " + config);
    expect_fits("analyze " + config + " --requirements configs/requirements/decam-rfi.yaml");
    expect_fits("analyze " + config + " --deflection-plane motion_plate --aligned-at 30deg,0deg");
    expect_fits("analyze " + config + " --deflection-plane centre_of_mass --focus-move 25mm");
  }
  expect_fits(
      "analyze configs/rubin-camera-hexapod.yaml --requirements "
      "configs/requirements/rubin-camera-hexapod.yaml");
}

TEST(TerminalWidth, PlanCalibration) {
  for (const std::string& config : shipped_configs())
    expect_fits("plan-calibration " + config + " --poses 20 --no-limits --fit-gains");
  expect_fits("plan-calibration configs/decam-configuration-2.yaml --poses 30");
  expect_fits("plan-calibration configs/rubin-camera-hexapod.yaml --poses 30");
}

TEST(TerminalWidth, SimulateMetrologyAndCalibrate) {
  for (const std::string& config : shipped_configs()) {
    const fs::path fit = scratch("fit"), fresh = scratch("fresh");
    expect_fits("simulate-metrology " + config + " --poses 80 --seed 5 --out " + fit.string());
    expect_fits("simulate-metrology " + config + " --poses 20 --seed 5 --pose-seed 6 --out " +
                fresh.string());
    expect_fits("calibrate " + config + " " + (fit / "data.csv").string());
    expect_fits("calibrate " + config + " " + (fit / "data.csv").string() +
                " --fit-gains --loss huber --validate " + (fresh / "data.csv").string());
    fs::remove_all(fit);
    fs::remove_all(fresh);
  }
}

TEST(TerminalWidth, Reproduce) { expect_fits("reproduce"); }

}  // namespace
}  // namespace hexapod::support::terminal_width_cli_test
