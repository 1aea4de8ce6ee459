#include "hexapod/io/reproduction_results.hpp"

#include <vector>

#include "hexapod/analysis/analysis.hpp"
#include "hexapod/analysis/elastic.hpp"
#include "hexapod/analysis/note_values.hpp"
#include "hexapod/io/elastic_figures.hpp"
#include "hexapod/io/force_figures.hpp"
#include "hexapod/io/plot.hpp"

namespace hexapod::io {
namespace {

std::vector<LabelledForces> variant_forces(const std::vector<note::Variant>& variants,
                                           const std::string& file_prefix) {
  std::vector<LabelledForces> forces;
  for (std::size_t k = 0; k < variants.size(); ++k) {
    const std::string file = file_prefix + std::to_string(k + 1) + ".yaml";
    forces.push_back({variants[k].label,
                      {variants[k].label, file},
                      analyze_forces(ring_geometry(variants[k].parameters), {})});
  }
  return forces;
}

}  // namespace

void write_reproduction_results(OutputDirectory& dir, const std::string& markdown) {
  dir.write("reproduction.md", markdown);
  const Design d1 = note::design(1), d2 = note::design(2);
  const FigureDesign f1{d1.name, "note Tables 1-2, Section 5"};
  const FigureDesign f2{d2.name, "note Tables 1-2, Section 5"};
  const ForceAnalysis forces1 = analyze_forces(d1.geometry, {});
  const ElasticAnalysis e1 = analyze_elastic(d1), e2 = analyze_elastic(d2);
  const std::vector<Figure> figures = {
      figure_3(forces1, f1),
      figure_4(forces1, f1),
      figure_5(variant_forces(note::table3_variants(), "configs/variations/figure-5.")),
      figure_6(variant_forces(note::table4_variants(), "configs/variations/figure-6.")),
      figure_7(d2.geometry, f2),
      figure_8(*e2.gravity, f2),
      figure_9(*e1.focus_move, e1.focus_move_distance, f1)};
  for (const Figure& figure : figures) render_figure(figure, dir.staging_path());
}

}  // namespace hexapod::io
