// Tests of io/reproduction_results.hpp: reproduction.md as given and the note's Figures 3-9, each
// as its gnuplot script, PNG and SVG (skipped without gnuplot).
#include "hexapod/io/reproduction_results.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "hexapod/io/plot.hpp"
#include "hexapod/io/yaml_document.hpp"
#include "support/results_dir.hpp"
#include "support/run_command.hpp"

namespace hexapod::io::reproduction_results_test {
namespace {

TEST(ReproductionResults, TheNotesFiguresBesideTheMarkdown) {
  if (!gnuplot_available()) GTEST_SKIP() << "gnuplot is not installed";
  const std::filesystem::path dir = support::fresh_results_dir("reproduction-results");
  {
    OutputDirectory out(dir, false);
    write_reproduction_results(out, "MARKDOWN\n");
    out.commit();
  }
  std::set<std::string> expected = {"reproduction.md"};
  for (int figure = 3; figure <= 9; ++figure)
    for (const char* ext : {".gp", ".png", ".svg"})
      expected.insert("figure-" + std::to_string(figure) + ext);
  EXPECT_EQ(support::file_names(dir), expected);
  EXPECT_EQ(support::read_file((dir / "reproduction.md").string()), "MARKDOWN\n");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hexapod::io::reproduction_results_test
