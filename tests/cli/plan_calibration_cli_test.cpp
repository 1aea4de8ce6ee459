// `hexapod plan-calibration` end to end: it plans the poses, predicts sigmas that beat
// the random baseline and that calibrate then reports on data simulated at those poses
// (simulate-metrology --at), writes poses.csv that the metrology reader accepts, says when even
// the plan cannot determine the offsets, and rejects bad input with status 2 and nothing written.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "support/run_command.hpp"

namespace hexapod::support::plan_calibration_cli_test {
namespace {

namespace fs = std::filesystem;

const std::string kDesign = std::string(HEXAPOD_SOURCE_DIR) + "/configs/decam-configuration-2.yaml";

fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("hexapod-plan-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

// The prediction is at the nominal parameters, calibrate's sigma at the fit (about 1 mm away on
// 0.7 m legs, over poses some 20 mm apart): the sigmas differ by a few percent at most.
constexpr double kPredictionAtNominal = 0.05;

TEST(PlanCalibrationCli, PlannedPosesPredictWhatCalibrateThenReports) {
  const fs::path plan = scratch("plan"), sim = scratch("sim");
  const CommandResult p =
      run_hexapod("plan-calibration " + kDesign + " --poses 24 --json --out " + plan.string());
  ASSERT_EQ(p.status, 0) << p.err;
  const nlohmann::json j = nlohmann::json::parse(p.out);
  EXPECT_EQ(j["planned_poses"].size(), 24u);
  EXPECT_GT(j["log_det_information"]["planned"].get<double>(),
            j["log_det_information"]["random"].get<double>());
  EXPECT_GT(j["worst_sigma_random_over_planned"].get<double>(), 1.0);
  EXPECT_EQ(j["legs"].size(), 6u);
  EXPECT_TRUE(fs::exists(plan / "plan.txt"));

  const CommandResult s = run_hexapod("simulate-metrology " + kDesign + " --at " +
                                      (plan / "poses.csv").string() + " --out " + sim.string());
  ASSERT_EQ(s.status, 0) << s.err;
  EXPECT_NE(s.out.find("24 poses"), std::string::npos) << s.out;
  const CommandResult c =
      run_hexapod("calibrate " + kDesign + " " + (sim / "data.csv").string() + " --json");
  ASSERT_EQ(c.status, 0) << c.err;
  const nlohmann::json cal = nlohmann::json::parse(c.out);
  for (int i = 0; i < 6; ++i) {
    const double predicted = j["legs"][i]["planned"]["sigma"]["offset_um"].get<double>();
    const double reported = cal["sigma"]["offsets_mm"][i].get<double>() * 1000;
    EXPECT_NEAR(reported, predicted, kPredictionAtNominal * predicted) << "leg " << i + 1;
  }
  fs::remove_all(plan);
  fs::remove_all(sim);
}

TEST(PlanCalibrationCli, ASmallBoxIsReportedAsUndetermined) {
  const CommandResult r = run_hexapod("plan-calibration " + kDesign +
                                      " --poses 20 --translation 2mm --rotation 0.05deg");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("WARNING: even the planned poses cannot determine"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("the offset and the position of its joints along the leg"),
            std::string::npos);
}

TEST(PlanCalibrationCli, BadInputIsStatus2AndWritesNothing) {
  const fs::path out = scratch("bad");
  for (const std::string& args :
       {std::string("--poses 5"),  // fewer than the 7 free parameters of a leg
        std::string("--poses 300 --candidates 10 --no-limits"),  // more than the candidates
        std::string("--poses 20 --translation 20"),              // no unit
        std::string("--poses 20 --noise=-1um"), std::string("--poses 20 --hold 7.offset")}) {
    const CommandResult r =
        run_hexapod("plan-calibration " + kDesign + " " + args + " --out " + out.string());
    EXPECT_EQ(r.status, 2) << args << ": " << r.out;
    EXPECT_NE(r.err.find("error"), std::string::npos) << args;
    EXPECT_EQ(r.out, "") << args;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
}

}  // namespace
}  // namespace hexapod::support::plan_calibration_cli_test
