// The optimizer's terms: every metric and constraint of a
// design problem as a vector of smooth pieces of the design values, templated on the scalar so
// that ceres::Jet carries exact gradients through the closed forms. The worst piece is the metric
// (max or min, problem_spec.hpp); the solver sees the pieces, an epigraph variable or a bound on
// each (design_nlp.hpp), so no max or min is ever differentiated.
//
// Poses: the nominal pose and the corners of the required box about the plane's point p,
// pose = Rot (r0 - p) + p + dt, Rot = Rx Ry Rz (range_of_motion.hpp). At each pose, with the leg
// directions f_i and J_p, J_cm the Jacobians at p and the centre of mass (the per-pose kernel,
// core/pose_kinematics.hpp):
//
//   force per weight  |F_i / w| = max over orientations |u_i . g|, U = -(J_cm^-1) rows x, y, z
//                     (statics.hpp, closed form; nominal pose)
//   allowed step      2 W_a / h_a, h_a = sum_j |(J_p^-1)_aj| (note Eq. 11) per toleranced axis a
//   resolution        S_L h_a / (2 W_a) <= 1
//   load              w |F_i / w| / rating <= 1
//   stroke            Delta L_i / s in [min_i, max_i] / s (s = max_i - min_i; relative to the
//                     current design's nominal lengths, or absolute lengths)
//   stroke use        Delta L_i / max_i and Delta L_i / min_i (non-nominal poses)
//   joint angle       (1 - cos angle) / (1 - cos cone) <= 1, cos angle = f_i . n (joint_angles.hpp)
//   clearance         (segment distance - (d_i + d_k) / 2) / d_mean >= gap / d_mean, 15 pairs
//   conditioning      kappa_2(J_p diag(I, I / l)) / max <= 1, l = the mean joint distance unless
//                     given, from the eigenvalues of the Gram matrix (pencil_eigenvalues.hpp)
//   first mode        f_k = sqrt(lambda_k) / (2 pi), K_cm v = lambda M_cm v, k_i = 1 / c_i(L_i)
//                     (modal.hpp, compliance.hpp; nominal pose); f_k / f_min >= 1
//   isotropy defect   || sum_i f_i f_i^T / 2 - I ||_F^2 (nominal pose)
//
// |x| inside h_a is smoothed as sqrt(x^2 + eps^2), eps = kAbsSmoothing: it overestimates h_a by at
// most 6 eps (m/m or rad/m), so a smoothed resolution constraint that holds implies the exact one,
// and the allowed step it reports is low by at most that fraction; the closed-form maximum over
// orientations is piecewise smooth (it switches branch where the worst orientation moves from
// the interior of the range to an end) and is differentiated piece by piece. The final design is
// always re-evaluated with the exact metrics (analysis/check.hpp).
//
// Each group is described by one entry of term_families.hpp (its needs, setup, bounds, labels
// and evaluation, term_pieces.hpp); evaluate_terms runs the wanted entries at every pose.
#pragma once

#include <vector>

#include "hexapod/design/pose_terms.hpp"
#include "hexapod/design/term_families.hpp"
#include "hexapod/design/term_family.hpp"
#include "hexapod/design/term_setup.hpp"

namespace hexapod {

// The pieces of every wanted group for the design values (design_variables order, SI). False, with
// *out unspecified, where the model is undefined: a singular Jacobian, a zero-length leg, a mass
// or stiffness matrix that is not positive definite.
template <typename T>
bool evaluate_terms(const TermSetup& s, const std::vector<T>& values, TermPieces<T>* out) {
  for (std::vector<T>& group : out->groups) group.clear();
  const TermDesign<T> design(s, values);
  if (!design.nominal.all_legs_have_length) return false;
  for (std::size_t k = 0; k < s.displacements.size(); ++k) {
    PoseTerms<T> pose(s, design, k);
    if (!pose.kinematics.reachable()) return false;
    for (const TermFamily<T>& family : term_families<T>()) {
      if (!s.wanted[static_cast<int>(family.group)] || !has_pieces_at(family.poses, pose.nominal))
        continue;
      if (!family.evaluate(pose, &(*out)[family.group])) return false;
    }
  }
  return true;
}

// Instantiated once for double, in design_terms.cpp (and for Jets in design_terms_jet.cpp): the
// template is heavy, and every other translation unit links to those.
extern template bool evaluate_terms<double>(const TermSetup&, const std::vector<double>&,
                                            TermPieces<double>*);

}  // namespace hexapod
