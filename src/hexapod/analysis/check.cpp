#include "hexapod/analysis/check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "hexapod/analysis/errors.hpp"
#include "hexapod/core/units.hpp"

namespace hexapod {
namespace {

struct DisplayUnit {
  const char* name;
  double si;
};

constexpr DisplayUnit kUm{"um", units::kUm};
constexpr DisplayUnit kMm{"mm", units::kMm};
constexpr DisplayUnit kArcsec{"arcsec", units::kArcsec};
constexpr DisplayUnit kDeg{"deg", units::kDeg};
constexpr DisplayUnit kNewton{"N", 1};
constexpr DisplayUnit kHz{"Hz", 1};
constexpr DisplayUnit kRatio{"", 1};

DisplayUnit fine_unit(int axis) { return axis < 3 ? kUm : kArcsec; }
DisplayUnit coarse_unit(int axis) { return axis < 3 ? kMm : kArcsec; }

std::string format(const char* spec, double value) {
  char text[64];
  std::snprintf(text, sizeof text, spec, value);
  return text;
}

// Rotations in arcsec, or in deg from kDegreesFrom on (0.36 deg reads better than 1296 arcsec).
constexpr double kDegreesFrom = 1000 * units::kArcsec;
std::string angle_text(double rad) {
  if (std::abs(rad) >= kDegreesFrom) return format("%+.4f", rad / units::kDeg) + " deg";
  return format("%+.1f", rad / units::kArcsec) + " arcsec";
}

std::string leg_name(int leg) { return "leg " + std::to_string(leg + 1); }

CheckRow make_row(std::string id, std::string requirement, const Provenance& provenance,
                  Sense sense, double required, double achieved, DisplayUnit unit,
                  std::string driver) {
  const double margin = sense == Sense::kAtMost ? required - achieved : achieved - required;
  return {std::move(id),    std::move(requirement),
          provenance,       sense,
          required,         achieved,
          margin,           margin >= 0,
          unit.name,        unit.si,
          std::move(driver)};
}

// " in the range of motion at x = ..." or " at the nominal pose".
std::string where(const std::optional<RangeOfMotionAnalysis>& range, const Vec6<double>& d) {
  if (!range) return " at the nominal pose";
  return " at " + describe_displacement(d);
}

void add_resolution_rows(const Requirements& req, const CheckResult& r,
                         std::vector<CheckRow>* rows) {
  if (!req.actuator || !req.actuator->step || !req.tolerances) return;
  const double step = *req.actuator->step;
  for (int k = 0; k < 6; ++k) {
    const std::optional<double>& half = req.tolerances->half_width[k];
    if (!half) continue;
    double h_per_step = r.nominal.steps.h_per_S_L[k];  // note units at the plane
    // In SI: translation m per m, rotation rad per m (the note's units divided by its factor).
    const double to_si = k < 3 ? 1.0 : units::kArcsec / units::kUm;
    h_per_step *= to_si;
    std::string driver = "h/S_L " + format("%.3f", r.nominal.steps.h_per_S_L[k]) +
                         (k < 3 ? "" : " arcsec/um") + " (Eq. 11)";
    if (r.range) {
      const MotionExtreme& worst = r.range->h_per_S_L[k];
      if (worst.value > h_per_step) {
        h_per_step = worst.value;
        driver = "h/S_L " + format("%.3f", worst.value / to_si) + (k < 3 ? "" : " arcsec/um") +
                 " (Eq. 11)" + where(r.range, worst.displacement);
      } else {
        driver += " at the nominal pose, the worst in the range";
      }
    }
    driver += "; allowed step " + format("%.2f", 2 * *half / h_per_step / units::kUm) + " um";
    rows->push_back(make_row("resolution." + std::string(kAxisNames[k]),
                             std::string("positioning resolution ") + kAxisNames[k] +
                                 " at S_L = " + format("%g", step / units::kUm) + " um",
                             req.tolerances->provenance, Sense::kAtMost, 2 * *half,
                             h_per_step * step, fine_unit(k), driver));
  }
}

void add_load_row(const Requirements& req, const CheckResult& r, double weight,
                  std::vector<CheckRow>* rows) {
  if (!req.actuator || !req.actuator->load_rating) return;
  double per_weight = r.nominal.forces.max_abs_per_weight;
  int leg = r.nominal.forces.worst_leg;
  std::string at = " at the nominal pose";
  if (r.range && r.range->force_per_weight.value > per_weight) {
    per_weight = r.range->force_per_weight.value;
    leg = r.range->force_per_weight.index;
    at = where(r.range, r.range->force_per_weight.displacement);
  }
  const std::string driver =
      leg_name(leg) + ", |F/w| " + format("%.4f", per_weight) + " over the orientation range" + at;
  rows->push_back(make_row("load", "actuator load", req.actuator->provenance, Sense::kAtMost,
                           *req.actuator->load_rating, weight * per_weight, kNewton, driver));
}

std::string scale_driver(const ScaleResult& s) {
  if (s.capped) return "nothing binds up to " + format("%g", s.scale) + " times the range";
  std::string text = motion_constraint_name(s.binding);
  if (s.leg >= 0) text += " (" + leg_name(s.leg) + ")";
  return text + " binds at " + describe_displacement(s.displacement);
}

void add_range_rows(const Requirements& req, const RangeOfMotionAnalysis& a,
                    std::vector<CheckRow>* rows) {
  const Provenance& p = req.range_of_motion->provenance;
  for (int k = 0; k < 6; ++k) {
    if (!a.axis_scale[k]) continue;
    const AxisRange& range = *a.box.axes[k];
    const std::string span = k < 3 ? format("%+.4g", range.min / units::kMm) + " to " +
                                         format("%+.4g", range.max / units::kMm) + " mm"
                                   : angle_text(range.min) + " to " + angle_text(range.max);
    rows->push_back(make_row("range." + std::string(kAxisNames[k]),
                             std::string("range of motion ") + kAxisNames[k] + " alone, " + span +
                                 " (largest scale that fits)",
                             p, Sense::kAtLeast, 1, a.axis_scale[k]->scale, kRatio,
                             scale_driver(*a.axis_scale[k])));
  }
  rows->push_back(make_row("range.box", "range of motion, all axes together (largest scale)", p,
                           Sense::kAtLeast, 1, a.box_scale.scale, kRatio,
                           scale_driver(a.box_scale)));
}

void add_stroke_row(const Requirements& req, const MotionLimits& limits,
                    const RangeOfMotionAnalysis& a, const Vec6<double>& nominal,
                    std::vector<CheckRow>* rows) {
  if (!req.stroke) return;
  // The side and leg with the least margin: required is that limit, achieved that extreme.
  double best = INFINITY, required = 0, achieved = 0;
  Sense sense = Sense::kAtMost;
  int leg = 0;
  Vec6<double> at = Vec6<double>::Zero();
  const bool relative = req.stroke->relative_to_nominal;
  for (int i = 0; i < kLegs; ++i) {
    const double base = relative ? nominal[i] : 0.0;
    const double up = (*limits.length_max)[i] - a.length_max[i].value;
    const double down = a.length_min[i].value - (*limits.length_min)[i];
    if (up < best) {
      best = up;
      sense = Sense::kAtMost;
      required = (*limits.length_max)[i] - base;
      achieved = a.length_max[i].value - base;
      leg = i;
      at = a.length_max[i].displacement;
    }
    if (down < best) {
      best = down;
      sense = Sense::kAtLeast;
      required = (*limits.length_min)[i] - base;
      achieved = a.length_min[i].value - base;
      leg = i;
      at = a.length_min[i].displacement;
    }
  }
  const std::string what = relative ? "leg length change from nominal" : "leg length";
  rows->push_back(make_row("stroke", what + " within the stroke", req.stroke->provenance, sense,
                           required, achieved, kMm,
                           leg_name(leg) + (sense == Sense::kAtMost ? " longest" : " shortest") +
                               " at " + describe_displacement(at)));
}

void add_motion_rows(const Requirements& req, const RangeOfMotionAnalysis& a,
                     std::vector<CheckRow>* rows) {
  if (req.joint_cone) {
    const std::string driver = std::string(a.joint_angle_on_platform ? "platform" : "base") +
                               " joint of " + leg_name(a.joint_angle.index) + " at " +
                               describe_displacement(a.joint_angle.displacement);
    rows->push_back(make_row(
        "joint_angle",
        std::string("joint angle from the joint axis (") +
            (req.joint_cone->axes == JointAxes::kNominalLeg ? "axes along the nominal legs"
                                                            : "axes along the plate normals") +
            ")",
        req.joint_cone->provenance, Sense::kAtMost, req.joint_cone->half_angle, a.joint_angle.value,
        kDeg, driver));
  }
  if (req.clearance) {
    const std::string driver = "legs " + std::to_string(a.gap.index + 1) + " and " +
                               std::to_string(a.gap_other_leg + 1) + " at " +
                               describe_displacement(a.gap.displacement);
    rows->push_back(make_row("clearance", "gap between leg surfaces", req.clearance->provenance,
                             Sense::kAtLeast, req.clearance->min_gap, a.gap.value, kMm, driver));
  }
}

void add_conditioning_row(const Requirements& req, const MotionLimits& limits, const CheckResult& r,
                          double nominal_condition, std::vector<CheckRow>* rows) {
  if (!req.conditioning) return;
  double condition = nominal_condition;
  Vec6<double> at = Vec6<double>::Zero();
  if (r.range && r.range->condition.value > condition) {
    condition = r.range->condition.value;
    at = r.range->condition.displacement;
  }
  const std::string driver =
      "rotations scaled by " + format("%.1f", limits.length_scale / units::kMm) + " mm" +
      (r.range ? " at " + describe_displacement(at) : " at the nominal pose");
  rows->push_back(make_row("conditioning", "Jacobian condition number at the plane",
                           req.conditioning->provenance, Sense::kAtMost,
                           req.conditioning->max_condition, condition, kRatio, driver));
}

std::string orientation_at(double theta, double gamma) {
  const double turn = 2 * units::kPi;
  const double gamma_wrapped = gamma - turn * std::floor(gamma / turn);  // [0, 360) deg
  return "theta " + format("%.1f", theta / units::kDeg) + " deg, gamma " +
         format("%.1f", gamma_wrapped / units::kDeg) + " deg";
}

void add_deflection_rows(const Requirements& req, const CheckResult& r,
                         std::vector<CheckRow>* rows) {
  if (!req.deflection) return;
  const DeflectionRequirement& d = *req.deflection;
  const DeflectionAnalysis& g = *r.elastic.gravity;
  for (int k = 0; k < 6; ++k) {
    std::optional<double> limit = d.limit[k];
    std::string what = "gravity deflection " + std::string(kAxisNames[k]) + " from alignment";
    if (d.corrected && !limit && req.range_of_motion && req.range_of_motion->axes[k]) {
      const AxisRange& range = *req.range_of_motion->axes[k];
      limit = std::min(-range.min, range.max);
      what += " (corrected: within the range of motion)";
    } else if (d.corrected && limit) {
      what += " (corrected: within the correction range)";
    }
    if (!limit) continue;
    const AxisExtremes<double>& e = g.from_alignment[k];
    const bool at_max = e.max.value >= -e.min.value;
    const OrientationExtremum<double>& worst = at_max ? e.max : e.min;
    const std::string driver =
        "leg compliance under " + format("%.0f", g.weight / units::kStandardGravity) +
        " kg, worst at " + orientation_at(worst.theta, worst.gamma) + " (Section 5)";
    rows->push_back(
        make_row((d.corrected ? "correction." : "deflection.") + std::string(kAxisNames[k]), what,
                 d.provenance, Sense::kAtMost, *limit, e.max_abs,
                 d.corrected ? coarse_unit(k) : fine_unit(k), driver));
  }
}

void add_focus_rows(const Requirements& req, const CheckResult& r, std::vector<CheckRow>* rows) {
  if (!req.focus_move) return;
  const FocusMoveRequirement& f = *req.focus_move;
  const DeflectionAnalysis& change = *r.elastic.focus_move;
  for (int k = 0; k < 6; ++k) {
    std::optional<double> limit = f.limit[k];
    Provenance provenance = f.provenance;
    if (!limit && req.tolerances && req.tolerances->half_width[k]) {
      limit = req.tolerances->half_width[k];
      provenance = req.tolerances->provenance;
    }
    if (!limit) continue;
    const AxisExtremes<double>& e = change.absolute[k];
    const OrientationExtremum<double>& worst = e.max.value >= -e.min.value ? e.max : e.min;
    rows->push_back(make_row("focus_move." + std::string(kAxisNames[k]),
                             "deflection change " + std::string(kAxisNames[k]) + " for a " +
                                 format("%g", f.distance / units::kMm) + " mm focus move",
                             provenance, Sense::kAtMost, *limit, e.max_abs, fine_unit(k),
                             "loads and lengths recomputed at the moved pose, worst at " +
                                 orientation_at(worst.theta, worst.gamma) + " (Figure 9)"));
  }
}

void add_mode_row(const Requirements& req, const CheckResult& r, std::vector<CheckRow>* rows) {
  if (!req.first_mode) return;
  const ModalAnalysis& m = *r.elastic.modal;
  rows->push_back(
      make_row("first_mode", "first eigenfrequency", req.first_mode->provenance, Sense::kAtLeast,
               req.first_mode->min_frequency, m.modes.frequencies_hz[0], kHz,
               m.descriptions[0].name + " (Appendix C; inertia " + m.inertia_source + ")"));
}

// What the elastic requirements need that the design does not give.
void require_elastic(const Requirements& req, const ElasticAnalysis& e) {
  const auto need = [&](bool wanted, bool present, const char* what) {
    if (wanted && !present)
      throw DesignError(
          std::string("the ") + what + " requirement needs " +
          (e.missing.empty() ? std::string("data the design lacks") : e.missing.front()) +
          " in the design");
  };
  need(req.deflection.has_value(), e.gravity.has_value(), "deflection");
  need(req.focus_move.has_value(), e.focus_move.has_value(), "focus_move");
  need(req.first_mode.has_value(), e.modal.has_value(), "first_mode");
}

}  // namespace

std::string describe_displacement(const Vec6<double>& d) {
  std::string text;
  for (int k = 0; k < 6; ++k) {
    if (d[k] == 0) continue;
    if (!text.empty()) text += ", ";
    text += std::string(kAxisNames[k]) + " = " +
            (k < 3 ? format("%+.3f", d[k] / units::kMm) + " mm" : angle_text(d[k]));
  }
  return text.empty() ? "the nominal pose" : text;
}

CheckResult run_check(const Design& design, const Requirements& req, const CheckOptions& options) {
  CheckResult r;
  r.design_name = design.name;
  r.requirements_name = req.name;
  r.plane = req.plane;

  AnalysisOptions analysis_options;
  analysis_options.orientations = req.orientations.range;
  analysis_options.tolerances.plane = req.plane;
  if (req.tolerances) analysis_options.tolerances.half_width = req.tolerances->half_width;
  r.nominal = analyze(design.geometry, analysis_options);

  const MotionLimits limits = motion_limits(design.geometry, req, design.payload.mass);
  const MotionEvaluator evaluator(design.geometry, req.plane, limits);
  const PoseEvaluation nominal_pose = evaluator.evaluate(Vec6<double>::Zero());
  if (req.range_of_motion)
    r.range = analyze_range_of_motion(evaluator, *req.range_of_motion, req.plane, options.range);

  if (req.deflection || req.focus_move || req.first_mode) {
    ElasticOptions elastic;
    elastic.orientations = req.orientations.range;
    elastic.plane = req.plane;
    if (req.focus_move) elastic.focus_move = req.focus_move->distance;
    if (req.deflection) {
      elastic.aligned_theta = req.deflection->aligned_theta;
      elastic.aligned_gamma = req.deflection->aligned_gamma;
    }
    r.elastic = analyze_elastic(design, elastic);
    require_elastic(req, r.elastic);
  }

  add_resolution_rows(req, r, &r.rows);
  add_load_row(req, r, limits.weight, &r.rows);
  if (r.range) {
    add_range_rows(req, *r.range, &r.rows);
    add_stroke_row(req, limits, *r.range, nominal_pose.leg_lengths, &r.rows);
    add_motion_rows(req, *r.range, &r.rows);
  }
  add_conditioning_row(req, limits, r, nominal_pose.condition, &r.rows);
  add_deflection_rows(req, r, &r.rows);
  add_focus_rows(req, r, &r.rows);
  add_mode_row(req, r, &r.rows);
  r.pass = std::all_of(r.rows.begin(), r.rows.end(), [](const CheckRow& row) { return row.pass; });
  for (const CheckRow& row : r.rows) {
    if (!std::isfinite(row.required) || !std::isfinite(row.achieved))
      throw DesignError("requirement " + row.id + " evaluated to a non-finite value");
  }
  return r;
}

}  // namespace hexapod
