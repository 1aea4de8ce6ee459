// Loading a requirement set (analysis/requirements.hpp) from YAML. The format, block by block:
// docs/formats.md, "Requirement files (YAML)".
//
// @throws io::InputError naming FILE:LINE:COLUMN and the key path
// ("FILE:LINE:COLUMN: key.path: message", io/yaml_document.hpp).
#pragma once

#include <string>

#include "hexapod/analysis/requirements.hpp"

namespace hexapod::io {

Requirements load_requirements_file(const std::string& path);

// The same for YAML text; `display_name` stands for the file in messages.
Requirements load_requirements_text(const std::string& yaml_text, const std::string& display_name);

}  // namespace hexapod::io
