// The gauge of a calibration with frames (calibration/fit.hpp): the residuals |B M_k P^-1 b_i -
// a_i| do not change when every base joint and the metrology frame move by one rigid motion G (a_i
// -> G a_i, B -> G B), nor when every platform joint and the measured frame do (b_i -> H b_i, P ->
// H P). The fit fixes both:
//
//   fix_gauge          G = rigid_fit(a_fit -> a_nominal), H = rigid_fit(b_fit -> b_nominal),
//                      applied to the joints and the frames (the residuals are unchanged)
//   gauge_constraints  the linearised conditions of that fix on a step d of the parameters:
//                      sum_i da_i = 0, sum_i (a0_i - c) x da_i = 0 (c the centroid of the nominal
//                      a0_i), the same for the b_i: a 6-row block per side fixed
//
// A side is fixed only when every joint coordinate on it is free (`fixed`); held coordinates fix
// it otherwise (or leave a near-null direction the fit reports). SI units.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "hexapod/core/geometry.hpp"

namespace hexapod {

struct GaugeSides {
  bool base = false, platform = false;
};

// Moves the fitted joints back onto the nominal ones (each side in `sides`) and the frames with
// them. base_T_metrology and platform_T_measured are updated in place.
void fix_gauge(const Geometry<double>& nominal, GaugeSides sides,
               std::array<Vec3<double>, kLegs>* a_base, std::array<Vec3<double>, kLegs>* b_platform,
               Pose<double>* base_T_metrology, Pose<double>* platform_T_measured);

// The constraint rows on the columns of a step: `columns` names, per column, the leg (0..5) and
// the joint coordinate (0..5: a_x .. b_z) it moves, or leg -1 for any other parameter (offset,
// gain, frame). 6 rows per fixed side.
Eigen::MatrixXd gauge_constraints(const Geometry<double>& nominal, GaugeSides sides,
                                  const std::vector<std::array<int, 2>>& columns);

}  // namespace hexapod
