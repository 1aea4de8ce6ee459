#include "hexapod/cli/design_options.hpp"

#include <cctype>

#include "hexapod/io/builtin_inputs.hpp"
#include "hexapod/io/design_loader.hpp"
#include "hexapod/io/input_error.hpp"
#include "hexapod/io/input_file.hpp"
#include "hexapod/io/quantity.hpp"
#include "hexapod/io/requirements_loader.hpp"
#include "hexapod/io/yaml_document.hpp"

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
            std::string("built-in default (") + io::kDefaultDesignName + ")",
            io::kDefaultDesignText,
            io::built_in_input("design", io::kDefaultDesignName, io::kDefaultDesignText, "")};
  }
  // The bytes are hashed as read; the text a derived design starts from has LF line ends.
  const std::string bytes = io::read_input_bytes(options.config, io::TextFormat::kYaml);
  std::string text = io::input_text(bytes, options.config, io::TextFormat::kYaml);
  Design design = io::load_design_text(text, options.config, overrides);
  io::InputRecord input = io::file_input("design", options.config, bytes);
  return {std::move(design), options.config, std::move(text), std::move(input)};
}

void add_output_options(CLI::App& command, OutputOptions& options, const std::string& what) {
  command.add_option("--out", options.dir, "also write " + what + " to this new directory");
  command.add_flag("--force", options.force, "replace the --out directory if it exists");
}

LoadedRequirements load_requirements(const std::string& path) {
  if (path.empty())
    return {io::load_requirements_text(io::kDefaultRequirementsText, io::kDefaultRequirementsName),
            std::string("built-in default (") + io::kDefaultRequirementsName + ")",
            io::built_in_input("requirements", io::kDefaultRequirementsName,
                               io::kDefaultRequirementsText, "--requirements")};
  const std::string text = io::read_input_bytes(path, io::TextFormat::kYaml);
  return {io::load_requirements_text(text, path), path, io::file_input("requirements", path, text)};
}

void add_reference_option(CLI::App& command, std::string& reference_name) {
  command
      .add_option("--reference", reference_name,
                  "the point the pose is about: motion_plate, centre_of_mass or focal_plane")
      ->check(CLI::IsMember({"motion_plate", "centre_of_mass", "focal_plane"}))
      ->capture_default_str();
}

ReferencePoint reference_point(const std::string& name) {
  for (const ReferencePoint p :
       {ReferencePoint::kMotionPlate, ReferencePoint::kCentreOfMass, ReferencePoint::kFocalPlane})
    if (reference_point_name(p) == name) return p;
  throw io::InputError("--reference " + name + ": unknown reference point");
}

double option_quantity(const std::string& option, const std::string& text, int dimension) {
  try {
    return io::parse_quantity(text, static_cast<io::Dimension>(dimension));
  } catch (const io::QuantityError& e) {
    throw io::InputError(option + " " + text + ": " + e.what());
  }
}

std::vector<double> comma_quantities(const std::string& option, const std::string& text,
                                     const std::vector<std::string>& names, int dimension,
                                     const std::string& example) {
  std::vector<std::string> parts(1);
  for (const char c : text) {
    if (c == ',')
      parts.emplace_back();
    else
      parts.back().push_back(c);
  }
  if (parts.size() != names.size()) {
    std::string form;
    for (const std::string& name : names) {
      form += form.empty() ? "" : ",";
      for (const char c : name) form += static_cast<char>(std::toupper(c));
    }
    throw io::InputError(option + " " + text + ": expected " + form + " with units, such as " +
                         example);
  }
  std::vector<double> values;
  for (std::size_t k = 0; k < names.size(); ++k)
    values.push_back(option_quantity(option + " (" + names[k] + ")", parts[k], dimension));
  return values;
}

}  // namespace hexapod::cli
