// Whether a calibration's numbers are those of a machined hexapod measured as the data file says
// (docs/calibration.md, "Plausibility"). With L_i leg i's nominal length at the nominal pose:
//
// clang-format off
//   length bound_i     min(change_bound, kRelativeLengthBound L_i)        m
//   gain bound         kGainBound, of the nominal gain
//   residual bound     min_i length bound_i
//   implausible        the nominal residual: RMS over all legs (the poses through the fitted
//                      frames, when fitted) > residual bound
//                      a change: |p_fit - p_nominal| > length bound_i (joint coordinate, offset)
//                                |gain_fit / gain_nominal - 1| > gain bound
//   better reading     an alternative reading of the data (another pose convention) whose
//                      nominal residual RMS is < kConventionRatio times the data's as read (both
//                      without frames)
// clang-format on
//
// Machining and assembly put a joint within tenths of a millimetre and an actuator's zero within
// a millimetre or so: a change of centimetres says the nominal was not the hexapod measured, or
// the poses were read wrong. SI units; legs 0-based.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "hexapod/calibration/fit.hpp"
#include "hexapod/calibration/measurement.hpp"
#include "hexapod/core/design.hpp"

namespace hexapod {

inline constexpr double kDefaultChangeBound = 5e-3;   // m, a joint coordinate or an offset
inline constexpr double kRelativeLengthBound = 0.01;  // of the leg's nominal length
inline constexpr double kGainBound = 0.01;            // relative
// An alternative reading must bring the nominal residual below a tenth of the data's as read to
// be named: as-built errors and noise cannot explain a tenfold difference, a misread rotation can.
inline constexpr double kConventionRatio = 0.1;

struct ImplausibleChange {
  int leg = 0;        // 0-based
  int parameter = 0;  // LegParameter
  double change = 0;  // m; for the gain gain_fit / gain_nominal - 1
  double bound = 0;   // m, or relative for the gain
};

struct Plausibility {
  double change_bound = kDefaultChangeBound;  // m, as given
  std::array<double, kLegs> length_bound{};   // m, per leg
  double gain_bound = kGainBound;
  double residual_bound = 0;          // m
  double residual_rms = 0;            // m, the nominal model's over all legs, through the frames
  bool residual_implausible = false;  // residual_rms > residual_bound
  double as_read_rms = 0;             // m, the same without frames: the alternatives' reference
  std::vector<ImplausibleChange> changes;  // by leg, then LegParameter; free parameters only
  // m, the nominal residual RMS of each alternative reading of the data, in the order given.
  std::vector<double> alternative_rms;
  // The alternative with the smallest residual, if it is below kConventionRatio * as_read_rms.
  std::optional<int> better_alternative;
};

// sqrt(mean over the legs of the mean over the poses of e_ik^2) at the design's nominal
// parameters (calibration_run.hpp's e_ik), m. @throws std::invalid_argument for empty data.
double nominal_residual_rms(const Design& nominal, const std::vector<Measurement>& data);

// Leg `leg`'s (0-based) fitted parameters minus the nominal ones, LegParameter order: m, and the
// gain relative to the nominal gain, (g - g0) / g0.
std::array<double, kLegParameters> leg_parameter_changes(const Design& nominal,
                                                         const LegCalibration& fitted, int leg);

// The bounds of `nominal` for `change_bound` (m, > 0), the fit's changes against them, the
// nominal residual of `data` (the data fitted) and the alternatives' residuals.
// @throws std::invalid_argument unless change_bound is positive and finite, for empty data or an
// empty alternative.
Plausibility assess_plausibility(const Design& nominal, const Calibration& fit,
                                 const std::vector<Measurement>& data, double change_bound,
                                 const std::vector<std::vector<Measurement>>& alternatives);

}  // namespace hexapod
