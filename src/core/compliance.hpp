// Axial compliance of a leg (note Section 5, Eq. 20): dL = [L / (A E)] F.
// Lengths in m, area in m^2, modulus in Pa; compliance in m/N.
#pragma once

namespace hexapod {

template <typename T>
T bar_compliance(const T& length, const T& area, const T& modulus) {
  return length / (area * modulus);
}

}  // namespace hexapod
