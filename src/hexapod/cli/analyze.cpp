// hexapod analyze [CONFIG]: the note's analysis of a design (leg lengths, Jacobians at the motion
// plate and the focal plane, resolution, allowed steps, forces; and, when the design gives its
// payload and legs, the elastic deflection, focus-move change and vibration modes), as text or
// JSON; --out DIR also writes the report, the JSON, the CSV series and the figures (Figures 3, 4,
// 7, 8, 9 and a mode summary, rendered with gnuplot when it is installed).
#include <iostream>
#include <memory>

#include "hexapod/analysis/analysis.hpp"
#include "hexapod/analysis/elastic.hpp"
#include "hexapod/analysis/errors.hpp"
#include "hexapod/analysis/series.hpp"
#include "hexapod/cli/commands.hpp"
#include "hexapod/cli/design_options.hpp"
#include "hexapod/core/units.hpp"
#include "hexapod/io/analysis_report.hpp"
#include "hexapod/io/elastic_figures.hpp"
#include "hexapod/io/elastic_report.hpp"
#include "hexapod/io/force_figures.hpp"
#include "hexapod/io/input_error.hpp"
#include "hexapod/io/output_dir.hpp"
#include "hexapod/io/plot.hpp"
#include "hexapod/io/quantity.hpp"
#include "hexapod/io/series_csv.hpp"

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

constexpr const char* kToleranceSource =
    "RFI as quoted by the note (Section 4): x = y = +-25 um, z = +-5 um, theta_x = theta_y = "
    "+-1 arcsec";
constexpr double kSeriesStep = 1 * units::kDeg;  // gamma and delta0 steps of the CSV series

struct Results {
  Analysis analysis;
  ElasticAnalysis elastic;
};

Results compute(const LoadedDesign& loaded, const AnalysisOptions& analysis,
                const ElasticOptions& elastic) {
  try {
    return {analyze(loaded.design.geometry, analysis), analyze_elastic(loaded.design, elastic)};
  } catch (const DesignError& e) {
    throw io::InputError(loaded.origin + ": " + e.what());
  }
}

void write_out(const AnalyzeOptions& options, const LoadedDesign& loaded, const Results& r,
               const std::string& text, const std::string& json) {
  const Design& design = loaded.design;
  io::OutputDirectory dir(options.output.dir, options.output.force);
  dir.write("analysis.txt", text);
  dir.write("analysis.json", json);
  dir.write(
      "forces_vs_gamma.csv",
      io::force_series_csv(design, loaded.origin,
                           force_series(r.analysis.forces, note_series_thetas(), kSeriesStep)));
  dir.write("resolution_vs_delta0.csv",
            io::resolution_series_csv(
                design, loaded.origin, ReferencePoint::kFocalPlane,
                resolution_series(design.geometry, ReferencePoint::kFocalPlane, kSeriesStep)));
  const ElasticAnalysis& e = r.elastic;
  if (e.gravity)
    dir.write("deflection_vs_gamma.csv",
              io::deflection_series_csv(
                  design, loaded.origin,
                  "focal-plane motion from the elastic deformation of the legs under gravity "
                  "(note Figure 8)",
                  deflection_series(e.gravity->matrix, note_series_thetas(), kSeriesStep)));
  if (e.focus_move)
    dir.write("focus_move_vs_gamma.csv",
              io::deflection_series_csv(
                  design, loaded.origin,
                  "change of the focal-plane motion when the camera moves " + options.focus_move +
                      " along its axis (note Figure 9)",
                  deflection_series(e.focus_move->matrix, note_series_thetas(), kSeriesStep)));
  if (e.modal) dir.write("modes.csv", io::modes_csv(design, loaded.origin, *e.modal));

  if (io::gnuplot_available()) {
    const io::FigureDesign figure_design{design.name, loaded.origin};
    std::vector<io::Figure> figures = {io::figure_3(r.analysis.forces, figure_design),
                                       io::figure_4(r.analysis.forces, figure_design),
                                       io::figure_7(design.geometry, figure_design)};
    if (e.gravity) figures.push_back(io::figure_8(*e.gravity, figure_design));
    if (e.focus_move)
      figures.push_back(io::figure_9(*e.focus_move, e.focus_move_distance, figure_design));
    if (e.modal) figures.push_back(io::mode_summary(*e.modal, figure_design));
    for (const io::Figure& figure : figures) io::render_figure(figure, dir.staging_path());
  } else {
    std::cerr << "hexapod: gnuplot is not installed, so no figures were rendered; the CSV series "
                 "are written (install it with: apt-get install gnuplot-nox)\n";
  }
  dir.commit();
  std::cerr << "hexapod: wrote " << options.output.dir << "/\n";
}

int run_analyze(const AnalyzeOptions& options) {
  const LoadedDesign loaded = load_design(options.design);
  ElasticOptions elastic;
  elastic.focus_move =
      option_quantity("--focus-move", options.focus_move, static_cast<int>(io::Dimension::kLength));
  const std::size_t comma = options.aligned_at.find(',');
  if (comma == std::string::npos)
    throw io::InputError("--aligned-at " + options.aligned_at +
                         ": expected THETA,GAMMA with units, such as 30deg,0deg");
  constexpr int kAngle = static_cast<int>(io::Dimension::kAngle);
  elastic.aligned_theta =
      option_quantity("--aligned-at (theta)", options.aligned_at.substr(0, comma), kAngle);
  elastic.aligned_gamma =
      option_quantity("--aligned-at (gamma)", options.aligned_at.substr(comma + 1), kAngle);
  elastic.plane = reference_point(options.plane);
  AnalysisOptions analysis;
  std::string tolerance_source = kToleranceSource;
  if (!options.requirements.empty()) {
    // The requirement set's tolerances (at its plane) and orientation range replace the note's.
    const LoadedRequirements req = load_requirements(options.requirements);
    const Requirements& q = req.requirements;
    analysis.orientations = elastic.orientations = q.orientations.range;
    analysis.tolerances = Tolerances{q.plane, {}};
    tolerance_source = "none in " + req.origin;
    if (q.tolerances) {
      analysis.tolerances.half_width = q.tolerances->half_width;
      tolerance_source = std::string(source_kind_name(q.tolerances->provenance.kind)) + ", " +
                         req.origin + ": " + q.tolerances->provenance.basis;
    }
  }
  const Results r = compute(loaded, analysis, elastic);
  const io::ReportContext context{loaded.origin, tolerance_source};
  const std::string text =
      io::analysis_text(loaded.design, r.analysis, context) + io::elastic_text(r.elastic);
  nlohmann::json report = io::analysis_json(loaded.design, r.analysis, context);
  io::add_elastic_json(r.elastic, report);
  const std::string json = report.dump(2) + "\n";
  if (!options.output.dir.empty()) write_out(options, loaded, r, text, json);
  std::cout << (options.json ? json : text);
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
                  "take the tolerances (at the set's plane) and the telescope's orientation range "
                  "from this requirement set (YAML) instead of the note's RFI and its 0-90 deg");
  sub->add_option("--deflection-plane", options->plane,
                  "the plane whose deflection is reported: focal_plane, motion_plate or "
                  "centre_of_mass")
      ->check(CLI::IsMember({"motion_plate", "centre_of_mass", "focal_plane"}))
      ->capture_default_str();
  sub->callback([options, command] { *command = [options] { return run_analyze(*options); }; });
}

}  // namespace hexapod::cli
