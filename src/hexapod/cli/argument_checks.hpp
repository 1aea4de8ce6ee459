// The command line checked before CLI11 parses it, for the mistakes CLI11 words poorly:
//   - an unknown subcommand or option, with the closest known one when it is a likely typo (the
//     YAML readers' io::likely_typo_of): "unknown command 'analyse'; did you mean 'analyze'?";
//   - a quantity split over two arguments ("--x 25 um", where the shell splits at the space):
//     a number followed by an argument that makes it a quantity with a unit.
// Both are bad input: the caller reports them with exit status 2.
#pragma once

#include <CLI/CLI.hpp>

namespace hexapod::cli {

// Throws io::InputError naming the argument.
void check_arguments(const CLI::App& app, int argc, const char* const* argv);

}  // namespace hexapod::cli
