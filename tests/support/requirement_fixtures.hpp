// Requirement pieces the analysis tests share: a test provenance and the DECam-sized box of the
// shipped requirements (configs/requirements/decam-rfi.yaml): +-5 mm lateral, +-10 mm focus,
// +-400 arcsec tip and tilt about the plane's point.
#pragma once

#include "hexapod/analysis/requirements.hpp"
#include "hexapod/core/units.hpp"

namespace hexapod::support {

inline Provenance assumed() { return {SourceKind::kAssumption, "test"}; }

inline RangeOfMotionRequirement decam_box() {
  constexpr double mm = units::kMm, arcsec = units::kArcsec;
  RangeOfMotionRequirement box{assumed(), {}};
  box.axes[0] = AxisRange{-5 * mm, 5 * mm};
  box.axes[1] = AxisRange{-5 * mm, 5 * mm};
  box.axes[2] = AxisRange{-10 * mm, 10 * mm};
  box.axes[3] = AxisRange{-400 * arcsec, 400 * arcsec};
  box.axes[4] = AxisRange{-400 * arcsec, 400 * arcsec};
  return box;
}

}  // namespace hexapod::support
