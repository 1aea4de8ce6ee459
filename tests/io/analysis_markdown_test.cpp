// Tests of io/analysis_markdown.hpp on configuration 2 with the note's camera: the summary's
// numbers, every section in order, every table well formed (as many cells in each row as in its
// header), deflection rows in the unit their values read well in, and the figures listed; and
// what a design without legs leaves out.
#include "hexapod/io/analysis_markdown.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "hexapod/analysis/note_values.hpp"
#include "support/text_lines.hpp"

namespace hexapod::io::analysis_markdown_test {
namespace {

using support::find_line;
using support::lines_of;

const AnalysisMarkdownContext kContext{"design.yaml", "the RFI"};

Design camera_design() {
  Design d = note::design(2);
  d.payload.cylinder = {{0.6, 1.5}};
  return d;
}

// The cells of a Markdown table row ("| a | b \| c |" has 2).
int cells(const std::string& row) {
  int count = 0;
  for (std::size_t k = 1; k < row.size(); ++k)
    if (row[k] == '|' && row[k - 1] != '\\') ++count;
  return count;
}

TEST(AnalysisMarkdown, SummaryAndSectionsInOrder) {
  const Design d = camera_design();
  const std::string md =
      analysis_markdown(d, analyze_design(d, {}, {}), kContext,
                        {{"figure-3.png", "Forces (note Figure 3)"}, {"modes.png", "Modes"}});
  const std::vector<std::string> lines = lines_of(md);
  EXPECT_EQ(lines[0], "# " + d.name + ": analysis");
  EXPECT_EQ(lines[2], "- Design: `design.yaml`");
  EXPECT_NE(md.find("- Tolerances: the RFI\n"), std::string::npos);
  EXPECT_NE(md.find("- Allowed actuator step: **3.30 um** at the nominal pose, focal plane, set by "
                    "theta_x.\n"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("- Largest actuator force: **0.5825** of the payload weight (leg 1, "),
            std::string::npos);
  EXPECT_NE(
      md.find(" from where the camera is aligned: 227.0 um (x) and 20.03 arcsec (theta_x).\n"),
      std::string::npos)
      << md;
  EXPECT_NE(md.find("- Lowest vibration mode: 35.59 Hz, lateral x"), std::string::npos);
  int previous = -1;
  for (const char* section :
       {"## Summary", "## Leg lengths at the nominal pose", "## Resolution", "## Jacobians",
        "### At the motion plate", "### At the focal plane", "## Actuator forces",
        "## Allowed actuator step", "## Leg stiffness", "## Gravity deflection of the focal plane",
        "## Focus move", "## Vibration modes", "## Figures"}) {
    const int at = find_line(lines, section);
    EXPECT_GT(at, previous) << section;
    previous = at;
  }
  EXPECT_EQ(lines[find_line(lines, "## Figures") + 2], "![Forces (note Figure 3)](figure-3.png)");
  EXPECT_NE(md.find("| x | um | 0.0 | -227.0 | 227.0 | 453.9 | 227.0 | 227.0 |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("| theta_x | arcsec | 0.00 | -20.03 | 20.03 | 40.05 | 20.03 | 20.03 |"),
            std::string::npos);
  EXPECT_NE(md.find("| x | +-25.0 um | 3.2477 | 15.40 |"), std::string::npos) << md;
  EXPECT_NE(
      md.find("Allowed actuator step: 3.30 um at the nominal pose, focal plane (set by theta_x)."),
      std::string::npos);
}

TEST(AnalysisMarkdown, EveryTableRowHasTheHeadersCells) {
  const Design d = camera_design();
  const std::vector<std::string> lines =
      lines_of(analysis_markdown(d, analyze_design(d, {}, {}), kContext, {}));
  int tables = 0;
  for (std::size_t k = 0; k + 1 < lines.size(); ++k) {
    if (lines[k].rfind("|", 0) != 0 || lines[k + 1].rfind("|---|", 0) != 0) continue;
    ++tables;
    const int header = cells(lines[k]);
    EXPECT_EQ(cells(lines[k + 1]), header) << lines[k + 1];
    for (std::size_t r = k + 2; r < lines.size() && lines[r].rfind("|", 0) == 0; ++r)
      EXPECT_EQ(cells(lines[r]), header) << lines[r];
  }
  // Leg lengths, resolution, 2 x (Jacobian, inverse), forces, ring loads, steps, stiffness,
  // deflection, focus move, modes.
  EXPECT_EQ(tables, 13);
}

TEST(AnalysisMarkdown, ARigidDesignSaysWhatIsNotComputed) {
  Design d = note::design(2);
  d.legs.reset();
  const std::string md = analysis_markdown(d, analyze_design(d, {}, {}), kContext, {});
  EXPECT_EQ(md.find("## Gravity deflection"), std::string::npos);
  EXPECT_EQ(md.find("## Vibration modes"), std::string::npos);
  EXPECT_EQ(md.find("## Figures"), std::string::npos);
  EXPECT_NE(md.find("Not computed, the design does not give:"), std::string::npos);
  EXPECT_EQ(md.find("nan"), std::string::npos);
}

}  // namespace
}  // namespace hexapod::io::analysis_markdown_test
