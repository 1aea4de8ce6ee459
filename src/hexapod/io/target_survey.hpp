// A laser-tracker survey (YAML; docs/formats.md, "Target survey (YAML)"): where the targets sit,
// for `hexapod calibrate --targets` and as `simulate-metrology` writes it (targets.yaml):
//
//   platform_targets:            # optional: t_j in the platform frame; without it, estimated
//     T1: [612.5 mm, 0 mm, 0 mm] # T1, T2, ... without gaps, each [x, y, z] lengths with units
//   base_targets:                # optional: c_m in the base frame, for the B columns of the data
//     B1: [786.5 mm, 0 mm, 0 mm]
//
// Read through io/yaml_document.hpp (a mapping of those keys only, every error at its file, line,
// column and key); SI units. Every error is an InputError.
#pragma once

#include <string>
#include <vector>

#include "hexapod/calibration/target_measurement.hpp"
#include "hexapod/io/target_csv.hpp"

namespace hexapod::io {

// At most kMaxTargets entries of each kind (io/input_limits.hpp); at least one of the two keys.
TargetSurvey read_survey_text(const std::string& text, const std::string& display_name);
TargetSurvey read_survey_file(const std::string& path);

// The survey as read_survey_text reads it back: each of `header_comments` as '#' lines, then the
// blocks it has, in mm with 9 decimals (1 pm).
std::string survey_yaml(const TargetSurvey& survey,
                        const std::vector<std::string>& header_comments);

// The survey (from the file `survey_name`, or none: empty) gives what the data needs: as many
// platform targets as the data sights, when it gives them, and exactly the base targets of the
// data. Throws InputError naming both files.
void check_survey_against(const TargetData& data, const TargetSurvey& survey,
                          const std::string& survey_name);

}  // namespace hexapod::io
