// hexapod ik [CONFIG]: leg lengths for a pose given about a reference point (note Eq. 3, 5-6).
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "hexapod/cli/commands.hpp"
#include "hexapod/cli/design_options.hpp"
#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/rotation.hpp"
#include "hexapod/core/units.hpp"
#include "hexapod/io/format.hpp"
#include "hexapod/io/quantity.hpp"

namespace hexapod::cli {
namespace {

struct IkOptions {
  DesignOptions design;
  std::string reference = "motion_plate";
  std::string x = "0 um", y = "0 um", z = "0 um";
  std::string rx = "0 arcsec", ry = "0 arcsec", rz = "0 arcsec";
  bool small_angle = false;
  bool json = false;
};

int run_ik(const IkOptions& o) {
  const LoadedDesign loaded = load_design(o.design);
  const Geometry<double>& g = loaded.design.geometry;
  constexpr int kLength = static_cast<int>(io::Dimension::kLength);
  constexpr int kAngle = static_cast<int>(io::Dimension::kAngle);
  const Vec3<double> dt(option_quantity("--x", o.x, kLength), option_quantity("--y", o.y, kLength),
                        option_quantity("--z", o.z, kLength));
  const Vec3<double> angles(option_quantity("--rx", o.rx, kAngle),
                            option_quantity("--ry", o.ry, kAngle),
                            option_quantity("--rz", o.rz, kAngle));
  const Mat3<double> rotation = o.small_angle
                                    ? tip_tilt_twist_small(angles.x(), angles.y(), angles.z())
                                    : tip_tilt_twist(angles.x(), angles.y(), angles.z());
  const Pose<double> pose = pose_about(g, g.reference(reference_point(o.reference)), dt, rotation);
  const Vec6<double> lengths = leg_lengths(g, pose);
  const Vec6<double> nominal = leg_lengths(g, g.base_T_platform_nominal);
  const std::string& reference = o.reference;
  if (o.json) {
    nlohmann::json out = {
        {"design", {{"name", loaded.design.name}, {"file", loaded.origin}}},
        {"reference", reference},
        {"rotation", o.small_angle ? "small-angle I + Mx tx + My ty + Mz tz (note Eq. 36)"
                                   : "exact Rx Ry Rz (note Eq. 33)"},
        {"translation_um", {dt.x() / units::kUm, dt.y() / units::kUm, dt.z() / units::kUm}},
        {"rotation_arcsec",
         {angles.x() / units::kArcsec, angles.y() / units::kArcsec, angles.z() / units::kArcsec}},
        {"leg_lengths_mm", nlohmann::json::array()},
        {"length_changes_um", nlohmann::json::array()}};
    for (int i = 0; i < kLegs; ++i) {
      out["leg_lengths_mm"].push_back(lengths[i] / units::kMm);
      out["length_changes_um"].push_back((lengths[i] - nominal[i]) / units::kUm);
    }
    std::cout << out.dump(2) << '\n';
    return 0;
  }
  std::cout << "hexapod ik: " << loaded.design.name << " (" << loaded.origin << ")\n"
            << "  pose about the " << reference << ": dx = " << io::fixed(dt.x() / units::kUm, 3)
            << " um, dy = " << io::fixed(dt.y() / units::kUm, 3)
            << " um, dz = " << io::fixed(dt.z() / units::kUm, 3)
            << " um; theta_x = " << io::fixed(angles.x() / units::kArcsec, 3)
            << " arcsec, theta_y = " << io::fixed(angles.y() / units::kArcsec, 3)
            << " arcsec, theta_z = " << io::fixed(angles.z() / units::kArcsec, 3) << " arcsec ("
            << (o.small_angle ? "small-angle rotation, note Eq. 36" : "exact Rx Ry Rz, note Eq. 33")
            << ")\n  " << io::pad_right("leg", 6) << io::pad_left("length [mm]", 14)
            << io::pad_left("change [um]", 14) << '\n';
  for (int i = 0; i < kLegs; ++i)
    std::cout << "  " << io::pad_right(std::to_string(i + 1), 6)
              << io::pad_left(io::fixed(lengths[i] / units::kMm, 6), 14)
              << io::pad_left(io::fixed((lengths[i] - nominal[i]) / units::kUm, 4), 14) << '\n';
  return 0;
}

}  // namespace

void setup_ik(CLI::App& app, Command* command) {
  auto options = std::make_shared<IkOptions>();
  CLI::App* sub = app.add_subcommand(
      "ik",
      "Inverse kinematics: the six leg lengths for a pose about a reference point.\n"
      "Example: hexapod ik --reference focal_plane --x 25um --rx 1arcsec");
  add_design_options(*sub, options->design);
  add_reference_option(*sub, options->reference);
  sub->add_option("--x", options->x, "translation along x, with unit (e.g. 25um)")
      ->capture_default_str();
  sub->add_option("--y", options->y, "translation along y, with unit")->capture_default_str();
  sub->add_option("--z", options->z, "translation along z, with unit")->capture_default_str();
  sub->add_option("--rx", options->rx, "tip: rotation about x, with unit (e.g. 1arcsec)")
      ->capture_default_str();
  sub->add_option("--ry", options->ry, "tilt: rotation about y, with unit")->capture_default_str();
  sub->add_option("--rz", options->rz, "twist: rotation about z, with unit")->capture_default_str();
  sub->add_flag("--small-angle", options->small_angle,
                "use the note's first-order rotation (Eq. 36) instead of the exact Rx Ry Rz");
  sub->add_flag("--json", options->json, "print JSON");
  sub->callback([options, command] { *command = [options] { return run_ik(*options); }; });
}

}  // namespace hexapod::cli
