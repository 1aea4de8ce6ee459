// The numbers printed in "The math of the hexapod system" (Gutierrez and Stefanik, 2008), as data:
// the designs of Tables 1 and 2, the matrices of Eqs. 8, 9, 12, 13, 16, 17 (Eq. 17 is printed as
// "(16)"), the vectors of Eqs. 10, 11, 14, 15, 18, 19 and Table 5, and the scalars quoted in the
// text. They are what docs/reproduction.md and the tests compare our results with; nothing in
// the tool computes from them. Entries our copy of the note garbles are marked not legible.
#pragma once

#include <array>
#include <vector>

#include "hexapod/core/design.hpp"
#include "hexapod/core/geometry.hpp"
#include "hexapod/core/ring_geometry.hpp"

namespace hexapod::note {

// Tables 1 and 2: configuration 1 or 2, SI units.
RingParameters<double> configuration(int which);

// Section 5: "a camera weight of 3000 Kg"; steel legs (E = 200 GPa) "equivalent to a one inch
// diameter bar".
inline constexpr double kCameraMass = 3000;     // kg
inline constexpr double kLegModulus = 200e9;    // Pa
inline constexpr double kLegDiameter = 0.0254;  // m

// Configuration 1 or 2 with Section 5's legs and camera mass (the note gives no inertia).
Design design(int which);

// The designs of Table 3 (Figure 5, configuration 1; garbled in our copy, the values from the
// text: B = 0, 150, 200 mm; A = A' = 460, 350 mm; R = r) and Table 4 (Figure 6, configuration 2).
struct Variant {
  const char* label;  // "5.1: B = 0 mm"
  RingParameters<double> parameters;
};
std::vector<Variant> table3_variants();
std::vector<Variant> table4_variants();

struct Matrix {
  const char* equation;  // "Eq. 8"
  int configuration;
  ReferencePoint plane;
  bool is_inverse;  // true for J^-1 (Eqs. 9, 13, 17)
  std::array<std::array<double, 6>, 6> printed;
  std::array<std::array<bool, 6>, 6> legible;
};

enum class VectorKind { kSigma, kH };

struct Vector {
  const char* equation;  // "Eq. 10" or "Table 5"
  int configuration;
  ReferencePoint plane;
  VectorKind kind;
  std::array<double, 6> printed;
  std::array<bool, 6> legible;
};

const std::vector<Matrix>& matrices();
const std::vector<Vector>& vectors();

// An entry of a printed matrix that differs from the analytic value by more than the 0.002
// tolerance, with the reason (docs/reproduction.md; checked by tests/analysis).
struct Exception {
  const char* equation;
  int row, col;  // 0-based
};
// The entries where the note's one-sided finite motions (note_method.hpp) move the printed value
// more than 0.002 away from the derivative; each is reproduced by re-running that method.
const std::vector<Exception>& finite_motion_exceptions();

// Scalars quoted in the text.
inline constexpr double kMaxForcePerWeight = 0.6;              // Section 3, Figure 4: "about 0.6"
inline constexpr double kRuleOfThumbForcePerWeight = 2.0 / 3;  // Abstract and Section 3
inline constexpr double kZenithForceConfiguration1 = 0.231;    // Eq. 9, row z
inline constexpr double kZenithForceConfiguration2 = 0.227;    // Eq. 13, row z (0.227-0.228)
inline constexpr double kEq20UmPerKgf = 0.066;                 // Eq. 20
inline constexpr double kFocusDzPerDL = 1.37;                  // Section 5: dz = 1.37 dL
// Section 4 after Eq. 19: the step sizes the note quotes, um, and the divisions it prints.
inline constexpr double kStepLateralUm = 16;  // "16 um (50/3.2)"
inline constexpr double kStepFocusUm = 6;     // "6 um (10/1.36)"
inline constexpr double kStepTipTiltUm = 3;   // "3 um (2/0.6)"
// Section 4 after Eq. 8: dx = 10 um changes the legs of configuration 1 by these um.
inline constexpr std::array<double, 6> kEq8ExampleDlUm = {2.64, -6.86, 4.23, 4.23, -6.86, 2.64};
// The same changes in whole steps of 1 um (Section 4, after Eq. 8).
inline constexpr std::array<int, 6> kEq8ExampleSteps = {3, -7, 4, 4, -7, 3};
// After Eq. 9: dL_1 = 10 um moves configuration 1 by (dx, dy, dz) um, (theta_x, _y, _z) arcsec.
inline constexpr std::array<double, 6> kEq9ExampleMotion = {0.0, -5.2, 2.3, 0.6, -1.6, -0.9};

}  // namespace hexapod::note
