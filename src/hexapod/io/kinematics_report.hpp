// The reports of `hexapod ik` and `hexapod fk` (analysis/reference_pose.hpp), as text and as
// JSON: translations in um, rotations in arcsec, leg lengths in mm and their changes in um; fk
// adds its Newton iterations and the largest leg residual in nm.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "hexapod/analysis/reference_pose.hpp"
#include "hexapod/core/design.hpp"
#include "hexapod/io/run_provenance.hpp"

namespace hexapod::io {

struct KinematicsContext {
  std::string design_origin;  // the design file, or "built-in default (...)"
  ReferencePoint about = ReferencePoint::kMotionPlate;
  RunProvenance provenance;  // the inputs read, the overrides, the command, version, revision
};

std::string ik_text(const Design& design, const LegLengthsForDisplacement& ik,
                    const KinematicsContext& context);
nlohmann::json ik_json(const Design& design, const LegLengthsForDisplacement& ik,
                       const KinematicsContext& context);

// @pre fk.fk.status == FkStatus::kConverged.
std::string fk_text(const Design& design, const DisplacementForLengths& fk,
                    const KinematicsContext& context);
nlohmann::json fk_json(const Design& design, const DisplacementForLengths& fk,
                       const KinematicsContext& context);

}  // namespace hexapod::io
