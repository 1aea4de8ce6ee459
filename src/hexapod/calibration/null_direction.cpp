#include "hexapod/calibration/null_direction.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hexapod {

NullDirection classify_null_direction(int leg, const Eigen::VectorXd& direction,
                                      const Geometry<double>& nominal) {
  if (leg < 0 || leg >= kLegs)
    throw std::invalid_argument("classify_null_direction: no leg " + std::to_string(leg));
  if (direction.size() != kLegParameters || !(direction.norm() > 0))
    throw std::invalid_argument("classify_null_direction: the direction must be a nonzero " +
                                std::to_string(kLegParameters) + "-vector");
  // Fractions of a component's share (squared) of the direction that count as "all of it",
  // "a real part of it" and "worth naming".
  constexpr double kDominant = 0.9, kSignificant = 0.01, kNamed = 0.05;
  const Eigen::Matrix<double, kLegParameters, 1> d = direction.normalized();
  const Pose<double>& pose = nominal.base_T_platform_nominal;
  const Vec3<double> along =
      (pose * nominal.b_platform[leg] - nominal.a_base[leg]).normalized();  // base frame
  const Vec3<double> da = d.segment<3>(kAx);
  const Vec3<double> db_base = pose.rotation * d.segment<3>(kBx);  // the b part in the base frame
  const double offset2 = d[kOffset] * d[kOffset], gain2 = d[kGain] * d[kGain];
  const double joints2 = da.squaredNorm() + db_base.squaredNorm();
  const double along2 = std::pow(da.dot(along), 2) + std::pow(db_base.dot(along), 2);

  NullDirection out;
  out.leg = leg;
  Eigen::Index biggest = 0;
  const double largest2 = d.cwiseAbs2().maxCoeff(&biggest);
  if (largest2 >= kDominant) {
    if (biggest == kGain) {
      out.kind = NullDirectionKind::kGainUnseen;
    } else if (biggest == kOffset) {
      out.kind = NullDirectionKind::kOffsetUnseen;
    } else {
      out.kind = NullDirectionKind::kJointCoordinate;
      out.parameter = static_cast<int>(biggest);
    }
    return out;
  }
  if (offset2 + gain2 >= kDominant && offset2 >= kSignificant && gain2 >= kSignificant) {
    out.kind = NullDirectionKind::kOffsetAgainstGain;
    return out;
  }
  if (offset2 >= kSignificant && offset2 + along2 >= kDominant) {
    out.kind = NullDirectionKind::kOffsetAlongLeg;
    return out;
  }
  if (joints2 >= kDominant && (da - db_base).squaredNorm() <= (1 - kDominant) * joints2) {
    out.kind = NullDirectionKind::kJointsTogether;
    return out;
  }
  std::vector<int> named;
  for (int j = 0; j < kLegParameters; ++j)
    if (d[j] * d[j] >= kNamed) named.push_back(j);
  std::sort(named.begin(), named.end(),
            [&](int x, int y) { return std::abs(d[x]) > std::abs(d[y]); });
  out.kind = NullDirectionKind::kCombination;
  for (const int j : named) out.components.emplace_back(j, d[j]);
  return out;
}

std::vector<NullDirection> classify_null_directions(int leg, const LegUncertainty& uncertainty,
                                                    const Geometry<double>& nominal) {
  std::vector<NullDirection> out;
  for (int k = 0; k < uncertainty.null_directions.cols(); ++k)
    out.push_back(classify_null_direction(leg, uncertainty.null_directions.col(k), nominal));
  return out;
}

}  // namespace hexapod
