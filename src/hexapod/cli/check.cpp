// hexapod check [CONFIG] [--requirements FILE]: feasibility of a design against a requirement
// set (analysis/check.hpp): the table of requirements with their margins and a one-line verdict,
// as text or JSON (io/check_report.hpp); --out DIR also writes report.md, a self-contained
// report.html with the figures embedded, the JSON and the figures (io/check_results.hpp). Exit
// status 0 when every requirement passes, 1 when any fails or is not evaluated (the design lacks
// its data, or another requirement fails at the nominal pose), 2 on an input error.
#include "hexapod/analysis/check.hpp"

#include <iostream>
#include <memory>

#include "hexapod/analysis/errors.hpp"
#include "hexapod/cli/commands.hpp"
#include "hexapod/cli/design_options.hpp"
#include "hexapod/cli/run_record.hpp"
#include "hexapod/io/check_report.hpp"
#include "hexapod/io/check_results.hpp"
#include "hexapod/io/input_error.hpp"
#include "hexapod/io/input_limits.hpp"

namespace hexapod::cli {
namespace {

struct CheckCliOptions {
  DesignOptions design;
  std::string requirements;  // empty: the built-in default
  bool json = false;
  OutputOptions output;
  int samples = 1000;
};

int run_check_command(const CheckCliOptions& options) {
  const LoadedDesign design = load_design(options.design);
  const LoadedRequirements req = load_requirements(options.requirements);
  CheckOptions check_options;
  check_options.range.samples = options.samples;
  CheckResult result;
  try {
    result = run_check(design.design, req.requirements, check_options);
  } catch (const DesignError& e) {
    throw io::InputError(design.origin + " against " + req.origin + ": " + e.what());
  }
  const io::CheckContext context{design.origin, req.origin,
                                 this_run({design.input, req.input}, options.design.overrides),
                                 design.design.reference_points_given};
  const std::string text = io::check_text(result, context);
  const std::string json = io::check_json(result, context).dump(2) + "\n";
  if (!options.output.dir.empty()) {
    io::OutputDirectory dir(options.output.dir, options.output.force);
    io::write_check_results(dir, design.design, req.requirements, result, context, text, json,
                            std::cerr);
    dir.commit();
    std::cerr << "hexapod: wrote " << options.output.dir << "/\n";
  }
  std::cout << (options.json ? json : text);
  return result.verdict == CheckVerdict::kPass ? 0 : 1;
}

}  // namespace

void setup_check(CLI::App& app, Command* command) {
  auto options = std::make_shared<CheckCliOptions>();
  CLI::App* sub = app.add_subcommand(
      "check",
      "Check a design against a requirement set (an RFI): every requirement with its source, "
      "the required and achieved values, the margin, PASS, FAIL or NOT EVALUATED and what drives "
      "it, then a verdict (pass, fail or incomplete). Exit status 0 when all pass, 1 when any "
      "fails or is not evaluated, 2 on bad input.\nExample: hexapod "
      "check configs/decam-configuration-1.yaml --requirements configs/requirements/decam-rfi.yaml "
      "--out results/check-config-1");
  add_design_options(*sub, options->design);
  sub->add_option("--requirements", options->requirements,
                  "requirement set (YAML); default: the built-in DECam RFI "
                  "(configs/requirements/decam-rfi.yaml)");
  sub->add_flag("--json", options->json, "print the result as JSON instead of the table");
  add_output_options(*sub, options->output,
                     "report.md, report.html (self-contained, figures embedded), the JSON and the "
                     "figures");
  sub->add_option("--samples", options->samples,
                  "Sobol points inside the range-of-motion box (besides its corners and axes)")
      ->check(CLI::Range(0, io::kMaxSamples))
      ->capture_default_str();
  sub->callback(
      [options, command] { *command = [options] { return run_check_command(*options); }; });
}

}  // namespace hexapod::cli
