// hexapod analyze [CONFIG]: the note's analysis of a design (leg lengths, Jacobians at the motion
// plate and the focal plane, resolution, allowed steps, forces), as text or JSON; --out DIR also
// writes the report, the JSON and the CSV series behind Figures 3-7.
#include <iostream>
#include <memory>

#include "analysis/analysis.hpp"
#include "analysis/errors.hpp"
#include "analysis/series.hpp"
#include "cli/commands.hpp"
#include "cli/design_options.hpp"
#include "core/units.hpp"
#include "io/analysis_report.hpp"
#include "io/input_error.hpp"
#include "io/output_dir.hpp"
#include "io/series_csv.hpp"

namespace hexapod::cli {
namespace {

struct AnalyzeOptions {
  DesignOptions design;
  bool json = false;
  std::string out;
  bool force = false;
};

constexpr const char* kToleranceSource =
    "RFI as quoted by the note (Section 4): x = y = +-25 um, z = +-5 um, theta_x = theta_y = "
    "+-1 arcsec";
constexpr double kSeriesStep = 1 * units::kDeg;  // gamma and delta0 steps of the CSV series

int run_analyze(const AnalyzeOptions& options) {
  const LoadedDesign loaded = load_design(options.design);
  const io::ReportContext context{loaded.origin, kToleranceSource};
  Analysis analysis;
  std::vector<ForceSeriesPoint> forces;
  std::vector<ResolutionSeriesPoint> resolution;
  try {
    analysis = analyze(loaded.design.geometry);
    if (!options.out.empty()) {
      forces = force_series(analysis.forces, note_series_thetas(), kSeriesStep);
      resolution =
          resolution_series(loaded.design.geometry, ReferencePoint::kFocalPlane, kSeriesStep);
    }
  } catch (const DesignError& e) {
    throw io::InputError(loaded.origin + ": " + e.what());
  }
  const std::string text = io::analysis_text(loaded.design, analysis, context);
  const std::string json = io::analysis_json(loaded.design, analysis, context).dump(2) + "\n";
  if (!options.out.empty()) {
    io::OutputDirectory dir(options.out, options.force);
    dir.write("analysis.txt", text);
    dir.write("analysis.json", json);
    dir.write("forces_vs_gamma.csv", io::force_series_csv(loaded.design, loaded.origin, forces));
    dir.write("resolution_vs_delta0.csv",
              io::resolution_series_csv(loaded.design, loaded.origin, ReferencePoint::kFocalPlane,
                                        resolution));
    dir.commit();
    std::cerr << "hexapod: wrote " << options.out
              << "/{analysis.txt, analysis.json, forces_vs_gamma.csv, resolution_vs_delta0.csv}\n";
  }
  std::cout << (options.json ? json : text);
  return 0;
}

}  // namespace

void setup_analyze(CLI::App& app, Command* command) {
  auto options = std::make_shared<AnalyzeOptions>();
  CLI::App* sub = app.add_subcommand(
      "analyze",
      "Analyze a design as the note does: leg lengths, Jacobians, resolution, allowed actuator "
      "steps and actuator forces.\nExample: hexapod analyze configs/decam-configuration-1.yaml "
      "--set geometry.plate_separation=460mm --json");
  add_design_options(*sub, options->design);
  sub->add_flag("--json", options->json, "print the report as JSON instead of text");
  sub->add_option("--out", options->out,
                  "also write analysis.txt, analysis.json and the CSV series of Figures 3-7 to "
                  "this new directory");
  sub->add_flag("--force", options->force, "replace the --out directory if it exists");
  sub->callback([options, command] { *command = [options] { return run_analyze(*options); }; });
}

}  // namespace hexapod::cli
