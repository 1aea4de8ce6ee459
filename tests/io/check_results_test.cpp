// Tests of io/check_results.hpp: the results directory of a check holds the text and JSON as
// given, report.md (io/check_report.hpp) and report.html; without gnuplot no figure, and a note.
#include "hexapod/io/check_results.hpp"

#include <gtest/gtest.h>

#include <set>
#include <sstream>
#include <string>

#include "hexapod/analysis/note_values.hpp"
#include "hexapod/io/yaml_document.hpp"
#include "support/requirement_fixtures.hpp"
#include "support/results_dir.hpp"
#include "support/run_command.hpp"

namespace hexapod::io::check_results_test {
namespace {

TEST(CheckResults, TheDirectoryHoldsTheReportsAndNotesMissingGnuplot) {
  Requirements req;
  req.name = "box";
  req.plane = ReferencePoint::kFocalPlane;
  req.range_of_motion = support::decam_box();
  CheckOptions options;
  options.range.samples = 16;
  const CheckResult result = run_check(note::design(2), req, options);
  const CheckContext context{"design.yaml", "box.yaml"};
  const std::filesystem::path dir = support::fresh_results_dir("check-results");
  std::ostringstream log;
  {
    const support::WithoutGnuplot no_figures;
    OutputDirectory out(dir, false);
    write_check_results(out, note::design(2), req, result, context, "TEXT\n", "{}\n", log);
    out.commit();
  }
  EXPECT_EQ(support::file_names(dir),
            (std::set<std::string>{"check.json", "check.txt", "report.html", "report.md"}));
  EXPECT_EQ(support::read_file((dir / "check.txt").string()), "TEXT\n");
  EXPECT_EQ(support::read_file((dir / "check.json").string()), "{}\n");
  EXPECT_EQ(support::read_file((dir / "report.md").string()), check_markdown(result, context, {}));
  EXPECT_NE(support::read_file((dir / "report.html").string()).find("<html"), std::string::npos);
  EXPECT_EQ(log.str(),
            "hexapod: gnuplot is not installed, so the report has no figures (install it with: "
            "apt-get install gnuplot-nox)\n");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hexapod::io::check_results_test
