// Loading a design-optimization problem (design/problem_spec.hpp) from YAML, with the starting
// design and the requirement set it names, every message naming the place ("FILE:LINE:COLUMN:
// key.path: message", io/yaml_document.hpp). All errors are InputError.
//
//   name: "DECam: the smallest largest actuator load"   required, not empty
//   description: "..."                                   optional
//   design: ../configs/decam-configuration-2.yaml        required: the start, a ring design
//   requirements: ../configs/requirements/decam-rfi.yaml required
//                    (both relative to the problem file's directory, then normalized; an error in
//                    either file is reported at this key: "design: cannot load the design:
//                    FILE:LINE:COL: ...")
//   parametrization: symmetric          symmetric (default) | free (design/parametrization.hpp);
//                                       symmetric needs the design's rings in its pattern
//   variables:                          required, at least one, each once; the names of
//     motion_ring_radius: [450 mm, 700 mm]    design_variables(parametrization): [lower, upper],
//     motion_pair_half_angle: [2 deg, 30 deg] lower < upper, a length (m variables) or an angle
//     motion_ring_angles[3]: [100 deg, 140 deg]  (rad); free: ring angles 1-based. The design's
//                                       value must lie within the bounds (it is the start); the
//                                       radii and separations must stay positive. Every other
//                                       variable keeps the design's value.
//   objective:                          required, exactly one of
//     minimize: max_force_per_weight    a metric (metric_infos(): max_force_per_weight,
//     maximize: allowed_step            allowed_step, first_mode, stroke_use, isotropy_defect) or
//     maximize: [{metric: allowed_step, weight: 1}, {metric: first_mode, weight: 0.5}]
//                                       a weighted sum (weight > 0, default 1; each metric once);
//                                       a largest-value metric is only minimized, a lowest-value
//                                       one (allowed_step, first_mode) only maximized
//   constraints:                        optional list, each entry
//     - resolution                      a constraint family, once (resolution, load, stroke,
//                                       joint_angle, clearance, conditioning, first_mode), or
//     - {metric: max_force_per_weight, max: 0.45}   a metric bound (min and/or max, min <= max,
//                                       each metric once) in the metric's unit: a bare number for
//                                       a ratio, a length for allowed_step, a frequency for
//                                       first_mode
//   pareto:                             optional epsilon-constraint sweep of a metric other than
//     metric: first_mode                the objective's and the bounded ones, in its unit:
//     from: 20 Hz                       from != to,
//     to: 30 Hz
//     points: 6                         an integer >= 2
//   solver:                             optional; defaults as in solvers/solve.hpp
//     algorithm: slsqp                  ipopt (default) | slsqp | mma | cobyla | bobyqa (bounds
//                                       only: not with constraints, bounds or pareto) | isres
//     polish: slsqp                     only with isres: a local algorithm (default slsqp)
//     starts: 1                         integer >= 1 (isres: 1)
//     seed: 1                           integer >= 0
//     tolerance: 1e-8                   > 0
//     constraint_tolerance: 1e-6        > 0
//     max_evaluations: 2000             integer >= 1
//     threads: 0                        integer >= 0 (0: all cores)
//
// What each constraint family and metric needs (reported at its entry, naming the file it is
// missing from; each family's entry in design/term_families.hpp says it):
//   resolution    tolerances, actuator.step          load   actuator.load_rating, payload.mass
//   stroke        stroke, range_of_motion            joint_angle  joint_cone, range_of_motion
//   clearance     clearance, range_of_motion         conditioning  conditioning
//   first_mode    first_mode; payload.mass, payload.inertia (or cylinder), legs in the design
//   metrics: allowed_step tolerances; first_mode the design data above; stroke_use stroke,
//   range_of_motion; max_force_per_weight and isotropy_defect nothing.
#pragma once

#include <string>
#include <vector>

#include "hexapod/analysis/requirements.hpp"
#include "hexapod/core/design.hpp"
#include "hexapod/design/problem_spec.hpp"
#include "hexapod/solvers/solve.hpp"

namespace hexapod::io {

struct LoadedProblem {
  ProblemSpec spec;
  SolverOptions solver;       // from the solver block (solve.hpp's defaults when absent)
  Design design;              // the starting design (always with rings)
  Requirements requirements;  // the requirement set the constraints come from
  std::string path;           // the problem file as given (the display name for text)
  std::string design_path, requirements_path;  // as resolved against the problem's directory
  // values_from_rings(spec.parametrization, *design.rings): the start, with a free variable's
  // value moved onto its bound when it misses it by rounding only (kBoundRounding).
  std::vector<double> start_values;
};

// Relative to the larger of 1 and the bound's magnitude (SI).
inline constexpr double kBoundRounding = 1e-12;

LoadedProblem load_problem_file(const std::string& path);

// The same for YAML text; `display_name` stands for the file in messages, and the design and
// requirements paths are relative to `base_dir` ("" for the working directory).
LoadedProblem load_problem_text(const std::string& yaml_text, const std::string& display_name,
                                const std::string& base_dir);

}  // namespace hexapod::io
