// Small Nlps with analytic derivatives and known solutions for the solver tests: Hock-Schittkowski
// problem 71, a bound-constrained Rosenbrock function, a circle-line equality problem, a problem
// undefined in part of its box, an infeasible problem and the six-hump camel function.
#pragma once

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "hexapod/solvers/nlp.hpp"
#include "hexapod/solvers/solve.hpp"

namespace hexapod::support {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// An Nlp from its sizes, bounds and an evaluation function (gradients always computed; the
// function writes gradient and jacobian only when `derivatives`).
class FunctionNlp : public Nlp {
 public:
  using Evaluate = std::function<bool(const double* x, bool derivatives, NlpEvaluation* out)>;

  FunctionNlp(std::vector<double> x_lower, std::vector<double> x_upper, std::vector<double> g_lower,
              std::vector<double> g_upper, Evaluate evaluate)
      : x_lower_(std::move(x_lower)),
        x_upper_(std::move(x_upper)),
        g_lower_(std::move(g_lower)),
        g_upper_(std::move(g_upper)),
        evaluate_(std::move(evaluate)) {}

  int variables() const override { return int(x_lower_.size()); }
  int constraints() const override { return int(g_lower_.size()); }
  const std::vector<double>& variable_lower() const override { return x_lower_; }
  const std::vector<double>& variable_upper() const override { return x_upper_; }
  const std::vector<double>& constraint_lower() const override { return g_lower_; }
  const std::vector<double>& constraint_upper() const override { return g_upper_; }
  // Appended, not "x" + std::to_string(...), which trips GCC 12's false -Wrestrict (PR 105651).
  std::string variable_name(int j) const override {
    return std::string("x").append(std::to_string(j + 1));
  }
  std::string constraint_name(int i) const override {
    return std::string("g").append(std::to_string(i + 1));
  }
  bool evaluate(const double* x, bool derivatives, NlpEvaluation* out) const override {
    out->constraints.assign(g_lower_.size(), 0.0);
    if (derivatives) {
      out->gradient.assign(x_lower_.size(), 0.0);
      out->jacobian.assign(g_lower_.size() * x_lower_.size(), 0.0);
    }
    return evaluate_(x, derivatives, out);
  }

 private:
  std::vector<double> x_lower_, x_upper_, g_lower_, g_upper_;
  Evaluate evaluate_;
};

// Hock-Schittkowski 71: minimize x1 x4 (x1 + x2 + x3) + x3 subject to x1 x2 x3 x4 >= 25,
// x1^2 + x2^2 + x3^2 + x4^2 = 40, 1 <= x <= 5; the standard start (1, 5, 5, 1).
inline FunctionNlp hs71() {
  return FunctionNlp({1, 1, 1, 1}, {5, 5, 5, 5}, {25, 40}, {kInfinity, 40},
                     [](const double* x, bool derivatives, NlpEvaluation* out) {
                       out->objective = x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2];
                       out->constraints[0] = x[0] * x[1] * x[2] * x[3];
                       out->constraints[1] = x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3];
                       if (derivatives) {
                         out->gradient = {x[3] * (2 * x[0] + x[1] + x[2]), x[0] * x[3],
                                          x[0] * x[3] + 1, x[0] * (x[0] + x[1] + x[2])};
                         out->jacobian = {x[1] * x[2] * x[3], x[0] * x[2] * x[3],
                                          x[0] * x[1] * x[3], x[0] * x[1] * x[2],
                                          2 * x[0],           2 * x[1],
                                          2 * x[2],           2 * x[3]};
                       }
                       return true;
                     });
}
inline const std::vector<double> kHs71Start = {1, 5, 5, 1};
inline const std::vector<double> kHs71Solution = {1, 4.7429994, 3.8211503, 1.3794082};
constexpr double kHs71Objective = 17.0140173;
// The published optimum has 9 significant digits: objective within 1e-8 relative of it.
constexpr double kHs71Digits = 1e-8;

// What HS71 needs from each algorithm, shared by the back-end and solve tests. Gradient-based runs
// with ftol_rel 1e-8 end within ~1e-8 of the optimum (quadratic convergence of SLSQP near a
// regular KKT point; MMA's conservative steps stop a little earlier): 1e-6 relative, plus the
// published digits. COBYLA builds linear models from n + 1 points; stopped at kCobylaTolerance it
// is ~1e-7 relative from the optimum: 1e-4 relative.
constexpr double kGradientObjectiveTolerance = 1e-6;
constexpr double kDerivativeFreeObjectiveTolerance = 1e-4;
// The stopping tolerances (options.tolerance) where the default 1e-8 does not stop on HS71: with
// 1e-7 or less COBYLA cycles between the optimum and trial points ~1e-7 away until maxeval (its
// best point is then right, but the run is not converged), and MMA inside the augmented
// Lagrangian (for the equality) runs to maxeval at 1e-8 while 1e-7 stops in ~140 evaluations.
constexpr double kCobylaTolerance = 1e-6;
constexpr double kMmaTolerance = 1e-7;

// The default options with another algorithm.
inline SolverOptions options_for(Algorithm algorithm) {
  SolverOptions options;
  options.algorithm = algorithm;
  return options;
}

// (1 - x1)^2 + 100 (x2 - x1^2)^2 on [-2, 2]^2, the minimum 0 at (1, 1).
inline FunctionNlp rosenbrock() {
  return FunctionNlp({-2, -2}, {2, 2}, {}, {},
                     [](const double* x, bool derivatives, NlpEvaluation* out) {
                       const double a = 1 - x[0];
                       const double b = x[1] - x[0] * x[0];
                       out->objective = a * a + 100 * b * b;
                       if (derivatives) out->gradient = {-2 * a - 400 * x[0] * b, 200 * b};
                       return true;
                     });
}

// minimize x1^2 + x2^2 subject to x1 + 2 x2 = 2 on [-5, 5]^2: (0.4, 0.8), objective 0.8.
inline FunctionNlp nearest_point_on_line() {
  return FunctionNlp({-5, -5}, {5, 5}, {2}, {2},
                     [](const double* x, bool derivatives, NlpEvaluation* out) {
                       out->objective = x[0] * x[0] + x[1] * x[1];
                       out->constraints[0] = x[0] + 2 * x[1];
                       if (derivatives) {
                         out->gradient = {2 * x[0], 2 * x[1]};
                         out->jacobian = {1, 2};
                       }
                       return true;
                     });
}
inline const std::vector<double> kLineSolution = {0.4, 0.8};
constexpr double kLineObjective = 0.8;

// (x1 - 0.2)^2 + (x2 - 0.2)^2 on [0, 1]^2, undefined (evaluate() false) where x1 < 0.5: the
// unconstrained minimum lies in the undefined part, so a solver heading for it meets it.
constexpr double kUndefinedBelow = 0.5;
inline FunctionNlp partly_undefined() {
  return FunctionNlp({0, 0}, {1, 1}, {}, {},
                     [](const double* x, bool derivatives, NlpEvaluation* out) {
                       if (x[0] < kUndefinedBelow) return false;
                       out->objective = std::pow(x[0] - 0.2, 2) + std::pow(x[1] - 0.2, 2);
                       if (derivatives) out->gradient = {2 * (x[0] - 0.2), 2 * (x[1] - 0.2)};
                       return true;
                     });
}

// x1 + x2 >= 3 and x1 - x2 >= 0.5 with 0 <= x <= 1: the first cannot hold (x1 + x2 <= 2).
inline FunctionNlp infeasible() {
  return FunctionNlp({0, 0}, {1, 1}, {3, 0.5}, {kInfinity, kInfinity},
                     [](const double* x, bool derivatives, NlpEvaluation* out) {
                       out->objective = x[0] * x[0] + x[1] * x[1];
                       out->constraints = {x[0] + x[1], x[0] - x[1]};
                       if (derivatives) {
                         out->gradient = {2 * x[0], 2 * x[1]};
                         out->jacobian = {1, 1, 1, -1};
                       }
                       return true;
                     });
}
// The violation of x1 + x2 >= 3 at best, at x = (1, 1).
constexpr double kInfeasibleGap = 1;

// The six-hump camel function (4 - 2.1 x^2 + x^4 / 3) x^2 + x y + (-4 + 4 y^2) y^2 on
// [-3, 3] x [-2, 2]: six local minima, the global -1.0316284535 at (0.0898, -0.7126) and
// (-0.0898, 0.7126), the next -0.2154638 at (-1.7036, 0.7961) and (1.7036, -0.7961).
inline FunctionNlp six_hump_camel() {
  return FunctionNlp(
      {-3, -2}, {3, 2}, {}, {}, [](const double* v, bool derivatives, NlpEvaluation* out) {
        const double x = v[0], y = v[1];
        out->objective =
            (4 - 2.1 * x * x + x * x * x * x / 3) * x * x + x * y + (-4 + 4 * y * y) * y * y;
        if (derivatives) {
          out->gradient = {8 * x - 8.4 * x * x * x + 2 * x * x * x * x * x + y,
                           x - 8 * y + 16 * y * y * y};
        }
        return true;
      });
}
constexpr double kCamelGlobalMinimum = -1.0316284535;
constexpr double kCamelSecondMinimum = -0.2154638;
// In the basin of the second-best minimum at (-1.7036, 0.7961).
inline const std::vector<double> kCamelBadStart = {-1.6, 0.7};

}  // namespace hexapod::support
