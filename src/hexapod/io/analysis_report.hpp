// The report of `hexapod analyze`: readable text tables, at most 100 columns wide (long lines
// wrapped onto indented ones: io/text_wrap.hpp), and the same content as JSON. Units are in every
// key or header: in the text lengths and angles in the unit that reads well (io/display_units.hpp;
// leg lengths in mm), in the JSON the documented fixed units (mm, um, deg, arcsec); forces per
// unit payload weight (F/w, positive = compression), Jacobians in the note's units (um/um,
// um/arcsec).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "hexapod/analysis/analysis.hpp"
#include "hexapod/analysis/requirements.hpp"
#include "hexapod/core/design.hpp"
#include "hexapod/io/run_provenance.hpp"

namespace hexapod::io {

struct ReportContext {
  std::string design_origin;  // the file it came from, or "built-in default (...)"
  std::string tolerance_source;
  RunProvenance provenance{};  // the inputs read, the overrides, the command, version, revision
};

// The tolerance source when no requirement set is given: the note's RFI (note_rfi_tolerances).
inline constexpr const char* kNoteToleranceSource =
    "RFI as quoted by the note (Section 4): x = y = +-25 um, z = +-5 um, theta_x = theta_y = "
    "+-1 arcsec";

// The tolerance source of a requirement set read from `origin`: "KIND, ORIGIN: BASIS", or "none in
// ORIGIN" when the set gives no tolerances.
std::string tolerance_source_text(const Requirements& requirements, const std::string& origin);

nlohmann::json analysis_json(const Design& design, const Analysis& analysis,
                             const ReportContext& context);

std::string analysis_text(const Design& design, const Analysis& analysis,
                          const ReportContext& context);

}  // namespace hexapod::io
