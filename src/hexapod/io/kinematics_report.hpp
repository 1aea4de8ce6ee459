// The reports of `hexapod ik` and `hexapod fk` (analysis/reference_pose.hpp), as text and as
// JSON. Text in units that read well (io/display_units.hpp: um, mm or m; arcsec or deg): leg
// lengths in mm, their changes and the actuator readings (the design's offsets and gains) in one
// unit per column (readings that are not lengths in theirs: rev, count); fk adds its Newton
// iterations and the largest leg residual. With a requirement set's placement limits
// (analysis/placement_limits.hpp: stroke, joint cone, clearance) a "warning:" line per violated
// limit, or one line saying the pose is within them; with ik --step the step counts per leg and
// the pose error of the rounded move (analysis/whole_steps.hpp). The JSON keeps fixed units named
// in its keys (um, arcsec, mm; the readings' and gains' as io/reading_units.hpp names them;
// docs/formats.md, "ik and fk JSON").
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "hexapod/analysis/placement_limits.hpp"
#include "hexapod/analysis/reference_pose.hpp"
#include "hexapod/analysis/whole_steps.hpp"
#include "hexapod/core/design.hpp"
#include "hexapod/io/run_provenance.hpp"

namespace hexapod::io {

struct KinematicsLimits {
  std::string origin;  // the requirement set's file, or "built-in default (...)"
  InputRecord input;   // that file with its SHA-256, for the provenance
  PlacementCheck check;
};

struct KinematicsContext {
  std::string design_origin;  // the design file, or "built-in default (...)"
  ReferencePoint about = ReferencePoint::kMotionPlate;
  RunProvenance provenance{};  // the inputs read, the overrides, the command, version, revision
  std::optional<KinematicsLimits> limits;  // checked only when a requirement set was given
};

// With `steps` (ik --step) also each leg's step count, and the pose error the rounded move
// leaves: in the text a column and lines below the table, in the JSON `step_um`, `steps` and
// `rounded_pose_error_um_arcsec` (null when forward kinematics failed).
std::string ik_text(const Design& design, const LegLengthsForDisplacement& ik,
                    const KinematicsContext& context,
                    const std::optional<WholeSteps>& steps = std::nullopt);
nlohmann::json ik_json(const Design& design, const LegLengthsForDisplacement& ik,
                       const KinematicsContext& context,
                       const std::optional<WholeSteps>& steps = std::nullopt);

// @pre fk.fk.status == FkStatus::kConverged.
std::string fk_text(const Design& design, const DisplacementForLengths& fk,
                    const KinematicsContext& context);
nlohmann::json fk_json(const Design& design, const DisplacementForLengths& fk,
                       const KinematicsContext& context);

// "limits of FILE:", "checked: leg stroke, joint angle, leg clearance", then "within every one"
// or per violated limit "warning: leg stroke: leg 4 is 1.102462 m long, outside its stroke
// 667.2185 mm .. 697.2185 mm" (other legs out of stroke on the next line).
std::string placement_text(const KinematicsLimits& limits);

}  // namespace hexapod::io
