// Seeded random draws that are the same on every platform: the 64-bit Mersenne Twister (its
// output is fixed by the standard) mapped by hand, not by std::uniform_real_distribution or
// std::normal_distribution, whose algorithms each standard library chooses.
//
// clang-format off
//   uniform      u = (64-bit draw >> 11) 2^-53                 in [0, 1), 53 random bits
//   symmetric    (2u - 1) h                                    in [-h, h)
//   normal       sigma sqrt(-2 ln(1 - u1)) cos(2 pi u2)        Box-Muller, the cosine branch only
// clang-format on
//
// so that each normal draw uses exactly two uniforms.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

#include "hexapod/core/units.hpp"

namespace hexapod {

class SeededDraws {
 public:
  explicit SeededDraws(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double symmetric(double half_range) { return (2 * uniform() - 1) * half_range; }
  double normal(double sigma) {
    const double u1 = 1 - uniform();  // (0, 1]: the logarithm stays finite
    const double u2 = uniform();
    return sigma * std::sqrt(-2 * std::log(u1)) * std::cos(2 * units::kPi * u2);
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace hexapod
