// hexapod fk [CONFIG]: the pose, about a reference point, that gives six leg lengths (Newton from
// the nominal pose, core/forward_kinematics.hpp). A failure is reported, never a wrong pose.
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "hexapod/cli/commands.hpp"
#include "hexapod/cli/design_options.hpp"
#include "hexapod/core/forward_kinematics.hpp"
#include "hexapod/core/units.hpp"
#include "hexapod/io/format.hpp"
#include "hexapod/io/input_error.hpp"
#include "hexapod/io/quantity.hpp"

namespace hexapod::cli {
namespace {

struct FkOptionsCli {
  DesignOptions design;
  std::string reference = "motion_plate";
  std::string lengths;
  std::string changes;
  bool json = false;
};

// "682.2mm, 682.3 mm, ..." -> six SI lengths.
Vec6<double> six_lengths(const std::string& option, const std::string& text) {
  std::vector<std::string> items;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) items.push_back(item);
  if (items.size() != kLegs)
    throw io::InputError(option + " " + text + ": expected 6 comma-separated lengths, got " +
                         std::to_string(items.size()));
  Vec6<double> out;
  for (int i = 0; i < kLegs; ++i)
    out[i] = option_quantity(option + " (leg " + std::to_string(i + 1) + ")", items[i],
                             static_cast<int>(io::Dimension::kLength));
  return out;
}

int run_fk(const FkOptionsCli& o) {
  const LoadedDesign loaded = load_design(o.design);
  const Geometry<double>& g = loaded.design.geometry;
  if (o.lengths.empty() == o.changes.empty())
    throw io::InputError("fk: give exactly one of --lengths and --changes");
  const Vec6<double> nominal = leg_lengths(g, g.base_T_platform_nominal);
  const Vec6<double> target = o.lengths.empty()
                                  ? Vec6<double>(nominal + six_lengths("--changes", o.changes))
                                  : six_lengths("--lengths", o.lengths);
  const FkResult<double> fk = forward_kinematics(g, target, g.base_T_platform_nominal);
  if (fk.status != FkStatus::kConverged)
    throw io::InputError(std::string("fk: no pose found for these leg lengths: ") +
                         fk_status_message(fk.status) + " (after " + std::to_string(fk.iterations) +
                         " iterations)");
  Vec3<double> dt;
  Mat3<double> rotation;
  displacement_about(g, g.reference(reference_point(o.reference)), fk.pose, &dt, &rotation);
  const Vec3<double> angles = tip_tilt_twist_angles(rotation);
  const std::string& reference = o.reference;
  if (o.json) {
    nlohmann::json out = {
        {"design", {{"name", loaded.design.name}, {"file", loaded.origin}}},
        {"reference", reference},
        {"translation_um", {dt.x() / units::kUm, dt.y() / units::kUm, dt.z() / units::kUm}},
        {"rotation_arcsec",
         {angles.x() / units::kArcsec, angles.y() / units::kArcsec, angles.z() / units::kArcsec}},
        {"rotation_convention", "R = Rx(theta_x) Ry(theta_y) Rz(theta_z) (note Eq. 33)"},
        {"iterations", fk.iterations},
        {"max_residual_nm", fk.max_residual / 1e-9}};
    std::cout << out.dump(2) << '\n';
    return 0;
  }
  std::cout << "hexapod fk: " << loaded.design.name << " (" << loaded.origin << ")\n"
            << "  pose about the " << reference << " (R = Rx Ry Rz, note Eq. 33):\n";
  const char* names[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k)
    std::cout << "    d" << names[k] << " = " << io::pad_left(io::fixed(dt[k] / units::kUm, 4), 14)
              << " um\n";
  for (int k = 0; k < 3; ++k)
    std::cout << "    theta_" << names[k] << " = "
              << io::pad_left(io::fixed(angles[k] / units::kArcsec, 4), 10) << " arcsec\n";
  std::cout << "  converged in " << fk.iterations << " Newton iterations; largest leg residual "
            << io::fixed(fk.max_residual / 1e-9, 6) << " nm\n";
  return 0;
}

}  // namespace

void setup_fk(CLI::App& app, Command* command) {
  auto options = std::make_shared<FkOptionsCli>();
  CLI::App* sub = app.add_subcommand(
      "fk",
      "Forward kinematics: the pose about a reference point that gives six leg lengths.\n"
      "Example: hexapod fk --reference focal_plane --changes 10um,0um,0um,0um,0um,0um");
  add_design_options(*sub, options->design);
  add_reference_option(*sub, options->reference);
  sub->add_option("--lengths", options->lengths,
                  "six absolute leg lengths with units, comma-separated (e.g. 682.2mm,...)");
  sub->add_option("--changes", options->changes,
                  "six leg-length changes from the nominal pose with units (e.g. 10um,0um,...)");
  sub->add_flag("--json", options->json, "print JSON");
  sub->callback([options, command] { *command = [options] { return run_fk(*options); }; });
}

}  // namespace hexapod::cli
