// Tests of io/calibration_results.hpp: the results directory of a calibration of simulated
// metrology holds the text and JSON as given, report.md with the text, and a calibrated design
// that loads back with the fitted joints and readings; without gnuplot, no figure. The design of
// an undetermined calibration carries the warnings in its header.
#include "hexapod/io/calibration_results.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "hexapod/calibration/simulated_metrology.hpp"
#include "hexapod/core/units.hpp"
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
  // Nothing to warn of: the header says where the design came from and what it was computed from.
  const std::string yaml = support::read_file((dir / "design.yaml").string());
  EXPECT_EQ(yaml.find("WARNING"), std::string::npos) << yaml;
  EXPECT_EQ(yaml.rfind("# Calibrated by hexapod calibrate from data.csv (30 poses)\n# starting "
                       "from the design built-in default\n",
                       0),
            0u)
      << yaml;
  std::filesystem::remove_all(dir);
}

// Over a DECam-sized range (+-1 mm, +-0.1 deg) the data cannot tell the offsets from the joints
// along the legs: the design written says, in its header, that it should not be believed; and a
// nominal design without reference points gives a calibrated one without them.
TEST(CalibrationResults, AnUndeterminedCalibrationsDesignSaysSoInItsHeader) {
  Design nominal = load_design_text(kDefaultDesignText, "built-in", {});
  nominal.reference_points_given = false;
  SimulationOptions o;
  o.poses = 40;
  o.translation_range = 1e-3;
  o.rotation_range = 0.1 * units::kDeg;
  const std::vector<Measurement> measured = simulate_metrology(nominal, o).measurements;
  const MetrologyData data = metrology_data("small.csv", measured, nominal.readings);
  const CalibrationRun run = run_calibration(nominal, measured, {}, std::nullopt);
  ASSERT_TRUE(has_undetermined(run));
  const CalibrationContext context{"built-in default", "model", "1 um", Loss::kNone, "", ""};
  const std::filesystem::path dir = support::fresh_results_dir("calibration-undetermined");
  {
    const support::WithoutGnuplot no_figures;
    OutputDirectory out(dir, false);
    write_calibration_results(out, std::string(kDefaultDesignText), nominal, data, run, context,
                              "TEXT\n", "{}\n");
    out.commit();
  }
  const std::string yaml = support::read_file((dir / "design.yaml").string());
  const std::size_t name = yaml.find("\nname: ");
  ASSERT_NE(name, std::string::npos);
  const std::string header = yaml.substr(0, name + 1);  // each line with its '\n'

  for (const char* line :
       {"\n# This design should not be believed as it stands: the calibration warned\n",
        "\n# WARNING: the data cannot determine every parameter:\n",
        "\n#   leg 1: the offset and "})
    EXPECT_NE(header.find(line), std::string::npos) << line << "\n" << header;
  for (std::size_t at = 0, end; at < header.size(); at = end + 1) {
    end = header.find('\n', at);
    ASSERT_NE(end, std::string::npos);
    EXPECT_EQ(header.compare(at, 1, "#"), 0) << "a comment line";
    EXPECT_LE(end - at, 100u) << header.substr(at, end - at);
  }
  EXPECT_EQ(yaml.find("reference_points"), std::string::npos);
  EXPECT_FALSE(load_design_file((dir / "design.yaml").string()).reference_points_given);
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
