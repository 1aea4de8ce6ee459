// Design optimization end to end (src/hexapod/design/optimization.hpp): a problem with a
// closed-form optimum is solved to tolerance by Ipopt and by NLopt; on the shipped DECam problems
// Ipopt and NLopt agree from the same start, and the optimized designs pass the check and beat
// configuration 2 on their objective; an infeasible start for a local solver is refused; a run
// cut short is not converged.
#include "hexapod/design/optimization.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "hexapod/io/optimize_report.hpp"
#include "hexapod/io/problem_loader.hpp"

namespace hexapod::optimization_test {
namespace {

const std::string kSource = HEXAPOD_SOURCE_DIR;
constexpr double kMm = units::kMm;

OptimizationInput input_of(const io::LoadedProblem& p) {
  return {p.spec, p.solver, p.design, p.requirements};
}

OptimizationInput problem(const std::string& name) {
  return input_of(io::load_problem_file(kSource + "/problems/" + name + ".yaml"));
}

// Minimize the isotropy defect over A' alone: three-fold symmetry gives sum f f^T = diag(a, a,
// b) with 2 a + b = 6, zero defect exactly at f_z^2 = 1/3, that is A'^2 = |r0_xy - R0_xy|^2 / 2.
OptimizationInput isotropy_problem(Algorithm algorithm) {
  OptimizationInput in = problem("decam-min-force");
  in.spec.variables = {{3, 200 * kMm, 650 * kMm}};
  in.spec.objective = {false, {{Metric::kIsotropyDefect, 1}}};
  in.spec.constraints.clear();
  in.spec.metric_bounds.clear();
  in.solver.algorithm = algorithm;
  in.solver.tolerance = 1e-12;
  return in;
}

double isotropic_joint_separation(const RingParameters<double>& rings) {
  const double r = rings.motion_radius, big_r = rings.fixed_radius;
  return std::sqrt(
      (r * r + big_r * big_r - 2 * r * big_r * std::cos(rings.alpha[0] - rings.beta[0])) / 2);
}

// The defect is quadratic in A' - A'* with curvature ~ 1e1 / m^2 relative to its start value, so
// an objective converged to ~1e-12 puts A' within ~1e-6 m; derivative-free COBYLA stops on its
// trust-region radius, ~1e-5 of the 0.45 m range.
constexpr double kAnalyticWithGradients = 2e-6;   // m
constexpr double kAnalyticDerivativeFree = 2e-5;  // m

TEST(Optimization, IsotropyOptimumIsFoundByIpoptAndNlopt) {
  const double expected = isotropic_joint_separation(*problem("decam-min-force").design.rings);
  ASSERT_GT(expected, 200 * kMm);
  ASSERT_LT(expected, 650 * kMm);
  for (const auto& [algorithm, tolerance] :
       {std::pair{Algorithm::kIpopt, kAnalyticWithGradients},
        std::pair{Algorithm::kSlsqp, kAnalyticWithGradients},
        std::pair{Algorithm::kCobyla, kAnalyticDerivativeFree}}) {
    const OptimizationResult r = optimize(isotropy_problem(algorithm));
    ASSERT_GE(r.solve.best, 0) << algorithm_name(algorithm);
    EXPECT_TRUE(r.converged) << algorithm_name(algorithm) << ": " << r.solve.best_start().status;
    EXPECT_NEAR(r.optimum.values[3], expected, tolerance) << algorithm_name(algorithm);
    EXPECT_LT(*r.optimum.metrics[metric_index(Metric::kIsotropyDefect)], 1e-8);
  }
}

// Ipopt and SLSQP from the same start on the same smooth problem reach the same local optimum:
// the objective to 1e-6 relative (both solvers converge it to ~1e-8) and each variable to 1e-3 of
// its range (the optima are flat along trade-offs: a change of 1e-3 of a half-angle range moves
// the objective by ~1e-7). The start is configuration 2 for the problems with one local optimum
// near it; decam-max-first-mode has two mirror optima (docs/optimization.md) and Ipopt and SLSQP
// from one Sobol start may take different ones, so there Ipopt starts from SLSQP's optimum (the
// best of its eight starts) and must stay at it: the point is a KKT point for both.
constexpr double kObjectivesAgree = 1e-6;
constexpr double kVariablesAgree = 1e-3;

TEST(Optimization, IpoptAndNloptAgreeOnTheDecamProblemsFromTheSameStart) {
  for (const std::string name :
       {"decam-min-force", "decam-max-step", "decam-max-first-mode", "decam-min-deflection"}) {
    OptimizationInput in = problem(name);
    in.solver.algorithm = Algorithm::kSlsqp;
    const OptimizationResult nlopt = optimize(in);
    ASSERT_TRUE(nlopt.success()) << name << ": " << io::optimize_verdict(in, nlopt);
    const DesignNlp nlp(in.spec, in.design, in.requirements,
                        kBackoffPerTolerance * in.solver.constraint_tolerance);
    SolverOptions ipopt_options = in.solver;
    ipopt_options.algorithm = Algorithm::kIpopt;
    ipopt_options.starts = 1;
    const bool multimodal = name == std::string("decam-max-first-mode");
    const StartResult& best = nlopt.solve.best_start();
    const SolveResult ipopt = solve(nlp, multimodal ? best.x : best.x0, ipopt_options);
    if (!multimodal) {
      EXPECT_EQ(best.start, 0) << name << ": configuration 2 is start 0";
    }
    ASSERT_TRUE(ipopt.feasible()) << name;
    ASSERT_TRUE(ipopt.best_start().converged) << name << ": " << ipopt.best_start().status;
    EXPECT_NEAR(ipopt.best_start().objective, nlopt.solve.best_start().objective,
                kObjectivesAgree * std::abs(nlopt.solve.best_start().objective))
        << name;
    const std::vector<double> ipopt_values = nlp.design_values(ipopt.best_start().x.data());
    for (const VariableBound& v : in.spec.variables)
      EXPECT_NEAR(nlopt.optimum.values[v.index], ipopt_values[v.index],
                  kVariablesAgree * (v.upper - v.lower))
          << name << ": " << design_variables(in.spec.parametrization)[v.index].name;
    // The objective improves on configuration 2 and the design passes every requirement.
    const Metric m = in.spec.objective.terms.front().metric;
    const double start = *nlopt.start.metrics[metric_index(m)];
    const double optimum = *nlopt.optimum.metrics[metric_index(m)];
    if (in.spec.objective.maximize)
      EXPECT_GT(optimum, start * 1.01) << name;
    else
      EXPECT_LT(optimum, start * 0.99) << name;
    EXPECT_EQ(nlopt.optimum.check.verdict, CheckVerdict::kPass) << name;
    EXPECT_EQ(nlopt.start.check.verdict, CheckVerdict::kPass) << name;
  }
}

// An explicit-joint design optimized in its joint coordinates: SLSQP (the shipped solver) and
// Ipopt from the built Rubin joints reach the same optimum (kObjectivesAgree, kVariablesAgree as
// above); the stroke use falls by more than a fifth, the optimum is explicit joints with legs 3-6
// the turned legs 1-2, and it still fails the stroke and range-box rows, which no flexure move
// within the box repairs (docs/optimization.md).
TEST(Optimization, RubinJointsOptimizeWithBothSolvers) {
  OptimizationInput in = problem("rubin-camera-min-stroke");
  ASSERT_EQ(in.spec.parametrization, Parametrization::kSymmetricJoints);
  const OptimizationResult slsqp = optimize(in);
  ASSERT_GE(slsqp.solve.best, 0);
  EXPECT_TRUE(slsqp.converged) << slsqp.solve.best_start().status;
  in.solver.algorithm = Algorithm::kIpopt;
  const OptimizationResult ipopt = optimize(in);
  ASSERT_GE(ipopt.solve.best, 0);
  EXPECT_TRUE(ipopt.converged) << ipopt.solve.best_start().status;
  const std::size_t k = metric_index(Metric::kStrokeUse);
  EXPECT_NEAR(*ipopt.optimum.metrics[k], *slsqp.optimum.metrics[k],
              kObjectivesAgree * *slsqp.optimum.metrics[k]);
  for (const VariableBound& v : in.spec.variables)
    EXPECT_NEAR(ipopt.optimum.values[v.index], slsqp.optimum.values[v.index],
                kVariablesAgree * (v.upper - v.lower))
        << design_variables(in.spec.parametrization)[v.index].name;
  EXPECT_LT(*slsqp.optimum.metrics[k], 0.8 * *slsqp.start.metrics[k]);

  const Design& optimum = slsqp.optimum.design;
  EXPECT_FALSE(optimum.rings);
  const double turn = -2 * units::kPi / 3;  // Rubin's pairs run clockwise
  const Vec3<double> a1 = optimum.geometry.a_base[0], a3 = optimum.geometry.a_base[2];
  EXPECT_NEAR(a3.x(), std::cos(turn) * a1.x() - std::sin(turn) * a1.y(), 1e-12);
  EXPECT_NEAR(a3.y(), std::sin(turn) * a1.x() + std::cos(turn) * a1.y(), 1e-12);
  EXPECT_EQ(slsqp.optimum.check.verdict, CheckVerdict::kFail);
  EXPECT_FALSE(slsqp.success());
}

TEST(Optimization, LocalSolverRefusesAnInfeasibleStart) {
  OptimizationInput in = problem("decam-min-force");
  in.spec.metric_bounds.push_back({Metric::kFirstMode, 60.0, std::nullopt});  // 35.6 Hz at start
  try {
    optimize(in);
    FAIL() << "expected InfeasibleStart";
  } catch (const InfeasibleStart& e) {
    // The start and what it violates, as data; what() is the solver's view.
    ASSERT_EQ(e.violations.metric_bounds.size(), 1u);
    EXPECT_EQ(in.spec.metric_bounds[e.violations.metric_bounds[0]].metric, Metric::kFirstMode);
    EXPECT_NEAR(*e.start.metrics[metric_index(Metric::kFirstMode)], 35.6, 0.1);
    EXPECT_NE(std::string(e.what()).find("first_mode[mode 1] (bound)"), std::string::npos)
        << e.what();
  }
}

TEST(Optimization, WorstViolationsComeWorstFirstWithTheirBounds) {
  OptimizationInput in = problem("decam-min-force");
  in.spec.metric_bounds.push_back({Metric::kFirstMode, 60.0, std::nullopt});  // 35.6 Hz at start
  const DesignNlp nlp(in.spec, in.design, in.requirements,
                      kBackoffPerTolerance * in.solver.constraint_tolerance);
  NlpEvaluation e;
  ASSERT_TRUE(nlp.evaluate(nlp.start().data(), false, &e));
  const Violations all = worst_violations(nlp, e.constraints, nlp.constraints());
  ASSERT_GE(all.total, 1);
  EXPECT_EQ(static_cast<int>(all.worst.size()), all.total);
  const Violations one = worst_violations(nlp, e.constraints, 1);
  EXPECT_EQ(one.total, all.total);
  ASSERT_EQ(one.worst.size(), 1u);
  EXPECT_EQ(one.worst[0].constraint, all.worst[0].constraint);
  for (const ConstraintViolation& v : all.worst)
    EXPECT_TRUE(v.value < v.lower || v.value > v.upper) << v.constraint;
  bool mode = false;
  for (const ConstraintViolation& v : all.worst)
    mode = mode || v.constraint == "first_mode[mode 1] (bound)";
  EXPECT_TRUE(mode);
}

TEST(Optimization, RunCutShortIsNotOptimal) {
  OptimizationInput in = problem("decam-min-force");
  in.solver.max_evaluations = 2;
  const OptimizationResult r = optimize(in);
  EXPECT_FALSE(r.converged);
  EXPECT_FALSE(r.success());
  EXPECT_TRUE(r.solve.best >= 0);
}

TEST(Optimization, ParetoSweepMovesAlongTheFront) {
  OptimizationInput in = problem("decam-pareto-step-mode");
  const std::vector<ParetoPoint> points = pareto_sweep(in);
  ASSERT_EQ(static_cast<int>(points.size()), in.spec.pareto->points);
  double previous = 0;
  for (const ParetoPoint& p : points) {
    ASSERT_TRUE(p.result.success())
        << p.bound << " Hz: " << io::optimize_verdict(pareto_point_input(in, p.bound), p.result);
    const double mode = *p.result.optimum.metrics[metric_index(Metric::kFirstMode)];
    const double step = *p.result.optimum.metrics[metric_index(Metric::kAllowedStep)];
    EXPECT_GE(mode, p.bound * (1 - 1e-6));
    // A tighter frequency bound can only cost step (the front is monotone).
    if (previous > 0) {
      EXPECT_LE(step, previous * (1 + 1e-6));
    }
    previous = step;
  }
}

// The front of lateral deflection against the largest load runs between the two single-objective
// optima: its loosest point is the smallest-load design (its deflection is under the bound), and
// no point is stiffer than the stiffest design; the load rises as the bound tightens.
TEST(Optimization, DeflectionForceFrontRunsBetweenTheTwoOptima) {
  const OptimizationInput in = problem("decam-pareto-deflection-force");
  const OptimizationResult min_force = optimize(problem("decam-min-force"));
  const OptimizationResult stiffest = optimize(problem("decam-min-deflection"));
  ASSERT_TRUE(min_force.success() && stiffest.success());
  const auto metric = [](const OptimizationResult& r, Metric m) {
    return *r.optimum.metrics[metric_index(m)];
  };
  const std::vector<ParetoPoint> points = pareto_sweep(in);
  double previous = 0;
  for (const ParetoPoint& p : points) {
    ASSERT_TRUE(p.result.success())
        << p.bound << " m: " << io::optimize_verdict(pareto_point_input(in, p.bound), p.result);
    const double force = metric(p.result, Metric::kMaxForcePerWeight);
    const double deflection = metric(p.result, Metric::kMaxDeflection);
    EXPECT_LE(deflection, p.bound * (1 + 1e-6));
    EXPECT_GE(deflection, metric(stiffest, Metric::kMaxDeflection) * (1 - 1e-6));
    EXPECT_GE(force, metric(min_force, Metric::kMaxForcePerWeight) * (1 - 1e-6));
    EXPECT_GE(force, previous * (1 - 1e-6));
    previous = force;
  }
  EXPECT_NEAR(metric(points.front().result, Metric::kMaxForcePerWeight),
              metric(min_force, Metric::kMaxForcePerWeight),
              1e-4 * metric(min_force, Metric::kMaxForcePerWeight));
}

// One axis's worst pose error per actuator step, minimized over A' alone: the optimizer's optimum
// is the lowest value on a fine scan of A' (the scan's spacing, 0.3 mm, moves the value by far
// less than 1e-4 near the optimum; the solver converges it to ~1e-8).
TEST(Optimization, OneAxisResolutionMetricIsMinimized) {
  OptimizationInput in = problem("decam-min-force");
  in.spec.variables = {{3, 350 * kMm, 650 * kMm}};
  in.spec.objective = {false, {{Metric::h_per_step(3), 1}}};
  in.spec.constraints = {{ConstraintFamily::kResolution, 2}};  // z only
  in.spec.metric_bounds.clear();
  in.solver.algorithm = Algorithm::kSlsqp;
  const OptimizationResult r = optimize(in);
  ASSERT_GE(r.solve.best, 0);
  EXPECT_TRUE(r.converged && r.feasible) << io::optimize_verdict(in, r);
  const std::size_t theta_x = metric_index(Metric::h_per_step(3));
  const double optimum = *r.optimum.metrics[theta_x];
  EXPECT_LT(optimum, *r.start.metrics[theta_x]);
  TermSetup exact = term_setup(in.spec, in.design, in.requirements);
  exact.exact = true;
  double scanned = 1e9;
  for (int k = 0; k <= 1000; ++k) {
    std::vector<double> values = r.start.values;
    values[3] = (350 + 0.3 * k) * kMm;
    TermPieces<double> pieces;
    ASSERT_TRUE(evaluate_terms<double>(exact, values, &pieces));
    const std::vector<double>& z = pieces[TermGroup::kResolution];  // S_L h_z / (2 W_z) <= 1
    if (*std::max_element(z.begin(), z.end()) > 1) continue;
    scanned = std::min(scanned, worst_piece(Metric::h_per_step(3),
                                            metric_pieces(Metric::h_per_step(3), exact, pieces)));
  }
  EXPECT_LE(optimum, scanned * (1 + 1e-4));
}

// The lowest eigenfrequency maximized as mode_frequency.1 under the x resolution alone: a run
// that converges to a feasible point above the start, where the x rows hold and the first mode
// equals the first_mode metric (the same piece).
TEST(Optimization, FirstModeFrequencyIsMaximizedUnderOneAxisResolution) {
  OptimizationInput in = problem("decam-min-force");
  in.spec.objective = {true, {{Metric::mode_frequency(0), 1}}};
  in.spec.constraints = {{ConstraintFamily::kResolution, 0}};
  in.spec.metric_bounds.clear();
  in.solver.algorithm = Algorithm::kSlsqp;
  const OptimizationResult r = optimize(in);
  ASSERT_GE(r.solve.best, 0);
  EXPECT_TRUE(r.converged && r.feasible) << io::optimize_verdict(in, r);
  const std::size_t mode = metric_index(Metric::mode_frequency(0));
  EXPECT_GT(*r.optimum.metrics[mode], *r.start.metrics[mode] * 1.01);
  EXPECT_EQ(*r.optimum.metrics[mode], *r.optimum.metrics[metric_index(Metric::kFirstMode)]);
  const double h_x = *r.optimum.metrics[metric_index(Metric::h_per_step(0))];
  EXPECT_LE(*in.requirements.actuator->step * h_x,
            2 * *in.requirements.tolerances->half_width[0] * (1 + 1e-6));
}

}  // namespace
}  // namespace hexapod::optimization_test
