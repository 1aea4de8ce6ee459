// The provenance of this run (io/run_provenance.hpp) as the subcommands build it: main records the
// command line once, before the subcommand runs; each subcommand then names the inputs it read
// (with the bytes' hashes) and the --set overrides it applied.
#pragma once

#include <string>
#include <vector>

#include "hexapod/io/run_provenance.hpp"

namespace hexapod::cli {

void record_command_line(int argc, const char* const* argv);

// The command line main recorded, this binary's version and revision, and `inputs`, `overrides`.
io::RunProvenance this_run(std::vector<io::InputRecord> inputs,
                           std::vector<std::string> overrides = {});

}  // namespace hexapod::cli
