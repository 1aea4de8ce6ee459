// Loading a design-optimization problem (design/problem_spec.hpp) from YAML, with the starting
// design and the requirement set it names. The format, key by key, with its limits, defaults and
// what each constraint and metric needs: docs/formats.md, "Problem files (YAML)".
//
// Returns the problem with its design, requirement set and start. @throws io::InputError naming
// FILE:LINE:COLUMN and the key path ("FILE:LINE:COLUMN: key.path: message", io/yaml_document.hpp);
// an error inside the named design or requirement file is reported at the key that names it,
// followed by that file's own message.
#pragma once

#include <string>
#include <vector>

#include "hexapod/analysis/requirements.hpp"
#include "hexapod/core/design.hpp"
#include "hexapod/design/problem_spec.hpp"
#include "hexapod/io/run_provenance.hpp"
#include "hexapod/io/yaml_document.hpp"
#include "hexapod/solvers/solve.hpp"

namespace hexapod::io {

struct LoadedProblem {
  ProblemSpec spec;
  SolverOptions solver;       // from the solver block (solve.hpp's defaults when absent)
  Design design;              // the starting design (always with rings)
  Requirements requirements;  // the requirement set the constraints come from
  std::string path;           // the problem file as given (the display name for text)
  std::string design_path, requirements_path;  // as resolved against the problem's directory
  std::string design_text;                     // the starting design's file as read
  // Every file read, with its SHA-256: the problem (load_problem_file only), the design and the
  // requirement set.
  std::vector<InputRecord> inputs;
  std::vector<Override> design_overrides;  // --set KEY=VALUE on the starting design
  // values_from_rings(spec.parametrization, *design.rings): the start, with a free variable's
  // value moved onto its bound when it misses it by rounding only (kBoundRounding).
  std::vector<double> start_values;
};

// Relative to the larger of 1 and the bound's magnitude (SI).
inline constexpr double kBoundRounding = 1e-12;

// `design_overrides` apply to the starting design the problem names, as analyze's --set
// (io/design_loader.hpp); their errors name the option.
LoadedProblem load_problem_file(const std::string& path,
                                const std::vector<Override>& design_overrides = {});

// The same for YAML text; `display_name` stands for the file in messages, and the design and
// requirements paths are relative to `base_dir` ("" for the working directory).
LoadedProblem load_problem_text(const std::string& yaml_text, const std::string& display_name,
                                const std::string& base_dir,
                                const std::vector<Override>& design_overrides = {});

}  // namespace hexapod::io
