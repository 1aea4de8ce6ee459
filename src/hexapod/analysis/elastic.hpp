// The elastic analysis of a design (note Section 5 and Appendix C), as `hexapod analyze` prints it:
//   leg compliances c_i = L_i / (E A) + joints + actuator (Eq. 20, core/compliance.hpp);
//   gravity deflection of a plane dx = V g over the orientation range, its zenith value, exact
//   extremes, peak-to-peak range and largest |dx|, absolute and from the zenith (Figure 8);
//   the change of that deflection when the camera moves along its axis (Figure 9);
//   stiffness K = J^T diag(k) J and the vibration modes K v = omega^2 M v (Eqs. 45-51);
//   the one-step force of each leg, S_L / c_i (Section 4's conclusions on the joints).
// Each part needs data the design may not give (payload mass, inertia, legs): what is missing is
// listed instead. Internal values SI (m, rad, N, kg).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hexapod/core/deflection.hpp"
#include "hexapod/core/design.hpp"
#include "hexapod/core/modal.hpp"
#include "hexapod/core/statics.hpp"

namespace hexapod {

struct ElasticOptions {
  OrientationRange orientations;  // the note's Section 3: theta 0..90 deg, all gamma
  ReferencePoint plane = ReferencePoint::kFocalPlane;
  double focus_move = 0.010;  // m, the note's 10 mm (Figure 9)
  // Where the camera is aligned (the motion that counts is the change from there): theta, gamma
  // in rad; the zenith by default.
  double aligned_theta = 0;
  double aligned_gamma = 0;
  // m: the actuator step S_L whose one-step force F_i = S_L / c_i is reported (the note's
  // conclusion, Section 4: 3 um).
  double actuator_step = 3e-6;
};

struct DeflectionAnalysis {
  ReferencePoint plane;
  double weight;                    // N
  DeflectionMatrix<double> matrix;  // dx = V g, m and rad per unit g
  Vec6<double> zenith;              // dx at the zenith
  std::array<AxisExtremes<double>, 6> absolute;
  double aligned_theta, aligned_gamma;                 // rad, ElasticOptions
  std::array<AxisExtremes<double>, 6> from_alignment;  // dx - dx(aligned orientation)
};

// Where the payload's inertia comes from: given in the design, or estimated from payload.cylinder
// as a solid cylinder about the camera axis.
struct InertiaSource {
  std::optional<std::array<double, 2>> cylinder;  // m, radius and length; unset: given
};

struct ModalAnalysis {
  InertiaSource inertia_source;
  Mat3<double> inertia_cm;    // kg m^2, base frame
  Mat6<double> stiffness_cm;  // K at the centre of mass
  Modes modes;                // about the centre of mass
  std::array<ModeDescription, 6> descriptions;
};

struct ElasticAnalysis {
  std::optional<Vec6<double>> compliances;  // m/N at the nominal pose, when legs are given
  // N: the force one actuator step S_L puts on the joints and plates of each leg when the rest of
  // the structure holds, k_i S_L = S_L / c_i (the note's conclusions: the joints must let one
  // step move the system, and the stiffer the legs, the larger this force); with compliances.
  std::optional<Vec6<double>> one_step_forces;
  double actuator_step = 0;  // m, options.actuator_step
  std::optional<DeflectionAnalysis> gravity;
  std::optional<DeflectionAnalysis> focus_move;  // the change for options.focus_move
  double focus_move_distance = 0;                // m
  std::optional<ModalAnalysis> modal;
  std::vector<std::string> missing;  // "gravity deflection needs payload.mass", ...
};

// The payload's inertia about the CM in the base frame at the nominal pose, given or estimated
// from payload.cylinder (needs payload.mass), and where it came from; empty when neither.
std::optional<std::pair<Mat3<double>, InertiaSource>> payload_inertia(const Design& design);

// Throws DesignError when the modes cannot be computed (a singular stiffness or mass matrix).
ElasticAnalysis analyze_elastic(const Design& design, const ElasticOptions& options = {});

struct DeflectionSeriesPoint {
  double theta;
  double gamma;
  Vec6<double> dx;  // m and rad
};

// dx = V g over gamma = 0, step, ..., 360 deg for each theta (Figures 8 and 9).
std::vector<DeflectionSeriesPoint> deflection_series(const DeflectionMatrix<double>& matrix,
                                                     const std::vector<double>& thetas,
                                                     double gamma_step);

}  // namespace hexapod
