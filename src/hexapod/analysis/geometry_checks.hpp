// Checks that a joint geometry describes a hexapod that can hold a payload: finite coordinates
// (and a Jacobian that does not overflow), no leg of zero length, no two legs joining the same
// pair of joints (one shared joint is allowed: 6-3 and 3-3 platforms), and a nonsingular Jacobian
// at the nominal pose (the note's "not over-constrained" argument, Section 4, made a test).
#pragma once

#include "hexapod/core/geometry.hpp"

namespace hexapod {

// Throws DesignError naming the legs or the unconstrained motion.
void check_geometry(const Geometry<double>& geometry);

// The reciprocal condition number (smallest / largest singular value) of the nominal Jacobian at
// the platform origin with its rotation columns divided by the longest leg (dimensionless).
double jacobian_rcond(const Geometry<double>& geometry);

// Below this the Jacobian is singular for all practical purposes: a unit leg error would move the
// platform by more than a billion times the leg length.
inline constexpr double kSingularRcond = 1e-9;

}  // namespace hexapod
