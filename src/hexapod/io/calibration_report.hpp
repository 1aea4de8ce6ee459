// The report of `hexapod calibrate` (calibration/calibration_run.hpp): the warnings first
// (io/calibration_warnings.hpp: an implausible nominal residual or change, a better pose
// convention, undetermined directions), then per leg the residual RMS and max before and after,
// every free parameter's change from nominal and its 1-sigma (two tables, one unit per parameter
// column: um or mm; the gain's relative to the nominal gain, (g - g0) / g0, in ppm or %), the
// fitted frames, with --truth the errors against the truth (io/truth_report.hpp), the poses the
// robust loss down-weights and, with validation data, the leg residuals (RMS and max per leg and
// over all legs) and the pose error of both models at the focal plane (the platform frame's origin
// when the design gives no reference points), "n/a" where forward kinematics converged at no
// pose; as text at most 100 columns wide (lengths and angles in units that read well,
// io/display_columns.hpp), as JSON (lengths in mm, pose errors in um and arcsec, null where they
// cannot be computed, the gains in their unit named in the key: io/reading_units.hpp)
//   {design, data, poses, residual_rms_mm: {before, after}, noise, loss, converged, legs, frames,
//    base_joints_mm, platform_joints_mm, offsets_mm, gains (or gains_mm_per_rev,
//    gains_nm_per_count), gain_changes_ppm, sigma: {..., gains_ppm}, warnings, plausibility,
//    accepted_undetermined, undetermined, outliers, truth, validation: {data, residual_rms_mm:
//    {nominal, calibrated}, residual_max_mm: {nominal, calibrated}, legs, pose_error}}
// (docs/formats.md, "calibrate --json", key by key)
// (io/calibration_results.hpp writes them, with the figure of io/calibration_figures.hpp).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hexapod/calibration/calibration_run.hpp"
#include "hexapod/core/design.hpp"
#include "hexapod/io/calibration_warnings.hpp"
#include "hexapod/io/metrology_csv.hpp"
#include "hexapod/io/run_provenance.hpp"

namespace hexapod::io {

struct CalibrationContext {
  std::string design_origin;  // the design file, or "built-in default (...)"
  std::string model;          // the model options in words: "free: joints, offsets; noise ..."
  std::string noise;          // the 1-sigma noise as the user gave it: "1 um"
  Loss loss = Loss::kNone;
  std::string loss_scale;      // as the user gave it: "100 um"
  std::string validation;      // the validation data's file; empty: none
  RunProvenance provenance{};  // the inputs read, the overrides, the command, version, revision
  // Report the a priori sigmas (for the stated noise) instead of those scaled by the variance
  // factor.
  bool a_priori_sigmas = false;
  std::string plausible_change = "5 mm";  // the change bound as the user gave it
  bool accept_undetermined = false;       // --accept-undetermined
  std::string truth{};                    // the truth design's file; empty: none
};

// The 1-sigma of a leg's parameter as the report gives it: scaled by the variance factor unless
// context.a_priori_sigmas (calibration/calibration_run.hpp, reported_sigma).
double reported_sigma(const LegCalibration& leg, int parameter, const CalibrationContext& context);

// Why a leg's fit did not converge, in words; empty when it converged at once.
std::string fit_stop_text(const LegCalibration& leg);

// The warnings of the report (io/calibration_warnings.hpp) under the context's options.
std::vector<CalibrationWarning> calibration_report_warnings(const MetrologyData& data,
                                                            const CalibrationRun& run,
                                                            const CalibrationContext& context);

std::string calibration_text(const Design& nominal, const MetrologyData& data,
                             const CalibrationRun& run, const CalibrationContext& context);

nlohmann::json calibration_json(const Design& nominal, const MetrologyData& data,
                                const CalibrationRun& run, const CalibrationContext& context);

}  // namespace hexapod::io
