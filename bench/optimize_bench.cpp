// Measures `hexapod optimize` on the shipped DECam problems:
//   evaluation        one DesignNlp evaluation of problems/decam-min-force.yaml (symmetric, five
//                     free variables; resolution, load, stroke, joint angles, clearance,
//                     conditioning and first mode at the nominal pose and the 32 corners: ~1500
//                     constraints) with the objective gradient and the whole Jacobian by Jets
//   values only       the same without derivatives
//   naive baseline    the same derivatives by central differences: 2 n + 1 value evaluations
//   solve             the SLSQP solve of that problem from configuration 2 (the solver alone)
//   optimize          the whole run as the command does it: the solve, the exact re-evaluation
//                     and the check of the start and the optimum (full range-of-motion sample)
//   deflection        one evaluation with gradients of problems/decam-min-deflection.yaml: the
//                     same constraints plus the correction and focus-move families and the
//                     lateral deflection objective (its baseline: the min-force evaluation)
//   min deflection    the whole run of that problem, as `optimize` does it
//   deflection front  problems/decam-pareto-deflection-force.yaml: six Ipopt solves, each
//                     re-evaluated and checked
//   joints            one evaluation with gradients of problems/rubin-camera-min-stroke.yaml: an
//                     explicit-joint design in the symmetric_joints form (12 free coordinates;
//                     stroke use over the 64 corners, conditioning), and its naive baseline by
//                     central differences; the whole run of that problem, as `optimize` does it
//   global free       problems/decam-free-global.yaml: the free parametrization's 16 ring
//                     variables, 32 SLSQP starts (configuration 2 and 31 Sobol points) on all
//                     cores
// main() checks once, untimed, that the Jet gradient and the central differences agree (both
// evaluations with a naive baseline), and aborts if not. Results per call.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "hexapod/design/design_nlp.hpp"
#include "hexapod/design/optimization.hpp"
#include "hexapod/io/problem_loader.hpp"

namespace hexapod {
namespace {

const std::string kProblems = std::string(HEXAPOD_SOURCE_DIR) + "/problems/";
constexpr double kStep = 1e-6;  // scaled variables in [0, 1]
constexpr double kGradientAgreement = 1e-5;

OptimizationInput input(const std::string& name) {
  const io::LoadedProblem p = io::load_problem_file(kProblems + name + ".yaml");
  return {p.spec, p.solver, p.design, p.requirements};
}

const OptimizationInput& min_force() {
  static const OptimizationInput in = input("decam-min-force");
  return in;
}

const DesignNlp& min_force_nlp() {
  static const DesignNlp nlp(min_force().spec, min_force().design, min_force().requirements);
  return nlp;
}

// The naive gradient: central differences of the value evaluation in every variable.
void central_differences(const Nlp& nlp, const std::vector<double>& x, NlpEvaluation* out) {
  const int n = nlp.variables(), m = nlp.constraints();
  nlp.evaluate(x.data(), false, out);
  out->gradient.assign(n, 0.0);
  out->jacobian.assign(static_cast<std::size_t>(m) * n, 0.0);
  NlpEvaluation hi, lo;
  std::vector<double> probe = x;
  for (int j = 0; j < n; ++j) {
    probe[j] = x[j] + kStep;
    nlp.evaluate(probe.data(), false, &hi);
    probe[j] = x[j] - kStep;
    nlp.evaluate(probe.data(), false, &lo);
    probe[j] = x[j];
    out->gradient[j] = (hi.objective - lo.objective) / (2 * kStep);
    for (int i = 0; i < m; ++i)
      out->jacobian[i * n + j] = (hi.constraints[i] - lo.constraints[i]) / (2 * kStep);
  }
}

void BM_EvaluationWithGradients(benchmark::State& state) {
  const DesignNlp& nlp = min_force_nlp();
  NlpEvaluation e;
  for (auto _ : state) benchmark::DoNotOptimize(nlp.evaluate(nlp.start().data(), true, &e));
  state.counters["constraints"] = nlp.constraints();
}
BENCHMARK(BM_EvaluationWithGradients)->Unit(benchmark::kMicrosecond);

void BM_EvaluationValuesOnly(benchmark::State& state) {
  const DesignNlp& nlp = min_force_nlp();
  NlpEvaluation e;
  for (auto _ : state) benchmark::DoNotOptimize(nlp.evaluate(nlp.start().data(), false, &e));
}
BENCHMARK(BM_EvaluationValuesOnly)->Unit(benchmark::kMicrosecond);

void BM_EvaluationNaiveCentralDifferences(benchmark::State& state) {
  const DesignNlp& nlp = min_force_nlp();
  NlpEvaluation e;
  for (auto _ : state) {
    central_differences(nlp, nlp.start(), &e);
    benchmark::DoNotOptimize(e.jacobian.data());
  }
}
BENCHMARK(BM_EvaluationNaiveCentralDifferences)->Unit(benchmark::kMicrosecond);

const OptimizationInput& min_deflection() {
  static const OptimizationInput in = input("decam-min-deflection");
  return in;
}

void BM_EvaluationWithGradientsDeflection(benchmark::State& state) {
  static const DesignNlp nlp(min_deflection().spec, min_deflection().design,
                             min_deflection().requirements);
  NlpEvaluation e;
  for (auto _ : state) benchmark::DoNotOptimize(nlp.evaluate(nlp.start().data(), true, &e));
  state.counters["constraints"] = nlp.constraints();
}
BENCHMARK(BM_EvaluationWithGradientsDeflection)->Unit(benchmark::kMicrosecond);

void BM_OptimizeSymmetricMinDeflection(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(optimize(min_deflection()));
}
BENCHMARK(BM_OptimizeSymmetricMinDeflection)->Unit(benchmark::kMillisecond);

void BM_ParetoDeflectionForce(benchmark::State& state) {
  static const OptimizationInput in = input("decam-pareto-deflection-force");
  for (auto _ : state) benchmark::DoNotOptimize(pareto_sweep(in));
  state.counters["points"] = in.spec.pareto->points;
}
BENCHMARK(BM_ParetoDeflectionForce)->Unit(benchmark::kMillisecond)->Iterations(3);

const DesignNlp& rubin_joints_nlp() {
  static const OptimizationInput in = input("rubin-camera-min-stroke");
  static const DesignNlp nlp(in.spec, in.design, in.requirements);
  return nlp;
}

void BM_EvaluationWithGradientsJoints(benchmark::State& state) {
  const DesignNlp& nlp = rubin_joints_nlp();
  NlpEvaluation e;
  for (auto _ : state) benchmark::DoNotOptimize(nlp.evaluate(nlp.start().data(), true, &e));
  state.counters["constraints"] = nlp.constraints();
  state.counters["variables"] = nlp.variables();
}
BENCHMARK(BM_EvaluationWithGradientsJoints)->Unit(benchmark::kMicrosecond);

void BM_EvaluationNaiveCentralDifferencesJoints(benchmark::State& state) {
  const DesignNlp& nlp = rubin_joints_nlp();
  NlpEvaluation e;
  for (auto _ : state) {
    central_differences(nlp, nlp.start(), &e);
    benchmark::DoNotOptimize(e.jacobian.data());
  }
}
BENCHMARK(BM_EvaluationNaiveCentralDifferencesJoints)->Unit(benchmark::kMicrosecond);

void BM_OptimizeRubinJoints(benchmark::State& state) {
  static const OptimizationInput in = input("rubin-camera-min-stroke");
  for (auto _ : state) benchmark::DoNotOptimize(optimize(in));
}
BENCHMARK(BM_OptimizeRubinJoints)->Unit(benchmark::kMillisecond);

void BM_SolveSymmetricMinForce(benchmark::State& state) {
  const DesignNlp nlp(min_force().spec, min_force().design, min_force().requirements,
                      kBackoffPerTolerance * min_force().solver.constraint_tolerance);
  for (auto _ : state) benchmark::DoNotOptimize(solve(nlp, nlp.start(), min_force().solver));
}
BENCHMARK(BM_SolveSymmetricMinForce)->Unit(benchmark::kMillisecond);

void BM_OptimizeSymmetricMinForce(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(optimize(min_force()));
}
BENCHMARK(BM_OptimizeSymmetricMinForce)->Unit(benchmark::kMillisecond);

void BM_GlobalFree32Starts(benchmark::State& state) {
  static const OptimizationInput in = input("decam-free-global");
  const DesignNlp nlp(in.spec, in.design, in.requirements,
                      kBackoffPerTolerance * in.solver.constraint_tolerance);
  for (auto _ : state) benchmark::DoNotOptimize(solve(nlp, nlp.start(), in.solver));
  state.counters["starts"] = in.solver.starts;
  state.counters["variables"] = static_cast<double>(in.spec.variables.size());
}
BENCHMARK(BM_GlobalFree32Starts)->Unit(benchmark::kMillisecond)->Iterations(3);

void check_gradients_agree(const DesignNlp& nlp) {
  NlpEvaluation exact, numeric;
  nlp.evaluate(nlp.start().data(), true, &exact);
  central_differences(nlp, nlp.start(), &numeric);
  double worst = 0;
  for (std::size_t k = 0; k < exact.jacobian.size(); ++k)
    worst = std::max(worst, std::abs(exact.jacobian[k] - numeric.jacobian[k]) /
                                std::max(1.0, std::abs(exact.jacobian[k])));
  if (!(worst < kGradientAgreement)) {
    std::fprintf(stderr, "optimize_bench: Jet and central-difference Jacobians differ by %g\n",
                 worst);
    std::abort();
  }
}

}  // namespace
}  // namespace hexapod

int main(int argc, char** argv) {
  hexapod::check_gradients_agree(hexapod::min_force_nlp());
  hexapod::check_gradients_agree(hexapod::rubin_joints_nlp());
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
