// Axial compliance of a leg (note Section 5, Eq. 20; docs/math.md, "Elastic deflection").
//
// clang-format off
//   bar (Eq. 20)   dL = [L / (A E)] F
//   whole leg      c = c_body + c_joints + c_actuator
//   body           c_body = 1 / k_body if a body stiffness is given, else L / (E A)
// clang-format on
//
// The parts are in series; positive F (compression) shortens the leg by c F. Lengths in m, area
// in m^2, modulus in Pa, stiffness in N/m; compliance in m/N.
#pragma once

#include <array>

#include "hexapod/core/types.hpp"

namespace hexapod {

template <typename T>
T bar_compliance(const T& length, const T& area, const T& modulus) {
  return length / (area * modulus);
}

// One leg. Zero compliances are rigid parts.
template <typename T>
struct LegCompliance {
  T modulus;              // E, Pa (used when axial_stiffness is 0)
  T area;                 // A, m^2 (used when axial_stiffness is 0)
  T axial_stiffness;      // N/m, of the whole leg body; 0 = use L / (E A)
  T joint_compliance;     // m/N, both joints together
  T actuator_compliance;  // m/N
};

// The compliance of a leg of the given length, m/N.
template <typename T>
T leg_compliance(const LegCompliance<T>& leg, const T& length) {
  const T body = leg.axial_stiffness > T(0) ? T(1) / leg.axial_stiffness
                                            : bar_compliance(length, leg.area, leg.modulus);
  return body + leg.joint_compliance + leg.actuator_compliance;
}

// The six compliances for the six leg lengths, m/N.
template <typename T>
Vec6<T> leg_compliances(const std::array<LegCompliance<T>, kLegs>& legs, const Vec6<T>& lengths) {
  Vec6<T> compliances;
  for (int i = 0; i < kLegs; ++i) compliances[i] = leg_compliance(legs[i], lengths[i]);
  return compliances;
}

}  // namespace hexapod
