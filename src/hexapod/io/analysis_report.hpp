// The report of `hexapod analyze`: a readable text table and the same content as JSON. Units are
// in every key or header: lengths in mm or um, angles in deg or arcsec, forces per unit payload
// weight (F/w, positive = compression), Jacobians in the note's units (um/um, um/arcsec).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "hexapod/analysis/analysis.hpp"
#include "hexapod/core/design.hpp"

namespace hexapod::io {

struct ReportContext {
  std::string design_origin;  // the file it came from, or "built-in default (...)"
  std::string tolerance_source;
};

nlohmann::json analysis_json(const Design& design, const Analysis& analysis,
                             const ReportContext& context);

std::string analysis_text(const Design& design, const Analysis& analysis,
                          const ReportContext& context);

}  // namespace hexapod::io
