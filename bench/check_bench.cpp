// Measures the range-of-motion analysis behind `hexapod check` on the note's
// configuration 2 with the shipped DECam requirements (configs/requirements/decam-rfi.yaml: a
// 5-axis box of +-5 mm, +-5 mm, +-10 mm, +-400 arcsec, +-400 arcsec about the focal plane; stroke,
// joint cone, clearance, conditioning and load limits):
//   evaluation       analyze_range_of_motion without the scale search: 32 corners, 10 axis
//                    ends and 1000 Sobol points, each with IK, the 12 joint angles, the 15
//                    segment distances, kappa_2 from the eigenvalues of J_h^T J_h, the CM
//                    Jacobian's LU, h at the plane and the closed-form worst |F/w|
//   with scales      the same plus the largest scale of each axis and of the box (ray search)
//   naive baseline   the same poses the way a script would do them: per pose, kappa_2 from a
//                    JacobiSVD, the worst |F/w| by the note's sweep (a fresh 6x6 solve per
//                    orientation, theta 0..90 deg and gamma 0..355 deg in 5 deg steps, 19 x 72),
//                    and each leg pair's gap by brute force over 32 x 32 points of the segments
//   whole process    `hexapod check` on the default, started and waited for (posix_spawn)
// main() checks once, untimed, that the baseline's worst force and condition agree with the
// analysis (the 5 deg grid trails the exact maximum by at most 1 - cos(3.6 deg) ~ 0.2 %) and
// aborts if not. Results per call.
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "hexapod/analysis/note_values.hpp"
#include "hexapod/analysis/range_of_motion.hpp"
#include "hexapod/core/condition.hpp"
#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/rotation.hpp"
#include "hexapod/core/statics.hpp"
#include "hexapod/core/units.hpp"
#include "hexapod/io/builtin_inputs.hpp"
#include "hexapod/io/requirements_loader.hpp"

extern char** environ;

namespace hexapod {
namespace {

constexpr int kSamples = 1000;
constexpr double kGridStep = 5 * units::kDeg;
constexpr int kThetaSteps = 19, kGammaSteps = 72;
constexpr int kSegmentPoints = 32;
constexpr double kForceAgreement = 0.003;  // relative: the 5 deg grid, see above
// The analysis returns kappa_2 enclosed from above within a few kJacobiTolerance
// (core/condition.hpp); the SVD's own rounding is below it.
constexpr double kConditionAgreement = 1e-12;

struct Setup {
  Design design;
  Requirements requirements;
  MotionEvaluator evaluator;
  std::vector<Vec6<double>> points;
};

const Setup& setup() {
  static const Setup s = [] {
    Design design = note::design(2);
    Requirements requirements =
        io::load_requirements_text(io::kDefaultRequirementsText, io::kDefaultRequirementsName);
    MotionEvaluator evaluator(design.geometry, requirements.plane,
                              motion_limits(design.geometry, requirements, design.payload.mass));
    int corners = 0, ends = 0;
    std::vector<Vec6<double>> points =
        range_points(*requirements.range_of_motion, kSamples, &corners, &ends);
    return Setup{design, requirements, evaluator, points};
  }();
  return s;
}

RangeOfMotionAnalysis analysis(bool scales) {
  const Setup& s = setup();
  RangeOptions options;
  options.samples = kSamples;
  options.largest_scales = scales;
  return analyze_range_of_motion(s.evaluator, *s.requirements.range_of_motion, s.requirements.plane,
                                 options);
}

struct NaiveResult {
  double max_force_per_weight = 0;
  double max_condition = 0;
  double min_gap = 1e300;
};

NaiveResult naive(const Setup& s) {
  const Geometry<double>& g = s.design.geometry;
  const Vec3<double> p = g.reference(s.requirements.plane);
  const Vec3<double> cm = g.reference(ReferencePoint::kCentreOfMass);
  const MotionLimits& limits = s.evaluator.limits();
  NaiveResult r;
  for (const Vec6<double>& d : s.points) {
    const Pose<double> pose =
        pose_about(g, p, Vec3<double>(d.head<3>()), tip_tilt_twist(d[3], d[4], d[5]));
    Mat6<double> j = length_jacobian(g, pose, p);
    j.rightCols<3>() /= limits.length_scale;
    const Eigen::JacobiSVD<Mat6<double>> svd(j);
    r.max_condition = std::max(r.max_condition, svd.singularValues()[0] / svd.singularValues()[5]);
    const Mat6<double> j_cm = length_jacobian(g, pose, cm);
    for (int t = 0; t < kThetaSteps; ++t) {
      for (int k = 0; k < kGammaSteps; ++k) {
        Vec6<double> rhs = Vec6<double>::Zero();
        rhs.head<3>() = -gravity_direction(t * kGridStep, k * kGridStep);
        const Vec6<double> f = j_cm.transpose().partialPivLu().solve(rhs);
        r.max_force_per_weight = std::max(r.max_force_per_weight, f.cwiseAbs().maxCoeff());
      }
    }
    for (int i = 0; i < kLegs; ++i) {
      for (int k = i + 1; k < kLegs; ++k) {
        const Vec3<double> a0 = g.a_base[i], a1 = pose * g.b_platform[i];
        const Vec3<double> b0 = g.a_base[k], b1 = pose * g.b_platform[k];
        double least = 1e300;
        for (int u = 0; u < kSegmentPoints; ++u) {
          const Vec3<double> x = a0 + (a1 - a0) * (u / (kSegmentPoints - 1.0));
          for (int v = 0; v < kSegmentPoints; ++v) {
            const Vec3<double> y = b0 + (b1 - b0) * (v / (kSegmentPoints - 1.0));
            least = std::min(least, (x - y).norm());
          }
        }
        const double gap = least - ((*limits.leg_diameter)[i] + (*limits.leg_diameter)[k]) / 2;
        r.min_gap = std::min(r.min_gap, gap);
      }
    }
  }
  return r;
}

void BM_RangeOfMotion_Evaluation(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(analysis(false));
}
BENCHMARK(BM_RangeOfMotion_Evaluation)->Unit(benchmark::kMillisecond);

void BM_RangeOfMotion_WithLargestScales(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(analysis(true));
}
BENCHMARK(BM_RangeOfMotion_WithLargestScales)->Unit(benchmark::kMillisecond);

void BM_RangeOfMotion_NaiveBaseline(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(naive(setup()));
}
BENCHMARK(BM_RangeOfMotion_NaiveBaseline)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_CheckProcess_Default(benchmark::State& state) {
  char program[] = HEXAPOD_EXE;
  char command[] = "check";
  char* argv[] = {program, command, nullptr};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  for (auto _ : state) {
    pid_t pid = 0;
    if (posix_spawn(&pid, program, &actions, nullptr, argv, environ) != 0) {
      state.SkipWithError("cannot start hexapod");
      break;
    }
    int status = 0;
    waitpid(pid, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      state.SkipWithError("hexapod check did not pass");
      break;
    }
  }
  posix_spawn_file_actions_destroy(&actions);
}
BENCHMARK(BM_CheckProcess_Default)->Unit(benchmark::kMillisecond)->UseRealTime();

// The baseline and the analysis agree, or the comparison is meaningless.
void check_agreement() {
  const RangeOfMotionAnalysis a = analysis(false);
  const NaiveResult n = naive(setup());
  const double force = a.force_per_weight.value;
  const bool ok = n.max_force_per_weight <= force * (1 + 1e-12) &&
                  n.max_force_per_weight >= force * (1 - kForceAgreement) &&
                  a.condition.value >= n.max_condition * (1 - 1e-12) &&
                  a.condition.value <= n.max_condition * (1 + kConditionAgreement) &&
                  n.min_gap >= a.gap.value - 1e-12;
  if (!ok) {
    std::fprintf(stderr,
                 "baseline disagrees: |F/w| %.6f vs %.6f, condition %.9f vs %.9f, gap %.6f vs "
                 "%.6f m\n",
                 n.max_force_per_weight, force, n.max_condition, a.condition.value, n.min_gap,
                 a.gap.value);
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
