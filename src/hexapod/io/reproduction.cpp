#include "hexapod/io/reproduction.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "hexapod/analysis/analysis.hpp"
#include "hexapod/analysis/elastic.hpp"
#include "hexapod/analysis/note_method.hpp"
#include "hexapod/analysis/note_values.hpp"
#include "hexapod/analysis/series.hpp"
#include "hexapod/core/compliance.hpp"
#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/resolution.hpp"
#include "hexapod/core/units.hpp"
#include "hexapod/io/format.hpp"
#include "hexapod/io/markdown_width.hpp"
#include "hexapod/io/reproduction_steps.hpp"
#include "hexapod/io/text_wrap.hpp"

namespace hexapod::io {
namespace {

// The tolerances the tests hold the printed tables to: matrices to 0.002 (the note
// prints three decimals; 0.002 allows rounding plus a unit in the last place), vectors to 0.02
// (printed with two decimals).
constexpr double kMatrixTolerance = 0.002;
constexpr double kVectorTolerance = 0.02;

std::string signed_fixed(double v, int decimals) {
  const std::string text = fixed(v, decimals);
  return text[0] == '-' || text.find_first_not_of("0.") == std::string::npos ? text : "+" + text;
}

bool is_exception(const char* equation, int row, int col) {
  for (const note::Exception& e : note::finite_motion_exceptions())
    if (std::string(e.equation) == equation && e.row == row && e.col == col) return true;
  return false;
}

struct Computed {
  Mat6<double> ours;
  Mat6<double> note_method;
};

Computed compute(const note::Matrix& m) {
  const Geometry<double> g = ring_geometry(note::configuration(m.configuration));
  const PlaneAnalysis plane = analyze_plane(g, m.plane);
  const Mat6<double> fd = finite_motion_jacobian(g, m.plane);
  if (m.is_inverse) return {plane.inverse, fd.inverse()};
  return {plane.jacobian, fd};
}

void matrix_section(std::ostringstream& out, const note::Matrix& m) {
  const Computed c = compute(m);
  out << "### " << m.equation << ": configuration " << m.configuration << ", "
      << (m.is_inverse ? "inverse Jacobian" : "Jacobian") << " at the "
      << reference_point_words(m.plane) << "\n\n"
      << (m.is_inverse ? "dx, dy, dz [um] and dθ [arcsec] per dL [um]; rows axes, columns legs."
                       : "dL [um] per dx, dy, dz [um] and dθ [arcsec]; rows legs, columns axes.")
      << " Each cell: note / ours.\n\n|   |";
  for (int j = 0; j < 6; ++j)
    out << ' '
        << (m.is_inverse ? std::string("L").append(std::to_string(j + 1))
                         : std::string(kAxisSymbols[j]))
        << " |";
  out << "\n|---|";
  for (int j = 0; j < 6; ++j) out << "---|";
  out << '\n';
  double worst = 0, worst_method = 0;
  int worst_i = 0, worst_j = 0;
  std::ostringstream exceptions, missing;
  for (int i = 0; i < 6; ++i) {
    out << "| "
        << (m.is_inverse ? std::string(kAxisSymbols[i])
                         : std::string("leg ").append(std::to_string(i + 1)))
        << " |";
    for (int j = 0; j < 6; ++j) {
      if (!m.legible[i][j]) {
        out << " (missing) / " << fixed(c.ours(i, j), 4) << " |";
        missing << "Row " << i + 1 << ", column " << j + 1
                << " is not printed in our copy of the note (the row has five numbers); ours is "
                << fixed(c.ours(i, j), 4) << ", minus its mirror neighbour as symmetry requires.\n";
        continue;
      }
      const double d = c.ours(i, j) - m.printed[i][j];
      const double d_method = c.note_method(i, j) - m.printed[i][j];
      worst_method = std::max(worst_method, std::abs(d_method));
      if (std::abs(d) > worst) {
        worst = std::abs(d);
        worst_i = i;
        worst_j = j;
      }
      const bool over = std::abs(d) > kMatrixTolerance;
      out << ' ' << fixed(m.printed[i][j], 3) << " / " << fixed(c.ours(i, j), 4)
          << (over ? " ¹" : "") << " |";
      if (over) {
        exceptions << "- row " << i + 1 << ", column " << j + 1 << ": note "
                   << fixed(m.printed[i][j], 3) << ", ours " << fixed(c.ours(i, j), 4) << " (Δ "
                   << signed_fixed(d, 4) << "); the note's method gives "
                   << fixed(c.note_method(i, j), 4) << " (Δ " << signed_fixed(d_method, 4) << ")"
                   << (is_exception(m.equation, i, j) ? "" : " (NOT in the documented list)")
                   << ".\n";
      }
    }
    out << '\n';
  }
  out << "\nLargest |ours − note| = " << fixed(worst, 4) << " (row " << worst_i + 1 << ", column "
      << worst_j + 1 << "); largest |note's method − note| = " << fixed(worst_method, 4) << ".\n";
  if (!missing.str().empty()) out << '\n' << missing.str();
  const std::string listed = exceptions.str();
  if (!listed.empty())
    out << "\n¹ Beyond " << fixed(kMatrixTolerance, 3)
        << ", and reproduced by the note's finite motions:\n\n"
        << listed;
  out << '\n';
}

void vector_section(std::ostringstream& out) {
  out << "## Resolution: Eqs. 10, 11, 14, 15, 18, 19 and Table 5\n\n"
      << "σ_i/σ_L = √(Σ_j D_ij²) and h_i/S_L = Σ_j |D_ij| with D the inverse Jacobian (um/um, "
         "arcsec/um). Tolerance "
      << fixed(kVectorTolerance, 2) << " (printed with two decimals).\n\n"
      << "| source | configuration | plane | quantity | x | y | z | θx | θy | θz | "
         "largest \\|Δ\\| |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const note::Vector& v : note::vectors()) {
    const Geometry<double> g = ring_geometry(note::configuration(v.configuration));
    const PlaneAnalysis plane = analyze_plane(g, v.plane);
    const bool sigma = v.kind == note::VectorKind::kSigma;
    const Vec6<double> ours = sigma ? plane.sigma_per_sigma_L : plane.h_per_S_L;
    out << "| " << v.equation << " | " << v.configuration << " | " << reference_point_words(v.plane)
        << " | " << (sigma ? "σ/σ_L" : "h/S_L") << " |";
    double worst = 0;
    bool any = false;
    for (int k = 0; k < 6; ++k) {
      if (!v.legible[k]) {
        out << " (garbled) / " << fixed(ours[k], 4) << " |";
        continue;
      }
      any = true;
      worst = std::max(worst, std::abs(ours[k] - v.printed[k]));
      out << ' ' << fixed(v.printed[k], 2) << " / " << fixed(ours[k], 4) << " |";
    }
    out << ' ' << (any ? fixed(worst, 4) : "—") << " |\n";
  }
  const Geometry<double> g1 = ring_geometry(note::configuration(1));
  const Mat6<double> fd_inverse =
      finite_motion_jacobian(g1, ReferencePoint::kMotionPlate).inverse();
  out << "\nEach cell: note / ours. Table 5's h rows for configuration 2 are garbled in our copy "
         "of the note; they repeat Eqs. 15 and 19. The largest difference, h_y/S_L of "
         "configuration 1 (Eq. 11 and Table 5: note 2.10, ours "
      << fixed(analyze_plane(g1, ReferencePoint::kMotionPlate).h_per_S_L[1], 4)
      << "), is not the finite-motion error: the note's own method gives "
      << fixed(h_per_S_L(fd_inverse)[1], 4)
      << " too. The absolute sum of the printed Eq. 9 row (with its missing entry taken as "
         "−0.260) is 2.08: the printed 2.10 is a slip in the note.\n\n";
}

void forces_section(std::ostringstream& out) {
  out << "## Forces: Section 3 and Appendix B\n\n"
      << "F/w = −J_cm^−T [g; 0] over the telescope orientations θ = 0..90°, γ = 0..360°; our "
         "maximum is the exact closed form, not a sweep.\n\n"
      << "| quantity | note | ours | where (ours) |\n|---|---|---|---|\n";
  for (const int c : {1, 2}) {
    const Analysis a = analyze(ring_geometry(note::configuration(c)));
    const LegForceExtremum& w = a.forces.by_leg[a.forces.worst_leg];
    const double zenith_min = a.forces.zenith_per_weight.minCoeff();
    const double zenith_max = a.forces.zenith_per_weight.maxCoeff();
    out << "| vertical camera (zenith) F/w, configuration " << c << " | "
        << fixed(c == 1 ? note::kZenithForceConfiguration1 : note::kZenithForceConfiguration2, 3)
        << " | " << fixed(zenith_min, 4)
        << (zenith_max - zenith_min > 5e-5 ? " .. " + fixed(zenith_max, 4) : "")
        << " | all six legs, compression |\n";
    out << "| maximum \\|F/w\\|, configuration " << c << " | "
        << (c == 1 ? "about " + fixed(note::kMaxForcePerWeight, 1) + " (Figure 4)"
                   : std::string("\"very little change\" (Figure 6.1)"))
        << " | " << fixed(a.forces.max_abs_per_weight, 4) << " | leg " << a.forces.worst_leg + 1
        << ", " << (w.compression ? "compression" : "tension")
        << ", θ = " << fixed(w.theta / units::kDeg, 2) << "° |\n";
    double on_curves = 0;
    for (const ForceSeriesPoint& p : force_series(a.forces, note_series_thetas(), units::kDeg))
      on_curves = std::max(on_curves, p.per_weight.cwiseAbs().maxCoeff());
    out << "| largest \\|F/w\\| on the note's five curves, configuration " << c << " | | "
        << fixed(on_curves, 4) << " | |\n";
  }
  out << "| rule of thumb: maximum force / camera weight | about 2/3 | see Tables 3 and 4 "
         "below | |\n\n"
      << "The note reads its maximum off curves at θ = 0, 30, 45, 60 and 90° (ours on them: γ "
         "every 1°); the exact maximum "
         "lies between them (θ ≈ 67°), and is 0.60 as the note says. The vertical forces are "
         "the z row of the inverse Jacobian (Eq. 44), so they equal the printed z rows of "
         "Eqs. 9 and 13 to their rounding; all six legs carry the same load because the "
         "designs are three-fold symmetric.\n\n";
}

// Tables 3 and 4 (Figures 5 and 6): every variant's figures of merit, and the note's "about 2/3"
// against the largest of them.
void variants_section(std::ostringstream& out) {
  out << "## The design variants: Tables 3 and 4\n\n"
      << "The note draws leg 1 for each variant (Figures 5 and 6) and concludes that the forces "
         "change little; here every variant's figures: the largest |F/w| over the orientations "
         "(exact) and where, the zenith F/w, the mean leg length, and h/S_L for x and θx at the "
         "focal plane.\n\n"
      << "| variant | max \\|F/w\\| | leg, sense | at θ, γ | zenith F/w | mean L [mm] | "
         "h_x/S_L | h_θx/S_L [arcsec/um] |\n|---|---|---|---|---|---|---|---|\n";
  double largest = 0;
  std::string largest_label;
  for (const std::vector<note::Variant>& table : {note::table3_variants(), note::table4_variants()})
    for (const note::Variant& v : table) {
      const Analysis a = analyze(ring_geometry(v.parameters));
      const LegForceExtremum& w = a.forces.by_leg[a.forces.worst_leg];
      if (a.forces.max_abs_per_weight > largest)
        largest = a.forces.max_abs_per_weight, largest_label = v.label;
      out << "| " << v.label << " | " << fixed(a.forces.max_abs_per_weight, 4) << " | "
          << a.forces.worst_leg + 1 << ", " << (w.compression ? "compression" : "tension") << " | "
          << fixed(w.theta / units::kDeg, 1) << "°, " << turn_degrees_text(w.gamma, 1) << "° | "
          << fixed(a.forces.zenith_per_weight.mean(), 4) << " | "
          << fixed(a.leg_lengths.mean() / units::kMm, 1) << " | "
          << fixed(a.focal_plane.h_per_S_L[0], 3) << " | " << fixed(a.focal_plane.h_per_S_L[3], 3)
          << " |\n";
    }
  const double nominal_1 = analyze(ring_geometry(note::configuration(1))).forces.max_abs_per_weight;
  const double nominal_2 = analyze(ring_geometry(note::configuration(2))).forces.max_abs_per_weight;
  out << "\nThe largest |F/w| over the twelve variants is " << fixed(largest, 4) << " ("
      << largest_label << "): the note's \"about 2/3 of the camera weight\" is the worst variant; "
      << "the two nominal designs stay below it (" << fixed(nominal_1, 4) << " and "
      << fixed(nominal_2, 4)
      << "). Raising the centre of mass (B) raises the largest force and the lateral h, and "
         "leaves the zenith forces and the tip/tilt h alone; closer joint planes (A, A') raise "
         "the zenith forces and every h and shorten the legs.\n\n";
}

void steps_section(std::ostringstream& out) {
  const Analysis a = analyze(ring_geometry(note::configuration(2)));
  const StepAnalysis& s = a.steps;
  out << "## Step sizes after Eq. 19\n\n"
      << "Configuration 2, tolerances at the focal plane from the RFI as the note quotes them; "
         "allowed step = full tolerance width / (h/S_L).\n\n"
      << "| axis | tolerance | h/S_L (ours) | note | ours |\n|---|---|---|---|---|\n";
  const char* note_text[6] = {"16 um (50/3.2)", "16 um (50/3.2)", "6 um (10/1.36)",
                              "3 um (2/0.6)",   "3 um (2/0.6)",   ""};
  for (int k = 0; k < 5; ++k) {
    const bool angle = k >= 3;
    const double tol = *s.tolerances.half_width[k] / (angle ? units::kArcsec : units::kUm);
    out << "| " << kAxisSymbols[k] << " | ±" << fixed(tol, 0) << (angle ? " arcsec" : " um")
        << " | " << fixed(s.h_per_S_L[k], 4) << " | " << note_text[k] << " | "
        << fixed(*s.allowed_step[k] / units::kUm, 2) << " um |\n";
  }
  out << "| required (smallest) | | | 3 um (tip and tilt) | "
      << fixed(s.required_step / units::kUm, 2) << " um (" << kAxisNames[s.limiting_axis]
      << ") |\n\n"
      << "The note rounds the lateral step down (50/3.24 = 15.4 um for x; y allows 16.9 um), "
         "and its focusing step is an arithmetic slip: 10/1.36 is 7.35 um, not 6 um. The "
         "conclusion stands: tip and tilt set the actuator resolution, "
      << fixed(s.required_step / units::kUm, 1) << " um (the note's \"3 um\").\n\n";
}

void text_numbers_section(std::ostringstream& out) {
  const Geometry<double> g1 = ring_geometry(note::configuration(1));
  const Geometry<double> g2 = ring_geometry(note::configuration(2));
  const PlaneAnalysis mp1 = analyze_plane(g1, ReferencePoint::kMotionPlate);
  const PlaneAnalysis fp2 = analyze_plane(g2, ReferencePoint::kFocalPlane);
  out << "## Numbers quoted in the text\n\n| quantity | note | ours |\n|---|---|---|\n";
  // After Eq. 8: dx = 10 um.
  out << "| dL for dx = 10 um, config. 1 (after Eq. 8) [um] |";
  for (int i = 0; i < 6; ++i) out << ' ' << fixed(note::kEq8ExampleDlUm[i], 2);
  out << " |";
  for (int i = 0; i < 6; ++i) out << ' ' << fixed(10 * mp1.jacobian(i, 0), 2);
  out << " |\n";
  // After Eq. 9: dL_1 = 10 um.
  out << "| motion for dL₁ = 10 um, config. 1 (after Eq. 9) [um, arcsec] |";
  for (int k = 0; k < 6; ++k) out << ' ' << fixed(note::kEq9ExampleMotion[k], 1);
  out << " |";
  for (int k = 0; k < 6; ++k) out << ' ' << fixed(10 * mp1.inverse(k, 0), 1);
  out << " |\n";
  // Section 5: focusing moves the focal plane by dz = 1.37 dL.
  out << "| focal-plane dz per dL of all legs, config. 2 (Section 5) | "
      << fixed(note::kFocusDzPerDL, 2) << " | " << fixed(fp2.inverse.row(2).sum(), 4) << " |\n";
  // Eq. 20.
  const double area = units::kPi * std::pow(units::kInch / 2, 2);
  const double compliance = bar_compliance(0.68, area, 200e9);  // m/N
  const double um_per_kgf = compliance * units::kStandardGravity / units::kUm;
  out << "| Eq. 20: dL per load, 0.68 m one-inch steel bar ¹ [um/kgf] | "
      << fixed(note::kEq20UmPerKgf, 3) << " | " << fixed(um_per_kgf, 4) << " |\n";
  out << "| Section 5: 2000 kg on that bar [um] | 130 | " << fixed(2000 * um_per_kgf, 1) << " |\n";
  out << "| Appendix A.1: 1 arcsec [urad] | 4.85 | " << fixed(units::kArcsec * 1e6, 3) << " |\n";
  out << "| Appendix A.1: largest angle with θ² < 1 arcsec [arcsec] | 454 | "
      << fixed(std::sqrt(units::kArcsec) / units::kArcsec, 1) << " |\n\n"
      << "¹ E = 200 GPa, area " << fixed(area * 1e4, 3) << " cm², " << fixed(compliance * 1e9, 3)
      << " nm/N.\n\n"
      << "The focusing factor is the sum of the z row of Eq. 17; the printed row sums to 1.363 "
         "(0.229 + 0.226 + 0.225 + 0.226 + 0.228 + 0.229), so the note's 1.37 is slightly high. "
         "The 130 um for 2000 kg is 2000 × 0.066 rounded.\n";
}

// The RFI tolerances the note quotes (Section 4), per axis in um or arcsec; 0 for theta_z (none).
double tolerance_display(int axis) {
  const Tolerances t = note_rfi_tolerances();
  if (!t.half_width[axis]) return 0;
  return *t.half_width[axis] / (axis < 3 ? units::kUm : units::kArcsec);
}

std::string unit(int axis) { return std::string(" ") + motion_unit(axis); }

void elastic_section(std::ostringstream& out) {
  const Design d2 = note::design(2);
  const ElasticAnalysis e2 = analyze_elastic(d2);
  const DeflectionAnalysis& g = *e2.gravity;
  const Vec6<double> lengths = leg_lengths(d2.geometry, d2.geometry.base_T_platform_nominal);
  out << "## Elastic deflection: Section 5, Figures 8 and 9\n\n"
      << "Configuration 2 with a " << fixed(note::kCameraMass, 0)
      << " kg camera and steel legs modelled as one-inch bars (E = 200 GPa) of their own nominal "
         "length, "
      << fixed(lengths[0] / units::kMm, 1)
      << " mm (Eq. 20 takes 0.68 m); focal-plane motion dx = J_fp⁻¹ (−C F) over θ = 0..90°, "
         "γ = 0..360°, with exact extremes. The camera is aligned at the "
         "zenith, so what counts against a ± tolerance is the largest change from the zenith.\n\n"
      << "| axis | zenith | peak-to-peak range | largest change from the zenith | tolerance | "
         "change / tolerance |\n|---|---|---|---|---|---|\n";
  for (int k = 0; k < 6; ++k) {
    const double tol = tolerance_display(k);
    const double change = motion_display(k, g.from_alignment[k].max_abs);
    out << "| " << kAxisSymbols[k] << " | " << fixed(motion_display(k, g.zenith[k]), 2) << unit(k)
        << " | " << fixed(motion_display(k, g.absolute[k].range), 2) << unit(k) << " | "
        << fixed(change, 2) << unit(k) << " | "
        << (tol > 0 ? "±" + fixed(tol, 0) + unit(k) : std::string("none")) << " | "
        << (tol > 0 ? fixed(change / tol, 1) : std::string("")) << " |\n";
  }
  const double mean_shortening =
      (*e2.compliances).cwiseProduct(analyze_forces(d2.geometry, {}).zenith_per_weight).mean() *
      g.weight;
  const PlaneAnalysis fp = analyze_plane(d2.geometry, ReferencePoint::kFocalPlane);
  out << "\nThe note: the displacements \"exceed our specifications by at least an order of "
         "magnitude\". Ours: focus "
      << fixed(motion_display(2, g.from_alignment[2].max_abs) / tolerance_display(2), 1)
      << "×, tip and tilt "
      << fixed(motion_display(3, g.from_alignment[3].max_abs) / tolerance_display(3), 1)
      << "× the tolerance, but lateral only "
      << fixed(motion_display(0, g.from_alignment[0].max_abs) / tolerance_display(0), 1)
      << "×: an order of magnitude for focus and tip/tilt, a little less for x and y. The "
         "conclusion stands: the deflection must be corrected as the telescope moves. At the "
         "zenith the motion is pure dz, the mean leg shortening times the focal plane's z factor: "
      << fixed(fp.inverse.row(2).sum(), 4) << " × (" << fixed(-mean_shortening / units::kUm, 2)
      << " um) = " << fixed(motion_display(2, g.zenith[2]), 2) << " um.\n\n";

  const Design d1 = note::design(1);
  const ElasticAnalysis e1 = analyze_elastic(d1);
  const double weight = note::kCameraMass * units::kStandardGravity;
  const DeflectionMatrix<double> recipe1 = note_focus_move_matrix(
      d1.geometry, *d1.legs, ReferencePoint::kFocalPlane, weight, e1.focus_move_distance);
  const DeflectionMatrix<double> recipe2 = note_focus_move_matrix(
      d2.geometry, *d2.legs, ReferencePoint::kFocalPlane, weight, e2.focus_move_distance);
  const auto recipe_max = [](const DeflectionMatrix<double>& v, int k) {
    return deflection_extremes(v, OrientationRange{})[k].max_abs;
  };
  out << "### Figure 9: moving the camera " << fixed(e2.focus_move_distance / units::kMm, 0)
      << " mm along its axis\n\n"
      << "The largest change of the focal-plane motion over all orientations. *Full*: the "
         "deflection recomputed at the moved pose (loads, leg lengths and compliances, Jacobian); "
         "*note's recipe*: the change in the loads only, through the nominal Eq. 17 and "
         "compliances (Section 5; the note shows configuration 1).\n\n"
      << "| axis | configuration 1, full | configuration 1, note's recipe | configuration 2, full "
         "| configuration 2, note's recipe | tolerance |\n|---|---|---|---|---|---|\n";
  double worst_fraction = 0;
  for (int k = 0; k < 6; ++k) {
    const double tol = tolerance_display(k);
    const double full1 = motion_display(k, e1.focus_move->absolute[k].max_abs);
    const double full2 = motion_display(k, e2.focus_move->absolute[k].max_abs);
    if (tol > 0) worst_fraction = std::max({worst_fraction, full1 / tol, full2 / tol});
    out << "| " << kAxisSymbols[k] << " | " << fixed(full1, 3) << unit(k) << " | "
        << fixed(motion_display(k, recipe_max(recipe1, k)), 3) << unit(k) << " | "
        << fixed(full2, 3) << unit(k) << " | "
        << fixed(motion_display(k, recipe_max(recipe2, k)), 3) << unit(k) << " | "
        << (tol > 0 ? "±" + fixed(tol, 0) + unit(k) : std::string("none")) << " |\n";
  }
  out << "\nThe note: \"all motions are well within specifications\". Ours agree: the largest "
         "change is "
      << fixed(100 * worst_fraction, 0)
      << "% of its tolerance. The note's recipe leaves out the lengthening of the legs (their "
         "compliance grows with L) and the change of the focal-plane Jacobian; both are of the "
         "same first order in the move as the change in the loads, so the recipe's lateral "
         "change is only "
      << fixed(100 * recipe_max(recipe1, 0) / e1.focus_move->absolute[0].max_abs, 0)
      << "% of the full one for configuration 1 ("
      << fixed(100 * recipe_max(recipe2, 0) / e2.focus_move->absolute[0].max_abs, 0)
      << "% for configuration 2). Either way the focus move stays well within the "
         "tolerances.\n\n"
      << "## Vibration: Appendix C\n\n"
      << "The note gives the equations (45-51) but no frequencies, and no inertia for the camera; "
         "`hexapod analyze` computes the modes from K = J_cmᵀ diag(k) J_cm and M = diag(m, m, m) "
         "⊕ I_cm (the shipped configurations assume a solid cylinder, stated in the files). Two "
         "points of the note's equations: Eq. 41 writes the moment arm as n_i = f_i × Δ_i, "
         "harmless in statics (Eq. 39 equals zero) but the dynamics of Eq. 46 need the moment "
         "Δ_i × F_i: with the printed sign the matrix of Eq. 51 has three negative eigenvalues. "
         "With that sign corrected and equal legs, Eq. 51's λ = ω² m/k are the eigenvalues of "
         "our generalized problem (tests/core/modal_test.cpp).\n\n";
}

void figures_section(std::ostringstream& out) {
  out << "## Figures\n\n"
      << "`hexapod reproduce --out docs/figures` renders the note's figures from the note's "
         "designs (gnuplot; SVG, PNG and the script with its data):\n\n";
  const char* captions[7][2] = {
      {"figure-3", "Figure 3: F/w at θ = 90° over γ, configuration 1, legs paired by joint"},
      {"figure-4", "Figure 4: F/w of legs 1 and 6 for θ = 0, 30, 45, 60, 90°, configuration 1"},
      {"figure-5", "Figure 5: leg 1 for the designs of Table 3 (configuration 1)"},
      {"figure-6", "Figure 6: leg 1 for the designs of Table 4 (configuration 2)"},
      {"figure-7", "Figure 7: h_i/S_L over δ0, configuration 2, focal plane"},
      {"figure-8", "Figure 8: focal-plane deflection, configuration 2, 3000 kg"},
      {"figure-9", "Figure 9: change for a 10 mm focus move, configuration 1"}};
  for (const auto& [stem, caption] : captions)
    out << "- [" << caption << "](figures/" << stem << ".png)\n";
  out << "\nThey agree with the note's descriptions: at θ = 90°, γ = 0 legs 1 and 6 of "
         "configuration 1 push lightly, 2 and 5 push and 3 and 4 pull slightly harder; the "
         "largest F/w on the plotted curves is about 0.6; the forces change little across "
         "Tables 3 and 4; h_i varies a little with δ0 and σ_i not at all.\n";
}

}  // namespace

std::string reproduction_markdown() {
  std::ostringstream out;
  out << "# The note's numbers, reproduced\n\n"
      << "<!-- Generated by `hexapod reproduce > docs/reproduction.md`; the test "
         "ReproductionDoc.IsCurrent fails when this file and the code disagree. -->\n\n"
      << "Every number of G. Gutierrez and A. Stefanik, *The math of the hexapod system* "
         "(Fermilab, 2008) that this tool computes, beside ours. *Note* is the printed value; "
         "*ours* is what `hexapod analyze` computes (the analytic Jacobian of docs/math.md); "
         "*the note's method* is our re-run of the way the note built its tables: one-sided "
         "finite motions, one axis at a time (Section 4), of "
      << fixed(kNoteTranslationStep / units::kMm, 0) << " mm and "
      << fixed(kNoteRotationStepArcsec, 0)
      << " arcsec (the largest rotation Appendix A.1 allows), with exact rotations. Δ = ours − "
         "note.\n\n"
      << "**Summary.** Every legible entry of Eqs. 8, 9, 12, 13, 16 and 17 is within "
      << fixed(kMatrixTolerance, 3) << " of ours except " << note::finite_motion_exceptions().size()
      << " entries (in the rotation columns of Eqs. 12 and 16, and one of Eq. 17), which the "
         "note's method reproduces to 0.0005: they are the curvature of L(θ) over a 400 arcsec "
         "step, "
         "largest at the focal plane where the lever arm is 1.375 m. The analytic values are "
         "the derivatives; symmetric legs agree in magnitude in ours (e.g. Eq. 16 legs 2 and 5: "
         "note 1.522 and −1.505, ours ±1.5136). Eqs. 10-19 and Table 5 agree to "
      << fixed(kVectorTolerance, 2)
      << ". Eq. 28 of the note misprints element (1,3) (s_φ s_θ for c_φ s_θ); we compute from "
         "Eq. 27. Eq. 31 writes the second-order term of a small rotation as I(1 − θ²/2), but the "
         "element on the rotation axis is exactly 1 (the term is M_i² θ²/2); nothing here uses "
         "Eq. 31. Eq. 17 is printed with the label \"(16)\", and the column-vector labels of "
         "Eqs. 12, 16 and 17 are garbled in our copy; the matrices themselves are legible.\n\n"
      << "## Jacobians and inverses: Eqs. 8, 9, 12, 13, 16, 17\n\n"
      << "Tolerance " << fixed(kMatrixTolerance, 3)
      << " (three printed decimals: rounding plus one unit in the last place).\n\n";
  for (const note::Matrix& m : note::matrices()) matrix_section(out, m);
  // The resolution table's rows are named by its first four columns.
  std::ostringstream vectors, rest;
  vector_section(vectors);
  forces_section(rest);
  variants_section(rest);
  steps_section(rest);
  text_numbers_section(rest);
  rest << '\n' << whole_steps_markdown();
  elastic_section(rest);
  figures_section(rest);
  return fit_markdown(out.str(), kTerminalWidth) + fit_markdown(vectors.str(), kTerminalWidth, 4) +
         fit_markdown(rest.str(), kTerminalWidth);
}

}  // namespace hexapod::io
