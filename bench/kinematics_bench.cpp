// Measures the kinematics of src/core on the note's configuration 2 (Table 2), each beside a naive
// baseline:
//   inverse kinematics     leg_lengths(g, pose)                      (no simpler method exists)
//   Jacobian at the focal  length_jacobian(g, pose, p_focal)         vs central differences of IK
//   plane                                                            (12 leg_lengths calls)
//   forward kinematics     forward_kinematics(g, lengths, nominal)   vs Newton with a central-
//                                                                    difference Jacobian
// Every timed call takes the next of 64 precomputed poses 1-5 mm and 0.1-0.5 deg from the nominal
// pose (or their leg lengths), so the compiler cannot hoist the work out of the loop. main()
// checks, once and untimed, that each baseline agrees with the code it is measured against, and
// aborts if not. Results are per call, ns.
#include <benchmark/benchmark.h>

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "analysis/note_values.hpp"
#include "core/forward_kinematics.hpp"
#include "core/kinematics.hpp"
#include "core/ring_geometry.hpp"
#include "core/rotation.hpp"
#include "core/units.hpp"

namespace hexapod {
namespace {

constexpr int kPoseCount = 64;  // a power of two: the index wraps with a mask
constexpr double kMinTranslation = 1 * units::kMm, kMaxTranslation = 5 * units::kMm;
constexpr double kMinAngle = 0.1 * units::kDeg, kMaxAngle = 0.5 * units::kDeg;
// Central-difference steps of the baselines: 1 um and 1 urad. Truncation error ~ h^2 / L ~ 1e-12,
// rounding ~ eps L / h ~ 1e-10 (relative to entries of order 1).
constexpr double kTranslationStep = 1e-6;  // m
constexpr double kRotationStep = 1e-6;     // rad
// How closely the baselines must agree with the code they are compared with.
constexpr double kJacobianAgreement = 1e-7;  // entries are O(1) m/m and O(0.1-1) m/rad
constexpr double kFkAgreement = 1e-11;       // m and rad; both stop at a residual ~7e-14 m
constexpr int kFkMaxIterations = 50;
constexpr double kFkRelativeTolerance = 1e-13;  // the same stopping rule as FkOptions

struct Setup {
  Geometry<double> geometry;
  std::array<Pose<double>, kPoseCount> poses;
  std::array<Vec6<double>, kPoseCount> lengths;
};

// A unit vector in a uniformly random direction.
Vec3<double> random_direction(std::mt19937& rng) {
  std::normal_distribution<double> normal;
  Vec3<double> v;
  do {
    v = Vec3<double>(normal(rng), normal(rng), normal(rng));
  } while (v.norm() < 1e-6);
  return v.normalized();
}

const Setup& setup() {
  static const Setup s = [] {
    Setup out;
    out.geometry = ring_geometry(note::configuration(2));
    std::mt19937 rng(20080101);
    std::uniform_real_distribution<double> translation(kMinTranslation, kMaxTranslation);
    std::uniform_real_distribution<double> angle(kMinAngle, kMaxAngle);
    const Vec3<double> plate = out.geometry.reference(ReferencePoint::kMotionPlate);
    for (int k = 0; k < kPoseCount; ++k) {
      const Vec3<double> dt = translation(rng) * random_direction(rng);
      const Vec3<double> rotation_vector = angle(rng) * random_direction(rng);
      out.poses[k] =
          pose_about(out.geometry, plate, dt, rotation_from_vector<double>(rotation_vector));
      out.lengths[k] = leg_lengths(out.geometry, out.poses[k]);
    }
    return out;
  }();
  return s;
}

// The small rotations about the base x, y, z axes by +h and -h, built once.
struct SmallRotations {
  std::array<Mat3<double>, 3> plus, minus;
};
const SmallRotations& small_rotations() {
  static const SmallRotations r = [] {
    SmallRotations out;
    for (int k = 0; k < 3; ++k) {
      Vec3<double> v = Vec3<double>::Zero();
      v[k] = kRotationStep;
      out.plus[k] = rotation_from_vector<double>(v);
      out.minus[k] = rotation_from_vector<double>((-v).eval());
    }
    return out;
  }();
  return r;
}

// Baseline: the Jacobian at p_platform by central differences of IK, 12 leg_lengths calls.
// Translations move the platform; rotations turn it about the reference point's current position.
Mat6<double> central_difference_jacobian(const Geometry<double>& g, const Pose<double>& pose,
                                         const Vec3<double>& p_platform) {
  const SmallRotations& rot = small_rotations();
  const Vec3<double> p_base = pose * p_platform;
  Mat6<double> j;
  for (int k = 0; k < 3; ++k) {
    Pose<double> plus = pose, minus = pose;
    plus.translation[k] += kTranslationStep;
    minus.translation[k] -= kTranslationStep;
    j.col(k) = (leg_lengths(g, plus) - leg_lengths(g, minus)) / (2 * kTranslationStep);
  }
  for (int k = 0; k < 3; ++k) {
    Pose<double> plus, minus;
    plus.rotation = rot.plus[k] * pose.rotation;
    plus.translation = rot.plus[k] * (pose.translation - p_base) + p_base;
    minus.rotation = rot.minus[k] * pose.rotation;
    minus.translation = rot.minus[k] * (pose.translation - p_base) + p_base;
    j.col(3 + k) = (leg_lengths(g, plus) - leg_lengths(g, minus)) / (2 * kRotationStep);
  }
  return j;
}

struct NaiveFkResult {
  bool converged = false;
  Pose<double> pose;
  int iterations = 0;
};

// Baseline: plain Newton from the seed with the central-difference Jacobian at the platform
// origin, t <- t + dt, R <- exp(dtheta) R; no line search, no singularity or assembly-mode tests.
// Same stopping rule as forward_kinematics: every residual below 1e-13 of the longest leg.
NaiveFkResult naive_forward_kinematics(const Geometry<double>& g, const Vec6<double>& target,
                                       const Pose<double>& seed) {
  NaiveFkResult result;
  result.pose = seed;
  const double tolerance = kFkRelativeTolerance * target.maxCoeff();
  const Vec3<double> origin = Vec3<double>::Zero();
  for (result.iterations = 0; result.iterations <= kFkMaxIterations; ++result.iterations) {
    const Vec6<double> residual = target - leg_lengths(g, result.pose);
    if (residual.cwiseAbs().maxCoeff() <= tolerance) {
      result.converged = true;
      return result;
    }
    const Mat6<double> j = central_difference_jacobian(g, result.pose, origin);
    const Vec6<double> step = Eigen::PartialPivLU<Mat6<double>>(j).solve(residual);
    result.pose.rotation =
        rotation_from_vector<double>(step.tail<3>().eval()) * result.pose.rotation;
    result.pose.translation += step.head<3>();
  }
  return result;
}

double pose_error(const Pose<double>& a, const Pose<double>& b) {
  return std::max((a.translation - b.translation).cwiseAbs().maxCoeff(),
                  (a.rotation - b.rotation).cwiseAbs().maxCoeff());
}

[[noreturn]] void fail(const char* what, int pose, double value) {
  std::fprintf(stderr, "kinematics_bench: %s (pose %d: %.3g)\n", what, pose, value);
  std::abort();
}

// Once, untimed: the baselines agree with the code they are compared with; FK recovers each pose.
void verify() {
  const Setup& s = setup();
  const Geometry<double>& g = s.geometry;
  const Vec3<double>& focal = g.reference(ReferencePoint::kFocalPlane);
  double worst_jacobian = 0, worst_fk = 0, worst_naive_fk = 0;
  for (int k = 0; k < kPoseCount; ++k) {
    const double dj =
        (central_difference_jacobian(g, s.poses[k], focal) - length_jacobian(g, s.poses[k], focal))
            .cwiseAbs()
            .maxCoeff();
    if (!(dj < kJacobianAgreement)) fail("central-difference Jacobian disagrees", k, dj);
    const FkResult<double> fk = forward_kinematics(g, s.lengths[k], g.base_T_platform_nominal);
    if (fk.status != FkStatus::kConverged) fail("forward_kinematics did not converge", k, 0);
    const double e = pose_error(fk.pose, s.poses[k]);
    if (!(e < kFkAgreement)) fail("forward_kinematics missed the pose", k, e);
    const NaiveFkResult naive =
        naive_forward_kinematics(g, s.lengths[k], g.base_T_platform_nominal);
    if (!naive.converged) fail("naive FK did not converge", k, 0);
    const double en = pose_error(naive.pose, s.poses[k]);
    if (!(en < kFkAgreement)) fail("naive FK missed the pose", k, en);
    worst_jacobian = std::max(worst_jacobian, dj);
    worst_fk = std::max(worst_fk, e);
    worst_naive_fk = std::max(worst_naive_fk, en);
  }
  std::fprintf(stderr,
               "kinematics_bench: %d poses; central differences match the analytic Jacobian "
               "within %.1e; FK and naive FK recover every pose within %.1e and %.1e\n",
               kPoseCount, worst_jacobian, worst_fk, worst_naive_fk);
}

double mean_iterations(bool naive) {
  const Setup& s = setup();
  const Pose<double>& seed = s.geometry.base_T_platform_nominal;
  double total = 0;
  for (int k = 0; k < kPoseCount; ++k) {
    if (naive)
      total += naive_forward_kinematics(s.geometry, s.lengths[k], seed).iterations;
    else
      total += forward_kinematics(s.geometry, s.lengths[k], seed).iterations;
  }
  return total / kPoseCount;
}

void BM_LegLengths(benchmark::State& state) {
  const Setup& s = setup();
  int k = 0;
  for (auto _ : state) {
    Vec6<double> lengths = leg_lengths(s.geometry, s.poses[k]);
    benchmark::DoNotOptimize(lengths);
    k = (k + 1) & (kPoseCount - 1);
  }
}
BENCHMARK(BM_LegLengths);

void BM_LengthJacobian_FocalPlane(benchmark::State& state) {
  const Setup& s = setup();
  const Vec3<double> focal = s.geometry.reference(ReferencePoint::kFocalPlane);
  int k = 0;
  for (auto _ : state) {
    Mat6<double> j = length_jacobian(s.geometry, s.poses[k], focal);
    benchmark::DoNotOptimize(j);
    k = (k + 1) & (kPoseCount - 1);
  }
}
BENCHMARK(BM_LengthJacobian_FocalPlane);

void BM_LengthJacobian_FocalPlane_CentralDifferences(benchmark::State& state) {
  const Setup& s = setup();
  const Vec3<double> focal = s.geometry.reference(ReferencePoint::kFocalPlane);
  int k = 0;
  for (auto _ : state) {
    Mat6<double> j = central_difference_jacobian(s.geometry, s.poses[k], focal);
    benchmark::DoNotOptimize(j);
    k = (k + 1) & (kPoseCount - 1);
  }
}
BENCHMARK(BM_LengthJacobian_FocalPlane_CentralDifferences);

void BM_ForwardKinematics(benchmark::State& state) {
  const Setup& s = setup();
  int k = 0;
  for (auto _ : state) {
    FkResult<double> fk =
        forward_kinematics(s.geometry, s.lengths[k], s.geometry.base_T_platform_nominal);
    benchmark::DoNotOptimize(fk);
    k = (k + 1) & (kPoseCount - 1);
  }
  state.counters["newton_iterations"] = mean_iterations(false);
}
BENCHMARK(BM_ForwardKinematics);

void BM_ForwardKinematics_NewtonFiniteDifferences(benchmark::State& state) {
  const Setup& s = setup();
  int k = 0;
  for (auto _ : state) {
    NaiveFkResult fk =
        naive_forward_kinematics(s.geometry, s.lengths[k], s.geometry.base_T_platform_nominal);
    benchmark::DoNotOptimize(fk);
    k = (k + 1) & (kPoseCount - 1);
  }
  state.counters["newton_iterations"] = mean_iterations(true);
}
BENCHMARK(BM_ForwardKinematics_NewtonFiniteDifferences);

}  // namespace
}  // namespace hexapod

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  hexapod::verify();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
