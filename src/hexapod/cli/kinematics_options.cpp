#include "hexapod/cli/kinematics_options.hpp"

#include <sstream>

#include "hexapod/analysis/errors.hpp"
#include "hexapod/analysis/placement_limits.hpp"
#include "hexapod/cli/design_options.hpp"
#include "hexapod/io/input_error.hpp"
#include "hexapod/io/quantity.hpp"
#include "hexapod/io/reading_units.hpp"

namespace hexapod::cli {

void add_limits_option(CLI::App& command, std::string& requirements_path) {
  command.add_option("--requirements", requirements_path,
                     "requirement set (YAML) whose stroke, joint cone and clearance limits the "
                     "pose is checked against: a warning per violated limit and exit status 1 "
                     "(not checked without this option)");
}

std::optional<io::KinematicsLimits> kinematics_limits(const std::string& path, const Design& design,
                                                      ReferencePoint about,
                                                      const Pose<double>& base_T_platform,
                                                      const Vec6<double>& displacement) {
  if (path.empty()) return std::nullopt;
  const LoadedRequirements req = load_requirements(path);
  try {
    const MotionLimits limits = placement_limits(design.geometry, req.requirements);
    return io::KinematicsLimits{
        req.origin, req.input,
        check_placement(design.geometry, limits, about, base_T_platform, displacement)};
  } catch (const DesignError& e) {
    throw io::InputError(req.origin + ": " + e.what());
  }
}

void add_six_values_option(CLI::App& command, const std::string& name,
                           std::vector<std::string>& values, const std::string& help) {
  command.add_option(name, values, help)->expected(1, kLegs)->allow_extra_args(false);
}

namespace {

Vec6<double> six_quantities(const std::string& option, const std::vector<std::string>& values,
                            io::Dimension dimension) {
  std::vector<std::string> items;
  for (const std::string& value : values) {
    std::stringstream in(value);
    for (std::string item; std::getline(in, item, ',');) items.push_back(item);
  }
  if (items.size() != kLegs) {
    std::string given;
    for (const std::string& value : values) given += (given.empty() ? "" : " ") + value;
    throw io::InputError(
        option + " " + given +
        ": expected 6 values with units (six arguments, or one comma-separated list; give "
        "CONFIG before this option), got " +
        std::to_string(items.size()));
  }
  Vec6<double> out;
  for (int i = 0; i < kLegs; ++i)
    out[i] = option_quantity(option + " (leg " + std::to_string(i + 1) + ")", items[i],
                             static_cast<int>(dimension));
  return out;
}

}  // namespace

Vec6<double> six_lengths(const std::string& option, const std::vector<std::string>& values) {
  return six_quantities(option, values, io::Dimension::kLength);
}

Vec6<double> six_readings(const std::string& option, const std::vector<std::string>& values,
                          const LegReadings& readings) {
  return six_quantities(option, values, io::reading_dimension(readings.unit));
}

int limits_status(const io::KinematicsContext& context) {
  return context.limits && !context.limits->check.pass() ? 1 : 0;
}

}  // namespace hexapod::cli
