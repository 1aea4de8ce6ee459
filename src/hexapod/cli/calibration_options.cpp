#include "hexapod/cli/calibration_options.hpp"

#include "hexapod/cli/design_options.hpp"
#include "hexapod/io/input_error.hpp"
#include "hexapod/io/quantity.hpp"
#include "hexapod/io/reading_units.hpp"

namespace hexapod::cli {
namespace {

// "3.offset" or "1.a_z": leg 1-6 and a parameter name.
void hold_parameter(const std::string& text, CalibrationOptions* options) {
  const std::size_t dot = text.find('.');
  const std::string leg = text.substr(0, dot);
  if (dot != std::string::npos && leg.size() == 1 && leg[0] >= '1' && leg[0] <= '6') {
    const std::string name = text.substr(dot + 1);
    for (int p = 0; p < kLegParameters; ++p) {
      if (name == leg_parameter_name(p)) {
        options->held[leg[0] - '1'][p] = true;
        return;
      }
    }
  }
  throw io::InputError("--hold " + text +
                       ": expected LEG.PARAMETER, LEG 1-6 and PARAMETER one of a_x, a_y, a_z, "
                       "b_x, b_y, b_z, offset, gain (e.g. --hold 3.offset)");
}

}  // namespace

void add_calibration_model_options(CLI::App& command, CalibrationModelOptions& options) {
  command.add_flag("--fit-gains", options.fit_gains, "fit each leg's reading gain too");
  command
      .add_option("--noise", options.noise,
                  "1 sigma of a leg-length residual (metrology and encoder)")
      ->capture_default_str();
  command
      .add_option("--joint-prior", options.joint_prior,
                  "1 sigma of each joint coordinate about nominal (0: no prior)")
      ->capture_default_str();
  command
      .add_option("--offset-prior", options.offset_prior,
                  "1 sigma of each offset about nominal (0: no prior)")
      ->capture_default_str();
  command
      .add_option("--gain-prior", options.gain_prior,
                  "1 sigma of each gain about nominal, relative to it: 100 ppm, 0.01 % or 1e-4 "
                  "(0: no prior)")
      ->capture_default_str();
  command.add_option("--hold", options.hold, "hold LEG.PARAMETER at nominal, e.g. 3.offset");
}

CalibrationOptions calibration_options(const CalibrationModelOptions& o) {
  constexpr int kLength = static_cast<int>(io::Dimension::kLength);
  constexpr int kNumber = static_cast<int>(io::Dimension::kDimensionless);
  CalibrationOptions options;
  options.fit_gains = o.fit_gains;
  options.reading_sigma = option_quantity("--noise", o.noise, kLength);
  options.joint_prior_sigma = option_quantity("--joint-prior", o.joint_prior, kLength);
  options.offset_prior_sigma = option_quantity("--offset-prior", o.offset_prior, kLength);
  options.gain_prior_sigma = option_quantity("--gain-prior", o.gain_prior, kNumber);
  for (const std::string& h : o.hold) hold_parameter(h, &options);
  return options;
}

CalibrationChecks calibration_checks(const std::string& plausible_change) {
  CalibrationChecks checks;
  checks.change_bound = option_quantity("--plausible-change", plausible_change,
                                        static_cast<int>(io::Dimension::kLength));
  if (!(checks.change_bound > 0))
    throw io::InputError("--plausible-change " + plausible_change + ": must be positive");
  return checks;
}

int calibration_exit_status(const CalibrationRun& run, bool accept_undetermined) {
  // A pose convention that fits far better means the data was read wrongly: not to be believed.
  const bool misread = run.plausibility.better_alternative.has_value();
  return run.converged && !misread && (accept_undetermined || !has_undetermined(run)) ? 0 : 1;
}

LoadedDesign load_truth(const std::string& path, const LoadedDesign& nominal) {
  LoadedDesign truth = load_design({path, {}});
  if (truth.design.readings.unit != nominal.design.readings.unit)
    throw io::InputError(path + ": its readings count " +
                         std::string(io::reading_unit_words(truth.design.readings.unit)) +
                         ", the design's (" + nominal.origin + ") " +
                         std::string(io::reading_unit_words(nominal.design.readings.unit)) +
                         ": the gains cannot be compared");
  truth.input.role = "truth";
  return truth;
}

std::string calibration_model_text(const CalibrationModelOptions& o) {
  return std::string("free: joints, offsets") + (o.fit_gains ? ", gains" : "") + "; noise " +
         o.noise + "; priors: joints " + o.joint_prior + ", offsets " + o.offset_prior +
         (o.fit_gains ? ", gains " + o.gain_prior : "") +
         (o.hold.empty() ? "" : "; held: " + std::to_string(o.hold.size()) + " parameters");
}

}  // namespace hexapod::cli
