// Verifies calibration/target_residuals.hpp: every term's analytic Jacobian equals central
// differences of its residuals, at turns of zero, below the series bound and of a tenth of a
// radian, and the left Jacobian J(w) is the derivative of exp(w) y.
#include "hexapod/calibration/target_residuals.hpp"

#include <gtest/gtest.h>

#include <array>
#include <functional>
#include <random>
#include <vector>

#include "hexapod/calibration/fit.hpp"
#include "hexapod/core/rotation.hpp"

namespace hexapod::target_residuals_test {
namespace {

// Central differences with step h on quantities of order 1 (m, rad; the scales below are 1):
// truncation ~h^2 |f'''| ~ 1e-12, rounding ~1e-16 / h ~ 1e-10. The analytic values agree with
// both to 1e-8.
constexpr double kStep = 1e-6;
constexpr double kAgreement = 1e-8;

// The turns tried: zero, inside the series branch of J (|w| < 1e-4) and well outside it.
const std::vector<Vec3<double>>& turns() {
  static const std::vector<Vec3<double>> w = {Vec3<double>::Zero(), Vec3<double>(3e-5, -2e-5, 1e-5),
                                              Vec3<double>(0.08, -0.05, 0.03)};
  return w;
}

using Evaluate = std::function<bool(const double* const*, double*, double**)>;

// Compares the analytic Jacobian of every block with central differences.
void expect_jacobians(const Evaluate& evaluate, std::vector<std::vector<double>> blocks,
                      int residuals) {
  std::vector<const double*> parameters;
  for (const std::vector<double>& b : blocks) parameters.push_back(b.data());
  std::vector<std::vector<double>> analytic(blocks.size());
  std::vector<double*> jacobians;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    analytic[b].resize(residuals * blocks[b].size());
    jacobians.push_back(analytic[b].data());
  }
  std::vector<double> r0(residuals);
  ASSERT_TRUE(evaluate(parameters.data(), r0.data(), jacobians.data()));
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    for (std::size_t c = 0; c < blocks[b].size(); ++c) {
      std::vector<double> plus(residuals), minus(residuals);
      const double saved = blocks[b][c];
      blocks[b][c] = saved + kStep;
      evaluate(parameters.data(), plus.data(), nullptr);
      blocks[b][c] = saved - kStep;
      evaluate(parameters.data(), minus.data(), nullptr);
      blocks[b][c] = saved;
      for (int r = 0; r < residuals; ++r)
        EXPECT_NEAR(analytic[b][r * blocks[b].size() + c], (plus[r] - minus[r]) / (2 * kStep),
                    kAgreement)
            << "block " << b << " column " << c << " residual " << r;
    }
  }
}

std::vector<double> motion_block(const Vec3<double>& w, const Vec3<double>& t) {
  return {w[0], w[1], w[2], t[0], t[1], t[2]};
}

TEST(TargetResiduals, LeftJacobianIsTheDerivativeOfTheExponential) {
  const Vec3<double> y(0.3, -0.7, 0.5);
  for (const Vec3<double>& w : turns()) {
    const Mat3<double> analytic =
        -skew(Vec3<double>(rotation_from_vector(w) * y)) * rotation_left_jacobian(w);
    for (int c = 0; c < 3; ++c) {
      Vec3<double> dw = Vec3<double>::Zero();
      dw[c] = kStep;
      const Vec3<double> numeric = (rotation_from_vector(Vec3<double>(w + dw)) * y -
                                    rotation_from_vector(Vec3<double>(w - dw)) * y) /
                                   (2 * kStep);
      for (int r = 0; r < 3; ++r) EXPECT_NEAR(analytic(r, c), numeric[r], kAgreement) << w;
    }
  }
}

TEST(TargetResiduals, LegJacobiansMatchCentralDifferences) {
  const Mat3<double> frame_r0 = tip_tilt_twist(0.1, -0.2, 0.7);
  const Mat3<double> pose_r0 = tip_tilt_twist(-0.02, 0.01, 0.3);
  for (const Vec3<double>& w : turns()) {
    const LegTerm term{&frame_r0, &pose_r0, 0.61, 1.3};
    const std::vector<double> leg = {0.46, 0.55, 0.1, 0.6, 0.1, -0.1, 0.002, 1.001};
    expect_jacobians(
        [&](const double* const* p, double* r, double** j) { return term.evaluate(p, r, j); },
        {motion_block(w, {2.0, -0.5, 0.3}), motion_block(-w, {0.1, 0.2, -1.1}), leg}, 1);
  }
}

TEST(TargetResiduals, TargetJacobiansMatchCentralDifferences) {
  const Mat3<double> r0 = tip_tilt_twist(0.3, 0.1, -0.4);
  for (const Vec3<double>& w : turns()) {
    const SurveyedTargetTerm surveyed{&r0, {0.6, 0.1, 0.05}, {1.0, 2.0, 0.5}, 0.7};
    expect_jacobians(
        [&](const double* const* p, double* r, double** j) { return surveyed.evaluate(p, r, j); },
        {motion_block(w, {0.4, -0.2, 1.5})}, 3);
    const EstimatedTargetTerm estimated{&r0, {1.0, 2.0, 0.5}, 0.7};
    expect_jacobians(
        [&](const double* const* p, double* r, double** j) { return estimated.evaluate(p, r, j); },
        {motion_block(w, {0.4, -0.2, 1.5}), {0.6, 0.1, 0.05}}, 3);
    const BaseTargetTerm base{&r0, {0.8, -0.3, 0.0}, {1.0, 2.0, 0.5}, 0.7};
    expect_jacobians(
        [&](const double* const* p, double* r, double** j) { return base.evaluate(p, r, j); },
        {motion_block(w, {2.0, -0.5, 0.3})}, 3);
  }
}

TEST(TargetResiduals, ResidualsAreTheModel) {
  const Mat3<double> frame_r0 = tip_tilt_twist(0.1, -0.2, 0.7);
  const Mat3<double> pose_r0 = tip_tilt_twist(-0.02, 0.01, 0.3);
  const Vec3<double> w(0.01, 0.02, -0.03);
  const std::vector<double> frame = motion_block(w, {2.0, -0.5, 0.3});
  const std::vector<double> pose = motion_block(-w, {0.1, 0.2, -1.1});
  const std::vector<double> leg = {0.46, 0.55, 0.1, 0.6, 0.1, -0.1, 0.002, 1.001};
  const Pose<double> base_T_tracker{rotation_from_vector(w) * frame_r0, {2.0, -0.5, 0.3}};
  const Pose<double> tracker_T_platform{rotation_from_vector(Vec3<double>(-w)) * pose_r0,
                                        {0.1, 0.2, -1.1}};
  const Vec3<double> a(0.46, 0.55, 0.1), b(0.6, 0.1, -0.1);
  const double reading = 0.61, scale = 1.3;
  const LegTerm term{&frame_r0, &pose_r0, reading, scale};
  const double* p[] = {frame.data(), pose.data(), leg.data()};
  double residual = 0;
  ASSERT_TRUE(term.evaluate(p, &residual, nullptr));
  const double expected =
      scale * ((base_T_tracker * (tracker_T_platform * b) - a).norm() - 0.002 - 1.001 * reading);
  EXPECT_NEAR(residual, expected, 1e-15);

  const Vec3<double> c(0.8, -0.3, 0.0), z(1.0, 2.0, 0.5);
  const BaseTargetTerm base{&frame_r0, c, z, 0.7};
  const double* q[] = {frame.data()};
  Vec3<double> e;
  ASSERT_TRUE(base.evaluate(q, e.data(), nullptr));
  EXPECT_LT((e - 0.7 * (base_T_tracker.inverse() * c - z)).norm(), 1e-15);
}

}  // namespace
}  // namespace hexapod::target_residuals_test
