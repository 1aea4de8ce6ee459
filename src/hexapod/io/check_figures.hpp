// The figures of the `hexapod check` report, as plot Figures (io/plot.hpp):
//   check-legs    each leg's length change from nominal at every pose of the range of motion
//                 (corners, axis ends, Sobol sample, in that order), with the stroke limits
//   check-scales  the largest scale of each axis's range alone and of the combined box, against 1:
//                 one bar per slot, green when it fits (scale >= 1), red when not, grey and
//                 hatched for an axis without a required range (not evaluated)
#pragma once

#include <optional>

#include "hexapod/analysis/check.hpp"
#include "hexapod/analysis/range_of_motion.hpp"
#include "hexapod/io/figure_style.hpp"
#include "hexapod/io/plot.hpp"

namespace hexapod::io {

Figure check_legs_figure(const RangeOfMotionAnalysis& range,
                         const std::optional<StrokeRequirement>& stroke,
                         const FigureDesign& design);

Figure check_scales_figure(const RangeOfMotionAnalysis& range, const FigureDesign& design);

}  // namespace hexapod::io
