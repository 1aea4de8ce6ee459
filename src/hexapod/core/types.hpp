// Fixed-size Eigen types shared by the core, and the leg count.
//
// Everything in src/hexapod/core is templated on the scalar T so that the same code runs with
// double and with automatic-differentiation scalars (ceres::Jet). Internal units are SI: m, rad, N,
// kg, s.
#pragma once

#include <Eigen/Core>

namespace hexapod {

inline constexpr int kLegs = 6;

template <typename T>
using Vec3 = Eigen::Matrix<T, 3, 1>;
template <typename T>
using Mat3 = Eigen::Matrix<T, 3, 3>;
template <typename T>
using Vec6 = Eigen::Matrix<T, 6, 1>;
template <typename T>
using Mat6 = Eigen::Matrix<T, 6, 6>;

}  // namespace hexapod
