// `hexapod analyze --out`'s report.html in a real browser (tests/support/browser.hpp): written by
// io/analysis_results.hpp for configuration 2 with the note's camera, with the figures when
// gnuplot is installed; the page loads, shows the summary and the tables' words, and every figure
// decodes with its caption as alt text.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "hexapod/analysis/note_values.hpp"
#include "hexapod/io/analysis_results.hpp"
#include "hexapod/io/plot.hpp"
#include "support/browser.hpp"
#include "support/results_dir.hpp"

namespace hexapod::io::analysis_page_browser_test {
namespace {

TEST(AnalysisPageInBrowser, ShowsTheReportAndEveryFigure) {
  HEXAPOD_SKIP_OR_FAIL_WITHOUT_BROWSER();
  Design d = note::design(2);
  d.payload.cylinder = {{0.6, 1.5}};
  const DesignAnalysis r = analyze_design(d, {}, {});
  const std::filesystem::path dir = support::fresh_results_dir("analysis-page");
  std::ostringstream log;
  {
    OutputDirectory out(dir, false);
    write_analysis_results(
        out, d, r,
        {.design_origin = "design.yaml", .focus_move = "10 mm", .tolerance_source = "the RFI"},
        "TEXT\n", "{}\n", log);
    out.commit();
  }
  const support::BrowserResult page = support::open_in_browser(dir / "report.html");
  ASSERT_TRUE(page.loaded) << page.error;
  EXPECT_EQ(page.title, d.name + ": analysis");
  for (const char* words :
       {"Summary", "Allowed actuator step: 3.30 um", "Leg lengths", "Jacobians", "Actuator forces",
        "Allowed actuator step", "Gravity deflection of the focal plane", "Vibration modes"})
    EXPECT_NE(page.text.find(words), std::string::npos) << words << "\n" << page.text;
  if (gnuplot_available()) {
    // Figures 1, 2, 3, 4, 7, 8, 9 and the mode summary.
    ASSERT_EQ(page.images.size(), 8u) << page.text;
    for (const support::BrowserImage& image : page.images) {
      EXPECT_GT(image.natural_width, 0) << image.alt;
      EXPECT_FALSE(image.alt.empty());
    }
    EXPECT_NE(page.images[0].alt.find("note Figure 1"), std::string::npos) << page.images[0].alt;
    EXPECT_NE(page.images[1].alt.find("note Figure 2"), std::string::npos) << page.images[1].alt;
    EXPECT_NE(page.images[2].alt.find("note Figure 3"), std::string::npos) << page.images[2].alt;
  } else {
    EXPECT_TRUE(page.images.empty());
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hexapod::io::analysis_page_browser_test
