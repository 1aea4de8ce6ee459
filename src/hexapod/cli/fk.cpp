// hexapod fk [CONFIG]: the pose, about a reference point, that gives six leg lengths, length
// changes or actuator readings (Newton from the nominal pose: analysis/reference_pose.hpp),
// reported by io/kinematics_report.hpp; with --requirements FILE the pose is checked against its
// stroke, joint cone and clearance limits (exit status 1 when one is violated). A failure is
// reported, never a wrong pose.
#include <iostream>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "hexapod/analysis/reference_pose.hpp"
#include "hexapod/cli/commands.hpp"
#include "hexapod/cli/design_options.hpp"
#include "hexapod/cli/kinematics_options.hpp"
#include "hexapod/cli/run_record.hpp"
#include "hexapod/io/input_error.hpp"
#include "hexapod/io/kinematics_report.hpp"

namespace hexapod::cli {
namespace {

struct FkOptionsCli {
  DesignOptions design;
  std::string reference = "motion_plate";
  std::vector<std::string> lengths, changes, readings;
  std::string requirements;  // empty: no limits checked
  bool json = false;
};

int run_fk(const FkOptionsCli& o) {
  const LoadedDesign loaded = load_design(o.design);
  const int given = !o.lengths.empty() + !o.changes.empty() + !o.readings.empty();
  if (given != 1)
    throw io::InputError("fk: give exactly one of --lengths, --changes and --readings");
  const ReferencePoint about = reference_point(o.reference);
  const DisplacementForLengths fk =
      !o.lengths.empty()
          ? displacement_for_legs(loaded.design, about, six_lengths("--lengths", o.lengths),
                                  LegInput::kLengths)
      : !o.changes.empty()
          ? displacement_for_legs(loaded.design, about, six_lengths("--changes", o.changes),
                                  LegInput::kChanges)
          : displacement_for_legs(loaded.design, about,
                                  six_readings("--readings", o.readings, loaded.design.readings),
                                  LegInput::kReadings);
  if (fk.fk.status != FkStatus::kConverged)
    throw io::InputError(std::string("fk: no pose found for these leg lengths: ") +
                         fk_status_message(fk.fk.status) + " (after " +
                         std::to_string(fk.fk.iterations) + " iterations)");
  Vec6<double> displacement;
  displacement << fk.translation, fk.angles;
  std::optional<io::KinematicsLimits> limits =
      kinematics_limits(o.requirements, loaded.design, about, fk.fk.pose, displacement);
  std::vector<io::InputRecord> inputs = {loaded.input};
  if (limits) inputs.push_back(limits->input);
  const io::KinematicsContext context{loaded.origin, about, this_run(inputs, o.design.overrides),
                                      std::move(limits)};
  if (o.json)
    std::cout << io::fk_json(loaded.design, fk, context).dump(2) << '\n';
  else
    std::cout << io::fk_text(loaded.design, fk, context);
  return limits_status(context);
}

}  // namespace

void setup_fk(CLI::App& app, Command* command) {
  auto options = std::make_shared<FkOptionsCli>();
  CLI::App* sub = app.add_subcommand(
      "fk",
      "Forward kinematics: the pose about a reference point that gives six leg lengths, length "
      "changes or actuator readings (the design's reading offsets and gains); with "
      "--requirements, a warning per violated stroke, joint cone or clearance limit and exit "
      "status 1.\nExample: hexapod fk --reference focal_plane --changes 10um,0um,0um,0um,0um,0um");
  add_design_options(*sub, options->design);
  add_reference_option(*sub, options->reference);
  add_six_values_option(*sub, "--lengths", options->lengths,
                        "six absolute leg lengths with units (e.g. 682.2mm,... or six arguments)");
  add_six_values_option(*sub, "--changes", options->changes,
                        "six leg-length changes from the nominal pose with units (e.g. 10um,...)");
  add_six_values_option(*sub, "--readings", options->readings,
                        "six actuator readings with units, as the actuators report them: length "
                        "= offset + gain * reading (the design's readings block); in rev or "
                        "count when its readings.unit is (e.g. 12.5rev,...)");
  add_limits_option(*sub, options->requirements);
  sub->add_flag("--json", options->json, "print JSON");
  sub->callback([options, command] { *command = [options] { return run_fk(*options); }; });
}

}  // namespace hexapod::cli
