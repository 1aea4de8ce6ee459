// The optimizer's terms: every metric and constraint of a design problem as a vector of smooth
// pieces of the design values, templated on the scalar so that ceres::Jet carries exact gradients
// through the closed forms (docs/optimization.md, "The problem as a nonlinear program", which
// tabulates every piece). The worst piece is the metric (max or min, problem_spec.hpp); the solver
// sees the pieces (design_nlp.hpp), so no max or min is ever differentiated.
//
// The poses are the nominal pose and the corners of the required box about the plane's point p,
// pose = Rot (r0 - p) + p + dt, Rot = Rx Ry Rz. |x| inside h_a = sum_j |(J_p^-1)_aj| is smoothed
// as sqrt(x^2 + kAbsSmoothing^2) unless TermSetup::exact (the re-evaluation of an optimum); the
// smoothed h is larger, so a smoothed resolution constraint that holds implies the exact one.
//
// Each group is described by one entry of term_families.hpp (its needs, setup, bounds, labels
// and evaluation, term_pieces.hpp) on the per-pose kernel (core/pose_kinematics.hpp);
// evaluate_terms runs the wanted entries at every pose.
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
