// Loading a design from YAML into a Design, applying --set overrides first. The format, key by
// key: docs/formats.md, "Design files (YAML)", "Units" and "Overrides: --set KEY=VALUE".
//
// @throws io::InputError naming FILE:LINE:COLUMN and the key path
// ("FILE:LINE:COLUMN: key.path: message"), or the option ("--set TEXT: message") for a value that
// came from an override; a geometry that fails check_geometry is reported at `geometry`.
#pragma once

#include <string>
#include <vector>

#include "hexapod/core/design.hpp"
#include "hexapod/io/yaml_document.hpp"

namespace hexapod::io {

// What analyze and check say once about a joints design without reference_points
// (Design::reference_points_given false).
inline constexpr const char* kDefaultReferencePointsNote =
    "reference points: the design gives none, so the motion plate, the centre of mass and the "
    "focal plane are all the platform frame's origin";

// Splits "path=value" at the first '='. Throws InputError if there is no '=' or the path is empty.
Override parse_override(const std::string& text);

// Reads the design in the file at `path` (named as given in messages), applying `overrides` in
// order to the YAML tree before validation. Throws InputError.
Design load_design_file(const std::string& path, const std::vector<Override>& overrides = {});

// The same for YAML text; `display_name` stands for the file in messages.
Design load_design_text(const std::string& yaml_text, const std::string& display_name,
                        const std::vector<Override>& overrides = {});

// `yaml_text` with `overrides` applied, as YAML (its comments are kept only when there is no
// override): the text a derived design's file (optimize's design.yaml) starts from when the
// starting design was loaded with --set. Throws InputError as load_design_text.
std::string design_text_with_overrides(const std::string& yaml_text,
                                       const std::string& display_name,
                                       const std::vector<Override>& overrides);

}  // namespace hexapod::io
