// Verifies calibration/fit.hpp on simulated metrology of the note's configuration 2 with its
// joints and offsets moved from the drawing: exact recovery from exact data, sigmas that cover the
// truth as often as they should, the offset / along-the-leg degeneracy of a small range of motion
// (and priors that tame it), robust losses against gross reading errors, held parameters, fitted
// gains, and the argument checks.
#include "hexapod/calibration/fit.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "hexapod/analysis/note_values.hpp"
#include "hexapod/calibration/null_direction.hpp"
#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/rigid_fit.hpp"
#include "hexapod/core/ring_geometry.hpp"
#include "hexapod/core/units.hpp"
#include "support/random_poses.hpp"
#include "support/test_report.hpp"

namespace hexapod::calibration_test {
namespace {

using units::kDeg;
using units::kMm;
using units::kUm;

// Exact data: the fit drives the residuals to rounding (~1e-16 m of 0.7 m legs); the parameters
// then follow to rounding amplified by the leg problems' conditioning (~1e3 over the generous
// range) and the solver's 1e-14 tolerances: 1e-9 m leaves orders of margin.
constexpr double kExactTolerance = 1e-9;           // m, or unitless for a gain
constexpr double kExactResidualTolerance = 1e-12;  // m, rms_after with exact data

// The simulated metrology noise on every reading.
constexpr double kNoise = 1 * kUm;

// The generous range (ample for identifying every parameter) and the DECam-sized one.
constexpr double kWideTranslation = 20 * kMm, kWideAngle = 1 * kDeg;
constexpr double kSmallTranslation = 1 * kMm, kSmallAngle = 0.1 * kDeg;

Geometry<double> nominal_geometry() { return ring_geometry(note::configuration(2)); }

struct Truth {
  Geometry<double> geometry;
  std::array<double, kLegs> offsets{}, gains{};
};

constexpr std::array<double, kLegs> kZeroOffsets{};
constexpr std::array<double, kLegs> kUnitGains = {1, 1, 1, 1, 1, 1};

// Every joint coordinate moved uniformly within +-joint and every offset within +-offset.
Truth perturbed(const Geometry<double>& nominal, double joint, double offset, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Truth t;
  t.geometry = nominal;
  for (int i = 0; i < kLegs; ++i) {
    for (int c = 0; c < 3; ++c) t.geometry.a_base[i][c] += joint * unit(rng);
    for (int c = 0; c < 3; ++c) t.geometry.b_platform[i][c] += joint * unit(rng);
    t.offsets[i] = offset * unit(rng);
    t.gains[i] = 1;
  }
  return t;
}

// The readings the built hexapod gives at `pose`, noise-free.
Vec6<double> true_readings(const Truth& truth, const Pose<double>& pose) {
  const Vec6<double> lengths = leg_lengths(truth.geometry, pose);
  Vec6<double> readings;
  for (int i = 0; i < kLegs; ++i) readings[i] = (lengths[i] - truth.offsets[i]) / truth.gains[i];
  return readings;
}

// `count` poses about the motion plate within +-translation and +-angle, readings with Gaussian
// noise of `noise`.
std::vector<Measurement> simulate(const Geometry<double>& nominal, const Truth& truth, int count,
                                  double translation, double angle, double noise,
                                  std::mt19937& rng) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<Measurement> data(count);
  for (Measurement& m : data) {
    m.base_T_platform = support::random_pose_about(
        nominal, nominal.reference(ReferencePoint::kMotionPlate), translation, angle, rng);
    m.readings = true_readings(truth, m.base_T_platform);
    for (int i = 0; i < kLegs; ++i) m.readings[i] += noise * gauss(rng);
  }
  return data;
}

// The true parameters of leg i in LegParameter order.
std::array<double, kLegParameters> true_parameters(const Truth& t, int i) {
  const Vec3<double>& a = t.geometry.a_base[i];
  const Vec3<double>& b = t.geometry.b_platform[i];
  return {a.x(), a.y(), a.z(), b.x(), b.y(), b.z(), t.offsets[i], t.gains[i]};
}

std::array<double, kLegParameters> fitted_parameters(const LegCalibration& leg) {
  const Vec3<double>& a = leg.a_base;
  const Vec3<double>& b = leg.b_platform;
  return {a.x(), a.y(), a.z(), b.x(), b.y(), b.z(), leg.offset, leg.gain};
}

// Whether the offset is one of the parameters a near-null direction cannot tell apart.
bool offset_is_part(const NullDirection& d) {
  switch (d.kind) {
    case NullDirectionKind::kOffsetUnseen:
    case NullDirectionKind::kOffsetAgainstGain:
    case NullDirectionKind::kOffsetAlongLeg:
      return true;
    case NullDirectionKind::kCombination:
      return std::any_of(d.components.begin(), d.components.end(),
                         [](const auto& c) { return c.first == kOffset; });
    default:
      return false;
  }
}

// The largest |fitted - true| / sigma over the free parameters of every leg.
double worst_error_in_sigmas(const Calibration& c, const Truth& truth) {
  double worst = 0;
  for (int i = 0; i < kLegs; ++i) {
    const std::array<double, kLegParameters> fit = fitted_parameters(c.legs[i]);
    const std::array<double, kLegParameters> tru = true_parameters(truth, i);
    for (int j = 0; j < kLegParameters; ++j) {
      if (c.legs[i].free[j])
        worst = std::max(worst, std::abs(fit[j] - tru[j]) / c.legs[i].sigma[j]);
    }
  }
  return worst;
}

CalibrationOptions noise_options() {
  CalibrationOptions o;
  o.reading_sigma = kNoise;
  return o;
}

TEST(CalibrationTest, ExactDataFromAPerturbedBuildRecoversTheTruth) {
  std::mt19937 rng(61);
  const Geometry<double> nominal = nominal_geometry();
  const Truth truth = perturbed(nominal, 1 * kMm, 1 * kMm, rng);
  const std::vector<Measurement> data =
      simulate(nominal, truth, 50, kWideTranslation, kWideAngle, 0, rng);
  const Calibration c = calibrate(nominal, kZeroOffsets, kUnitGains, data, noise_options());
  for (int i = 0; i < kLegs; ++i) {
    const LegCalibration& leg = c.legs[i];
    EXPECT_TRUE(leg.converged) << leg.status;
    EXPECT_EQ(leg.free_parameters, 7);
    EXPECT_LT((leg.a_base - truth.geometry.a_base[i]).cwiseAbs().maxCoeff(), kExactTolerance);
    EXPECT_LT((leg.b_platform - truth.geometry.b_platform[i]).cwiseAbs().maxCoeff(),
              kExactTolerance);
    EXPECT_NEAR(leg.offset, truth.offsets[i], kExactTolerance);
    EXPECT_EQ(leg.gain, 1.0);  // held: fit_gains is off
    EXPECT_LT(leg.rms_after, kExactResidualTolerance);
    // The nominal model is wrong by about the perturbation.
    EXPECT_GT(leg.rms_before, 0.1 * kMm);
    // Over this range every direction is seen (the weakest at ~8e-5 of the strongest).
    EXPECT_EQ(leg.null_directions.cols(), 0) << "leg " << i + 1;
    EXPECT_EQ(c.geometry.a_base[i], leg.a_base);
    EXPECT_EQ(c.offsets[i], leg.offset);
  }
}

TEST(CalibrationTest, WithNoiseTheResidualsAreTheNoiseAndTheSigmasCoverTheTruth) {
  std::mt19937 rng(62);
  const Geometry<double> nominal = nominal_geometry();
  const Truth truth = perturbed(nominal, 1 * kMm, 1 * kMm, rng);
  constexpr int kPoses = 200;
  const std::vector<Measurement> data =
      simulate(nominal, truth, kPoses, kWideTranslation, kWideAngle, kNoise, rng);
  const Calibration c = calibrate(nominal, kZeroOffsets, kUnitGains, data, noise_options());
  // Pooled over the six legs (1200 residuals, 42 parameters): the rms is kNoise sqrt(1 - 42 /
  // 1200) = 0.98 kNoise, with a sampling spread of 1 / sqrt(2 * 1200) = 2 %: 10 % is 5 spreads.
  constexpr double kRmsRelativeTolerance = 0.10;
  double sum2 = 0;
  for (const LegCalibration& leg : c.legs) {
    EXPECT_TRUE(leg.converged) << leg.status;
    sum2 += leg.rms_after * leg.rms_after * kPoses;
  }
  const double rms = std::sqrt(sum2 / (kLegs * kPoses));
  EXPECT_NEAR(rms / kNoise, 1.0, kRmsRelativeTolerance);
  support::report_measurement("rms_after_over_noise", rms / kNoise, "");
  // The a posteriori variance factor estimates (noise / reading_sigma)^2 = 1 per leg (spread
  // sqrt(2 / 193) = 10 % each): within 35 %, 3.5 spreads.
  constexpr double kVarianceFactorTolerance = 0.35;
  for (const LegCalibration& leg : c.legs)
    EXPECT_NEAR(leg.variance_factor, 1.0, kVarianceFactorTolerance);
  // Every one of the 42 errors within 4 sigma (all 42 would fail to be that close only with
  // probability 42 * 6e-5 = 0.3 % for correct sigmas).
  constexpr double kAllWithinSigmas = 4;
  EXPECT_LT(worst_error_in_sigmas(c, truth), kAllWithinSigmas);
  support::report_measurement("worst_error", worst_error_in_sigmas(c, truth), "sigma");
}

TEST(CalibrationTest, OneSigmaCoversTheTruthSixtyEightPercentOfTheTimeOverFiftySeeds) {
  // 50 seeds x 6 legs x 7 parameters = 2100 errors; the fraction within one a priori sigma
  // should be 0.683. Errors of one leg are correlated, so count at least the 300 legs as the
  // independent samples: binomial spread sqrt(0.683 * 0.317 / 300) = 0.027; 0.07 is 2.6 spreads.
  constexpr int kSeeds = 50, kPoses = 100;
  constexpr double kOneSigmaFraction = 0.6827, kCoverageTolerance = 0.07;
  const Geometry<double> nominal = nominal_geometry();
  int within = 0, total = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    std::mt19937 rng(1000 + seed);
    const Truth truth = perturbed(nominal, 1 * kMm, 1 * kMm, rng);
    const std::vector<Measurement> data =
        simulate(nominal, truth, kPoses, kWideTranslation, kWideAngle, kNoise, rng);
    const Calibration c = calibrate(nominal, kZeroOffsets, kUnitGains, data, noise_options());
    for (int i = 0; i < kLegs; ++i) {
      const std::array<double, kLegParameters> fit = fitted_parameters(c.legs[i]);
      const std::array<double, kLegParameters> tru = true_parameters(truth, i);
      for (int j = 0; j < kLegParameters; ++j) {
        if (!c.legs[i].free[j]) continue;
        ++total;
        within += std::abs(fit[j] - tru[j]) <= c.legs[i].sigma[j];
      }
    }
  }
  EXPECT_EQ(total, kSeeds * kLegs * 7);
  EXPECT_NEAR(double(within) / total, kOneSigmaFraction, kCoverageTolerance);
  support::report_measurement("within_one_sigma", double(within) / total, "");
}

TEST(CalibrationTest, ASmallRangeCannotTellTheOffsetFromTheJointsAlongTheLeg) {
  std::mt19937 rng(63);
  const Geometry<double> nominal = nominal_geometry();
  constexpr double kJointSpread = 0.1 * kMm, kOffsetSpread = 1 * kMm;
  const Truth truth = perturbed(nominal, kJointSpread, kOffsetSpread, rng);
  const std::vector<Measurement> data =
      simulate(nominal, truth, 200, kSmallTranslation, kSmallAngle, kNoise, rng);

  const Calibration free_fit = calibrate(nominal, kZeroOffsets, kUnitGains, data, noise_options());
  for (int i = 0; i < kLegs; ++i) {
    const LegCalibration& leg = free_fit.legs[i];
    ASSERT_GT(leg.null_directions.cols(), 0) << "leg " << i + 1;
    EXPECT_LT(leg.singular_values.tail<1>()[0] / leg.singular_values[0], kIdentifiableRatio);
    bool involves_offset = false;
    for (const NullDirection& d : classify_null_directions(i, leg, nominal)) {
      EXPECT_EQ(d.leg, i);
      involves_offset = involves_offset || offset_is_part(d);
    }
    EXPECT_TRUE(involves_offset) << "leg " << i + 1;
  }

  CalibrationOptions with_priors = noise_options();
  with_priors.joint_prior_sigma = kJointSpread;
  with_priors.offset_prior_sigma = kOffsetSpread;
  const Calibration c = calibrate(nominal, kZeroOffsets, kUnitGains, data, with_priors);
  // The truth is within one prior sigma of nominal per coordinate and the data pin the rest: the
  // fit stays within 3 prior sigmas of the truth.
  constexpr double kPriorSigmas = 3;
  double worst_in_prior_sigmas = 0;
  for (int i = 0; i < kLegs; ++i) {
    worst_in_prior_sigmas = std::max(
        {worst_in_prior_sigmas,
         (c.legs[i].a_base - truth.geometry.a_base[i]).cwiseAbs().maxCoeff() / kJointSpread,
         (c.legs[i].b_platform - truth.geometry.b_platform[i]).cwiseAbs().maxCoeff() / kJointSpread,
         std::abs(c.legs[i].offset - truth.offsets[i]) / kOffsetSpread});
  }
  support::report_measurement("worst_error_with_priors", worst_in_prior_sigmas, "prior sigma");
  for (int i = 0; i < kLegs; ++i) {
    const LegCalibration& leg = c.legs[i];
    EXPECT_TRUE(leg.converged) << leg.status;
    EXPECT_EQ(leg.null_directions.cols(), 0)
        << "leg " << i + 1 << ": the priors fix every direction";
    EXPECT_LT((leg.a_base - truth.geometry.a_base[i]).cwiseAbs().maxCoeff(),
              kPriorSigmas * kJointSpread);
    EXPECT_LT((leg.b_platform - truth.geometry.b_platform[i]).cwiseAbs().maxCoeff(),
              kPriorSigmas * kJointSpread);
    EXPECT_NEAR(leg.offset, truth.offsets[i], kPriorSigmas * kOffsetSpread);
  }
  // Within the measured range the calibrated model predicts the readings to the noise level: the
  // fit's prediction error has a spread of ~kNoise sqrt(7 / 200) = 0.19 um, so the largest of 600
  // is ~3.3 spreads = 0.6 um (measured 0.59 um); 1.5 kNoise is 8 spreads.
  constexpr double kPredictionTolerance = 1.5 * kNoise;
  std::mt19937 fresh(64);
  const std::vector<Measurement> check =
      simulate(nominal, truth, 100, kSmallTranslation, kSmallAngle, 0, fresh);
  double worst = 0;
  for (const Measurement& m : check) {
    const Vec6<double> lengths = leg_lengths(c.geometry, m.base_T_platform);
    for (int i = 0; i < kLegs; ++i)
      worst = std::max(worst, std::abs((lengths[i] - c.offsets[i]) / c.gains[i] - m.readings[i]));
  }
  EXPECT_LT(worst, kPredictionTolerance);
  support::report_measurement("worst_prediction_error", worst, "m");
}

TEST(CalibrationTest, RobustLossesIgnoreGrossReadingErrors) {
  std::mt19937 rng(65);
  const Geometry<double> nominal = nominal_geometry();
  const Truth truth = perturbed(nominal, 1 * kMm, 1 * kMm, rng);
  std::vector<Measurement> data =
      simulate(nominal, truth, 200, kWideTranslation, kWideAngle, kNoise, rng);
  constexpr int kBadLeg = 2;
  const std::vector<int> bad_rows = {17, 88, 150};
  for (const int k : bad_rows) data[k].readings[kBadLeg] += 1 * kMm;

  // Least squares: the three 1 mm errors pull the leg's parameters by many sigmas.
  constexpr double kVisiblyOff = 10;  // sigmas
  const Calibration plain = calibrate(nominal, kZeroOffsets, kUnitGains, data, noise_options());
  EXPECT_GT(worst_error_in_sigmas(plain, truth), kVisiblyOff);
  support::report_measurement("least_squares_worst_error", worst_error_in_sigmas(plain, truth),
                              "sigma");

  // With the loss bending at 3 noise sigmas, each outlier pulls like a 3-sigma residual at most
  // (Huber) or not at all (Cauchy): within 5 sigmas of the truth.
  constexpr double kRobustSigmas = 5;
  for (const Loss loss : {Loss::kHuber, Loss::kCauchy}) {
    CalibrationOptions o = noise_options();
    o.loss = loss;
    o.loss_scale = 3 * kNoise;
    const Calibration c = calibrate(nominal, kZeroOffsets, kUnitGains, data, o);
    const char* name = loss == Loss::kHuber ? "huber" : "cauchy";
    EXPECT_LT(worst_error_in_sigmas(c, truth), kRobustSigmas) << name;
    support::report_measurement(std::string(name) + "_worst_error", worst_error_in_sigmas(c, truth),
                                "sigma");
    const std::vector<double>& w = c.legs[kBadLeg].robust_weights;
    ASSERT_EQ(w.size(), data.size());
    std::vector<int> order(w.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
    std::sort(order.begin(), order.end(), [&](int x, int y) { return w[x] < w[y]; });
    std::vector<int> lowest(order.begin(), order.begin() + 3);
    std::sort(lowest.begin(), lowest.end());
    EXPECT_EQ(lowest, bad_rows) << name;
    for (const LegCalibration& leg : c.legs) EXPECT_TRUE(leg.converged) << name << leg.status;
  }
}

TEST(CalibrationTest, HeldParametersStayAtNominalAndGainsAreFitted) {
  std::mt19937 rng(66);
  const Geometry<double> nominal = nominal_geometry();
  Truth truth = perturbed(nominal, 1 * kMm, 1 * kMm, rng);
  // What is held is built as drawn; leg 3 (index 2) reads 0.1 % long.
  truth.geometry.a_base[0].z() = nominal.a_base[0].z();
  truth.offsets[0] = 0;
  truth.geometry.b_platform[3].x() = nominal.b_platform[3].x();
  truth.gains[2] = 1.001;
  const std::vector<Measurement> data =
      simulate(nominal, truth, 50, kWideTranslation, kWideAngle, 0, rng);
  CalibrationOptions o = noise_options();
  o.fit_gains = true;
  o.held[0][kAz] = o.held[0][kOffset] = true;
  o.held[3][kBx] = true;
  const Calibration c = calibrate(nominal, kZeroOffsets, kUnitGains, data, o);
  EXPECT_EQ(c.legs[0].a_base.z(), nominal.a_base[0].z());
  EXPECT_EQ(c.legs[0].offset, 0.0);
  EXPECT_EQ(c.legs[3].b_platform.x(), nominal.b_platform[3].x());
  EXPECT_EQ(c.legs[0].free_parameters, 6);
  EXPECT_EQ(c.legs[3].free_parameters, 7);
  EXPECT_EQ(c.legs[2].free_parameters, 8);
  EXPECT_EQ(c.legs[0].sigma[kAz], 0.0);
  EXPECT_EQ(c.legs[0].covariance.row(kOffset).norm(), 0.0);
  for (int i = 0; i < kLegs; ++i) {
    const std::array<double, kLegParameters> fit = fitted_parameters(c.legs[i]);
    const std::array<double, kLegParameters> tru = true_parameters(truth, i);
    for (int j = 0; j < kLegParameters; ++j)
      EXPECT_NEAR(fit[j], tru[j], kExactTolerance)
          << "leg " << i + 1 << " " << leg_parameter_name(j);
    EXPECT_TRUE(c.legs[i].converged) << c.legs[i].status;
  }
  EXPECT_NEAR(c.gains[2], 1.001, kExactTolerance);
}

TEST(CalibrationTest, FewerPosesThanFreeParametersIsAnArgumentError) {
  std::mt19937 rng(67);
  const Geometry<double> nominal = nominal_geometry();
  const Truth truth = perturbed(nominal, 1 * kMm, 1 * kMm, rng);
  const std::vector<Measurement> six =
      simulate(nominal, truth, 6, kWideTranslation, kWideAngle, 0, rng);
  try {
    calibrate(nominal, kZeroOffsets, kUnitGains, six, noise_options());
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("7 free parameters but the data has only 6 poses"),
              std::string::npos)
        << e.what();
  }
  std::vector<Measurement> bad_weight =
      simulate(nominal, truth, 10, kWideTranslation, kWideAngle, 0, rng);
  bad_weight[4].weight = 0;
  EXPECT_THROW(calibrate(nominal, kZeroOffsets, kUnitGains, bad_weight, noise_options()),
               std::invalid_argument);
}

// The metrology frame in the base frame and the measured frame in the platform frame of the
// frame tests: a tracker set up 30 mm off and turned by half a degree, a target adapter 4 mm off.
Pose<double> metrology_frame() {
  return {tip_tilt_twist(0.2 * kDeg, -0.1 * kDeg, 0.5 * kDeg), Vec3<double>(12, -5, 30) * kMm};
}
Pose<double> measured_frame() {
  return {tip_tilt_twist(0.1 * kDeg, 0.3 * kDeg, -0.2 * kDeg), Vec3<double>(2, 3, -4) * kMm};
}

// The data of `simulate` as an instrument in those frames reports it: M_k = B^-1 T_k P.
std::vector<Measurement> in_frames(std::vector<Measurement> data) {
  for (Measurement& m : data)
    m.base_T_platform = metrology_frame().inverse() * m.base_T_platform * measured_frame();
  return data;
}

// The truth in the fit's gauge: each side's joints moved back onto the nominal ones by their
// best rigid motion, and the frames with them (calibration/frame_gauge.hpp).
struct GaugedTruth {
  Truth truth;
  Pose<double> metrology, measured;
};

GaugedTruth gauged(const Truth& t, const Geometry<double>& nominal) {
  const auto points = [](const std::array<Vec3<double>, kLegs>& p) {
    return std::vector<Vec3<double>>(p.begin(), p.end());
  };
  const Pose<double> g = *rigid_fit(points(t.geometry.a_base), points(nominal.a_base));
  const Pose<double> h = *rigid_fit(points(t.geometry.b_platform), points(nominal.b_platform));
  GaugedTruth out{t, g * metrology_frame(), h * measured_frame()};
  for (int i = 0; i < kLegs; ++i) {
    out.truth.geometry.a_base[i] = g * t.geometry.a_base[i];
    out.truth.geometry.b_platform[i] = h * t.geometry.b_platform[i];
  }
  return out;
}

// |fitted - true| / sigma of the frames' twelve parameters (small-angle rotation errors).
std::vector<double> frame_errors_in_sigmas(const FrameFit& f, const GaugedTruth& t) {
  std::vector<double> e;
  for (const auto& [fit, truth] :
       {std::pair{&f.metrology, t.metrology}, {&f.measured, t.measured}}) {
    const Vec3<double> dt = fit->pose.translation - truth.translation;
    const Eigen::AngleAxisd turn(Mat3<double>(fit->pose.rotation * truth.rotation.transpose()));
    const Vec3<double> dr = turn.angle() * turn.axis();
    for (int j = 0; j < 3; ++j) e.push_back(dt[j] / fit->sigma[j]);
    for (int j = 0; j < 3; ++j) e.push_back(dr[j] / fit->sigma[3 + j]);
  }
  return e;
}

CalibrationOptions frame_options() {
  CalibrationOptions o = noise_options();
  o.fit_frames = true;
  return o;
}

TEST(CalibrationFrames, TheFramesAreFittedWithTheLegsInTheNominalJointsGauge) {
  std::mt19937 rng(71);
  const Geometry<double> nominal = nominal_geometry();
  const Truth truth = perturbed(nominal, 0.5 * kMm, 1 * kMm, rng);
  const std::vector<Measurement> data =
      in_frames(simulate(nominal, truth, 200, kWideTranslation, kWideAngle, kNoise, rng));

  // The frames are the gauge: without them the joints absorb them exactly (the same residuals)
  // and are reported in the instrument's frames, tens of mm from the design's.
  const Calibration plain = calibrate(nominal, kZeroOffsets, kUnitGains, data, noise_options());
  const Calibration c = calibrate(nominal, kZeroOffsets, kUnitGains, data, frame_options());
  double moved = 0;
  for (int i = 0; i < kLegs; ++i) {
    EXPECT_NEAR(plain.legs[i].rms_after, c.legs[i].rms_after, 1e-6 * c.legs[i].rms_after);
    moved = std::max(moved, (plain.legs[i].a_base - nominal.a_base[i]).norm());
  }
  EXPECT_GT(moved, 10 * kMm);
  ASSERT_TRUE(c.frames);
  EXPECT_TRUE(c.converged);
  EXPECT_TRUE(c.base_gauge && c.platform_gauge);
  // The residuals are the noise, and so the variance factor is about 1 (1158 degrees of freedom:
  // a relative spread of 4 %, the bounds at 5 of them).
  EXPECT_NEAR(c.variance_factor, 1.0, 0.2);
  // The gauge: the fitted joints' best rigid motion onto the nominal ones is the identity.
  std::vector<Vec3<double>> a_fit, a_nominal;
  for (int i = 0; i < kLegs; ++i) {
    a_fit.push_back(c.legs[i].a_base);
    a_nominal.push_back(nominal.a_base[i]);
  }
  const Pose<double> g = *rigid_fit(a_fit, a_nominal);
  EXPECT_LT(g.translation.norm(), 1e-9);
  EXPECT_LT((g.rotation - Mat3<double>::Identity()).norm(), 1e-9);
  // Each parameter and each frame coordinate within 5 sigmas of the gauged truth (1 in 1.7e6 for
  // one normal error; 54 of them).
  constexpr double kSigmas = 5;
  const GaugedTruth t = gauged(truth, nominal);
  EXPECT_LT(worst_error_in_sigmas(c, t.truth), kSigmas);
  for (const double e : frame_errors_in_sigmas(*c.frames, t)) EXPECT_LT(std::abs(e), kSigmas);
}

// With joint priors (or a held joint coordinate) the frames are more than the gauge: the one
// problem with the frame blocks fits them, and still finds the truth.
TEST(CalibrationFrames, WithJointPriorsOrHeldCoordinatesTheFramesAreFittedJointly) {
  std::mt19937 rng(74);
  const Geometry<double> nominal = nominal_geometry();
  const Truth truth = perturbed(nominal, 0.2 * kMm, 1 * kMm, rng);
  const std::vector<Measurement> data =
      in_frames(simulate(nominal, truth, 200, kWideTranslation, kWideAngle, kNoise, rng));
  constexpr double kSigmas = 5;
  CalibrationOptions priors = frame_options();
  priors.joint_prior_sigma = 0.5 * kMm;
  CalibrationOptions held = frame_options();
  held.held[0][kAz] = true;
  for (const CalibrationOptions& o : {priors, held}) {
    const Calibration c = calibrate(nominal, kZeroOffsets, kUnitGains, data, o);
    ASSERT_TRUE(c.frames);
    EXPECT_TRUE(c.converged) << c.legs[0].status;
    EXPECT_NEAR(c.variance_factor, 1.0, 0.2);
    if (o.joint_prior_sigma > 0) {
      EXPECT_TRUE(c.base_gauge && c.platform_gauge);
      const GaugedTruth t = gauged(truth, nominal);
      for (const double e : frame_errors_in_sigmas(*c.frames, t)) EXPECT_LT(std::abs(e), kSigmas);
    } else {
      // The held a_z of leg 1 fixes one of the base side's six gauge freedoms: the other five
      // are near-null directions of the frames and the legs together, and reported.
      EXPECT_FALSE(c.base_gauge);
      EXPECT_TRUE(c.platform_gauge);
      EXPECT_EQ(c.coupled_null_directions.size(), 5u);
    }
  }
}

// The gauge-restricted covariance is the right one: over 20 seeds the normalized errors of the
// 54 parameters have an RMS of 1 (1080 errors, correlated within a seed: bounds of +-25 %).
TEST(CalibrationFrames, TheFrameSigmasCoverTheTruthAsOftenAsTheyShould) {
  const Geometry<double> nominal = nominal_geometry();
  double sum2 = 0;
  int n = 0;
  for (int seed = 0; seed < 20; ++seed) {
    std::mt19937 rng(100 + seed);
    const Truth truth = perturbed(nominal, 0.5 * kMm, 1 * kMm, rng);
    const std::vector<Measurement> data =
        in_frames(simulate(nominal, truth, 100, kWideTranslation, kWideAngle, kNoise, rng));
    const Calibration c = calibrate(nominal, kZeroOffsets, kUnitGains, data, frame_options());
    const GaugedTruth t = gauged(truth, nominal);
    for (int i = 0; i < kLegs; ++i) {
      const std::array<double, kLegParameters> fit = fitted_parameters(c.legs[i]);
      const std::array<double, kLegParameters> tru = true_parameters(t.truth, i);
      for (int j = 0; j < kLegParameters; ++j) {
        if (!c.legs[i].free[j]) continue;
        sum2 += std::pow((fit[j] - tru[j]) / c.legs[i].sigma[j], 2);
        ++n;
      }
    }
    for (const double e : frame_errors_in_sigmas(*c.frames, t)) {
      sum2 += e * e;
      ++n;
    }
  }
  const double rms = std::sqrt(sum2 / n);
  support::report_measurement("frames_normalized_error_rms", rms, "");
  EXPECT_GT(rms, 0.75);
  EXPECT_LT(rms, 1.25);
}

TEST(CalibrationNoise, TheVarianceFactorAndTheLossScaleComeFromTheData) {
  std::mt19937 rng(72);
  const Geometry<double> nominal = nominal_geometry();
  const Truth truth = perturbed(nominal, 0.5 * kMm, 1 * kMm, rng);
  constexpr double kTrueNoise = 10 * kUm;  // ten times the stated 1 um
  const std::vector<Measurement> data =
      simulate(nominal, truth, 200, kWideTranslation, kWideAngle, kTrueNoise, rng);
  CalibrationOptions o = noise_options();
  const Calibration c = calibrate(nominal, kZeroOffsets, kUnitGains, data, o);
  // 100 within the chi-square spread of 1158 degrees of freedom (4 %; bounds at 5 of them).
  EXPECT_NEAR(c.variance_factor, 100, 20);
  for (const LegCalibration& leg : c.legs)
    for (int j = 0; j < kLegParameters; ++j)
      EXPECT_DOUBLE_EQ(leg.sigma_scaled[j], leg.sigma[j] * std::sqrt(c.variance_factor));
  // The robust spread of the least-squares residuals is the noise (less the 7 of 200 degrees of
  // freedom the fit takes, and the median's 4 % spread over 1200 residuals).
  EXPECT_GT(c.robust_spread, 0.85 * kTrueNoise);
  EXPECT_LT(c.robust_spread, 1.1 * kTrueNoise);
  EXPECT_FALSE(c.loss_scale_from_data);
  o.loss = Loss::kHuber;
  const Calibration robust = calibrate(nominal, kZeroOffsets, kUnitGains, data, o);
  EXPECT_TRUE(robust.loss_scale_from_data);
  EXPECT_DOUBLE_EQ(robust.loss_scale, kLossScaleSpreads * robust.robust_spread);
  EXPECT_DOUBLE_EQ(robust.robust_spread, c.robust_spread);
  EXPECT_TRUE(robust.converged);
}

TEST(CalibrationNoise, AFitStoppedAtTheIterationLimitSaysSo) {
  std::mt19937 rng(73);
  const Geometry<double> nominal = nominal_geometry();
  const Truth truth = perturbed(nominal, 5 * kMm, 5 * kMm, rng);
  const std::vector<Measurement> data =
      simulate(nominal, truth, 100, kWideTranslation, kWideAngle, kNoise, rng);
  CalibrationOptions o = noise_options();
  o.max_iterations = 1;
  const Calibration c = calibrate(nominal, kZeroOffsets, kUnitGains, data, o);
  EXPECT_FALSE(c.converged);
  for (const LegCalibration& leg : c.legs) {
    EXPECT_EQ(leg.stop, FitStop::kIterationLimit);
    EXPECT_FALSE(leg.converged);
    EXPECT_EQ(leg.iterations, 1);
    EXPECT_GT(leg.last_step, 0);
  }
  o.max_iterations = 200;
  const Calibration enough = calibrate(nominal, kZeroOffsets, kUnitGains, data, o);
  for (const LegCalibration& leg : enough.legs) EXPECT_EQ(leg.stop, FitStop::kConverged);
}

}  // namespace
}  // namespace hexapod::calibration_test
