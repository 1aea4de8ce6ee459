// hexapod check [CONFIG] [--requirements FILE]: feasibility of a design against a requirement
// set (analysis/check.hpp): the table of requirements with their margins and a one-line verdict,
// as text or JSON; --out DIR also writes report.md, a self-contained report.html with the figures
// embedded, the JSON and the figures. Exit status 0 when every requirement passes, 1 when any
// fails, 2 on an input error.
#include "hexapod/analysis/check.hpp"

#include <iostream>
#include <memory>

#include "hexapod/analysis/errors.hpp"
#include "hexapod/cli/commands.hpp"
#include "hexapod/cli/design_options.hpp"
#include "hexapod/io/check_figures.hpp"
#include "hexapod/io/check_report.hpp"
#include "hexapod/io/elastic_figures.hpp"
#include "hexapod/io/force_figures.hpp"
#include "hexapod/io/html_report.hpp"
#include "hexapod/io/input_error.hpp"
#include "hexapod/io/output_dir.hpp"
#include "hexapod/io/plot.hpp"

namespace hexapod::cli {
namespace {

struct CheckCliOptions {
  DesignOptions design;
  std::string requirements;  // empty: the built-in default
  bool json = false;
  OutputOptions output;
  int samples = 1000;
};

void write_out(const CheckCliOptions& options, const LoadedDesign& design,
               const Requirements& requirements, const CheckResult& result,
               const io::CheckContext& context, const std::string& text, const std::string& json) {
  io::OutputDirectory dir(options.output.dir, options.output.force);
  dir.write("check.txt", text);
  dir.write("check.json", json);
  std::vector<io::ReportFigure> report_figures;
  if (io::gnuplot_available()) {
    const io::FigureDesign figure_design{design.design.name, design.origin};
    std::vector<std::pair<io::Figure, std::string>> figures;
    if (result.range) {
      figures.emplace_back(io::check_legs_figure(*result.range, requirements.stroke, figure_design),
                           "Leg length change at every pose evaluated in the range of motion");
      figures.emplace_back(io::check_scales_figure(*result.range, figure_design),
                           "The largest scale of each required range that fits");
    }
    figures.emplace_back(io::figure_3(result.nominal.forces, figure_design),
                         "Actuator force per unit weight over the telescope's orientations "
                         "(note Figure 3)");
    if (result.elastic.gravity)
      figures.emplace_back(io::figure_8(*result.elastic.gravity, figure_design),
                           "Gravity deflection of the plane over the orientations (note Figure 8)");
    for (auto& [figure, caption] : figures) {
      io::render_figure(figure, dir.staging_path());
      report_figures.push_back({figure.file_stem + ".png", caption});
    }
  } else {
    std::cerr << "hexapod: gnuplot is not installed, so the report has no figures (install it "
                 "with: apt-get install gnuplot-nox)\n";
  }
  const std::string markdown = io::check_markdown(result, context, report_figures);
  dir.write("report.md", markdown);
  dir.write(
      "report.html",
      io::markdown_to_html(markdown, result.design_name + " against " + result.requirements_name,
                           dir.staging_path()));
  dir.commit();
  std::cerr << "hexapod: wrote " << options.output.dir << "/\n";
}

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
  const io::CheckContext context{design.origin, req.origin};
  const std::string text = io::check_text(result, context);
  const std::string json = io::check_json(result, context).dump(2) + "\n";
  if (!options.output.dir.empty())
    write_out(options, design, req.requirements, result, context, text, json);
  std::cout << (options.json ? json : text);
  return result.pass ? 0 : 1;
}

}  // namespace

void setup_check(CLI::App& app, Command* command) {
  auto options = std::make_shared<CheckCliOptions>();
  CLI::App* sub = app.add_subcommand(
      "check",
      "Check a design against a requirement set (an RFI): every requirement with its source, "
      "the required and achieved values, the margin, PASS or FAIL and what drives it, then a "
      "verdict. Exit status 0 when all pass, 1 when any fails, 2 on bad input.\nExample: hexapod "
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
      ->check(CLI::Range(0, 1000000))
      ->capture_default_str();
  sub->callback(
      [options, command] { *command = [options] { return run_check_command(*options); }; });
}

}  // namespace hexapod::cli
