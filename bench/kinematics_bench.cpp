// Measures the kinematics of src/hexapod/core on the note's configuration 2 (Table 2), each beside
// a naive baseline:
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

#include "hexapod/analysis/note_values.hpp"
#include "hexapod/core/forward_kinematics.hpp"
#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/ring_geometry.hpp"
#include "hexapod/core/rotation.hpp"
#include "hexapod/core/units.hpp"
#include "naive_kinematics.hpp"

namespace hexapod {
namespace {

using naive::central_difference_jacobian;
using naive::naive_forward_kinematics;
using naive::NaiveFkResult;

constexpr int kPoseCount = 64;  // a power of two: the index wraps with a mask
constexpr double kMinTranslation = 1 * units::kMm, kMaxTranslation = 5 * units::kMm;
constexpr double kMinAngle = 0.1 * units::kDeg, kMaxAngle = 0.5 * units::kDeg;
// How closely the baselines must agree with the code they are compared with.
constexpr double kJacobianAgreement = 1e-7;  // entries are O(1) m/m and O(0.1-1) m/rad
constexpr double kFkAgreement = 1e-11;       // m and rad; both stop at a residual ~7e-14 m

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
