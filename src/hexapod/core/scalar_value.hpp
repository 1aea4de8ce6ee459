// The value part of a scalar: x itself for a floating-point type, x.a for an automatic-
// differentiation scalar such as ceres::Jet (whose value member is `a`). For code templated on
// the scalar that must take a decision, or call a double-only routine, on the value alone.
#pragma once

#include <type_traits>

namespace hexapod {

template <typename T>
double value_of(const T& x) {
  if constexpr (std::is_arithmetic_v<T>)
    return static_cast<double>(x);
  else
    return x.a;
}

}  // namespace hexapod
