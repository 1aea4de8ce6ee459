// What `hexapod calibrate` reports beyond the legs for laser-tracker data (the target bundle,
// calibration/target_bundle.hpp), after io/calibration_report.hpp's leg tables: per target its
// sightings, residual rms and max and the sightings the robust stage down-weights (from which
// pose), the targets that moved (down-weighted sightings), the estimated targets' positions with
// their 1 sigma, the tracker frame with its 1 sigma and what fixes it, the poses' 1 sigma at most,
// and the bundle's size and variance factor. As text at most 100 columns wide, and as JSON
// (docs/formats.md, "`hexapod calibrate --json`", the `targets` object):
//   {survey, target_noise, targets_estimated, platform_targets: [...], base_targets: [...],
//    moved_targets: [...], tracker_frame: {...}, poses: [...], unknowns, gauge, residuals,
//    variance_factor, robust_stage}
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "hexapod/calibration/target_bundle.hpp"
#include "hexapod/io/target_csv.hpp"

namespace hexapod::io {

struct TargetContext {
  std::string survey;        // the survey's file; empty: none (the targets estimated)
  std::string target_noise;  // as the user gave it: "10 um"
};

std::string target_text(const TargetData& data, const TargetBundle& bundle,
                        const TargetContext& context);

nlohmann::json target_json(const TargetData& data, const TargetBundle& bundle,
                           const TargetContext& context);

}  // namespace hexapod::io
