// Measures what the elastic analysis (note Section 5 and Appendix C) adds to a design
// evaluation, on the note's configuration 2 with a 3000 kg camera, one-inch steel legs and a
// solid-cylinder inertia:
//   increment      given the nominal J_cm^-1 and J_fp^-1 a design evaluation has already: leg
//                  compliances, the deflection matrix V, its exact extremes and range per axis
//                  (absolute and from the zenith), K and M at the centre of mass and the six
//                  modes (generalized eigenproblem): what an optimizer's evaluation needs
//   mode names     the kinetic-energy shares and names of the six modes, for reports
//   extremes only  the closed-form extremes of the six axes of dx = V g
//   modes only     K, M and the generalized eigenproblem
//   analyze_elastic the whole public call, which also recomputes the Jacobians and the
//                  focus-move matrix at the moved pose
//   naive sweep    the deflection extremes by evaluating dx = V g on the 1 deg grid (91 x 360)
//   naive modes    the modes as a script finds them: the general (nonsymmetric) eigenvalues and
//                  eigenvectors of M^-1 K, their real parts sorted
//   naive increment the increment done that way: the sweep (absolute, and from the zenith, on
//                  the same grid) and the naive modes
// main() checks once, untimed, that the sweep never exceeds the closed form and trails it by less
// than the grid's resolution, and that the naive frequencies equal vibration_modes's, and aborts
// otherwise. Results per call.
#include <benchmark/benchmark.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "hexapod/analysis/elastic.hpp"
#include "hexapod/analysis/note_values.hpp"
#include "hexapod/core/deflection.hpp"
#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/modal.hpp"
#include "hexapod/core/statics.hpp"
#include "hexapod/core/units.hpp"

namespace hexapod {
namespace {

struct Setup {
  Design design;
  Mat6<double> jacobian_cm, inverse_cm, inverse_fp;
  Vec6<double> lengths;
  Vec3<double> r_cm;     // base frame
  Mat3<double> inertia;  // about the CM, base frame (the cylinder estimate)
  double weight;
  OrientationRange range;
};

const Setup& setup() {
  static const Setup s = [] {
    Setup out;
    out.design = note::design(2);
    out.design.payload.cylinder = {{0.6, 1.5}};
    const Geometry<double>& g = out.design.geometry;
    out.jacobian_cm = nominal_jacobian(g, ReferencePoint::kCentreOfMass);
    out.inverse_cm = out.jacobian_cm.inverse();
    out.r_cm = g.base_T_platform_nominal * g.reference(ReferencePoint::kCentreOfMass);
    out.inertia =
        solid_cylinder_inertia(*out.design.payload.mass, 0.6, 1.5, Mat3<double>::Identity().eval());
    out.inverse_fp = nominal_jacobian(g, ReferencePoint::kFocalPlane).inverse();
    out.lengths = leg_lengths(g, g.base_T_platform_nominal);
    out.weight = *out.design.payload.mass * units::kStandardGravity;
    return out;
  }();
  return s;
}

DeflectionMatrix<double> matrix_of(const Setup& s) {
  const Vec6<double> c = leg_compliances(*s.design.legs, s.lengths);
  return deflection_matrix<double>(s.inverse_fp, c, force_per_weight_vectors(s.inverse_cm),
                                   s.weight);
}

void BM_ElasticIncrement(benchmark::State& state) {
  const Setup& s = setup();
  const Mat6<double>& jacobian_cm = s.jacobian_cm;
  const Vec3<double>& r_cm = s.r_cm;
  const Mat3<double>& inertia = s.inertia;
  for (auto _ : state) {
    const Vec6<double> c = leg_compliances(*s.design.legs, s.lengths);
    const DeflectionMatrix<double> v = deflection_matrix<double>(
        s.inverse_fp, c, force_per_weight_vectors(s.inverse_cm), s.weight);
    const auto absolute = deflection_extremes(v, s.range);
    const auto from_zenith = shifted_extremes(absolute, v, gravity_direction(0.0, 0.0));
    const Modes modes =
        vibration_modes(stiffness_matrix<double>(jacobian_cm, c.cwiseInverse()),
                        mass_matrix_at(*s.design.payload.mass, inertia, r_cm, r_cm));
    benchmark::DoNotOptimize(absolute);
    benchmark::DoNotOptimize(from_zenith);
    benchmark::DoNotOptimize(modes);
  }
}
BENCHMARK(BM_ElasticIncrement);

// Naming the six modes in words: for reports, not for an optimizer's evaluation.
void BM_ModeNames(benchmark::State& state) {
  const Setup& s = setup();
  const Vec3<double>& r_cm = s.r_cm;
  const Mat3<double>& inertia = s.inertia;
  const Modes modes =
      vibration_modes(stiffness_matrix<double>(
                          s.jacobian_cm, leg_compliances(*s.design.legs, s.lengths).cwiseInverse()),
                      mass_matrix_at(*s.design.payload.mass, inertia, r_cm, r_cm));
  for (auto _ : state) {
    ModeDescription names[6];
    for (int j = 0; j < 6; ++j)
      names[j] = describe_mode(modes.shapes_p.col(j), *s.design.payload.mass, inertia, r_cm, r_cm);
    benchmark::DoNotOptimize(names);
  }
}
BENCHMARK(BM_ModeNames);

void BM_DeflectionExtremes(benchmark::State& state) {
  const Setup& s = setup();
  const DeflectionMatrix<double> v = matrix_of(s);
  for (auto _ : state) {
    benchmark::DoNotOptimize(v);
    const auto absolute = deflection_extremes(v, s.range);
    benchmark::DoNotOptimize(absolute);
  }
}
BENCHMARK(BM_DeflectionExtremes);

void BM_Modes(benchmark::State& state) {
  const Setup& s = setup();
  const Mat6<double>& jacobian_cm = s.jacobian_cm;
  const Vec3<double>& r_cm = s.r_cm;
  const Mat3<double>& inertia = s.inertia;
  const Vec6<double> k = leg_compliances(*s.design.legs, s.lengths).cwiseInverse();
  for (auto _ : state) {
    benchmark::DoNotOptimize(k);
    const Modes modes =
        vibration_modes(stiffness_matrix<double>(jacobian_cm, k),
                        mass_matrix_at(*s.design.payload.mass, inertia, r_cm, r_cm));
    benchmark::DoNotOptimize(modes);
  }
}
BENCHMARK(BM_Modes);

void BM_AnalyzeElastic(benchmark::State& state) {
  const Setup& s = setup();
  for (auto _ : state) {
    const ElasticAnalysis e = analyze_elastic(s.design);
    benchmark::DoNotOptimize(e);
  }
}
BENCHMARK(BM_AnalyzeElastic);

// The naive baseline: dx = V g on the 1 deg grid, max and min per axis.
std::array<double, 12> sweep_extremes(const DeflectionMatrix<double>& v) {
  std::array<double, 12> e;
  for (int k = 0; k < 6; ++k) {
    e[k] = -INFINITY;
    e[6 + k] = INFINITY;
  }
  for (int t = 0; t <= 90; ++t) {
    for (int gdeg = 0; gdeg < 360; ++gdeg) {
      const Vec6<double> dx = v * gravity_direction(t * units::kDeg, gdeg * units::kDeg);
      for (int k = 0; k < 6; ++k) {
        e[k] = std::max(e[k], dx[k]);
        e[6 + k] = std::min(e[6 + k], dx[k]);
      }
    }
  }
  return e;
}

void BM_NaiveDeflectionSweep(benchmark::State& state) {
  const DeflectionMatrix<double> v = matrix_of(setup());
  for (auto _ : state) {
    benchmark::DoNotOptimize(v);
    const std::array<double, 12> e = sweep_extremes(v);
    benchmark::DoNotOptimize(e);
  }
}
BENCHMARK(BM_NaiveDeflectionSweep);

// The naive baseline of the modes, as a script finds them (np.linalg.eig(inv(M) @ K)): the
// general eigensolver on M^-1 K, eigenvalues and eigenvectors, real parts, in ascending order of
// frequency (Hz). The same outputs as vibration_modes but for the M-normalisation of the shapes.
struct NaiveModes {
  Vec6<double> frequencies_hz;
  Mat6<double> shapes;
};

NaiveModes naive_modes(const Mat6<double>& stiffness, const Mat6<double>& mass) {
  const Eigen::EigenSolver<Mat6<double>> eigen(mass.inverse() * stiffness);
  const Vec6<double> f = eigen.eigenvalues().real().cwiseMax(0.0).cwiseSqrt() / (2 * units::kPi);
  std::array<int, 6> order = {0, 1, 2, 3, 4, 5};
  std::sort(order.begin(), order.end(), [&](int a, int b) { return f[a] < f[b]; });
  NaiveModes modes;
  for (int j = 0; j < 6; ++j) {
    modes.frequencies_hz[j] = f[order[j]];
    modes.shapes.col(j) = eigen.eigenvectors().col(order[j]).real();
  }
  return modes;
}

void BM_NaiveModes(benchmark::State& state) {
  const Setup& s = setup();
  const Vec6<double> k = leg_compliances(*s.design.legs, s.lengths).cwiseInverse();
  for (auto _ : state) {
    benchmark::DoNotOptimize(k);
    const NaiveModes modes =
        naive_modes(stiffness_matrix<double>(s.jacobian_cm, k),
                    mass_matrix_at(*s.design.payload.mass, s.inertia, s.r_cm, s.r_cm));
    benchmark::DoNotOptimize(modes);
  }
}
BENCHMARK(BM_NaiveModes);

// The naive baseline of BM_ElasticIncrement: the same quantities by the grid and the general
// eigensolver. The extremes from the zenith are those of dx - V g_zenith over the same grid.
void BM_NaiveElasticIncrement(benchmark::State& state) {
  const Setup& s = setup();
  for (auto _ : state) {
    const Vec6<double> c = leg_compliances(*s.design.legs, s.lengths);
    const DeflectionMatrix<double> v = deflection_matrix<double>(
        s.inverse_fp, c, force_per_weight_vectors(s.inverse_cm), s.weight);
    const std::array<double, 12> absolute = sweep_extremes(v);
    const Vec6<double> at_zenith = v * gravity_direction(0.0, 0.0);
    std::array<double, 12> from_zenith;
    for (int k = 0; k < 6; ++k) {
      from_zenith[k] = absolute[k] - at_zenith[k];
      from_zenith[6 + k] = absolute[6 + k] - at_zenith[k];
    }
    const NaiveModes modes =
        naive_modes(stiffness_matrix<double>(s.jacobian_cm, c.cwiseInverse()),
                    mass_matrix_at(*s.design.payload.mass, s.inertia, s.r_cm, s.r_cm));
    benchmark::DoNotOptimize(absolute);
    benchmark::DoNotOptimize(from_zenith);
    benchmark::DoNotOptimize(modes);
  }
}
BENCHMARK(BM_NaiveElasticIncrement);

// Untimed: the sweep never passes the closed form and trails it by less than the grid allows
// (|V_k| (1 - cos(0.5 deg)) < 4e-5 |V_k|).
void check_agreement() {
  const DeflectionMatrix<double> v = matrix_of(setup());
  const auto exact = deflection_extremes(v, setup().range);
  const std::array<double, 12> swept = sweep_extremes(v);
  double worst_gap = 0;  // relative to |V_k|
  for (int k = 0; k < 6; ++k) {
    const double scale = v.row(k).norm() + 1e-30;
    const double tolerance = 4e-5 * scale;
    worst_gap = std::max({worst_gap, (exact[k].max.value - swept[k]) / scale,
                          (swept[6 + k] - exact[k].min.value) / scale});
    if (swept[k] > exact[k].max.value + 1e-12 * scale ||
        swept[6 + k] < exact[k].min.value - 1e-12 * scale ||
        exact[k].max.value - swept[k] > tolerance ||
        swept[6 + k] - exact[k].min.value > tolerance) {
      std::fprintf(stderr, "elastic_bench: sweep and closed form disagree on axis %d\n", k);
      std::exit(1);
    }
  }
  // The two eigensolvers: the same frequencies to rounding (1e-9 relative is far above it).
  const Setup& s = setup();
  const Vec6<double> k = leg_compliances(*s.design.legs, s.lengths).cwiseInverse();
  const Mat6<double> stiffness = stiffness_matrix<double>(s.jacobian_cm, k);
  const Mat6<double> mass = mass_matrix_at(*s.design.payload.mass, s.inertia, s.r_cm, s.r_cm);
  const Modes modes = vibration_modes(stiffness, mass);
  const double naive_difference_hz =
      (naive_modes(stiffness, mass).frequencies_hz - modes.frequencies_hz).cwiseAbs().maxCoeff();
  if (modes.status != ModalStatus::kOk ||
      !(naive_difference_hz <= 1e-9 * modes.frequencies_hz.maxCoeff())) {
    std::fprintf(stderr, "elastic_bench: the naive frequencies differ from vibration_modes\n");
    std::exit(1);
  }
  std::printf(
      "elastic_bench: the sweep trails the closed form by at most %.1e |V_k| (allowed 4e-5); "
      "the naive frequencies are within %.1e Hz of vibration_modes (%.2f to %.2f Hz)\n",
      worst_gap, naive_difference_hz, modes.frequencies_hz[0], modes.frequencies_hz[5]);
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
