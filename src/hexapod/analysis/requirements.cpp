#include "hexapod/analysis/requirements.hpp"

#include <algorithm>

namespace hexapod {

const char* source_kind_name(SourceKind kind) {
  switch (kind) {
    case SourceKind::kRfi:
      return "RFI";
    case SourceKind::kSpec:
      return "spec";
    case SourceKind::kNote:
      return "note";
    case SourceKind::kAssumption:
      return "assumption";
  }
  return "";
}

AxisValues deflection_limits(const Requirements& r) {
  AxisValues limits;
  if (!r.deflection) return limits;
  for (int k = 0; k < 6; ++k) {
    limits[k] = r.deflection->limit[k];
    if (r.deflection->corrected && !limits[k] && r.range_of_motion && r.range_of_motion->axes[k]) {
      const AxisRange& range = *r.range_of_motion->axes[k];
      limits[k] = std::min(-range.min, range.max);
    }
  }
  return limits;
}

AxisValues focus_move_limits(const Requirements& r) {
  AxisValues limits;
  if (!r.focus_move) return limits;
  for (int k = 0; k < 6; ++k) {
    limits[k] = r.focus_move->limit[k];
    if (!limits[k] && r.tolerances) limits[k] = r.tolerances->half_width[k];
  }
  return limits;
}

}  // namespace hexapod
