// hexapod: analyze, check, optimize and calibrate precision hexapods.
// Exit status: 0 success, 1 a result that fails its requirements, 2 bad input or a failed
// computation (the message on stderr names the place).
#include <CLI/CLI.hpp>
#include <iostream>

#include "hexapod/analysis/errors.hpp"
#include "hexapod/cli/argument_checks.hpp"
#include "hexapod/cli/commands.hpp"
#include "hexapod/cli/run_record.hpp"
#include "hexapod/io/build_revision.hpp"
#include "hexapod/io/input_error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"hexapod " HEXAPOD_VERSION
               ": design analysis of six-leg Gough-Stewart platforms (after Gutierrez & "
               "Stefanik, \"The math of the hexapod system\", Fermilab 2008)",
               "hexapod"};
  app.set_version_flag("--version", std::string("hexapod " HEXAPOD_VERSION ", revision ") +
                                        hexapod::io::build_revision());
  app.require_subcommand(1);
  hexapod::cli::Command command;
  hexapod::cli::setup_analyze(app, &command);
  hexapod::cli::setup_check(app, &command);
  hexapod::cli::setup_optimize(app, &command);
  hexapod::cli::setup_calibrate(app, &command);
  hexapod::cli::setup_simulate_metrology(app, &command);
  hexapod::cli::setup_plan_calibration(app, &command);
  hexapod::cli::setup_ik(app, &command);
  hexapod::cli::setup_fk(app, &command);
  hexapod::cli::setup_reproduce(app, &command);
  hexapod::cli::record_command_line(argc, argv);
  try {
    hexapod::cli::check_arguments(app, argc, argv);
  } catch (const hexapod::io::InputError& e) {
    std::cerr << "hexapod: error: " << e.what() << '\n';
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int status = app.exit(e);
    return status == 0 ? 0 : 2;
  }
  try {
    return command();
  } catch (const hexapod::io::InputError& e) {
    std::cerr << "hexapod: error: " << e.what() << '\n';
  } catch (const hexapod::DesignError& e) {
    std::cerr << "hexapod: error: " << e.what() << '\n';
  }
  return 2;
}
