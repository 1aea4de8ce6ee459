#include "cli/design_options.hpp"

#include <map>

#include "io/default_design.hpp"
#include "io/design_loader.hpp"
#include "io/input_error.hpp"
#include "io/quantity.hpp"

namespace hexapod::cli {

void add_design_options(CLI::App& command, DesignOptions& options) {
  command.add_option("CONFIG", options.config,
                     "design file (YAML); default: the built-in DECam configuration 2 of the note "
                     "(configs/decam-configuration-2.yaml)");
  command.add_option("--set", options.overrides,
                     "override a design value, e.g. --set geometry.plate_separation=460mm "
                     "(repeatable; [i] picks a list entry, 1-based)");
}

LoadedDesign load_design(const DesignOptions& options) {
  std::vector<io::Override> overrides;
  for (const std::string& text : options.overrides) overrides.push_back(io::parse_override(text));
  if (options.config.empty()) {
    return {io::load_design_text(io::kDefaultDesignText, io::kDefaultDesignName, overrides),
            std::string("built-in default (") + io::kDefaultDesignName + ")"};
  }
  return {io::load_design_file(options.config, overrides), options.config};
}

void add_reference_option(CLI::App& command, ReferencePoint& reference) {
  static const std::map<std::string, ReferencePoint> kNames = {
      {"motion_plate", ReferencePoint::kMotionPlate},
      {"centre_of_mass", ReferencePoint::kCentreOfMass},
      {"focal_plane", ReferencePoint::kFocalPlane}};
  command
      .add_option("--reference", reference,
                  "the point the pose is about: motion_plate, centre_of_mass or focal_plane")
      ->transform(CLI::CheckedTransformer(kNames, CLI::ignore_case))
      ->capture_default_str();
}

double option_quantity(const std::string& option, const std::string& text, int dimension) {
  try {
    return io::parse_quantity(text, static_cast<io::Dimension>(dimension));
  } catch (const io::QuantityError& e) {
    throw io::InputError(option + " " + text + ": " + e.what());
  }
}

}  // namespace hexapod::cli
