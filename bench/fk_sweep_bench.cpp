// Forward kinematics over a million random poses: for the note's configuration 2, poses
// uniform in a box about the focal plane, their leg lengths by IK, then forward_kinematics from
// the nominal pose on those lengths. Reported per box (counters, not only time): the fraction
// that converged, the worst position and rotation error of a converged pose against the true one,
// the failures by status, and "wrong": converged poses off by more than kWrongPose (must be 0:
// FK reports failure rather than a wrong pose). Boxes:
//   rfi        the DECam RFI's range of motion (configs/requirements/decam-rfi.yaml): +-5 mm
//              lateral, +-10 mm focus, +-400 arcsec tip and tilt, no twist
//   4x rfi     four times that on every axis, plus +-1600 arcsec of twist
//   40x rfi    +-200 mm lateral, +-400 mm focus, +-4.4 deg on every angle: far beyond any
//              stroke, to see how far Newton from the nominal pose still converges
// One iteration is the whole million (poses drawn once, untimed, from a fixed seed). Beside each
// box, the naive baseline on the same million: Newton with a central-difference Jacobian and no
// safety checks (naive_kinematics.hpp), with the same counters (a non-converged naive solve counts
// as failed; it has no statuses).
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "hexapod/analysis/note_values.hpp"
#include "hexapod/core/forward_kinematics.hpp"
#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/ring_geometry.hpp"
#include "hexapod/core/rotation.hpp"
#include "hexapod/core/units.hpp"
#include "naive_kinematics.hpp"

namespace hexapod {
namespace {

constexpr int kPoses = 1000000;
// A converged pose further than this from the true one counts as wrong: FK stops at a leg
// residual of 1e-13 of a 0.7 m leg (7e-14 m), which the Jacobian's condition (~10 at the focal
// plane) maps to ~1e-12 m; 1 nm and 1 nrad is a thousand times that and far below any tolerance.
constexpr double kWrongPose = 1e-9;  // m, and rad

struct Box {
  std::array<double, 6> half;  // m, rad: x, y, z, theta_x, theta_y, theta_z
};

struct Sweep {
  std::vector<Pose<double>> poses;
  std::vector<Vec6<double>> lengths;
};

const Geometry<double>& geometry() {
  static const Geometry<double> g = ring_geometry(note::configuration(2));
  return g;
}

Sweep sweep(const Box& box) {
  std::mt19937_64 rng(20081);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Geometry<double>& g = geometry();
  const Vec3<double> p = g.reference(ReferencePoint::kFocalPlane);
  Sweep s;
  s.poses.reserve(kPoses);
  s.lengths.reserve(kPoses);
  for (int k = 0; k < kPoses; ++k) {
    std::array<double, 6> d;
    for (int a = 0; a < 6; ++a) d[a] = box.half[a] * unit(rng);
    const Pose<double> pose =
        pose_about(g, p, Vec3<double>(d[0], d[1], d[2]), tip_tilt_twist(d[3], d[4], d[5]));
    s.poses.push_back(pose);
    s.lengths.push_back(leg_lengths(g, pose));
  }
  return s;
}

// The pose and status of one solve, from forward_kinematics or the naive baseline.
struct Solved {
  int status;  // FkStatus (0: converged), or 0 / 1 (converged / not) for the naive solver
  int iterations;
  Pose<double> pose;
};
static_assert(static_cast<int>(FkStatus::kConverged) == 0);

Solved solve(const Geometry<double>& g, const Vec6<double>& lengths, bool naive) {
  if (naive) {
    const naive::NaiveFkResult fk =
        naive::naive_forward_kinematics(g, lengths, g.base_T_platform_nominal);
    return {fk.converged ? 0 : 1, fk.iterations, fk.pose};
  }
  const FkResult<double> fk = forward_kinematics(g, lengths, g.base_T_platform_nominal);
  return {static_cast<int>(fk.status), fk.iterations, fk.pose};
}

void run(benchmark::State& state, const Box& box, bool naive) {
  const Sweep s = sweep(box);
  const Geometry<double>& g = geometry();
  const Vec3<double> p = g.reference(ReferencePoint::kFocalPlane);
  std::array<long, 6> by_status{};
  double worst_position = 0, worst_angle = 0;
  long wrong = 0, iterations = 0;
  for (auto _ : state) {
    by_status.fill(0);
    worst_position = worst_angle = 0;
    wrong = iterations = 0;
    for (int k = 0; k < kPoses; ++k) {
      const Solved fk = solve(g, s.lengths[k], naive);
      ++by_status[fk.status];
      iterations += fk.iterations;
      if (fk.status != 0) continue;
      const double dp = (fk.pose * p - s.poses[k] * p).norm();
      const double da =
          Eigen::AngleAxisd(Mat3<double>(fk.pose.rotation * s.poses[k].rotation.transpose()))
              .angle();
      worst_position = std::max(worst_position, dp);
      worst_angle = std::max(worst_angle, std::abs(da));
      if (dp > kWrongPose || std::abs(da) > kWrongPose) ++wrong;
    }
  }
  state.counters["converged_fraction"] = static_cast<double>(by_status[0]) / kPoses;
  state.counters["worst_position_error_m"] = worst_position;
  state.counters["worst_angle_error_rad"] = worst_angle;
  state.counters["wrong_poses"] = static_cast<double>(wrong);
  state.counters["failed"] = static_cast<double>(kPoses - by_status[0]);
  state.counters["mean_iterations"] = static_cast<double>(iterations) / kPoses;
  state.counters["time_per_pose"] = benchmark::Counter(
      kPoses, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

constexpr double mm = units::kMm, arcsec = units::kArcsec;

const Box kRfiBox = Box{{5 * mm, 5 * mm, 10 * mm, 400 * arcsec, 400 * arcsec, 0}};
void BM_ForwardKinematicsMillionPoses_RfiBox(benchmark::State& state) {
  run(state, kRfiBox, false);
}
BENCHMARK(BM_ForwardKinematicsMillionPoses_RfiBox)->Unit(benchmark::kMillisecond)->Iterations(1);
void BM_NaiveNewtonMillionPoses_RfiBox(benchmark::State& state) { run(state, kRfiBox, true); }
BENCHMARK(BM_NaiveNewtonMillionPoses_RfiBox)->Unit(benchmark::kMillisecond)->Iterations(1);

const Box k4xRfiBox = Box{{20 * mm, 20 * mm, 40 * mm, 1600 * arcsec, 1600 * arcsec, 1600 * arcsec}};
void BM_ForwardKinematicsMillionPoses_4xRfiBox(benchmark::State& state) {
  run(state, k4xRfiBox, false);
}
BENCHMARK(BM_ForwardKinematicsMillionPoses_4xRfiBox)->Unit(benchmark::kMillisecond)->Iterations(1);
void BM_NaiveNewtonMillionPoses_4xRfiBox(benchmark::State& state) { run(state, k4xRfiBox, true); }
BENCHMARK(BM_NaiveNewtonMillionPoses_4xRfiBox)->Unit(benchmark::kMillisecond)->Iterations(1);

const Box k40xRfiBox =
    Box{{200 * mm, 200 * mm, 400 * mm, 16000 * arcsec, 16000 * arcsec, 16000 * arcsec}};
void BM_ForwardKinematicsMillionPoses_40xRfiBox(benchmark::State& state) {
  run(state, k40xRfiBox, false);
}
BENCHMARK(BM_ForwardKinematicsMillionPoses_40xRfiBox)->Unit(benchmark::kMillisecond)->Iterations(1);
void BM_NaiveNewtonMillionPoses_40xRfiBox(benchmark::State& state) { run(state, k40xRfiBox, true); }
BENCHMARK(BM_NaiveNewtonMillionPoses_40xRfiBox)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace hexapod

BENCHMARK_MAIN();
