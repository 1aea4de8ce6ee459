// The note's own way of building its Jacobian tables (Section 4): "we calculate the 6x6 matrix M by
// performing small motions using the general equations given in Section 2", one axis at a time.
// Re-running that with one-sided finite motions of 1 mm and 400 arcsec (the largest rotation the
// note's Appendix A.1 allows, Eq. 36) reproduces its printed Eqs. 8, 12 and 16 to about 0.0005,
// which explains where they differ from the analytic Jacobian (docs/reproduction.md). Result in the
// note's units: um/um and um/arcsec.
#pragma once

#include <array>

#include "hexapod/core/compliance.hpp"
#include "hexapod/core/deflection.hpp"
#include "hexapod/core/geometry.hpp"

namespace hexapod {

inline constexpr double kNoteTranslationStep = 1e-3;  // m
inline constexpr double kNoteRotationStepArcsec = 400;

Mat6<double> finite_motion_jacobian(const Geometry<double>& geometry, ReferencePoint plane,
                                    double translation_step = kNoteTranslationStep,
                                    double rotation_step_arcsec = kNoteRotationStepArcsec);

// The note's recipe for Figure 9 (Section 5): "for a given camera position we calculated all the
// actuator loads, we moved the camera axially by 10 millimeters and recalculated all the loads,
// we calculated the elastic deformation on the actuators due to the change in loads and we used
// Eq. 17 to calculate all the displacements": -w D_p(nominal) diag(c(nominal)) (U(moved) -
// U(nominal))^T. It leaves out the change of the legs' compliance (they lengthen) and of the
// plane's Jacobian, which are of the same first order in the move (core/deflection.hpp).
DeflectionMatrix<double> note_focus_move_matrix(
    const Geometry<double>& geometry, const std::array<LegCompliance<double>, kLegs>& legs,
    ReferencePoint plane, double weight_newton, double focus_move_m);

}  // namespace hexapod
