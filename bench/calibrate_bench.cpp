// Measures `hexapod calibrate` on synthetic metrology of the note's configuration 2
// (simulate_metrology: 200 poses, seed 1, the default errors: 0.5 mm per joint coordinate, 1 mm
// offsets, 1 um reading noise, poses over +-20 mm, +-1 deg about the motion plate):
//   calibrate 42       calibrate() with the defaults: six legs x (a_i, b_i, offset_i), one
//                      8-parameter ceres::Problem per leg (gains held) with all its poses in one
//                      residual block, autodiff, LM with dense QR, then the SVD of each leg's
//                      Jacobian (singular values, near-null directions, covariance), which
//                      calibrate always does: the target of "< 5 ms fit, < 20 ms with
//                      covariance" is one figure here
//   calibrate 48 gains the same with fit_gains (six legs x 8 parameters)
//   calibrate Huber    the same as calibrate 42 with a Huber loss bending at 3 um: two solves
//                      per leg (least squares, then the robust restart, whose loss needs one
//                      residual block per pose)
//   naive baseline     the naive way: one ceres::Problem with one 42-parameter block (all
//                      six legs together, the structure ignored) and one cost function of all
//                      1200 residuals (200 poses x 6 legs) by central differences
//                      (NumericDiffCostFunction, 85 evaluations per Jacobian), LM with dense QR
//                      and calibrate's tolerances, from the nominal; without and with a
//                      ceres::Covariance (DENSE_SVD) of the 42-block
// and for laser-tracker data (calibration/target_bundle.hpp; simulate_metrology with 4 targets on
// the default layout, 10 um per coordinate, the tracker 2 m away and turned by 30 deg, the same
// 200 poses and legs):
//   target bundle      target_bundle() with fit_gains: 200 poses x 6 + 6 legs x 8 + the tracker
//                      frame's 6 = 1254 unknowns, from the closed-form start, LM with DENSE_SCHUR
//                      (the poses eliminated), then the gauge fixed and the square-root Schur
//                      covariance: the target of "< 100 ms" is this figure
//   naive tracker      the same terms (calibration/target_residuals.hpp) and start in one
//                      ceres::Problem solved with DENSE_QR on the whole system (1248 columns, the
//                      frame held for the gauge as the bundle holds it), then the covariance as
//                      the inverse of the whole bordered normal matrix (1260 x 1260, the gauge's
//                      six constraints); one call per repetition, three repetitions
// and for the pose form in an instrument's frames (fit_frames: B = base_T_metrology at 12 mm,
// -5 mm, 30 mm, 0.2, -0.1, 0.5 deg and P = platform_T_measured at 0, 0, 100 mm, 90 deg about z;
// the same 200 poses and legs; the poses M_k those of P in B, base_T_platform_k = B M_k P^-1):
//   calibrate frames   calibrate() with fit_frames, gains held: 42 + 12 parameters; the frames
//                      are pure gauge, so the legs one by one as calibrate 42, the frames from
//                      the gauge fix, then the SVD of the whole 1200 x 54 Jacobian restricted to
//                      the gauge-fixed subspace (the covariance): the target of "< 10 ms with
//                      covariance" is this figure
//   calibrate frames prior  the same with a joint prior of 0.5 mm and fit_gains: 48 + 12, one
//                      problem, the frames alone first, then DENSE_SCHUR (legs eliminated onto
//                      the 12 frame parameters), the same covariance
//   naive frames       the naive way: one ceres::Problem with one block of every parameter (54,
//                      or 60 with the prior) and one cost function of every residual (1200, or
//                      1236 with the prior's rows), automatic differentiation (central
//                      differences would step by 1e-6 |x|, nothing on a frame coordinate near
//                      zero), LM with dense QR on the whole system from the nominal and the
//                      identity frames, calibrate's tolerances; then calibrate's gauge fix and,
//                      with covariance, the inverse of the bordered normal matrix (the gauge's
//                      12 conditions)
// main() checks once, untimed, that each naive fit agrees with its fast one (every parameter
// within kParameterAgreement, kTrackerAgreement or kFramesAgreement, the frames after the same
// gauge fix; every leg's covariance block within kCovarianceAgreement,
// kTrackerCovarianceAgreement or kFramesCovarianceAgreement, and the frames' sigmas within the
// last) and aborts if not. Results per call; each call builds its problems from the data, as
// calibrate does. A new case: its setup beside setup(), framed() and tracker(), a BM_ function
// and, if it has a baseline, a check in main().
#include <benchmark/benchmark.h>
#include <ceres/ceres.h>
#include <ceres/covariance.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "hexapod/analysis/note_values.hpp"
#include "hexapod/calibration/fit.hpp"
#include "hexapod/calibration/frame_gauge.hpp"
#include "hexapod/calibration/simulated_metrology.hpp"
#include "hexapod/calibration/target_bundle.hpp"
#include "hexapod/calibration/target_residuals.hpp"
#include "hexapod/calibration/target_start.hpp"
#include "hexapod/core/rigid_fit.hpp"
#include "hexapod/core/ring_geometry.hpp"
#include "hexapod/core/rotation.hpp"
#include "hexapod/core/units.hpp"

namespace hexapod {
namespace {

constexpr int kPoses = 200;
constexpr int kNaivePerLeg = 7;  // a_i, b_i, offset_i
constexpr int kNaiveParameters = kLegs * kNaivePerLeg;
constexpr int kNaiveResiduals = kPoses * kLegs;
// Both solve the same least-squares problem, but the naive one stops where its central-difference
// Jacobian says the gradient vanishes: measured, the exact Gauss-Newton step (analytic Jacobian)
// from the naive fit is up to 1.0e-8 m (leg 5's a_x, a_z, offset), from calibrate's at most
// 4e-10 m (legs 4 and 6, one LM step short of 1e-14; the other legs 1e-13 m). Likely cause:
// ceres's step of 1e-6 |x| is ~1e-9 m on a ~1 mm offset, where the rounding of a ~0.5 m leg
// length (~6e-17 m) costs that column ~3e-8 of its derivative. 5x the measured difference;
// still 1/20 of the 1 um reading noise.
constexpr double kParameterAgreement = 5e-8;  // m
// Relative, against the largest entry of the leg's block: the covariance squares the Jacobian's
// condition (~1e4 in the weak direction), so the central differences' ~1e-10 may grow to ~1e-2
// in the worst case; measured 3.2e-7.
constexpr double kCovarianceAgreement = 3e-6;  // 10x the measured
// The tracker fits solve the same problem with the same tolerances and analytic Jacobians, so they
// stop within rounding of each other: measured 1.1e-13 (m, and unitless for the gains), 100x
// that allowed. The naive covariance inverts the normal equations, which squares the problem's
// condition number, the bundle's is in square-root form: measured 1.8e-6
// of each leg's largest entry, 10x that allowed.
constexpr double kTrackerAgreement = 1e-11;
constexpr double kTrackerCovarianceAgreement = 2e-5;
constexpr double kReadingSigma = 1e-6;        // m, calibrate's default
constexpr double kFramesJointPrior = 0.5e-3;  // m
// The frames fits (exact Jacobians both) after the same gauge fix: measured 4.5e-9 (m; rad for
// the frames' turns) with gains held, where the exact Gauss-Newton step from calibrate's fit is
// 5.1e-9 m (leg 3's a_z, where that leg's solve stopped at calibrate's tolerances) and from
// the naive one's 3.5e-13 m; 3.2e-10 with the joint prior (steps 3.4e-11 and 2.9e-10). 10x the
// measured, 1/20 of the reading noise. Covariances: both invert at points 5e-9 m apart, the naive
// one the normal equations (the condition squared): measured 3.0e-8 of a leg's largest entry and
// 6.0e-9 relative for the frames' sigmas; 10x that allowed.
constexpr double kFramesAgreement = 5e-8;
constexpr double kFramesCovarianceAgreement = 3e-7;

struct Setup {
  Design design;
  std::vector<Measurement> data;
  std::array<double, kLegs> offsets, gains;
};

const Setup& setup() {
  static const Setup s = [] {
    Design d;
    d.rings = note::configuration(2);
    d.geometry = ring_geometry(*d.rings);
    SimulationOptions o;
    o.poses = kPoses;
    o.seed = 1;
    const SimulatedMetrology m = simulate_metrology(d, o);
    return Setup{d, m.measurements, d.readings.offset, d.readings.gain};
  }();
  return s;
}

Calibration run(const CalibrationOptions& options) {
  const Setup& s = setup();
  return calibrate(s.design.geometry, s.offsets, s.gains, s.data, options);
}

CalibrationOptions huber() {
  CalibrationOptions o;
  o.loss = Loss::kHuber;
  o.loss_scale = 3e-6;
  return o;
}

// All 1200 residuals (pose-major, leg-minor) of the 42 parameters (leg-major: a, b, offset), in
// units of the 1 um reading sigma; the gains held at nominal (1).
struct AllLegsResidual {
  const std::vector<Measurement>* data;

  bool operator()(const double* p, double* residual) const {
    int r = 0;
    for (const Measurement& m : *data) {
      for (int i = 0; i < kLegs; ++i) {
        const double* q = p + kNaivePerLeg * i;
        const Vec3<double> a(q[0], q[1], q[2]), b(q[3], q[4], q[5]);
        const double length =
            (m.base_T_platform.translation + m.base_T_platform.rotation * b - a).norm();
        residual[r++] = (length - q[6] - m.readings[i]) / 1e-6;
      }
    }
    return true;
  }
};

using NaiveCost = ceres::NumericDiffCostFunction<AllLegsResidual, ceres::CENTRAL, ceres::DYNAMIC,
                                                 kNaiveParameters>;

struct NaiveResult {
  std::array<double, kNaiveParameters> p{};
  std::array<double, kNaiveParameters * kNaiveParameters> covariance{};  // row-major
  bool converged = false, covariance_ok = false;
};

NaiveResult naive(bool covariance) {
  const Setup& s = setup();
  NaiveResult out;
  for (int i = 0; i < kLegs; ++i) {
    double* q = out.p.data() + kNaivePerLeg * i;
    for (int c = 0; c < 3; ++c) {
      q[c] = s.design.geometry.a_base[i][c];
      q[3 + c] = s.design.geometry.b_platform[i][c];
    }
    q[6] = s.offsets[i];
  }
  ceres::Problem problem;
  problem.AddResidualBlock(
      new NaiveCost(new AllLegsResidual{&s.data}, ceres::TAKE_OWNERSHIP, kNaiveResiduals), nullptr,
      out.p.data());
  ceres::Solver::Options o;  // as calibration/fit.cpp
  o.minimizer_type = ceres::TRUST_REGION;
  o.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  o.linear_solver_type = ceres::DENSE_QR;
  o.max_num_iterations = 100;
  o.function_tolerance = 1e-14;
  o.parameter_tolerance = 1e-14;
  o.gradient_tolerance = 1e-14;
  o.num_threads = 1;
  o.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(o, &problem, &summary);
  out.converged = summary.termination_type == ceres::CONVERGENCE;
  if (covariance) {
    ceres::Covariance::Options co;
    co.algorithm_type = ceres::DENSE_SVD;
    co.num_threads = 1;
    ceres::Covariance cov(co);
    const std::vector<std::pair<const double*, const double*>> blocks = {
        {out.p.data(), out.p.data()}};
    out.covariance_ok = cov.Compute(blocks, &problem) &&
                        cov.GetCovarianceBlock(out.p.data(), out.p.data(), out.covariance.data());
  }
  return out;
}

void BM_Calibrate42(benchmark::State& state) {
  const CalibrationOptions o;
  for (auto _ : state) benchmark::DoNotOptimize(run(o));
}
BENCHMARK(BM_Calibrate42)->Unit(benchmark::kMillisecond);

void BM_Calibrate48Gains(benchmark::State& state) {
  CalibrationOptions o;
  o.fit_gains = true;
  for (auto _ : state) benchmark::DoNotOptimize(run(o));
}
BENCHMARK(BM_Calibrate48Gains)->Unit(benchmark::kMillisecond);

void BM_CalibrateHuber(benchmark::State& state) {
  const CalibrationOptions o = huber();
  for (auto _ : state) benchmark::DoNotOptimize(run(o));
}
BENCHMARK(BM_CalibrateHuber)->Unit(benchmark::kMillisecond);

void BM_NaiveDense42NumericDiff(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(naive(false));
}
BENCHMARK(BM_NaiveDense42NumericDiff)->Unit(benchmark::kMillisecond);

void BM_NaiveDense42NumericDiffWithCovariance(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(naive(true));
}
BENCHMARK(BM_NaiveDense42NumericDiffWithCovariance)->Unit(benchmark::kMillisecond);

// The same hexapod and poses measured in an instrument's frames: the poses are those of
// platform_T_measured in base_T_metrology (file header).
struct FramesSetup {
  Design design;
  std::vector<Measurement> data;
};

const FramesSetup& framed() {
  static const FramesSetup f = [] {
    FramesSetup f;
    f.design = setup().design;
    SimulationOptions o;
    o.poses = kPoses;
    o.seed = 1;
    o.base_T_metrology = {tip_tilt_twist(0.2 * units::kDeg, -0.1 * units::kDeg, 0.5 * units::kDeg),
                          Vec3<double>(12e-3, -5e-3, 30e-3)};
    o.platform_T_measured = {tip_tilt_twist(0.0, 0.0, 90 * units::kDeg), Vec3<double>(0, 0, 0.1)};
    f.data = simulate_metrology(f.design, o).measurements;
    return f;
  }();
  return f;
}

// Path 1 (gains held, no prior) or path 2 (a joint prior, gains fitted).
CalibrationOptions frames_options(bool prior) {
  CalibrationOptions o;
  o.fit_frames = true;
  if (prior) {
    o.joint_prior_sigma = kFramesJointPrior;
    o.fit_gains = true;
  }
  return o;
}

Calibration run_frames(bool prior) {
  const FramesSetup& f = framed();
  return calibrate(f.design.geometry, f.design.readings.offset, f.design.readings.gain, f.data,
                   frames_options(prior));
}

void BM_CalibrateFrames(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(run_frames(false));
}
BENCHMARK(BM_CalibrateFrames)->Unit(benchmark::kMillisecond);

void BM_CalibrateFramesPrior(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(run_frames(true));
}
BENCHMARK(BM_CalibrateFramesPrior)->Unit(benchmark::kMillisecond);

// The naive frames fit's one block: PerLeg parameters per leg (a_i, b_i, offset_i, and with 8 the
// gain as its ratio to the nominal), then B and P as calibrate's frame blocks (translation m,
// rotation vector rad).
template <int PerLeg>
constexpr int kFramedParameters = kLegs* PerLeg + 12;

// All 1200 residuals (pose-major, leg-minor) through B M_k P^-1 in units of the 1 um reading
// sigma, then with a prior its 36 rows (joint coordinate - nominal) / prior_sigma, leg-major.
template <int PerLeg>
struct FramedAllLegsResidual {
  const std::vector<Measurement>* data;
  const Design* nominal;
  double prior_sigma;  // m; 0: no prior rows

  template <typename T>
  bool operator()(const T* p, T* residual) const {
    const T* f = p + kLegs * PerLeg;
    const Pose<T> base_T_metrology{rotation_from_vector(Vec3<T>(f[3], f[4], f[5])),
                                   Vec3<T>(f[0], f[1], f[2])};
    const Pose<T> measured_T_platform =
        Pose<T>{rotation_from_vector(Vec3<T>(f[9], f[10], f[11])), Vec3<T>(f[6], f[7], f[8])}
            .inverse();
    int r = 0;
    for (const Measurement& m : *data) {
      const Pose<T> pose =
          base_T_metrology * m.base_T_platform.template cast<T>() * measured_T_platform;
      for (int i = 0; i < kLegs; ++i) {
        const T* q = p + PerLeg * i;
        const Vec3<T> a(q[0], q[1], q[2]), b(q[3], q[4], q[5]);
        const T gain = PerLeg == kLegParameters ? q[kGain] : T(1);
        const T length = (pose.translation + pose.rotation * b - a).norm();
        residual[r++] =
            (length - q[6] - gain * nominal->readings.gain[i] * m.readings[i]) / kReadingSigma;
      }
    }
    if (prior_sigma == 0) return true;
    for (int i = 0; i < kLegs; ++i)
      for (int c = 0; c < 6; ++c) {
        const double joint =
            c < 3 ? nominal->geometry.a_base[i][c] : nominal->geometry.b_platform[i][c - 3];
        residual[r++] = (p[PerLeg * i + c] - joint) / prior_sigma;
      }
    return true;
  }
};

template <int PerLeg>
struct NaiveFramesResult {
  std::array<double, kFramedParameters<PerLeg>> p{};  // after the gauge fix
  Pose<double> base_T_metrology, platform_T_measured;
  Eigen::MatrixXd covariance;  // over p, in the gauge
  bool converged = false;
};

// The naive frames fit (file header): from the nominal and the identity frames, LM with DENSE_QR
// and calibrate's tolerances, then calibrate's gauge fix (frame_gauge.hpp) and, with covariance,
// the top-left block of the inverse of the bordered normal matrix [J^T J, G^T; G, 0] at the fixed
// fit, G the gauge's 12 linearised conditions (sum_i da_i = 0, sum_i (a0_i - c) x da_i = 0, the
// same for the b_i) written out here.
template <int PerLeg>
NaiveFramesResult<PerLeg> naive_frames(bool covariance) {
  constexpr int n = kFramedParameters<PerLeg>;
  const FramesSetup& f = framed();
  const Geometry<double>& g = f.design.geometry;
  const bool prior = PerLeg == kLegParameters;
  NaiveFramesResult<PerLeg> out;
  for (int i = 0; i < kLegs; ++i) {
    double* q = out.p.data() + PerLeg * i;
    for (int c = 0; c < 3; ++c) {
      q[c] = g.a_base[i][c];
      q[3 + c] = g.b_platform[i][c];
    }
    q[6] = f.design.readings.offset[i];
    if (prior) q[kGain] = 1;
  }
  const int residuals = kNaiveResiduals + (prior ? 6 * kLegs : 0);
  ceres::Problem problem;
  problem.AddResidualBlock(
      new ceres::AutoDiffCostFunction<FramedAllLegsResidual<PerLeg>, ceres::DYNAMIC, n>(
          new FramedAllLegsResidual<PerLeg>{&f.data, &f.design, prior ? kFramesJointPrior : 0},
          residuals),
      nullptr, out.p.data());
  ceres::Solver::Options o;  // as calibration/fit.cpp, but for the linear solver
  o.linear_solver_type = ceres::DENSE_QR;
  o.max_num_iterations = 200;
  o.function_tolerance = 1e-12;
  o.parameter_tolerance = 1e-12;
  o.gradient_tolerance = 1e-12;
  o.num_threads = 1;
  o.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(o, &problem, &summary);
  out.converged = summary.termination_type == ceres::CONVERGENCE;
  std::array<Vec3<double>, kLegs> a, b;
  for (int i = 0; i < kLegs; ++i) {
    a[i] = Vec3<double>(out.p.data() + PerLeg * i);
    b[i] = Vec3<double>(out.p.data() + PerLeg * i + 3);
  }
  double* frames = out.p.data() + kLegs * PerLeg;
  out.base_T_metrology = {rotation_from_vector(Vec3<double>(frames + 3)), Vec3<double>(frames)};
  out.platform_T_measured = {rotation_from_vector(Vec3<double>(frames + 9)),
                             Vec3<double>(frames + 6)};
  fix_gauge(g, {true, true}, &a, &b, &out.base_T_metrology, &out.platform_T_measured);
  for (int i = 0; i < kLegs; ++i)
    for (int c = 0; c < 3; ++c) {
      out.p[PerLeg * i + c] = a[i][c];
      out.p[PerLeg * i + 3 + c] = b[i][c];
    }
  for (const auto& [pose, at] : {std::pair{&out.base_T_metrology, frames},
                                 std::pair{&out.platform_T_measured, frames + 6}}) {
    const Eigen::AngleAxisd turn(pose->rotation);
    const Vec3<double> w = turn.angle() * turn.axis();
    for (int c = 0; c < 3; ++c) {
      at[c] = pose->translation[c];
      at[3 + c] = w[c];
    }
  }
  if (!covariance) return out;
  ceres::CRSMatrix crs;
  problem.Evaluate(ceres::Problem::EvaluateOptions(), nullptr, nullptr, nullptr, &crs);
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
  for (int r = 0; r < crs.num_rows; ++r)
    for (int q = crs.rows[r]; q < crs.rows[r + 1]; ++q) j(r, crs.cols[q]) = crs.values[q];
  Eigen::MatrixXd bordered = Eigen::MatrixXd::Zero(n + 12, n + 12);
  bordered.topLeftCorner(n, n) = j.transpose() * j;
  Vec3<double> ca = Vec3<double>::Zero(), cb = Vec3<double>::Zero();
  for (int i = 0; i < kLegs; ++i) {
    ca += g.a_base[i] / kLegs;
    cb += g.b_platform[i] / kLegs;
  }
  for (int i = 0; i < kLegs; ++i) {
    bordered.block<3, 3>(n, PerLeg * i) = Mat3<double>::Identity();
    bordered.block<3, 3>(n + 3, PerLeg * i) = skew(Vec3<double>(g.a_base[i] - ca));
    bordered.block<3, 3>(n + 6, PerLeg * i + 3) = Mat3<double>::Identity();
    bordered.block<3, 3>(n + 9, PerLeg * i + 3) = skew(Vec3<double>(g.b_platform[i] - cb));
  }
  bordered.topRightCorner(n, 12) = bordered.bottomLeftCorner(12, n).transpose();
  out.covariance = bordered.partialPivLu().inverse().topLeftCorner(n, n);
  return out;
}

void BM_NaiveFrames54AutoDiff(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(naive_frames<kNaivePerLeg>(false));
}
BENCHMARK(BM_NaiveFrames54AutoDiff)->Unit(benchmark::kMillisecond);

void BM_NaiveFrames54AutoDiffWithCovariance(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(naive_frames<kNaivePerLeg>(true));
}
BENCHMARK(BM_NaiveFrames54AutoDiffWithCovariance)->Unit(benchmark::kMillisecond);

void BM_NaiveFramesPrior60AutoDiff(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(naive_frames<kLegParameters>(false));
}
BENCHMARK(BM_NaiveFramesPrior60AutoDiff)->Unit(benchmark::kMillisecond);

void BM_NaiveFramesPrior60AutoDiffWithCovariance(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(naive_frames<kLegParameters>(true));
}
BENCHMARK(BM_NaiveFramesPrior60AutoDiffWithCovariance)->Unit(benchmark::kMillisecond);

// Laser-tracker data of the same hexapod and poses.
struct TrackerSetup {
  Design design;
  SimulatedMetrology sim;
  TargetBundleOptions options;
};

const TrackerSetup& tracker() {
  static const TrackerSetup t = [] {
    TrackerSetup t;
    t.design = setup().design;
    SimulationOptions o;
    o.poses = kPoses;
    o.seed = 1;
    o.targets = 4;
    o.base_T_tracker = {tip_tilt_twist(0.01, -0.02, 0.5), Vec3<double>(2.0, -0.5, 0.3)};
    t.sim = simulate_metrology(t.design, o);
    t.options.legs.fit_gains = true;
    t.options.target_sigma = o.target_noise;
    return t;
  }();
  return t;
}

TargetBundle tracker_bundle() {
  const TrackerSetup& t = tracker();
  return target_bundle(t.design.geometry, t.design.readings, t.sim.target_measurements,
                       t.sim.survey, t.options);
}

void BM_TargetBundle1254(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(tracker_bundle());
}
BENCHMARK(BM_TargetBundle1254)->Unit(benchmark::kMillisecond);

// A term of target_residuals.hpp as a ceres cost function (as target_bundle.cpp wraps them).
template <typename Term, int Residuals, int... Blocks>
class NaiveTerm final : public ceres::SizedCostFunction<Residuals, Blocks...> {
 public:
  explicit NaiveTerm(const Term& term) : term_(term) {}
  bool Evaluate(double const* const* p, double* r, double** j) const override {
    return term_.evaluate(p, r, j);
  }

 private:
  Term term_;
};

struct NaiveTrackerResult {
  std::array<std::array<double, 8>, kLegs> legs{};
  Eigen::MatrixXd leg_covariance;  // 48 x 48, the legs' block
  bool converged = false;
};

// The naive tracker fit (file header); the legs in the bundle's gauge (the base joints' rigid fit
// onto the nominal ones), so that the two compare.
NaiveTrackerResult naive_tracker(bool covariance) {
  const TrackerSetup& t = tracker();
  const std::vector<TargetMeasurement>& data = t.sim.target_measurements;
  const Geometry<double>& g = t.design.geometry;
  const TargetStart start = target_start(g, t.design.readings, data, t.sim.survey);
  Mat3<double> frame_r0 = start.base_T_tracker.rotation;
  std::array<double, 6> frame = {0,
                                 0,
                                 0,
                                 start.base_T_tracker.translation[0],
                                 start.base_T_tracker.translation[1],
                                 start.base_T_tracker.translation[2]};
  std::vector<Mat3<double>> pose_r0(kPoses);
  std::vector<std::array<double, 6>> poses(kPoses);
  for (int k = 0; k < kPoses; ++k) {
    pose_r0[k] = start.tracker_T_platform[k].rotation;
    const Vec3<double>& p = start.tracker_T_platform[k].translation;
    poses[k] = {0, 0, 0, p[0], p[1], p[2]};
  }
  NaiveTrackerResult out;
  for (int i = 0; i < kLegs; ++i)
    out.legs[i] = {g.a_base[i][0],
                   g.a_base[i][1],
                   g.a_base[i][2],
                   g.b_platform[i][0],
                   g.b_platform[i][1],
                   g.b_platform[i][2],
                   0,
                   1};
  ceres::Problem problem;
  for (int k = 0; k < kPoses; ++k) {
    const TargetMeasurement& m = data[k];
    for (int i = 0; i < kLegs; ++i)
      problem.AddResidualBlock(
          new NaiveTerm<LegTerm, 1, 6, 6, 8>(
              {&frame_r0, &pose_r0[k], m.readings[i], 1 / t.options.legs.reading_sigma}),
          nullptr, frame.data(), poses[k].data(), out.legs[i].data());
    for (std::size_t j = 0; j < m.platform_tracker.size(); ++j)
      problem.AddResidualBlock(new NaiveTerm<SurveyedTargetTerm, 3, 6>(
                                   {&pose_r0[k], t.sim.survey.platform[j], *m.platform_tracker[j],
                                    1 / t.options.target_sigma}),
                               nullptr, poses[k].data());
  }
  problem.SetParameterBlockConstant(frame.data());  // the gauge, as the bundle holds it
  ceres::Solver::Options o;  // as target_bundle.cpp, but for the linear solver
  o.linear_solver_type = ceres::DENSE_QR;
  o.initial_trust_region_radius = 1e10;
  o.function_tolerance = 1e-12;
  o.parameter_tolerance = 1e-10;
  o.gradient_tolerance = 1e-14;
  o.num_threads = 1;
  o.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(o, &problem, &summary);
  out.converged = summary.termination_type == ceres::CONVERGENCE;
  // The gauge: the base joints onto the nominal ones, and the frame with them.
  std::vector<Vec3<double>> fitted, nominal;
  for (int i = 0; i < kLegs; ++i) {
    fitted.emplace_back(out.legs[i][0], out.legs[i][1], out.legs[i][2]);
    nominal.push_back(g.a_base[i]);
  }
  const Pose<double> onto = *rigid_fit(fitted, nominal);
  for (int i = 0; i < kLegs; ++i) {
    const Vec3<double> a = onto * fitted[i];
    for (int c = 0; c < 3; ++c) out.legs[i][c] = a[c];
  }
  const Pose<double> base_T_tracker =
      onto * Pose<double>{block_rotation(frame.data(), frame_r0),
                          Vec3<double>(frame[3], frame[4], frame[5])};
  frame_r0 = base_T_tracker.rotation;
  frame = {0,
           0,
           0,
           base_T_tracker.translation[0],
           base_T_tracker.translation[1],
           base_T_tracker.translation[2]};
  if (!covariance) return out;
  // The dense covariance at the gauge-fixed fit (the gauge's constraints linearised at the nominal
  // joints, as target_bundle.cpp's), everything variable: the Jacobian as a dense matrix.
  problem.SetParameterBlockVariable(frame.data());
  ceres::Problem::EvaluateOptions e;
  for (auto& p : poses) e.parameter_blocks.push_back(p.data());
  e.parameter_blocks.push_back(frame.data());
  for (auto& l : out.legs) e.parameter_blocks.push_back(l.data());
  ceres::CRSMatrix crs;
  problem.Evaluate(e, nullptr, nullptr, nullptr, &crs);
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
  for (int r = 0; r < crs.num_rows; ++r)
    for (int q = crs.rows[r]; q < crs.rows[r + 1]; ++q) j(r, crs.cols[q]) = crs.values[q];
  const int n = crs.num_cols, legs0 = 6 * kPoses + 6;
  Eigen::MatrixXd bordered = Eigen::MatrixXd::Zero(n + 6, n + 6);
  bordered.topLeftCorner(n, n) = j.transpose() * j;
  Vec3<double> centre = Vec3<double>::Zero();
  for (const Vec3<double>& a : nominal) centre += a / kLegs;
  for (int i = 0; i < kLegs; ++i) {
    bordered.block<3, 3>(n, legs0 + 8 * i) = Mat3<double>::Identity();
    bordered.block<3, 3>(n + 3, legs0 + 8 * i) = skew(Vec3<double>(nominal[i] - centre));
  }
  bordered.topRightCorner(n, 6) = bordered.bottomLeftCorner(6, n).transpose();
  const Eigen::MatrixXd inverse = bordered.partialPivLu().inverse();
  out.leg_covariance = inverse.block(legs0, legs0, 8 * kLegs, 8 * kLegs);
  return out;
}

void BM_NaiveTrackerDenseQR(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(naive_tracker(false));
}
BENCHMARK(BM_NaiveTrackerDenseQR)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3);

void BM_NaiveTrackerDenseQRWithCovariance(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(naive_tracker(true));
}
BENCHMARK(BM_NaiveTrackerDenseQRWithCovariance)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(3);

// The naive frames fit and calibrate agree (the same gauge), or the comparison is meaningless.
template <int PerLeg>
void check_frames_agreement() {
  const bool prior = PerLeg == kLegParameters;
  const Calibration c = run_frames(prior);
  const NaiveFramesResult<PerLeg> n = naive_frames<PerLeg>(true);
  const Design& d = framed().design;
  double worst_p = 0, worst_cov = 0, worst_frame_sigma = 0;
  for (int i = 0; i < kLegs; ++i) {
    const LegCalibration& leg = c.legs[i];
    const double* q = n.p.data() + PerLeg * i;
    const double fitted[kLegParameters] = {
        leg.a_base[0],     leg.a_base[1],     leg.a_base[2], leg.b_platform[0],
        leg.b_platform[1], leg.b_platform[2], leg.offset,    leg.gain / d.readings.gain[i]};
    for (int r = 0; r < PerLeg; ++r) worst_p = std::max(worst_p, std::abs(fitted[r] - q[r]));
    const Eigen::MatrixXd mine = leg.covariance.topLeftCorner(PerLeg, PerLeg);
    const Eigen::MatrixXd theirs = n.covariance.block(PerLeg * i, PerLeg * i, PerLeg, PerLeg);
    worst_cov =
        std::max(worst_cov, (mine - theirs).cwiseAbs().maxCoeff() / mine.cwiseAbs().maxCoeff());
  }
  const auto pose_difference = [](const Pose<double>& x, const Pose<double>& y) {
    const Eigen::AngleAxisd turn(Mat3<double>(x.rotation * y.rotation.transpose()));
    return std::max((x.translation - y.translation).cwiseAbs().maxCoeff(), std::abs(turn.angle()));
  };
  worst_p = std::max(worst_p, pose_difference(c.frames->metrology.pose, n.base_T_metrology));
  worst_p = std::max(worst_p, pose_difference(c.frames->measured.pose, n.platform_T_measured));
  const int frames0 = kLegs * PerLeg;
  for (int side = 0; side < 2; ++side) {
    const FrameEstimate& e = side == 0 ? c.frames->metrology : c.frames->measured;
    for (int r = 0; r < 6; ++r) {
      const double naive_sigma =
          std::sqrt(n.covariance(frames0 + 6 * side + r, frames0 + 6 * side + r));
      worst_frame_sigma =
          std::max(worst_frame_sigma, std::abs(e.sigma[r] - naive_sigma) / e.sigma[r]);
    }
  }
  std::fprintf(stderr,
               "naive frames (%d parameters) vs calibrate: parameters within %.3g (tolerance "
               "%.3g), leg covariance within %.3g of each leg's largest entry, frame sigmas within "
               "%.3g (tolerance %.3g)\n",
               kFramedParameters<PerLeg>, worst_p, kFramesAgreement, worst_cov, worst_frame_sigma,
               kFramesCovarianceAgreement);
  if (!n.converged || !c.converged || !(worst_p <= kFramesAgreement) ||
      !(worst_cov <= kFramesCovarianceAgreement) ||
      !(worst_frame_sigma <= kFramesCovarianceAgreement)) {
    std::fprintf(stderr, "frames baseline disagrees (converged: naive %d, calibrate %d)\n",
                 n.converged, c.converged);
    std::abort();
  }
}

// The naive tracker fit and the bundle agree, or the comparison is meaningless.
void check_tracker_agreement() {
  const TargetBundle b = tracker_bundle();
  const NaiveTrackerResult n = naive_tracker(true);
  double worst_p = 0, worst_cov = 0;
  for (int i = 0; i < kLegs; ++i) {
    const LegCalibration& leg = b.calibration.legs[i];
    const double fitted[8] = {leg.a_base[0],     leg.a_base[1],     leg.a_base[2],
                              leg.b_platform[0], leg.b_platform[1], leg.b_platform[2],
                              leg.offset,        leg.gain};
    for (int q = 0; q < 8; ++q) worst_p = std::max(worst_p, std::abs(fitted[q] - n.legs[i][q]));
    const Eigen::MatrixXd block = n.leg_covariance.block(8 * i, 8 * i, 8, 8);
    worst_cov = std::max(
        worst_cov, (leg.covariance - block).cwiseAbs().maxCoeff() / block.cwiseAbs().maxCoeff());
  }
  std::fprintf(stderr,
               "naive tracker vs bundle: parameters within %.3g (tolerance %.3g), covariance "
               "within %.3g of each leg's largest entry (tolerance %.3g)\n",
               worst_p, kTrackerAgreement, worst_cov, kTrackerCovarianceAgreement);
  if (!n.converged || !b.converged || !(worst_p <= kTrackerAgreement) ||
      !(worst_cov <= kTrackerCovarianceAgreement)) {
    std::fprintf(stderr, "tracker baseline disagrees (converged: naive %d, bundle %d)\n",
                 n.converged, b.converged);
    std::abort();
  }
}

// The baseline and calibrate agree, or the comparison is meaningless.
void check_agreement() {
  const Calibration c = run(CalibrationOptions());
  const NaiveResult n = naive(true);
  bool ok = n.converged && n.covariance_ok;
  double worst_p = 0, worst_cov = 0;
  for (int i = 0; i < kLegs; ++i) {
    const LegCalibration& leg = c.legs[i];
    ok = ok && leg.converged;
    const double* q = n.p.data() + kNaivePerLeg * i;
    for (int c3 = 0; c3 < 3; ++c3) {
      worst_p = std::max(worst_p, std::abs(q[c3] - leg.a_base[c3]));
      worst_p = std::max(worst_p, std::abs(q[3 + c3] - leg.b_platform[c3]));
    }
    worst_p = std::max(worst_p, std::abs(q[6] - leg.offset));
    // The leg's 7x7 block (parameters kAx..kOffset; the gain, held, is the 8th and zero).
    const double scale =
        leg.covariance.topLeftCorner<kNaivePerLeg, kNaivePerLeg>().cwiseAbs().maxCoeff();
    for (int r = 0; r < kNaivePerLeg; ++r)
      for (int k = 0; k < kNaivePerLeg; ++k) {
        const int row = kNaivePerLeg * i + r, col = kNaivePerLeg * i + k;
        const double d = n.covariance[row * kNaiveParameters + col] - leg.covariance(r, k);
        worst_cov = std::max(worst_cov, std::abs(d) / scale);
      }
    // Between legs the naive covariance must vanish: no residual ties two legs together.
    for (int k = 0; k < kLegs; ++k) {
      if (k == i) continue;
      for (int r = 0; r < kNaivePerLeg; ++r)
        for (int j = 0; j < kNaivePerLeg; ++j) {
          const double v =
              n.covariance[(kNaivePerLeg * i + r) * kNaiveParameters + kNaivePerLeg * k + j];
          worst_cov = std::max(worst_cov, std::abs(v) / scale);
        }
    }
  }
  std::fprintf(stderr,
               "naive vs calibrate: parameters within %.3g m (tolerance %.3g), covariance within "
               "%.3g of each leg's largest entry (tolerance %.3g)\n",
               worst_p, kParameterAgreement, worst_cov, kCovarianceAgreement);
  if (!ok || !(worst_p <= kParameterAgreement) || !(worst_cov <= kCovarianceAgreement)) {
    std::fprintf(stderr, "baseline disagrees (converged: naive %d, covariance %d, legs %d)\n",
                 n.converged, n.covariance_ok, ok);
    std::abort();
  }
}

}  // namespace
}  // namespace hexapod

int main(int argc, char** argv) {
  hexapod::check_agreement();
  hexapod::check_tracker_agreement();
  hexapod::check_frames_agreement<hexapod::kNaivePerLeg>();
  hexapod::check_frames_agreement<hexapod::kLegParameters>();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
