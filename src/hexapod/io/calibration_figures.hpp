// The figure of `hexapod calibrate --out` (io/calibration_results.hpp), residuals.png: the
// leg-length residuals e_ik (calibration/calibration_run.hpp), um, of the nominal model and of the
// calibrated one, in two columns:
//   top     e_ik against leg i's extension at pose k, the nominal model's length minus the nominal
//           length, o_i + g_i reading_ik - L_i(nominal pose) (mm, the design's offsets and gains):
//           one point per pose, one colour per leg, nothing joined;
//   bottom  the histogram of e_ik over every leg and pose (counts in bins of equal width).
#pragma once

#include <vector>

#include "hexapod/calibration/calibration_run.hpp"
#include "hexapod/core/design.hpp"
#include "hexapod/io/calibration_report.hpp"
#include "hexapod/io/metrology_csv.hpp"
#include "hexapod/io/plot.hpp"

namespace hexapod::io {

// The number of histogram bins for `count` values: Sturges' rule, 1 + log2(count), rounded up.
int histogram_bins(std::size_t count);

// Counts of `values` in `bins` bins of equal width over [min, max] as bars (x the bin centres);
// all values equal: one bin of width 1 about them. Throws std::invalid_argument on no values.
Curve histogram_curve(const std::vector<double>& values, int bins, std::string label,
                      std::string color);

Figure calibration_residual_figure(const Design& nominal, const MetrologyData& data,
                                   const CalibrationRun& run, const CalibrationContext& context);

}  // namespace hexapod::io
