// The largest count a user may ask for, in a file or on the command line: one constant per count,
// used by the CLI option (CLI::Range) and by the loader of the file that gives the same count, so
// that neither accepts what the other refuses. Each bounds the work of one run to hours at most
// (a start, a sweep point or a planned pose costs about a second or less) and the memory to what a
// workstation has. docs/formats.md gives them.
#pragma once

namespace hexapod::io {

// Multistart starts: `optimize --starts`, `solver.starts` in a problem.
inline constexpr int kMaxStarts = 100000;
// Threads of a multistart: `optimize --threads`, `solver.threads` (0: all cores).
inline constexpr int kMaxThreads = 1024;
// Evaluations (Ipopt: iterations) per start: `solver.max_evaluations`.
inline constexpr int kMaxEvaluations = 1000000;
// Points of a Pareto sweep, one optimization each: `pareto.points`.
inline constexpr int kMaxParetoPoints = 1000;
// Sobol samples of the range-of-motion box: `check --samples`.
inline constexpr int kMaxSamples = 1000000;
// Measured or planned poses: `simulate-metrology --poses`, `plan-calibration --poses`, and the
// data rows of a metrology CSV (`calibrate` DATA and --validate, `simulate-metrology --at`).
inline constexpr int kMaxPoses = 100000;
// Laser-tracker targets of each kind, on the platform and on the base: `simulate-metrology
// --targets` and `--base-targets`, the columns of a target-form metrology CSV and the entries of a
// target survey (a tracker campaign sights a handful; each adds three columns to every row).
inline constexpr int kMaxTargets = 100;
// Candidate poses of a plan: `plan-calibration --candidates`.
inline constexpr int kMaxCandidates = 200000;

}  // namespace hexapod::io
