// hexapod reproduce: print docs/reproduction.md, the note's numbers beside ours; with --out DIR
// also write it there with the note's Figures 3-9 rendered from the note's designs.
#include <iostream>
#include <memory>

#include "hexapod/analysis/analysis.hpp"
#include "hexapod/analysis/elastic.hpp"
#include "hexapod/analysis/note_values.hpp"
#include "hexapod/cli/commands.hpp"
#include "hexapod/cli/design_options.hpp"
#include "hexapod/io/elastic_figures.hpp"
#include "hexapod/io/force_figures.hpp"
#include "hexapod/io/input_error.hpp"
#include "hexapod/io/output_dir.hpp"
#include "hexapod/io/plot.hpp"
#include "hexapod/io/reproduction.hpp"

namespace hexapod::cli {
namespace {

struct ReproduceOptions {
  OutputOptions output;
};

std::vector<io::LabelledForces> variant_forces(const std::vector<note::Variant>& variants,
                                               const std::string& file_prefix) {
  std::vector<io::LabelledForces> forces;
  for (std::size_t k = 0; k < variants.size(); ++k) {
    const std::string file = file_prefix + std::to_string(k + 1) + ".yaml";
    forces.push_back({variants[k].label,
                      {variants[k].label, file},
                      analyze_forces(ring_geometry(variants[k].parameters), {})});
  }
  return forces;
}

void write_figures(const std::string& markdown, const ReproduceOptions& options) {
  if (!io::gnuplot_available())
    throw io::InputError(
        "reproduce --out: gnuplot is not installed, so the figures cannot be rendered (install "
        "it with: apt-get install gnuplot-nox)");
  io::OutputDirectory dir(options.output.dir, options.output.force);
  dir.write("reproduction.md", markdown);
  const Design d1 = note::design(1), d2 = note::design(2);
  const io::FigureDesign f1{d1.name, "note Tables 1-2, Section 5"};
  const io::FigureDesign f2{d2.name, "note Tables 1-2, Section 5"};
  const ForceAnalysis forces1 = analyze_forces(d1.geometry, {});
  const ElasticAnalysis e1 = analyze_elastic(d1), e2 = analyze_elastic(d2);
  const std::vector<io::Figure> figures = {
      io::figure_3(forces1, f1),
      io::figure_4(forces1, f1),
      io::figure_5(variant_forces(note::table3_variants(), "configs/variations/figure-5.")),
      io::figure_6(variant_forces(note::table4_variants(), "configs/variations/figure-6.")),
      io::figure_7(d2.geometry, f2),
      io::figure_8(*e2.gravity, f2),
      io::figure_9(*e1.focus_move, e1.focus_move_distance, f1)};
  for (const io::Figure& figure : figures) io::render_figure(figure, dir.staging_path());
  dir.commit();
  std::cerr << "hexapod: wrote " << options.output.dir << "/ (reproduction.md and Figures 3-9)\n";
}

int run_reproduce(const ReproduceOptions& options) {
  const std::string markdown = io::reproduction_markdown();
  if (!options.output.dir.empty()) write_figures(markdown, options);
  std::cout << markdown;
  return 0;
}

}  // namespace

void setup_reproduce(CLI::App& app, Command* command) {
  auto options = std::make_shared<ReproduceOptions>();
  CLI::App* sub = app.add_subcommand(
      "reproduce",
      "Print the reproduction of the note's tables (docs/reproduction.md) from the code; with "
      "--out also render the note's Figures 3-9.\nExample: hexapod reproduce --out "
      "docs/figures --force > docs/reproduction.md");
  add_output_options(*sub, options->output, "reproduction.md and the note's Figures 3-9");
  sub->callback([options, command] { *command = [options] { return run_reproduce(*options); }; });
}

}  // namespace hexapod::cli
