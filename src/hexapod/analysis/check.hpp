// Feasibility of a design against a requirement set (`hexapod check`; docs/check.md, "What each
// row computes"): one row per requirement with what is required, what the design achieves, the
// margin (positive = met, in the requirement's unit) and what drives it. The rows:
// resolution.<axis> (h_i = (sum_j |(J^-1)_ij|) S_L <= 2 half_width_i, note Eq. 11), load,
// range.<axis>, range.box, stroke, joint_angle, clearance, conditioning (over the range of
// motion), deflection.<axis>, correction.<axis> (Figure 8), focus_move.<axis> (Figure 9) and
// first_mode (Appendix C). Values are SI; each row names its display unit.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "hexapod/analysis/analysis.hpp"
#include "hexapod/analysis/elastic.hpp"
#include "hexapod/analysis/range_of_motion.hpp"
#include "hexapod/analysis/requirements.hpp"
#include "hexapod/core/design.hpp"

namespace hexapod {

enum class Sense { kAtMost, kAtLeast };

struct CheckRow {
  std::string id;           // "resolution.theta_x", "range.box", ...
  std::string requirement;  // in words
  Provenance provenance;
  Sense sense;
  double required;  // SI
  double achieved;  // SI
  double margin;    // SI, > 0 when met: required - achieved (at most), achieved - required
  bool pass;
  std::string unit;    // the display unit: "um", "arcsec", "mm", "deg", "N", "Hz", "" (a ratio)
  double unit_si;      // the display unit in SI (1e-6 for um)
  std::string driver;  // what drives the achieved value, in words
};

struct CheckOptions {
  RangeOptions range;
};

struct CheckResult {
  std::string design_name;
  std::string requirements_name;
  ReferencePoint plane;
  std::vector<CheckRow> rows;
  bool pass;
  Analysis nominal;
  std::optional<RangeOfMotionAnalysis> range;
  ElasticAnalysis elastic;
};

// Throws DesignError when a requirement needs design data that is missing (payload mass, legs,
// inertia) or the geometry is singular.
CheckResult run_check(const Design& design, const Requirements& requirements,
                      const CheckOptions& options = {});

// "x = +5.000 mm, theta_y = -400.0 arcsec" (only the nonzero axes; "the nominal pose" if none).
std::string describe_displacement(const Vec6<double>& displacement);

}  // namespace hexapod
