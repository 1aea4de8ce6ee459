// The calibration-model options shared by `calibrate` and `plan-calibration`
// (cli/calibration_options.hpp): both accept them alike, a held parameter is held (printed as
// such), a bad --hold or a quantity without its unit names the option, status 2.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/run_command.hpp"

namespace hexapod::support::calibration_options_cli_test {
namespace {

const std::string kDesign = std::string(HEXAPOD_SOURCE_DIR) + "/configs/decam-configuration-2.yaml";

TEST(CalibrationOptionsCli, HeldParametersAndPriorsReachTheModel) {
  const CommandResult r = run_hexapod(
      "plan-calibration " + kDesign +
      " --poses 20 --hold 3.offset --hold 3.b_z --fit-gains --joint-prior 0.5mm --gain-prior 1e-3");
  ASSERT_EQ(r.status, 0) << r.err;
  // The model line may continue on an indented line (the output fits 100 columns).
  std::string unwrapped = r.out;
  for (std::size_t at = unwrapped.find("\n  "); at != std::string::npos;
       at = unwrapped.find("\n  ", at))
    unwrapped.replace(at, 3, " ");
  EXPECT_NE(unwrapped.find("free: joints, offsets, gains; noise 1 um; priors: joints 0.5mm, "
                           "offsets 0 mm, gains 1e-3; held: 2 parameters"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("held"), std::string::npos);
}

// The gain prior is relative to the nominal gain: a bare fraction, or in ppm or %.
TEST(CalibrationOptionsCli, TheGainPriorIsARatio) {
  const std::string plan = "plan-calibration " + kDesign + " --poses 20 --fit-gains";
  for (const char* prior : {"'100 ppm'", "0.01%", "1e-4"}) {
    const CommandResult r = run_hexapod(plan + " --gain-prior " + prior);
    EXPECT_EQ(r.status, 0) << prior << "\n" << r.err;
  }
  const CommandResult split = run_hexapod(plan + " --gain-prior 100 ppm");
  EXPECT_EQ(split.status, 2);
  EXPECT_NE(split.err.find("the value of --gain-prior is split over two arguments ('100' 'ppm')"),
            std::string::npos)
      << split.err;
  const CommandResult length = run_hexapod(plan + " --gain-prior 3mm");
  EXPECT_EQ(length.status, 2);
  EXPECT_NE(length.err.find("--gain-prior 3mm: unit 'mm' is a length, not a bare number (or a "
                            "ratio in %, ppm)"),
            std::string::npos)
      << length.err;
}

TEST(CalibrationOptionsCli, BadOptionsNameThemselvesInBothCommands) {
  for (const std::string& command : {std::string("plan-calibration ") + kDesign + " --poses 20",
                                     std::string("calibrate ") + kDesign + " /nonexistent.csv"}) {
    const CommandResult hold = run_hexapod(command + " --hold 3.c_x");
    EXPECT_EQ(hold.status, 2);
    EXPECT_NE(hold.err.find("--hold 3.c_x: expected LEG.PARAMETER"), std::string::npos) << hold.err;
    const CommandResult prior = run_hexapod(command + " --joint-prior 3");
    EXPECT_EQ(prior.status, 2);
    EXPECT_NE(prior.err.find("--joint-prior 3"), std::string::npos) << prior.err;
  }
}

}  // namespace
}  // namespace hexapod::support::calibration_options_cli_test
