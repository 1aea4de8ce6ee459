// hexapod analyze [CONFIG]: the note's analysis of a design (analysis/design_analysis.hpp: leg
// lengths, Jacobians at the motion plate and the focal plane, resolution, allowed steps, forces,
// the loads on the rings;
// and, when the design gives its payload and legs, the elastic deflection, focus-move change and
// vibration modes), as text or JSON (io/analysis_report.hpp, io/elastic_report.hpp); --out DIR
// also writes the report, the JSON, the CSV series and the figures (io/analysis_results.hpp).
#include <iostream>
#include <memory>
#include <optional>

#include "hexapod/analysis/design_analysis.hpp"
#include "hexapod/analysis/errors.hpp"
#include "hexapod/cli/commands.hpp"
#include "hexapod/cli/design_options.hpp"
#include "hexapod/cli/run_record.hpp"
#include "hexapod/io/analysis_report.hpp"
#include "hexapod/io/analysis_results.hpp"
#include "hexapod/io/elastic_report.hpp"
#include "hexapod/io/input_error.hpp"
#include "hexapod/io/quantity.hpp"
#include "hexapod/io/ring_loads_report.hpp"

namespace hexapod::cli {
namespace {

struct AnalyzeOptions {
  DesignOptions design;
  bool json = false;
  OutputOptions output;
  std::string focus_move = "10 mm";
  std::string aligned_at = "0 deg,0 deg";
  std::string plane = "focal_plane";
  std::string requirements;  // empty: the note's RFI tolerances and orientation range
};

ElasticOptions elastic_options(const AnalyzeOptions& o) {
  ElasticOptions elastic;
  elastic.focus_move =
      option_quantity("--focus-move", o.focus_move, static_cast<int>(io::Dimension::kLength));
  const std::vector<double> aligned =
      comma_quantities("--aligned-at", o.aligned_at, {"theta", "gamma"},
                       static_cast<int>(io::Dimension::kAngle), "30deg,0deg");
  elastic.aligned_theta = aligned[0];
  elastic.aligned_gamma = aligned[1];
  elastic.plane = reference_point(o.plane);
  return elastic;
}

int run_analyze(const AnalyzeOptions& o) {
  const LoadedDesign loaded = load_design(o.design);
  ElasticOptions elastic = elastic_options(o);
  AnalysisOptions analysis;
  io::ReportContext context{loaded.origin, io::kNoteToleranceSource,
                            this_run({loaded.input}, o.design.overrides)};
  io::AnalysisResultsContext results{loaded.origin, o.focus_move};
  if (!o.requirements.empty()) {
    // The requirement set's tolerances (at its plane) and orientation range replace the note's.
    const LoadedRequirements req = load_requirements(o.requirements);
    const Requirements& q = req.requirements;
    analysis.orientations = elastic.orientations = q.orientations.range;
    analysis.tolerances = Tolerances{q.plane, {}};
    if (q.tolerances) analysis.tolerances.half_width = q.tolerances->half_width;
    context.tolerance_source = io::tolerance_source_text(q, req.origin);
    context.provenance.inputs.push_back(req.input);
    if (q.tolerances) results.band_source = source_kind_name(q.tolerances->provenance.kind);
    if (q.actuator && q.actuator->step) elastic.actuator_step = *q.actuator->step;
  }
  DesignAnalysis r;
  try {
    r = analyze_design(loaded.design, analysis, elastic);
  } catch (const DesignError& e) {
    throw io::InputError(loaded.origin + ": " + e.what());
  }
  const std::string text = io::analysis_text(loaded.design, r.nominal, context) +
                           io::ring_loads_text(loaded.design, r.ring_loads) +
                           io::elastic_text(r.elastic);
  nlohmann::json report = io::analysis_json(loaded.design, r.nominal, context);
  io::add_ring_loads_json(loaded.design, r.ring_loads, report);
  io::add_elastic_json(r.elastic, report);
  const std::string json = report.dump(2) + "\n";
  if (!o.output.dir.empty()) {
    io::OutputDirectory dir(o.output.dir, o.output.force);
    results.provenance = context.provenance;
    results.tolerance_source = context.tolerance_source;
    io::write_analysis_results(dir, loaded.design, r, results, text, json, std::cerr);
    dir.commit();
    std::cerr << "hexapod: wrote " << o.output.dir << "/\n";
  }
  std::cout << (o.json ? json : text);
  return 0;
}

}  // namespace

void setup_analyze(CLI::App& app, Command* command) {
  auto options = std::make_shared<AnalyzeOptions>();
  CLI::App* sub = app.add_subcommand(
      "analyze",
      "Analyze a design as the note does: leg lengths, Jacobians, resolution, allowed actuator "
      "steps, actuator forces, elastic deflection and vibration modes.\nExample: hexapod analyze "
      "configs/decam-configuration-1.yaml --set geometry.plate_separation=460mm --json");
  add_design_options(*sub, options->design);
  sub->add_flag("--json", options->json, "print the report as JSON instead of text");
  add_output_options(*sub, options->output, "the report, the JSON, the CSV series and the figures");
  sub->add_option("--focus-move", options->focus_move,
                  "camera move along its axis for the focus-move deflection (note Figure 9)")
      ->capture_default_str();
  sub->add_option("--aligned-at", options->aligned_at,
                  "the orientation THETA,GAMMA where the camera is aligned: the deflection that "
                  "counts is the change from there")
      ->capture_default_str();
  sub->add_option("--requirements", options->requirements,
                  "take the tolerances (at the set's plane), the telescope's orientation range "
                  "and the actuator step from this requirement set (YAML) instead of the note's "
                  "RFI, its 0-90 deg and 3 um");
  sub->add_option("--deflection-plane", options->plane,
                  "the plane whose deflection is reported: focal_plane, motion_plate or "
                  "centre_of_mass")
      ->check(CLI::IsMember({"motion_plate", "centre_of_mass", "focal_plane"}))
      ->capture_default_str();
  sub->callback([options, command] { *command = [options] { return run_analyze(*options); }; });
}

}  // namespace hexapod::cli
