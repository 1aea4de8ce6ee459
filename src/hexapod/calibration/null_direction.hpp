// What a near-null direction of a leg's calibration (LegUncertainty::null_directions, an
// 8-vector d over LegParameter, normalised here) is, by the shares d_j^2 of its components:
//
//   kGainUnseen         gain^2 >= 0.9          the readings are all near zero
//   kOffsetUnseen       offset^2 >= 0.9        the poses' weights are tiny
//   kJointCoordinate    one joint coordinate's share >= 0.9 (`parameter`): the leg is nearly
//                       perpendicular to that axis at every pose
//   kOffsetAgainstGain  offset^2 + gain^2 >= 0.9, each >= 0.01: the readings span too small a range
//   kOffsetAlongLeg     offset^2 >= 0.01 and offset^2 + (a.n)^2 + (R b.n)^2 >= 0.9, n the nominal
//                       leg direction (base frame): offset against the joints along the leg
//   kJointsTogether     |a|^2 + |R b|^2 >= 0.9 with |a - R b|^2 <= 0.1 of it: both joints moved
//                       together across the leg
//   kCombination        none of these: `components`, every d_j with d_j^2 >= 0.05, largest |d_j|
//                       first
//
// tested in that order. R is the nominal platform rotation. Legs are 0-based.
#pragma once

#include <Eigen/Core>
#include <utility>
#include <vector>

#include "hexapod/calibration/fit.hpp"
#include "hexapod/core/geometry.hpp"

namespace hexapod {

enum class NullDirectionKind {
  kGainUnseen,
  kOffsetUnseen,
  kJointCoordinate,
  kOffsetAgainstGain,
  kOffsetAlongLeg,
  kJointsTogether,
  kCombination,
};

struct NullDirection {
  int leg = 0;  // 0-based
  NullDirectionKind kind = NullDirectionKind::kCombination;
  int parameter = -1;  // kJointCoordinate: the LegParameter (kAx..kBz); -1 otherwise
  // kCombination: (LegParameter, component of the unit direction), largest magnitude first.
  std::vector<std::pair<int, double>> components;
};

// @throws std::invalid_argument unless 0 <= leg < 6 and `direction` is a nonzero 8-vector.
NullDirection classify_null_direction(int leg, const Eigen::VectorXd& direction,
                                      const Geometry<double>& nominal);

// classify_null_direction of each column of uncertainty.null_directions, in order.
std::vector<NullDirection> classify_null_directions(int leg, const LegUncertainty& uncertainty,
                                                    const Geometry<double>& nominal);

}  // namespace hexapod
