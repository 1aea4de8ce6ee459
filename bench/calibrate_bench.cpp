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
// main() checks once, untimed, that the naive fit agrees with calibrate (every parameter within
// kParameterAgreement; every leg's covariance block within kCovarianceAgreement) and aborts if
// not. Results per call; each call builds its problems from the data, as calibrate does.
#include <benchmark/benchmark.h>
#include <ceres/ceres.h>
#include <ceres/covariance.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "hexapod/analysis/note_values.hpp"
#include "hexapod/calibration/fit.hpp"
#include "hexapod/calibration/simulated_metrology.hpp"
#include "hexapod/core/ring_geometry.hpp"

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
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
