// hexapod reproduce: print docs/reproduction.md, the note's numbers beside ours; with --out DIR
// also write it there with the note's Figures 3-9 rendered from the note's designs.
#include <iostream>
#include <memory>

#include "hexapod/cli/commands.hpp"
#include "hexapod/cli/design_options.hpp"
#include "hexapod/io/input_error.hpp"
#include "hexapod/io/output_dir.hpp"
#include "hexapod/io/plot.hpp"
#include "hexapod/io/reproduction.hpp"
#include "hexapod/io/reproduction_results.hpp"

namespace hexapod::cli {
namespace {

struct ReproduceOptions {
  OutputOptions output;
};

int run_reproduce(const ReproduceOptions& options) {
  const std::string markdown = io::reproduction_markdown();
  if (!options.output.dir.empty()) {
    if (!io::gnuplot_available())
      throw io::InputError(
          "reproduce --out: gnuplot is not installed, so the figures cannot be rendered (install "
          "it with: apt-get install gnuplot-nox)");
    io::OutputDirectory dir(options.output.dir, options.output.force);
    io::write_reproduction_results(dir, markdown);
    dir.commit();
    std::cerr << "hexapod: wrote " << options.output.dir << "/ (reproduction.md and Figures 3-9)\n";
  }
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
