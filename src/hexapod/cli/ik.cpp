// hexapod ik [CONFIG]: leg lengths and actuator readings for a pose given about a reference point
// (note Eq. 3, 5-6: analysis/reference_pose.hpp), reported by io/kinematics_report.hpp; with
// --requirements FILE the pose is checked against its stroke, joint cone and clearance limits
// (exit status 1 when one is violated); with --step S each leg's change in whole steps of S and
// the pose error the rounded move leaves (analysis/whole_steps.hpp).
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "hexapod/analysis/reference_pose.hpp"
#include "hexapod/analysis/whole_steps.hpp"
#include "hexapod/cli/commands.hpp"
#include "hexapod/cli/design_options.hpp"
#include "hexapod/cli/kinematics_options.hpp"
#include "hexapod/cli/run_record.hpp"
#include "hexapod/core/rotation.hpp"
#include "hexapod/io/input_error.hpp"
#include "hexapod/io/kinematics_report.hpp"
#include "hexapod/io/quantity.hpp"

namespace hexapod::cli {
namespace {

struct IkOptions {
  DesignOptions design;
  std::string reference = "motion_plate";
  std::string x = "0 um", y = "0 um", z = "0 um";
  std::string rx = "0 arcsec", ry = "0 arcsec", rz = "0 arcsec";
  bool small_angle = false;
  std::string euler;         // "PHI,THETA,GAMMA": the rotation as Euler angles (note Eq. 27)
  std::string requirements;  // empty: no limits checked
  std::string step;          // empty: the lengths are not rounded to whole steps
  bool json = false;
};

constexpr int kLength = static_cast<int>(io::Dimension::kLength);

// R = Rz(phi) Ry(theta) Rz(gamma) from "PHI,THETA,GAMMA", each with its unit.
Mat3<double> euler_rotation(const std::string& text) {
  const std::vector<double> e =
      comma_quantities("--euler", text, {"phi", "theta", "gamma"},
                       static_cast<int>(io::Dimension::kAngle), "0deg,30arcsec,90deg");
  return euler_zyz(e[0], e[1], e[2]);
}

WholeSteps rounded_to_steps(const std::string& text, const Geometry<double>& g,
                            ReferencePoint about, const LegLengthsForDisplacement& ik) {
  const double step = option_quantity("--step", text, kLength);
  try {
    return whole_steps(g, about, ik, step);
  } catch (const std::invalid_argument& e) {
    throw io::InputError("--step " + text + ": " + e.what());
  }
}

int run_ik(const IkOptions& o) {
  const LoadedDesign loaded = load_design(o.design);
  constexpr int kAngle = static_cast<int>(io::Dimension::kAngle);
  const Vec3<double> dt(option_quantity("--x", o.x, kLength), option_quantity("--y", o.y, kLength),
                        option_quantity("--z", o.z, kLength));
  const Vec3<double> angles = o.euler.empty() ? Vec3<double>(option_quantity("--rx", o.rx, kAngle),
                                                             option_quantity("--ry", o.ry, kAngle),
                                                             option_quantity("--rz", o.rz, kAngle))
                                              : tip_tilt_twist_angles(euler_rotation(o.euler));
  const ReferencePoint about = reference_point(o.reference);
  const LegLengthsForDisplacement ik =
      leg_lengths_for_displacement(loaded.design, about, dt, angles, o.small_angle);
  std::optional<WholeSteps> steps;
  if (!o.step.empty()) steps = rounded_to_steps(o.step, loaded.design.geometry, about, ik);
  Vec6<double> displacement;
  displacement << dt, angles;
  std::optional<io::KinematicsLimits> limits =
      kinematics_limits(o.requirements, loaded.design, about, ik.base_T_platform, displacement);
  std::vector<io::InputRecord> inputs = {loaded.input};
  if (limits) inputs.push_back(limits->input);
  const io::KinematicsContext context{loaded.origin, about, this_run(inputs, o.design.overrides),
                                      std::move(limits)};
  if (o.json)
    std::cout << io::ik_json(loaded.design, ik, context, steps).dump(2) << '\n';
  else
    std::cout << io::ik_text(loaded.design, ik, context, steps);
  return limits_status(context);
}

}  // namespace

void setup_ik(CLI::App& app, Command* command) {
  auto options = std::make_shared<IkOptions>();
  CLI::App* sub = app.add_subcommand(
      "ik",
      "Inverse kinematics: the six leg lengths, and the actuator readings (the design's reading "
      "offsets and gains), for a pose about a reference point; with --requirements, a warning per "
      "violated stroke, joint cone or clearance limit and exit status 1.\n"
      "Example: hexapod ik --reference focal_plane --x 25um --rx 1arcsec");
  add_design_options(*sub, options->design);
  add_reference_option(*sub, options->reference);
  sub->add_option("--x", options->x, "translation along x, with unit (e.g. 25um or '25 um')")
      ->capture_default_str();
  sub->add_option("--y", options->y, "translation along y, with unit")->capture_default_str();
  sub->add_option("--z", options->z, "translation along z, with unit")->capture_default_str();
  CLI::Option* rx =
      sub->add_option("--rx", options->rx, "tip: rotation about x, with unit (e.g. 1arcsec)")
          ->capture_default_str();
  CLI::Option* ry = sub->add_option("--ry", options->ry, "tilt: rotation about y, with unit")
                        ->capture_default_str();
  CLI::Option* rz = sub->add_option("--rz", options->rz, "twist: rotation about z, with unit")
                        ->capture_default_str();
  CLI::Option* small =
      sub->add_flag("--small-angle", options->small_angle,
                    "use the note's first-order rotation (Eq. 36) instead of the exact Rx Ry Rz");
  sub->add_option("--euler", options->euler,
                  "the rotation as Euler angles PHI,THETA,GAMMA with units, R = Rz(phi) Ry(theta) "
                  "Rz(gamma) (note Eq. 27; e.g. -90deg,1arcsec,90deg is --rx 1arcsec), instead "
                  "of --rx, --ry, --rz")
      ->excludes(rx)
      ->excludes(ry)
      ->excludes(rz)
      ->excludes(small);
  sub->add_option("--step", options->step,
                  "actuator step, with unit (e.g. 1um; 1 nm to 10 mm): each leg's change rounded "
                  "to the nearest whole step, the step counts and the pose error the rounded "
                  "move leaves");
  add_limits_option(*sub, options->requirements);
  sub->add_flag("--json", options->json, "print JSON");
  sub->callback([options, command] { *command = [options] { return run_ik(*options); }; });
}

}  // namespace hexapod::cli
