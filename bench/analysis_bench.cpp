// Measures the nominal analysis of src/hexapod/analysis on the note's configuration 2 (Table 2),
// and the worst actuator force per unit weight over the note's orientation range (theta 0..90 deg,
// every gamma), closed form against the note's sweep:
//   analyze(g)                           both planes, resolution, closed-form forces, steps
//   closed form, vectors given           max_abs_over_orientations for each u_i, all six legs
//   closed form with J_cm factorisation  analyze_forces(g, range)
//   naive sweep (the note's method)      for theta = 0..90 deg and gamma = 0..359 deg in 1 deg
//                                        steps (91 x 360 = 32760 points): build the 6x6 system
//                                        of Eq. 41, factorise it with a fresh LU, solve it, and
//                                        keep the largest |F_i / w| of each leg
// The sweep has three variants: the system built in the hexapod frame (J_cm^T F = -w [g; 0]), the
// headline baseline; the same with J_cm^T built once so only the LU and solve repeat (the floor
// of any one-solve-per-point method); and the note's literal form, every joint vector rotated by
// R(0, theta, gamma) (Eq. 27) and gravity along -z. main() checks, once and untimed, that every
// sweep agrees with the closed form within 1e-3 per leg, and aborts if not. Results per call.
#include <benchmark/benchmark.h>

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "hexapod/analysis/analysis.hpp"
#include "hexapod/analysis/note_values.hpp"
#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/ring_geometry.hpp"
#include "hexapod/core/rotation.hpp"
#include "hexapod/core/statics.hpp"
#include "hexapod/core/units.hpp"

namespace hexapod {
namespace {

constexpr int kThetaSteps = 91;   // 0..90 deg inclusive
constexpr int kGammaSteps = 360;  // 0..359 deg
constexpr int kGridPoints = kThetaSteps * kGammaSteps;
// The grid maximum trails the exact one by at most |u| (1 - cos(0.71 deg)) ~ 5e-5 per leg: the
// nearest grid point is within 0.5 deg in theta and in gamma.
constexpr double kSweepAgreement = 1e-3;

using Forces = std::array<double, kLegs>;  // max |F_i / w| per leg

struct Setup {
  Geometry<double> geometry;
  OrientationRange range;  // the note's: theta 0..90 deg, gamma 0..360 deg
  Eigen::Matrix<double, 3, 6> vectors;
};

const Setup& setup() {
  static const Setup s = [] {
    Setup out;
    out.geometry = ring_geometry(note::configuration(2));
    out.vectors = analyze_forces(out.geometry, out.range).vectors;
    return out;
  }();
  return s;
}

Forces closed_form(const Eigen::Matrix<double, 3, 6>& vectors, const OrientationRange& range) {
  Forces worst;
  for (int i = 0; i < kLegs; ++i)
    worst[i] = std::abs(max_abs_over_orientations<double>(vectors.col(i), range).value);
  return worst;
}

void track(const Vec6<double>& f, Forces* worst) {
  for (int i = 0; i < kLegs; ++i) (*worst)[i] = std::max((*worst)[i], std::abs(f[i]));
}

// The headline baseline: per grid point, build J_cm^T (Eq. 41 in the hexapod frame), factorise it
// afresh and solve J_cm^T (F/w) = -[g; 0].
Forces sweep_build_and_solve(const Geometry<double>& g) {
  const Vec3<double>& cm = g.reference(ReferencePoint::kCentreOfMass);
  Forces worst{};
  for (int t = 0; t < kThetaSteps; ++t) {
    for (int k = 0; k < kGammaSteps; ++k) {
      benchmark::DoNotOptimize(g);  // the compiler must not build the system once and reuse it
      const Vec3<double> gravity = gravity_direction(t * units::kDeg, k * units::kDeg);
      const Mat6<double> system = length_jacobian(g, g.base_T_platform_nominal, cm).transpose();
      Vec6<double> rhs = Vec6<double>::Zero();
      rhs.head<3>() = -gravity;
      const Eigen::PartialPivLU<Mat6<double>> lu(system);
      track(lu.solve(rhs), &worst);
    }
  }
  return worst;
}

// The floor: J_cm^T built once; per grid point only a fresh LU of it and the solve.
Forces sweep_solve_only(const Mat6<double>& system) {
  Forces worst{};
  for (int t = 0; t < kThetaSteps; ++t) {
    for (int k = 0; k < kGammaSteps; ++k) {
      const Vec3<double> gravity = gravity_direction(t * units::kDeg, k * units::kDeg);
      Vec6<double> rhs = Vec6<double>::Zero();
      rhs.head<3>() = -gravity;
      Mat6<double> m = system;
      benchmark::DoNotOptimize(m);  // the compiler must not factorise once and reuse it
      const Eigen::PartialPivLU<Mat6<double>> lu(m);
      track(lu.solve(rhs), &worst);
    }
  }
  return worst;
}

// The note's literal method (Section 3, Appendix B): turn cage and camera together by
// R(0, theta, gamma), recompute f_i and n_i = f_i x (r_i - r_CM) from the turned joints, solve
// Eq. 41 with w = (0, 0, -w): F / w = M^-1 (0, 0, 1, 0, 0, 0).
Forces sweep_note_frame(const Geometry<double>& g) {
  const Vec3<double> cm0 = g.base_T_platform_nominal * g.reference(ReferencePoint::kCentreOfMass);
  std::array<Vec3<double>, kLegs> r0;
  for (int i = 0; i < kLegs; ++i) r0[i] = g.r0_base(i);
  Vec6<double> rhs = Vec6<double>::Zero();
  rhs[2] = 1;
  Forces worst{};
  for (int t = 0; t < kThetaSteps; ++t) {
    for (int k = 0; k < kGammaSteps; ++k) {
      const Mat3<double> turn = euler_zyz(0.0, t * units::kDeg, k * units::kDeg);
      const Vec3<double> cm = turn * cm0;
      Mat6<double> m;
      for (int i = 0; i < kLegs; ++i) {
        const Vec3<double> r = turn * r0[i];
        const Vec3<double> f = (r - turn * g.a_base[i]).normalized();
        m.col(i).head<3>() = f;
        m.col(i).tail<3>() = f.cross(r - cm);
      }
      const Eigen::PartialPivLU<Mat6<double>> lu(m);
      track(lu.solve(rhs), &worst);
    }
  }
  return worst;
}

// Aborts unless the sweep agrees with the closed form on every leg; returns the largest difference.
double check(const char* name, const Forces& sweep, const Forces& exact) {
  double largest = 0;
  for (int i = 0; i < kLegs; ++i) {
    const double d = std::abs(sweep[i] - exact[i]);
    largest = std::max(largest, d);
    if (!(d < kSweepAgreement)) {
      std::fprintf(stderr,
                   "analysis_bench: %s disagrees with the closed form on leg %d: %.6f vs %.6f\n",
                   name, i + 1, sweep[i], exact[i]);
      std::abort();
    }
  }
  return largest;
}

// Once, untimed: every sweep agrees with the closed form, leg by leg.
void verify() {
  const Setup& s = setup();
  const Forces exact = closed_form(s.vectors, s.range);
  const Forces from_forces = closed_form(analyze_forces(s.geometry, s.range).vectors, s.range);
  check("analyze_forces", from_forces, exact);
  const Mat6<double> system =
      nominal_jacobian(s.geometry, ReferencePoint::kCentreOfMass).transpose();
  const double largest =
      std::max({check("sweep (build and solve)", sweep_build_and_solve(s.geometry), exact),
                check("sweep (solve only)", sweep_solve_only(system), exact),
                check("sweep (note frame)", sweep_note_frame(s.geometry), exact)});
  std::fprintf(stderr, "analysis_bench: max |F/w| per leg (closed form):");
  for (int i = 0; i < kLegs; ++i) std::fprintf(stderr, " %.6f", exact[i]);
  std::fprintf(stderr, "; every sweep agrees within %.1e (required %.0e)\n", largest,
               kSweepAgreement);
}

void BM_Analyze(benchmark::State& state) {
  Geometry<double> g = setup().geometry;
  for (auto _ : state) {
    benchmark::DoNotOptimize(g);
    Analysis a = analyze(g);
    benchmark::DoNotOptimize(a);
  }
}
BENCHMARK(BM_Analyze);

void BM_MaxAbsForce_ClosedForm_VectorsGiven(benchmark::State& state) {
  const Setup& s = setup();
  Eigen::Matrix<double, 3, 6> vectors = s.vectors;
  for (auto _ : state) {
    benchmark::DoNotOptimize(vectors);
    Forces worst = closed_form(vectors, s.range);
    benchmark::DoNotOptimize(worst);
  }
}
BENCHMARK(BM_MaxAbsForce_ClosedForm_VectorsGiven);

void BM_MaxAbsForce_ClosedForm_AnalyzeForces(benchmark::State& state) {
  const Setup& s = setup();
  Geometry<double> g = s.geometry;
  for (auto _ : state) {
    benchmark::DoNotOptimize(g);
    ForceAnalysis f = analyze_forces(g, s.range);
    benchmark::DoNotOptimize(f);
  }
}
BENCHMARK(BM_MaxAbsForce_ClosedForm_AnalyzeForces);

void BM_MaxAbsForce_Sweep_BuildAndSolve(benchmark::State& state) {
  Geometry<double> g = setup().geometry;
  for (auto _ : state) {
    benchmark::DoNotOptimize(g);
    Forces worst = sweep_build_and_solve(g);
    benchmark::DoNotOptimize(worst);
  }
  state.SetItemsProcessed(state.iterations() * kGridPoints);
}
BENCHMARK(BM_MaxAbsForce_Sweep_BuildAndSolve)->Unit(benchmark::kMillisecond);

void BM_MaxAbsForce_Sweep_SolveOnly(benchmark::State& state) {
  const Mat6<double> system =
      nominal_jacobian(setup().geometry, ReferencePoint::kCentreOfMass).transpose();
  for (auto _ : state) {
    Forces worst = sweep_solve_only(system);
    benchmark::DoNotOptimize(worst);
  }
  state.SetItemsProcessed(state.iterations() * kGridPoints);
}
BENCHMARK(BM_MaxAbsForce_Sweep_SolveOnly)->Unit(benchmark::kMillisecond);

void BM_MaxAbsForce_Sweep_NoteFrame(benchmark::State& state) {
  Geometry<double> g = setup().geometry;
  for (auto _ : state) {
    benchmark::DoNotOptimize(g);
    Forces worst = sweep_note_frame(g);
    benchmark::DoNotOptimize(worst);
  }
  state.SetItemsProcessed(state.iterations() * kGridPoints);
}
BENCHMARK(BM_MaxAbsForce_Sweep_NoteFrame)->Unit(benchmark::kMillisecond);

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
