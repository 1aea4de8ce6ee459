// The note's force and resolution figures as plot descriptions (io/plot.hpp), built from
// analysis results (no I/O):
//   Figure 3: F/w at theta = 90 deg over gamma, the legs paired by their motion-ring joint as the
//             note pairs configuration 1's: (6, 1), (2, 3), (4, 5); legs 2, 4, 6 red, 1, 3, 5
//             black.
//   Figure 4: F/w of legs 1 and 6 over gamma for theta = 0, 30, 45, 60, 90 deg.
//   Figures 5 and 6: F/w of leg 1 over gamma, the same five theta, one panel per design (the
//             designs of Tables 3 and 4: configs/variations/figure-5.*.yaml, figure-6.*.yaml).
//   Figure 7: h_i / S_L at the focal plane over delta0 (Eqs. 1-2, 11), the joints turned about z.
// gamma every 1 deg in [0, 360] (361 points), delta0 every 1 deg in [0, 360) (360 points);
// F/w positive = compression; h_x, h_y, h_z in um per um of leg step, h_theta in arcsec per um.
// The theta curves are coloured as the note's: light blue, blue, green, red, black.
#pragma once

#include <string>
#include <vector>

#include "hexapod/analysis/analysis.hpp"
#include "hexapod/io/figure_style.hpp"
#include "hexapod/io/plot.hpp"

namespace hexapod::io {

// One panel of Figure 5 or 6.
struct LabelledForces {
  std::string label;  // the panel title: "5.1: B = 0 mm"
  FigureDesign design;
  ForceAnalysis forces;
};

Figure figure_3(const ForceAnalysis& forces, const FigureDesign& design);
Figure figure_4(const ForceAnalysis& forces, const FigureDesign& design);
Figure figure_5(const std::vector<LabelledForces>& designs);  // Table 3's designs
Figure figure_6(const std::vector<LabelledForces>& designs);  // Table 4's designs
// Throws DesignError if the Jacobian at some delta0 is singular.
Figure figure_7(const Geometry<double>& geometry, const FigureDesign& design);

}  // namespace hexapod::io
