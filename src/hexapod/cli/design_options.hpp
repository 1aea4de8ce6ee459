// The options every design-reading subcommand shares: an optional CONFIG file (default: the
// built-in configuration 2 of the note) and repeatable --set KEY=VALUE overrides; and the loading
// of a requirement set (default: the built-in DECam RFI); --out DIR with --force.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "hexapod/analysis/requirements.hpp"
#include "hexapod/core/design.hpp"
#include "hexapod/core/geometry.hpp"
#include "hexapod/io/run_provenance.hpp"

namespace hexapod::cli {

struct DesignOptions {
  std::string config;  // empty: the built-in default
  std::vector<std::string> overrides;
};

struct LoadedDesign {
  Design design;
  std::string origin;  // the file name, or "built-in default (configs/...)"
  std::string text;    // the bytes read: the file's, or the built-in copy's
  io::InputRecord input;
};

void add_design_options(CLI::App& command, DesignOptions& options);

// Throws io::InputError.
LoadedDesign load_design(const DesignOptions& options);

struct LoadedRequirements {
  Requirements requirements;
  std::string origin;  // the file name, or "built-in default (configs/requirements/...)"
  io::InputRecord input;
};

// The requirement set at `path`, or the built-in DECam RFI when it is empty. Throws io::InputError.
LoadedRequirements load_requirements(const std::string& path);

// --out DIR and --force, for the subcommands that write a results directory (io/output_dir.hpp).
struct OutputOptions {
  std::string dir;  // empty: nothing written
  bool force = false;
};

// Registers --out (described as "also write `what` to this new directory") and --force.
void add_output_options(CLI::App& command, OutputOptions& options, const std::string& what);

// --reference motion_plate|centre_of_mass|focal_plane, stored by name (default: motion_plate).
void add_reference_option(CLI::App& command, std::string& reference_name);
ReferencePoint reference_point(const std::string& name);

// Parses an option's quantity ("10um"); throws io::InputError naming the option.
double option_quantity(const std::string& option, const std::string& text, int dimension);

// The quantities of "A,B,...", one per name in `names` ("theta", "gamma"), each with its unit;
// throws io::InputError naming the option: "--aligned-at 30deg: expected THETA,GAMMA with units,
// such as 30deg,0deg" (`example`), or the entry with a bad quantity ("--aligned-at (gamma) ...").
std::vector<double> comma_quantities(const std::string& option, const std::string& text,
                                     const std::vector<std::string>& names, int dimension,
                                     const std::string& example);

}  // namespace hexapod::cli
