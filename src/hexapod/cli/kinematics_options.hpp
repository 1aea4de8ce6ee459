// What `hexapod ik` and `hexapod fk` share: --requirements FILE, whose placement limits (stroke,
// joint cone, clearance: analysis/placement_limits.hpp) the pose is checked against, only when
// given; and six leg values given as six arguments or one comma-separated list.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "hexapod/core/design.hpp"
#include "hexapod/io/kinematics_report.hpp"

namespace hexapod::cli {

void add_limits_option(CLI::App& command, std::string& requirements_path);

// The check of the pose against the limits of the requirement set at `path`; none when `path` is
// empty. Throws io::InputError (the file, or a requirement the design cannot resolve).
std::optional<io::KinematicsLimits> kinematics_limits(const std::string& path, const Design& design,
                                                      ReferencePoint about,
                                                      const Pose<double>& base_T_platform,
                                                      const Vec6<double>& displacement);

// "--lengths 682.2mm 682.3mm ..." or "--lengths 682.2mm,682.3mm,...": six values.
void add_six_values_option(CLI::App& command, const std::string& name,
                           std::vector<std::string>& values, const std::string& help);

// The six SI lengths of `values` (each with its unit); throws io::InputError naming the option
// and the leg.
Vec6<double> six_lengths(const std::string& option, const std::vector<std::string>& values);

// The same for six readings in the unit of `readings` (a design's): lengths, or "12.5 rev", "300
// count" (io/reading_units.hpp).
Vec6<double> six_readings(const std::string& option, const std::vector<std::string>& values,
                          const LegReadings& readings);

// 1 when the pose violates a limit, else 0.
int limits_status(const io::KinematicsContext& context);

}  // namespace hexapod::cli
