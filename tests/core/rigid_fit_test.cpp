#include "hexapod/core/rigid_fit.hpp"

#include <gtest/gtest.h>

#include <random>

namespace hexapod {
namespace {

Pose<double> some_pose() {
  return {rotation_from_vector(Vec3<double>(0.3, -1.1, 2.0)), Vec3<double>(0.5, -2.0, 0.25)};
}

TEST(RigidFit, RecoversAnExactMotionToRounding) {
  const Pose<double> truth = some_pose();
  const std::vector<Vec3<double>> from = {
      {0, 0, 0}, {1, 0, 0}, {0, 0.5, 0}, {0.2, 0.3, 0.7}, {-0.4, 0.1, 0.2}};
  std::vector<Vec3<double>> to;
  for (const Vec3<double>& p : from) to.push_back(truth * p);
  const std::optional<Pose<double>> fit = rigid_fit(from, to);
  ASSERT_TRUE(fit);
  EXPECT_LT((fit->rotation - truth.rotation).norm(), 1e-12);
  EXPECT_LT((fit->translation - truth.translation).norm(), 1e-12);
  EXPECT_NEAR(fit->rotation.determinant(), 1.0, 1e-12);
}

// Kabsch is the least-squares optimum: no small rigid perturbation of it lowers the cost.
TEST(RigidFit, IsTheLeastSquaresOptimumOfNoisyPoints) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0, 0.01);
  const Pose<double> truth = some_pose();
  std::vector<Vec3<double>> from, to;
  for (int k = 0; k < 20; ++k) {
    from.push_back(Vec3<double>(noise(rng), noise(rng), noise(rng)) * 100);
    to.push_back(truth * from.back() + Vec3<double>(noise(rng), noise(rng), noise(rng)));
  }
  const std::optional<Pose<double>> fit = rigid_fit(from, to);
  ASSERT_TRUE(fit);
  const auto cost = [&](const Pose<double>& t) {
    double c = 0;
    for (std::size_t k = 0; k < from.size(); ++k) c += (t * from[k] - to[k]).squaredNorm();
    return c;
  };
  const double best = cost(*fit);
  for (int axis = 0; axis < 6; ++axis) {
    for (const double step : {-1e-4, 1e-4}) {
      Vec3<double> v = Vec3<double>::Zero();
      v[axis % 3] = step;
      Pose<double> moved = *fit;
      if (axis < 3)
        moved.rotation = rotation_from_vector(v) * fit->rotation;
      else
        moved.translation += v;
      EXPECT_GT(cost(moved), best);
    }
  }
}

TEST(RigidFit, NeverReturnsAReflection) {
  // A mirror image: the best rotation, not the reflection that would fit it exactly.
  const std::vector<Vec3<double>> from = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  std::vector<Vec3<double>> to;
  for (const Vec3<double>& p : from) to.push_back(Vec3<double>(-p[0], p[1], p[2]));
  const std::optional<Pose<double>> fit = rigid_fit(from, to);
  ASSERT_TRUE(fit);
  EXPECT_NEAR(fit->rotation.determinant(), 1.0, 1e-12);
}

TEST(RigidFit, RefusesPointsOnALineAndMismatchedSets) {
  const std::vector<Vec3<double>> line = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}};
  EXPECT_FALSE(rigid_fit(line, line));
  const std::vector<Vec3<double>> two = {{0, 0, 0}, {1, 0, 0}};
  EXPECT_FALSE(rigid_fit(two, two));
  const std::vector<Vec3<double>> three = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  EXPECT_FALSE(rigid_fit(three, two));
  EXPECT_FALSE(rigid_fit(three, three, {1, 1}));
}

TEST(PoseAlgebra, InverseAndCompositionAreConsistent) {
  const Pose<double> a = some_pose();
  const Pose<double> identity = a * a.inverse();
  EXPECT_LT((identity.rotation - Mat3<double>::Identity()).norm(), 1e-14);
  EXPECT_LT(identity.translation.norm(), 1e-14);
  const Vec3<double> x(0.1, 0.2, 0.3);
  const Pose<double> b{rotation_from_vector(Vec3<double>(0.1, 0, 0.2)), Vec3<double>(1, 2, 3)};
  EXPECT_LT(((a * b) * x - a * (b * x)).norm(), 1e-14);
}

}  // namespace
}  // namespace hexapod
