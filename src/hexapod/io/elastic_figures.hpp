// The note's elastic figures as plot descriptions (io/plot.hpp), from analysis results (no I/O):
//   Figure 8: the focal-plane motions (dx, dy, dz [um], dtheta_x, dtheta_y, dtheta_z [arcsec])
//             from the elastic deformation of the legs as the telescope moves, over gamma for
//             theta = 0, 30, 45, 60, 90 deg; six panels. Given the limits on the motion (a
//             tolerance, or what a check requires of the deflection), each axis with one shows it
//             as a band dx(aligned) +- limit: what is limited is the motion from the orientation
//             where the camera was aligned. A band far wider than the curves fills the panel.
//   Figure 9: the same for the change when the camera moves along its axis (default 10 mm).
//   Mode summary: the six vibration frequencies and each mode's kinetic-energy shares, as bars
//             grouped by mode (the modes are categories: nothing is joined across them).
#pragma once

#include <array>
#include <optional>
#include <string>

#include "hexapod/analysis/analysis.hpp"
#include "hexapod/analysis/check.hpp"
#include "hexapod/analysis/elastic.hpp"
#include "hexapod/io/figure_style.hpp"
#include "hexapod/io/plot.hpp"

namespace hexapod::io {

// Limits on the motion from the alignment orientation, |dx_k - dx_k(aligned)| <= axes[k] (m or
// rad), on the axes that have one.
struct DeflectionBands {
  ReferencePoint plane;  // where the limits apply; a figure of another plane draws none
  std::array<std::optional<double>, 6> axes;
  std::string description;  // what they are, in the footnote: "the tolerances (source: RFI)"
};

// The positioning tolerances as bands, `source` naming where they come from ("RFI").
DeflectionBands tolerance_bands(const Tolerances& tolerances, const std::string& source);

// The limits the check applied to the deflection (its deflection and correction rows), at the
// requirements' plane; nothing when it has no such row.
std::optional<DeflectionBands> check_deflection_bands(const CheckResult& result,
                                                      ReferencePoint plane);

Figure figure_8(const DeflectionAnalysis& gravity, const FigureDesign& design,
                const std::optional<DeflectionBands>& bands = std::nullopt);
Figure figure_9(const DeflectionAnalysis& focus_move, double distance_m,
                const FigureDesign& design);
Figure mode_summary(const ModalAnalysis& modal, const FigureDesign& design);

}  // namespace hexapod::io
