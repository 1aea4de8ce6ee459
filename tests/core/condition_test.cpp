// Verifies core/condition.hpp: the exact condition number kappa_2 = sigma_max / sigma_min (from the
// eigenvalues of J^T J in any orthonormal basis) against Eigen's JacobiSVD, and the certified upper
// bound (Cauchy interlacing, then two Cholesky proofs) on random matrices and on the Jacobians of
// the note's designs at poses about the nominal one: never below kappa_2, within its slack of it
// when a bound is proved, and +infinity (never a wrong value) when the basis is poor or J singular.
#include "hexapod/core/condition.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/units.hpp"
#include "support/note_designs.hpp"
#include "support/random_poses.hpp"
#include "support/test_report.hpp"

namespace hexapod::condition_test {
namespace {

using support::kAllReferencePoints;
using support::note_geometry;
using support::random_pose_about;
using support::report_measurement;

// condition_number against the SVD for kappa_2 <= ~30: the Gram matrix squares kappa_2, so its
// smallest eigenvalue carries a relative error of ~eps kappa_2^2 ~ 2e-13 (the square root halves
// it) and JacobiSVD's sigma_min ~eps kappa_2; 1e-12 leaves a few times that.
constexpr double kExactRelative = 1e-12;
// "Never below kappa_2": the Cholesky proofs decide in floating point, so a bound may fall short of
// kappa_2 by the rounding of A's extreme eigenvalues, ~eps kappa_2^2 relative; with the SVD's own
// error, the same 1e-12.
constexpr double kNeverBelowRelative = 1e-12;
// A proved bound is sqrt(U / L) <= kappa_2 sqrt((1 + s) / (1 - s)) ~ kappa_2 (1 + s), s the slack
// (interlacing puts the Ritz values inside [lambda_min, lambda_max]); the brief's 3 s is loose.
constexpr double kProvedBoundFactor = 1 + 3 * kConditionBoundSlack;
// The displacements of the range-of-motion sweeps: +-10 mm, +-0.5 deg about the nominal pose.
constexpr double kMaxTranslation = 10 * units::kMm;
constexpr double kMaxAngle = 0.5 * units::kDeg;
// kappa_2 = 1e6: A's smallest eigenvalue carries ~eps kappa_2^2 ~ 2e-4 relative error (halved by
// the square root).
constexpr double kIllConditionedRelative = 1e-3;
// symmetric_2x2_eigenvalues on O(1) entries: a few ulps.
constexpr double kRoundoff = 1e-14;
// Normal random entries up to ~4: the same few ulps of the larger magnitudes.
constexpr double kRandomRoundoff = 4 * kRoundoff;

double svd_condition(const Mat6<double>& j) {
  const Eigen::JacobiSVD<Mat6<double>> svd(j);
  const Vec6<double> sigma = svd.singularValues();  // descending
  return sigma[0] / sigma[5];
}

Mat6<double> random_orthogonal(std::mt19937& rng) {
  std::normal_distribution<double> normal;
  Mat6<double> m;
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) m(r, c) = normal(rng);
  const Eigen::HouseholderQR<Mat6<double>> qr(m);
  const Mat6<double> q = qr.householderQ();
  return q;
}

// Q1 diag(sigma) Q2^T with the singular values uniform in [1, max_sigma]: kappa_2 <= max_sigma.
Mat6<double> random_matrix(double max_sigma, std::mt19937& rng) {
  std::uniform_real_distribution<double> sigma(1.0, max_sigma);
  Vec6<double> s;
  for (int k = 0; k < 6; ++k) s[k] = sigma(rng);
  const Mat6<double> q1 = random_orthogonal(rng), q2 = random_orthogonal(rng);
  const Mat6<double> j = q1 * s.asDiagonal() * q2.transpose();
  return j;
}

// The mean distance of the platform joints from p (as analysis/range_of_motion.cpp scales).
double mean_joint_distance(const Geometry<double>& g, const Vec3<double>& p_platform) {
  double sum = 0;
  for (int i = 0; i < kLegs; ++i) sum += (g.b_platform[i] - p_platform).norm();
  return sum / kLegs;
}

// The Jacobian at p with the rotation columns divided by a length: dimensionless.
Mat6<double> scaled_jacobian(const Geometry<double>& g, const Pose<double>& pose,
                             const Vec3<double>& p_platform, double length) {
  Mat6<double> j = length_jacobian(g, pose, p_platform);
  j.rightCols<3>() /= length;
  return j;
}

double relative_error(double value, double reference) {
  return std::abs(value - reference) / reference;
}

TEST(Condition, ExactMatchesSvdForRandomMatricesInAnyBasis) {
  std::mt19937 rng(11);
  double worst = 0;
  for (int k = 0; k < 300; ++k) {
    const Mat6<double> j = random_matrix(30, rng);
    const double expected = svd_condition(j);
    for (const Mat6<double>& basis :
         {Mat6<double>(Mat6<double>::Identity()), random_orthogonal(rng), gram_eigenvectors(j)}) {
      const double kappa = condition_number(j, basis);
      worst = std::max(worst, relative_error(kappa, expected));
      EXPECT_NEAR(kappa, expected, kExactRelative * expected) << k;
    }
  }
  report_measurement("condition_vs_svd_worst_relative", worst, "");
}

TEST(Condition, ExactMatchesSvdForHexapodJacobians) {
  std::mt19937 rng(12);
  double worst = 0;
  for (const int which : {1, 2}) {
    const Geometry<double> g = note_geometry(which);
    for (const ReferencePoint plane : kAllReferencePoints) {
      const Vec3<double> p = g.reference(plane);
      const double length = mean_joint_distance(g, p);
      const Mat6<double> nominal_basis =
          gram_eigenvectors(scaled_jacobian(g, g.base_T_platform_nominal, p, length));
      for (int k = 0; k < 100; ++k) {
        const Pose<double> pose = random_pose_about(g, p, kMaxTranslation, kMaxAngle, rng);
        // The length scale as range_of_motion takes it, and 1 m (the rotation columns unscaled).
        for (const double scale : {length, 1.0}) {
          const Mat6<double> j = scaled_jacobian(g, pose, p, scale);
          const double expected = svd_condition(j);
          for (const Mat6<double>& basis :
               {Mat6<double>(Mat6<double>::Identity()), random_orthogonal(rng), nominal_basis}) {
            const double kappa = condition_number(j, basis);
            worst = std::max(worst, relative_error(kappa, expected));
            EXPECT_NEAR(kappa, expected, kExactRelative * expected) << which << " " << k;
          }
        }
      }
    }
  }
  report_measurement("condition_vs_svd_worst_relative", worst, "");
}

// The bound over poses within (max_translation, max_angle) of nominal, both designs, every plane,
// with the nominal eigenvectors: never below kappa_2, within its slack when proved. Returns the
// fraction proved.
double check_bound_over_poses(double max_translation, double max_angle, int poses_per_plane,
                              std::mt19937& rng) {
  int proved = 0, total = 0;
  double worst_ratio = 1;
  for (const int which : {1, 2}) {
    const Geometry<double> g = note_geometry(which);
    for (const ReferencePoint plane : kAllReferencePoints) {
      const Vec3<double> p = g.reference(plane);
      const double length = mean_joint_distance(g, p);
      const Mat6<double> basis =
          gram_eigenvectors(scaled_jacobian(g, g.base_T_platform_nominal, p, length));
      for (int k = 0; k < poses_per_plane; ++k) {
        const Pose<double> pose = random_pose_about(g, p, max_translation, max_angle, rng);
        const Mat6<double> j = scaled_jacobian(g, pose, p, length);
        const double kappa = svd_condition(j);
        const double bound = condition_upper_bound(j, basis);
        ++total;
        EXPECT_GE(bound, kappa * (1 - kNeverBelowRelative)) << which << " " << k;
        if (!std::isfinite(bound)) continue;
        ++proved;
        worst_ratio = std::max(worst_ratio, bound / kappa);
        EXPECT_LE(bound, kappa * kProvedBoundFactor) << which << " " << k;
      }
    }
  }
  report_measurement("bound_over_kappa_worst", worst_ratio, "");
  return static_cast<double>(proved) / total;
}

TEST(Condition, BoundIsNeverBelowAndProvedBoundsAreTightOverTheRangeOfMotion) {
  // +-10 mm, +-0.5 deg: the rotation mixes the top pair with a close third eigenvalue (0.1 apart
  // at the focal plane), so the Ritz values can miss by more than the slack and the proof then
  // fails (about 1 pose in 5, the exact value is computed instead); never a wrong bound.
  std::mt19937 rng(13);
  const double proved = check_bound_over_poses(kMaxTranslation, kMaxAngle, 1000, rng);
  EXPECT_GT(proved, 0.5);
  report_measurement("bound_fraction_proved", proved, "");
}

TEST(Condition, BoundIsAlwaysProvedInAnRfiSizedBox) {
  // +-2 mm, +-0.1 deg (the shipped requirement's tip/tilt is +-400 arcsec = 0.11 deg): the Ritz
  // values stay within 5e-4 of the extreme eigenvalues, inside the slack, so every pose is proved.
  std::mt19937 rng(18);
  EXPECT_EQ(check_bound_over_poses(2 * units::kMm, 0.1 * units::kDeg, 300, rng), 1.0);
}

TEST(Condition, PoorBasisGivesInfinityNotAWrongValue) {
  std::mt19937 rng(14);
  const double infinity = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 200; ++k) {
    // Ill conditioned: singular values spread over [1, 1000]; the Ritz values of a random
    // subspace lie far inside the spectrum, so a Cholesky proof fails.
    const Vec6<double> spread = (Vec6<double>() << 1, 3, 10, 30, 300, 1000).finished();
    const Mat6<double> q1 = random_orthogonal(rng), q2 = random_orthogonal(rng);
    const Mat6<double> j = q1 * spread.asDiagonal() * q2.transpose();
    const double kappa = svd_condition(j);
    const double bound = condition_upper_bound(j, random_orthogonal(rng));
    EXPECT_EQ(bound, infinity) << k;
    EXPECT_GE(bound, kappa * (1 - kNeverBelowRelative)) << k;
  }
  // Well conditioned with a random basis: proved or not, never below kappa_2.
  for (int k = 0; k < 200; ++k) {
    const Mat6<double> j = random_matrix(3, rng);
    const double kappa = svd_condition(j);
    const double bound = condition_upper_bound(j, random_orthogonal(rng));
    EXPECT_GE(bound, kappa * (1 - kNeverBelowRelative)) << k;
    if (std::isfinite(bound)) {
      EXPECT_LE(bound, kappa * kProvedBoundFactor) << k;
    }
  }
}

TEST(Condition, SingularMatrixGivesInfinityFromBoth) {
  std::mt19937 rng(15);
  const double infinity = std::numeric_limits<double>::infinity();
  const Geometry<double> g = note_geometry(2);
  const Vec3<double> p = g.reference(ReferencePoint::kFocalPlane);
  std::vector<Mat6<double>> singular = {scaled_jacobian(g, g.base_T_platform_nominal, p, 1.0)};
  for (int k = 0; k < 20; ++k) singular.push_back(random_matrix(10, rng));
  for (Mat6<double>& j : singular) {
    j.row(3) = j.row(1);  // two equal rows: rank 5
    for (const Mat6<double>& basis :
         {Mat6<double>(Mat6<double>::Identity()), random_orthogonal(rng), gram_eigenvectors(j)}) {
      EXPECT_EQ(condition_number(j, basis), infinity);
      EXPECT_EQ(condition_upper_bound(j, basis), infinity);
    }
  }
}

TEST(Condition, ConditionAboveAbout1e7CountsAsSingular) {
  // kappa_2 = 1e6 is still resolved (A's smallest eigenvalue is 1e-12 of its largest, well above
  // the rounding); 1e8 puts it at 1e-16, inside the rounding: +infinity from both.
  std::mt19937 rng(19);
  const double infinity = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 20; ++k) {
    const Mat6<double> q1 = random_orthogonal(rng), q2 = random_orthogonal(rng);
    const Vec6<double> resolved = (Vec6<double>() << 1e-6, 0.1, 0.3, 0.5, 0.7, 1).finished();
    const Mat6<double> j = q1 * resolved.asDiagonal() * q2.transpose();
    const Mat6<double> basis = gram_eigenvectors(j);
    const double kappa = svd_condition(j);
    EXPECT_NEAR(condition_number(j, basis), kappa, kIllConditionedRelative * kappa) << k;
    EXPECT_GE(condition_upper_bound(j, basis), kappa * (1 - kIllConditionedRelative)) << k;
    const Vec6<double> unresolved = (Vec6<double>() << 1e-8, 0.1, 0.3, 0.5, 0.7, 1).finished();
    const Mat6<double> singular = q1 * unresolved.asDiagonal() * q2.transpose();
    for (const Mat6<double>& b :
         {gram_eigenvectors(singular), Mat6<double>(Mat6<double>::Identity())}) {
      EXPECT_EQ(condition_number(singular, b), infinity) << k;
      EXPECT_EQ(condition_upper_bound(singular, b), infinity) << k;
    }
  }
}

TEST(Condition, DegeneratePairsAtTheTopAndBottomWithTheirOwnEigenvectors) {
  std::mt19937 rng(16);
  const Vec6<double> sigma = (Vec6<double>() << 1, 1, 2, 3, 5, 5).finished();
  for (int k = 0; k < 50; ++k) {
    const Mat6<double> q1 = random_orthogonal(rng), q2 = random_orthogonal(rng);
    for (const Mat6<double>& j : {Mat6<double>(q1 * sigma.asDiagonal() * q1.transpose()),
                                  Mat6<double>(q1 * sigma.asDiagonal() * q2.transpose())}) {
      const Mat6<double> basis = gram_eigenvectors(j);
      EXPECT_NEAR(condition_number(j, basis), 5, kExactRelative * 5) << k;
      const double bound = condition_upper_bound(j, basis);
      EXPECT_GE(bound, 5 * (1 - kNeverBelowRelative)) << k;
      EXPECT_LE(bound, 5 * kProvedBoundFactor) << k;
    }
  }
}

TEST(Condition, Symmetric2x2EigenvaluesMatchTheClosedForm) {
  struct Case {
    double a, b, c, lo, hi;
  };
  const double root2 = std::sqrt(2.0);
  for (const Case& t : {Case{2, 0, 5, 2, 5}, Case{5, 0, 2, 2, 5}, Case{2, 1, 2, 1, 3},
                        Case{0, 1, 0, -1, 1}, Case{1, -1, 1, 0, 2}, Case{3, 0, 3, 3, 3},
                        Case{1, 1, 0, (1 - std::sqrt(5.0)) / 2, (1 + std::sqrt(5.0)) / 2},
                        Case{0, 1, 1, (1 - std::sqrt(5.0)) / 2, (1 + std::sqrt(5.0)) / 2},
                        Case{1, 1, -1, -root2, root2}}) {
    double lo, hi;
    detail::symmetric_2x2_eigenvalues(t.a, t.b, t.c, &lo, &hi);
    EXPECT_NEAR(lo, t.lo, kRoundoff) << t.a << " " << t.b << " " << t.c;
    EXPECT_NEAR(hi, t.hi, kRoundoff) << t.a << " " << t.b << " " << t.c;
  }
  // Random entries: the trace and determinant, and Eigen's solver.
  std::mt19937 rng(17);
  std::normal_distribution<double> normal;
  for (int k = 0; k < 200; ++k) {
    const double a = normal(rng), b = normal(rng), c = normal(rng);
    double lo, hi;
    detail::symmetric_2x2_eigenvalues(a, b, c, &lo, &hi);
    EXPECT_LE(lo, hi);
    EXPECT_NEAR(lo + hi, a + c, kRandomRoundoff);
    EXPECT_NEAR(lo * hi, a * c - b * b, kRandomRoundoff * (1 + std::abs(a * c) + b * b));
    const Eigen::Matrix2d m = (Eigen::Matrix2d() << a, b, b, c).finished();
    const Eigen::Vector2d expected =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(m, Eigen::EigenvaluesOnly).eigenvalues();
    EXPECT_NEAR(lo, expected[0], kRandomRoundoff);
    EXPECT_NEAR(hi, expected[1], kRandomRoundoff);
  }
}

}  // namespace
}  // namespace hexapod::condition_test
