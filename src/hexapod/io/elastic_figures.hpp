// The note's elastic figures as plot descriptions (io/plot.hpp), from analysis results (no I/O):
//   Figure 8: the focal-plane motions (dx, dy, dz [um], dtheta_x, dtheta_y, dtheta_z [arcsec])
//             from the elastic deformation of the legs as the telescope moves, over gamma for
//             theta = 0, 30, 45, 60, 90 deg; six panels.
//   Figure 9: the same for the change when the camera moves along its axis (default 10 mm).
//   Mode summary: the six vibration frequencies and each mode's kinetic-energy shares.
#pragma once

#include "hexapod/analysis/elastic.hpp"
#include "hexapod/io/figure_style.hpp"
#include "hexapod/io/plot.hpp"

namespace hexapod::io {

Figure figure_8(const DeflectionAnalysis& gravity, const FigureDesign& design);
Figure figure_9(const DeflectionAnalysis& focus_move, double distance_m,
                const FigureDesign& design);
Figure mode_summary(const ModalAnalysis& modal, const FigureDesign& design);

}  // namespace hexapod::io
