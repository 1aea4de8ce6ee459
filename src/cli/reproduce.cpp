// hexapod reproduce: print docs/reproduction.md, the note's numbers beside ours.
#include <iostream>

#include "cli/commands.hpp"
#include "io/reproduction.hpp"

namespace hexapod::cli {

void setup_reproduce(CLI::App& app, Command* command) {
  CLI::App* sub = app.add_subcommand(
      "reproduce",
      "Print the reproduction of the note's tables (docs/reproduction.md) from the code.\n"
      "Example: hexapod reproduce > docs/reproduction.md");
  sub->callback([command] {
    *command = [] {
      std::cout << io::reproduction_markdown();
      return 0;
    };
  });
}

}  // namespace hexapod::cli
