// Tests of io/calibration_results.hpp: the results directory of a calibration of simulated
// metrology holds the text and JSON as given, report.md with the text, and a calibrated design
// that loads back with the fitted joints and readings; without gnuplot, no figure.
#include "hexapod/io/calibration_results.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "hexapod/calibration/simulated_metrology.hpp"
#include "hexapod/io/builtin_inputs.hpp"
#include "hexapod/io/design_loader.hpp"
#include "hexapod/io/yaml_document.hpp"
#include "support/results_dir.hpp"
#include "support/run_command.hpp"

namespace hexapod::io::calibration_results_test {
namespace {

// The design file writes joints and offsets to 1 pm.
constexpr double kWrittenJoint = 1e-11;  // m

TEST(CalibrationResults, TheDirectoryHoldsALoadableCalibratedDesign) {
  const Design nominal = load_design_text(kDefaultDesignText, "built-in", {});
  SimulationOptions o;
  o.poses = 30;
  const std::vector<Measurement> measured = simulate_metrology(nominal, o).measurements;
  const MetrologyData data = metrology_data("data.csv", measured, nominal.readings);
  const CalibrationRun run = run_calibration(nominal, measured, {}, std::nullopt);
  const CalibrationContext context{"built-in default", "model", "1 um", Loss::kNone, "", ""};
  const std::filesystem::path dir = support::fresh_results_dir("calibration-results");
  {
    const support::WithoutGnuplot no_figures;
    OutputDirectory out(dir, false);
    write_calibration_results(out, std::string(kDefaultDesignText), nominal, data, run, context,
                              "TEXT\n", "{}\n");
    out.commit();
  }
  EXPECT_EQ(support::file_names(dir),
            (std::set<std::string>{"calibrate.json", "calibrate.txt", "design.yaml", "report.html",
                                   "report.md"}));
  EXPECT_EQ(support::read_file((dir / "calibrate.txt").string()), "TEXT\n");
  EXPECT_EQ(support::read_file((dir / "calibrate.json").string()), "{}\n");
  EXPECT_EQ(support::read_file((dir / "report.md").string()),
            "# " + nominal.name + " calibrated from data.csv\n\n```\nTEXT\n```\n");
  // The same page as HTML.
  const std::string html = support::read_file((dir / "report.html").string());
  EXPECT_NE(html.find("<title>" + nominal.name + " calibrated from data.csv</title>"),
            std::string::npos);
  EXPECT_NE(html.find("<pre><code>TEXT\n</code></pre>"), std::string::npos) << html;
  const Design calibrated = load_design_file((dir / "design.yaml").string());
  EXPECT_EQ(calibrated.name, nominal.name + " as calibrated");
  for (int i = 0; i < kLegs; ++i) {
    EXPECT_LT((calibrated.geometry.a_base[i] - run.fit.geometry.a_base[i]).norm(), kWrittenJoint);
    EXPECT_LT((calibrated.geometry.b_platform[i] - run.fit.geometry.b_platform[i]).norm(),
              kWrittenJoint);
    EXPECT_NEAR(calibrated.readings.offset[i], run.fit.offsets[i], kWrittenJoint);
  }
  std::filesystem::remove_all(dir);
}

// The calibrated design keeps the nominal's reading unit, with its fitted gains in it.
TEST(CalibrationResults, TheCalibratedDesignKeepsTheReadingUnit) {
  const std::string start = std::string(kDefaultDesignText) +
                            "readings:\n  unit: rev\n  offset: 600 mm\n  gain: 75.69 mm/rev\n";
  const Design nominal = load_design_text(start, "rev.yaml", {});
  SimulationOptions o;
  o.poses = 30;
  o.gain_error = 1e-3;
  const std::vector<Measurement> measured = simulate_metrology(nominal, o).measurements;
  CalibrationOptions options;
  options.fit_gains = true;
  const CalibrationRun run = run_calibration(nominal, measured, options, std::nullopt);
  const CalibrationContext context{"rev.yaml", "model", "1 um", Loss::kNone, "", ""};
  const std::filesystem::path dir = support::fresh_results_dir("calibration-results-rev");
  {
    const support::WithoutGnuplot no_figures;
    OutputDirectory out(dir, false);
    write_calibration_results(out, start, nominal,
                              metrology_data("data.csv", measured, nominal.readings), run, context,
                              "TEXT\n", "{}\n");
    out.commit();
  }
  const Design calibrated = load_design_file((dir / "design.yaml").string());
  EXPECT_EQ(calibrated.readings.unit, ReadingUnit::kRevolution);
  for (int i = 0; i < kLegs; ++i) {
    // 12 significant digits in mm/rev.
    EXPECT_NEAR(calibrated.readings.gain[i], run.fit.gains[i], 1e-11 * run.fit.gains[i]);
    EXPECT_NE(calibrated.readings.gain[i], nominal.readings.gain[i]) << "fitted";
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hexapod::io::calibration_results_test
