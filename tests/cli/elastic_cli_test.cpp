// `hexapod analyze` with the elastic sections: the JSON keys later tools read, the
// figures in --out, and a clear message and the CSVs when gnuplot is missing.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "support/run_command.hpp"

namespace hexapod::support::elastic_cli_test {
namespace {

namespace fs = std::filesystem;

TEST(ElasticCli, JsonCarriesThePromisedKeys) {
  const CommandResult r = run_hexapod("analyze --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key : {"zenith", "range", "max_abs"})
    ASSERT_EQ(j["deflection"][key].size(), 6u) << key;
  ASSERT_EQ(j["focus_move"]["max_abs"].size(), 6u);
  ASSERT_EQ(j["modes"]["frequencies_hz"].size(), 6u);
  ASSERT_EQ(j["modes"]["shapes"].size(), 6u);
  EXPECT_NEAR(j["deflection"]["zenith"][2].get<double>(), -61.45, 0.01);  // um
  EXPECT_NEAR(j["deflection"]["range"][0].get<double>(), 453.93, 0.01);   // um
  EXPECT_NEAR(j["deflection"]["range"][3].get<double>(), 40.05, 0.01);    // arcsec
  EXPECT_TRUE(j["modes"]["shapes"][0].contains("name"));
}

TEST(ElasticCli, DesignWithoutPayloadSaysWhatIsMissing) {
  const CommandResult r = run_hexapod(
      "analyze configs/decam-configuration-2.yaml --set 'payload={}' --set 'legs={axial_stiffness: "
      "150 N/um}'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("Not computed, the design does not give: payload.mass"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("k [N/um]             150.0"), std::string::npos) << r.out;
}

TEST(ElasticCli, OutRendersTheFigures) {
  if (std::system("gnuplot --version >/dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot missing";
  const fs::path dir = fs::temp_directory_path() / ("hexapod-figures-" + std::to_string(getpid()));
  fs::remove_all(dir);
  const CommandResult r = run_hexapod("analyze --out " + dir.string());
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* stem : {"figure-1", "figure-2", "figure-3", "figure-4", "figure-7", "figure-8",
                           "figure-9", "modes"}) {
    for (const char* ext : {".png", ".svg", ".gp"})
      EXPECT_GT(fs::file_size(dir / (std::string(stem) + ext)), 1000u) << stem << ext;
  }
  for (const char* csv : {"deflection_vs_gamma.csv", "focus_move_vs_gamma.csv", "modes.csv"})
    EXPECT_TRUE(fs::exists(dir / csv)) << csv;
  fs::remove_all(dir);
}

TEST(ElasticCli, WithoutGnuplotTheCsvsAndAClearMessage) {
  const fs::path dir =
      fs::temp_directory_path() / ("hexapod-nognuplot-" + std::to_string(getpid()));
  fs::remove_all(dir);
  const CommandResult r = run_hexapod("analyze --out " + dir.string(), "PATH=/nonexistent");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("gnuplot is not installed"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(dir / "deflection_vs_gamma.csv"));
  EXPECT_FALSE(fs::exists(dir / "figure-8.png"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hexapod::support::elastic_cli_test
