// The subcommands of the hexapod executable. Each setup_* registers its options on the app and,
// when that subcommand is chosen, stores in *command the function that runs it and returns the
// exit status: 0 success, 1 a result that fails its requirements (check, optimize), 2 bad
// input.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace hexapod::cli {

using Command = std::function<int()>;

void setup_analyze(CLI::App& app, Command* command);
void setup_check(CLI::App& app, Command* command);
void setup_ik(CLI::App& app, Command* command);
void setup_fk(CLI::App& app, Command* command);
void setup_reproduce(CLI::App& app, Command* command);
void setup_optimize(CLI::App& app, Command* command);
void setup_simulate_metrology(CLI::App& app, Command* command);
void setup_calibrate(CLI::App& app, Command* command);
void setup_plan_calibration(CLI::App& app, Command* command);

}  // namespace hexapod::cli
