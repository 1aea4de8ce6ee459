// Tests of io/analysis_results.hpp: the results directory of an analysis holds the report and the
// JSON as given, report.md and report.html, and the CSV series the design allows (the elastic
// ones only with payload and legs); without gnuplot it renders no figure and says so.
#include "hexapod/io/analysis_results.hpp"

#include <gtest/gtest.h>

#include <set>
#include <sstream>
#include <string>

#include "hexapod/analysis/note_values.hpp"
#include "hexapod/io/analysis_markdown.hpp"
#include "hexapod/io/yaml_document.hpp"
#include "support/results_dir.hpp"
#include "support/run_command.hpp"

namespace hexapod::io::analysis_results_test {
namespace {

std::set<std::string> written(const Design& design, const std::string& name, std::string* log) {
  const DesignAnalysis r = analyze_design(design, {}, {});
  const std::filesystem::path dir = support::fresh_results_dir(name);
  std::ostringstream notes;
  {
    const support::WithoutGnuplot no_figures;
    OutputDirectory out(dir, false);
    write_analysis_results(
        out, design, r,
        {.design_origin = "design.yaml", .focus_move = "10 mm", .tolerance_source = "the RFI"},
        "TEXT\n", "{}\n", notes);
    out.commit();
  }
  EXPECT_EQ(support::read_file((dir / "analysis.txt").string()), "TEXT\n");
  EXPECT_EQ(support::read_file((dir / "analysis.json").string()), "{}\n");
  EXPECT_EQ(support::read_file((dir / "report.md").string()),
            analysis_markdown(design, r, {"design.yaml", "the RFI"}, {}));
  const std::string html = support::read_file((dir / "report.html").string());
  EXPECT_NE(html.find("<title>" + design.name + ": analysis</title>"), std::string::npos);
  EXPECT_NE(html.find("Allowed actuator step"), std::string::npos);
  const std::set<std::string> files = support::file_names(dir);
  if (files.count("focus_move_vs_gamma.csv")) {
    EXPECT_NE(support::read_file((dir / "focus_move_vs_gamma.csv").string())
                  .find("when the camera moves 10 mm along its axis (note Figure 9)"),
              std::string::npos);
  }
  std::filesystem::remove_all(dir);
  *log = notes.str();
  return files;
}

TEST(AnalysisResults, EverySeriesTheDesignAllowsAndNoFiguresWithoutGnuplot) {
  Design d = note::design(2);
  d.payload.cylinder = {{0.6, 1.5}};
  std::string log;
  EXPECT_EQ(written(d, "analysis-results", &log),
            (std::set<std::string>{"analysis.json", "analysis.txt", "deflection_vs_gamma.csv",
                                   "focus_move_vs_gamma.csv", "forces_vs_gamma.csv", "modes.csv",
                                   "report.html", "report.md", "resolution_vs_delta0.csv"}));
  EXPECT_EQ(log,
            "hexapod: gnuplot is not installed, so no figures were rendered and the report has "
            "none; the CSV series are written (install it with: apt-get install gnuplot-nox)\n");
  d.legs.reset();
  EXPECT_EQ(written(d, "analysis-results-rigid", &log),
            (std::set<std::string>{"analysis.json", "analysis.txt", "forces_vs_gamma.csv",
                                   "report.html", "report.md", "resolution_vs_delta0.csv"}));
}

}  // namespace
}  // namespace hexapod::io::analysis_results_test
