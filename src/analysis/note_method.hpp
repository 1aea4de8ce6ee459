// The note's own way of building its Jacobian tables (Section 4): "we calculate the 6x6 matrix M by
// performing small motions using the general equations given in Section 2", one axis at a time.
// Re-running that with one-sided finite motions of 1 mm and 400 arcsec (the largest rotation the
// note's Appendix A.1 allows, Eq. 36) reproduces its printed Eqs. 8, 12 and 16 to about 0.0005,
// which explains where they differ from the analytic Jacobian (docs/reproduction.md). Result in the
// note's units: um/um and um/arcsec.
#pragma once

#include "core/geometry.hpp"

namespace hexapod {

inline constexpr double kNoteTranslationStep = 1e-3;  // m
inline constexpr double kNoteRotationStepArcsec = 400;

Mat6<double> finite_motion_jacobian(const Geometry<double>& geometry, ReferencePoint plane,
                                    double translation_step = kNoteTranslationStep,
                                    double rotation_step_arcsec = kNoteRotationStepArcsec);

}  // namespace hexapod
