// Verifies calibration/target_bundle.hpp on simulated laser-tracker metrology of configuration 2
// (support/tracker_metrology.hpp): exact recovery from exact data in the documented gauge; the
// truth within its sigmas; the sigmas against the scatter over 20 pose seeds; the covariance
// against the dense bordered inverse of the whole Jacobian, rebuilt from the terms at the fit; a
// target knocked off its nest half-way found, named from the pose it moved and down-weighted;
// estimated targets and base targets; held parameters; and the argument checks.
#include "hexapod/calibration/target_bundle.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "hexapod/calibration/target_residuals.hpp"
#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/rigid_fit.hpp"
#include "hexapod/core/rotation.hpp"
#include "hexapod/core/units.hpp"
#include "support/tracker_metrology.hpp"

namespace hexapod::target_bundle_test {
namespace {

using units::kMm;
using units::kUm;

// Exact data: residuals to rounding, the parameters to rounding amplified by the problem's
// conditioning (~1e4 in its weakest direction over +-20 mm, +-1 deg) and the solver's
// tolerances: 1e-8 m and rad leaves a margin of ten.
constexpr double kExact = 1e-8;
// The covariance against the dense reference, relative to each leg block's largest entry: both
// are QR-based, each erring by ~1e-16 times the condition of its factor (~1e4 here); measured
// 3e-12, and 1e-8 allows poorer conditioning than these small problems have.
constexpr double kDenseAgreement = 1e-8;
// Four and a half sigmas: over the ~50 parameters compared a normal error passes it with
// probability 1 - 3.4e-4 (Bonferroni); a wrong sigma or a bias of a few sigmas does not.
constexpr double kSigmas = 4.5;

Design design() { return support::note_design(2); }

double pose_distance(const Pose<double>& a, const Pose<double>& b) {
  const Pose<double> d = a.inverse() * b;
  return std::max(d.translation.norm(), Eigen::AngleAxisd(d.rotation).angle());
}

struct Case {
  SimulationOptions options;
  SimulatedMetrology sim;
  TargetSurvey survey;  // the one the bundle is given
  support::GaugedTruth truth;
};

Case make_case(const SimulationOptions& o, bool estimated) {
  Case c;
  c.options = o;
  c.sim = simulate_metrology(design(), o);
  c.survey = c.sim.survey;
  if (estimated) c.survey.platform.clear();
  c.truth = support::gauged_truth(c.sim, o, design().geometry, c.survey.base.empty(), estimated);
  return c;
}

TargetBundle fit(const Case& c, const TargetBundleOptions& options) {
  const Design d = design();
  return target_bundle(d.geometry, d.readings, c.sim.target_measurements, c.survey, options);
}

TargetBundleOptions options_for(const SimulationOptions& o) {
  TargetBundleOptions b;
  b.legs.reading_sigma = o.reading_noise;
  b.target_sigma = o.target_noise;
  return b;
}

// (fitted - truth) / sigma for every free leg parameter.
std::vector<double> normalised_leg_errors(const TargetBundle& b, const Case& c) {
  std::vector<double> errors;
  for (int i = 0; i < kLegs; ++i) {
    const LegCalibration& leg = b.calibration.legs[i];
    Eigen::Matrix<double, kLegParameters, 1> d;
    d << leg.a_base - c.truth.geometry.a_base[i], leg.b_platform - c.truth.geometry.b_platform[i],
        leg.offset - c.sim.truth_readings.offset[i], leg.gain - c.sim.truth_readings.gain[i];
    for (int j = 0; j < kLegParameters; ++j)
      if (leg.free[j]) errors.push_back(d[j] / leg.sigma[j]);
  }
  return errors;
}

TEST(TargetBundle, ExactDataGiveTheTruthInTheGauge) {
  for (const bool estimated : {false, true})
    for (const int base_targets : {0, 3}) {
      SimulationOptions o = support::tracker_options(40, 4, base_targets);
      o.reading_noise = 0;
      o.target_noise = 0;
      const Case c = make_case(o, estimated);
      TargetBundleOptions options;  // the sigmas only weigh the residuals against each other
      options.legs.fit_gains = true;
      const TargetBundle b = fit(c, options);
      SCOPED_TRACE("estimated " + std::to_string(estimated) + ", base targets " +
                   std::to_string(base_targets));
      EXPECT_TRUE(b.converged) << b.status;
      EXPECT_FALSE(b.robust);
      for (int i = 0; i < kLegs; ++i) {
        const LegCalibration& leg = b.calibration.legs[i];
        EXPECT_LT((leg.a_base - c.truth.geometry.a_base[i]).norm(), kExact) << i;
        EXPECT_LT((leg.b_platform - c.truth.geometry.b_platform[i]).norm(), kExact) << i;
        EXPECT_NEAR(leg.offset, c.sim.truth_readings.offset[i], kExact) << i;
        EXPECT_NEAR(leg.gain, c.sim.truth_readings.gain[i], kExact) << i;
        EXPECT_LT(leg.rms_after, kExact) << i;
        EXPECT_GT(leg.rms_before, 10 * kUm) << i;
      }
      EXPECT_LT(pose_distance(b.base_T_tracker, c.truth.base_T_tracker), kExact);
      for (std::size_t k = 0; k < b.poses.size(); ++k)
        EXPECT_LT(pose_distance(b.poses[k].base_T_platform, c.truth.base_T_platform[k]), kExact)
            << k;
      for (std::size_t j = 0; j < b.targets_platform.size(); ++j)
        EXPECT_LT((b.targets_platform[j] - c.truth.targets_platform[j]).norm(), kExact) << j;
      // The gauge: the joints' rigid fit onto the nominal ones is the identity.
      const Design d = design();
      std::array<Vec3<double>, kLegs> a, bp;
      for (int i = 0; i < kLegs; ++i) {
        a[i] = b.calibration.legs[i].a_base;
        bp[i] = b.calibration.legs[i].b_platform;
      }
      if (base_targets == 0) {
        EXPECT_LT(pose_distance(support::onto_nominal(a, d.geometry.a_base), Pose<double>()),
                  1e-12);
      }
      if (estimated) {
        EXPECT_LT(pose_distance(support::onto_nominal(bp, d.geometry.b_platform), Pose<double>()),
                  1e-12);
      }
    }
}

TEST(TargetBundle, TheTruthLiesWithinItsSigmas) {
  for (const bool estimated : {false, true}) {
    const SimulationOptions o = support::tracker_options(200, 4, 0);
    const Case c = make_case(o, estimated);
    TargetBundleOptions options = options_for(o);
    options.legs.fit_gains = true;
    const TargetBundle b = fit(c, options);
    SCOPED_TRACE("estimated " + std::to_string(estimated));
    EXPECT_TRUE(b.converged) << b.status;
    EXPECT_EQ(b.unknowns, 200 * 6 + 6 + 48 + (estimated ? 12 : 0));
    EXPECT_EQ(b.gauge, estimated ? 12 : 6);
    const std::vector<double> errors = normalised_leg_errors(b, c);
    double sum2 = 0;
    for (const double e : errors) {
      EXPECT_LT(std::abs(e), kSigmas);
      sum2 += e * e;
    }
    // The rms of 48 normalised errors: near 1 (correlated, so not tightly).
    const double rms = std::sqrt(sum2 / errors.size());
    EXPECT_GT(rms, 0.4);
    EXPECT_LT(rms, 1.8);
    // The data agree with the noise they were drawn with.
    EXPECT_NEAR(b.variance_factor, 1, 0.1);
    const Pose<double> frame_error = c.truth.base_T_tracker.inverse() * b.base_T_tracker;
    for (int axis = 0; axis < 3; ++axis)
      EXPECT_LT(std::abs((b.base_T_tracker.translation - c.truth.base_T_tracker.translation)[axis]),
                kSigmas * b.frame_sigma[axis])
          << axis;
    EXPECT_LT(Eigen::AngleAxisd(frame_error.rotation).angle(),
              kSigmas * b.frame_sigma.tail<3>().norm());
  }
}

TEST(TargetBundle, SigmasMatchTheScatterOverPoseSeeds) {
  // One as-built hexapod measured 20 times with fresh poses and noise: the sample standard
  // deviation of each error against the mean reported sigma. Twenty samples give the standard
  // deviation to about 16 %: [0.55, 1.6] is three of those either side.
  constexpr int kSeeds = 20;
  const std::vector<std::pair<int, int>> watched = {{0, kAx}, {2, kBz}, {4, kOffset}};
  std::vector<double> sum2(watched.size() + 2, 0), sigma(watched.size() + 2, 0);
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const SimulationOptions o = support::tracker_options(60, 4, 0, 100 + seed);
    const Case c = make_case(o, false);
    const TargetBundle b = fit(c, options_for(o));
    ASSERT_TRUE(b.converged) << seed;
    for (std::size_t w = 0; w < watched.size(); ++w) {
      const auto [leg, p] = watched[w];
      const LegCalibration& l = b.calibration.legs[leg];
      const double fitted = p == kOffset ? l.offset : p < kBx ? l.a_base[p] : l.b_platform[p - kBx];
      const double truth = p == kOffset ? c.sim.truth_readings.offset[leg]
                           : p < kBx    ? c.truth.geometry.a_base[leg][p]
                                        : c.truth.geometry.b_platform[leg][p - kBx];
      sum2[w] += std::pow(fitted - truth, 2);
      sigma[w] += l.sigma[p] / kSeeds;
    }
    const std::size_t f = watched.size();
    sum2[f] +=
        std::pow(b.base_T_tracker.translation.z() - c.truth.base_T_tracker.translation.z(), 2);
    sigma[f] += b.frame_sigma[2] / kSeeds;
    sum2[f + 1] += std::pow(
        b.poses[7].base_T_platform.translation.x() - c.truth.base_T_platform[7].translation.x(), 2);
    sigma[f + 1] += b.poses[7].sigma[0] / kSeeds;
  }
  for (std::size_t w = 0; w < sum2.size(); ++w) {
    const double ratio = std::sqrt(sum2[w] / kSeeds) / sigma[w];
    EXPECT_GT(ratio, 0.55) << w;
    EXPECT_LT(ratio, 1.6) << w;
  }
}

// The whole Jacobian at the fit, rebuilt from the terms (target_residuals.hpp) with every
// rotation as R0 and w = 0: rows legs, sightings, base sightings; columns the poses, the frame,
// each leg's free parameters, the estimated targets.
Eigen::MatrixXd dense_jacobian(const TargetBundle& b, const Case& c,
                               const TargetBundleOptions& options, bool estimated) {
  const std::vector<TargetMeasurement>& data = c.sim.target_measurements;
  const int poses = static_cast<int>(data.size());
  const int targets = static_cast<int>(b.targets_platform.size());
  const int legs0 = 6 * poses + 6;
  const int columns = legs0 + kLegs * 7 + (estimated ? 3 * targets : 0);
  std::vector<Eigen::RowVectorXd> rows;
  const Mat3<double> frame_r0 = b.base_T_tracker.rotation;
  double frame[6] = {0,
                     0,
                     0,
                     b.base_T_tracker.translation[0],
                     b.base_T_tracker.translation[1],
                     b.base_T_tracker.translation[2]};
  for (int k = 0; k < poses; ++k) {
    const Pose<double> t = b.base_T_tracker.inverse() * b.poses[k].base_T_platform;
    const Mat3<double> pose_r0 = t.rotation;
    const double pose[6] = {0, 0, 0, t.translation[0], t.translation[1], t.translation[2]};
    for (int i = 0; i < kLegs; ++i) {
      const LegCalibration& l = b.calibration.legs[i];
      const double leg[8] = {l.a_base[0],     l.a_base[1],     l.a_base[2], l.b_platform[0],
                             l.b_platform[1], l.b_platform[2], l.offset,    l.gain};
      const double* p[] = {frame, pose, leg};
      double r = 0, jf[6], jp[6], jl[8];
      double* j[] = {jf, jp, jl};
      LegTerm{&frame_r0, &pose_r0, data[k].readings[i], 1 / options.legs.reading_sigma}.evaluate(
          p, &r, j);
      Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(columns);
      for (int q = 0; q < 6; ++q) {
        row[6 * k + q] = jp[q];
        row[6 * poses + q] = jf[q];
      }
      for (int q = 0; q < 7; ++q) row[legs0 + 7 * i + q] = jl[q];  // the gain held
      rows.push_back(row);
    }
    for (int j = 0; j < targets; ++j) {
      if (!data[k].platform_tracker[j]) continue;
      double e[3], jp[18], jt[9];
      const double target[3] = {b.targets_platform[j][0], b.targets_platform[j][1],
                                b.targets_platform[j][2]};
      const double* p[] = {pose, target};
      double* jac[] = {jp, jt};
      const double scale = 1 / options.target_sigma;
      if (estimated)
        EstimatedTargetTerm{&pose_r0, *data[k].platform_tracker[j], scale}.evaluate(p, e, jac);
      else
        SurveyedTargetTerm{&pose_r0, b.targets_platform[j], *data[k].platform_tracker[j], scale}
            .evaluate(p, e, jac);
      for (int r = 0; r < 3; ++r) {
        Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(columns);
        for (int q = 0; q < 6; ++q) row[6 * k + q] = jp[6 * r + q];
        if (estimated)
          for (int q = 0; q < 3; ++q) row[legs0 + kLegs * 7 + 3 * j + q] = jt[3 * r + q];
        rows.push_back(row);
      }
    }
  }
  Eigen::MatrixXd j(rows.size(), columns);
  for (std::size_t r = 0; r < rows.size(); ++r) j.row(r) = rows[r];
  return j;
}

TEST(TargetBundle, CovarianceEqualsTheDenseOneOfTheWholeProblem) {
  // Twelve poses of four estimated targets, no base targets: both gauges. The reference is the
  // covariance in the gauge-fixed subspace of the whole Jacobian, by a QR of J Z (Z an
  // orthonormal basis of the constraints' null space), never the normal equations.
  for (const bool estimated : {false, true}) {
    SimulationOptions o = support::tracker_options(12, 4, 0);
    o.rotation_range = 3 * units::kDeg;  // a better conditioned small problem
    const Case c = make_case(o, estimated);
    const TargetBundleOptions options = options_for(o);
    const TargetBundle b = fit(c, options);
    ASSERT_TRUE(b.converged) << b.status;
    const Eigen::MatrixXd j = dense_jacobian(b, c, options, estimated);
    const int poses = 12, legs0 = 6 * poses + 6;
    Eigen::MatrixXd constraints = Eigen::MatrixXd::Zero(estimated ? 12 : 6, j.cols());
    const Design d = design();
    for (const int first : {0, 3}) {
      if (first == 3 && !estimated) continue;
      const int row = first == 0 ? 0 : 6;
      Vec3<double> centre = Vec3<double>::Zero();
      for (int i = 0; i < kLegs; ++i)
        centre += (first == 0 ? d.geometry.a_base[i] : d.geometry.b_platform[i]) / kLegs;
      for (int i = 0; i < kLegs; ++i) {
        const Vec3<double> arm =
            (first == 0 ? d.geometry.a_base[i] : d.geometry.b_platform[i]) - centre;
        constraints.block<3, 3>(row, legs0 + 7 * i + first) = Mat3<double>::Identity();
        constraints.block<3, 3>(row + 3, legs0 + 7 * i + first) = skew(arm);
      }
    }
    const Eigen::MatrixXd q = constraints.transpose().householderQr().householderQ();
    const Eigen::MatrixXd z = q.rightCols(j.cols() - constraints.rows());
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(j * z);
    const Eigen::MatrixXd r = qr.matrixQR().topRows(z.cols()).triangularView<Eigen::Upper>();
    const Eigen::MatrixXd r_inverse =
        r.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(z.cols(), z.cols()));
    const Eigen::MatrixXd dense = z * r_inverse * r_inverse.transpose() * z.transpose();
    double worst = 0;
    for (int i = 0; i < kLegs; ++i) {
      const Eigen::MatrixXd block = dense.block(legs0 + 7 * i, legs0 + 7 * i, 7, 7);
      const double scale = block.cwiseAbs().maxCoeff();
      worst = std::max(
          worst,
          (b.calibration.legs[i].covariance.topLeftCorner<7, 7>() - block).cwiseAbs().maxCoeff() /
              scale);
    }
    EXPECT_LT(worst, kDenseAgreement) << "estimated " << estimated;
    // The tracker frame's sigmas: its origin and turn.
    const Eigen::MatrixXd frame = dense.block(6 * poses, 6 * poses, 6, 6);
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(b.frame_sigma[a], std::sqrt(frame(3 + a, 3 + a)),
                  kDenseAgreement * b.frame_sigma[a]);
      EXPECT_NEAR(b.frame_sigma[3 + a], std::sqrt(frame(a, a)),
                  kDenseAgreement * b.frame_sigma[3 + a]);
    }
    if (estimated)
      for (int t = 0; t < 4; ++t)
        for (int a = 0; a < 3; ++a) {
          const int col = legs0 + kLegs * 7 + 3 * t + a;
          EXPECT_NEAR(b.target_sigmas[t][a], std::sqrt(dense(col, col)),
                      kDenseAgreement * b.target_sigmas[t][a]);
        }
  }
}

TEST(TargetBundle, FindsAndDownWeightsATargetKnockedOffItsNest) {
  // Target T2 knocked by 0.3 mm (30 sigmas) on the platform from pose 51 of 100 on.
  const SimulationOptions o = support::tracker_options(100, 4, 0);
  Case c = make_case(o, false);
  const Vec3<double> knock(0.2 * kMm, -0.2 * kMm, 0.1 * kMm);
  for (std::size_t k = 50; k < c.sim.target_measurements.size(); ++k) {
    const Pose<double> tracker_T_platform = o.base_T_tracker.inverse() * c.sim.true_poses[k];
    *c.sim.target_measurements[k].platform_tracker[1] += tracker_T_platform.rotation * knock;
  }
  const TargetBundle b = fit(c, options_for(o));
  EXPECT_TRUE(b.converged) << b.status;
  EXPECT_TRUE(b.robust);
  const TargetResiduals& bad = b.platform_residuals[1];
  EXPECT_EQ(bad.first_down_weighted, 50);
  EXPECT_GE(bad.down_weighted, 48);
  EXPECT_LE(bad.down_weighted, 50);
  EXPECT_GT(bad.rms, 0.15 * kMm);  // half its sightings 0.3 mm off
  for (const int j : {0, 2, 3}) {
    EXPECT_LE(b.platform_residuals[j].down_weighted, 1) << j;
    EXPECT_LT(b.platform_residuals[j].rms, 30 * kUm) << j;
  }
  // Cauchy's weight 1 / (1 + (|e| / 5 sigma)^2) at |e| ~ 30 sigma: 0.027.
  for (int k = 50; k < 100; ++k) EXPECT_LT(b.target_weights[k][1], 0.04) << k;
  // The variance factor leaves the down-weighted sightings out: the rest agree with the noise.
  EXPECT_NEAR(b.variance_factor, 1, 0.15);
  // Down-weighted, the knocked target no longer moves the legs: the truth within its sigmas.
  for (const double e : normalised_leg_errors(b, c)) EXPECT_LT(std::abs(e), kSigmas);
}

TEST(TargetBundle, BaseTargetsFixTheFrameAndEstimatedTargetsAreFound) {
  const SimulationOptions o = support::tracker_options(150, 5, 4);
  const Case c = make_case(o, true);
  const TargetBundle b = fit(c, options_for(o));
  EXPECT_TRUE(b.converged) << b.status;
  EXPECT_TRUE(b.frame_from_base_targets);
  EXPECT_TRUE(b.targets_estimated);
  EXPECT_EQ(b.gauge, 6);  // the platform's only
  // Sixty sightings of each base target at 10 um: the frame to about a micrometre.
  EXPECT_LT(b.frame_sigma.head<3>().maxCoeff(), 2 * kUm);
  for (int a = 0; a < 3; ++a)
    EXPECT_LT(std::abs(b.base_T_tracker.translation[a] - c.truth.base_T_tracker.translation[a]),
              kSigmas * b.frame_sigma[a]);
  for (std::size_t j = 0; j < b.targets_platform.size(); ++j)
    for (int a = 0; a < 3; ++a)
      EXPECT_LT(std::abs(b.targets_platform[j][a] - c.truth.targets_platform[j][a]),
                kSigmas * b.target_sigmas[j][a])
          << j << " " << a;
  for (const TargetResiduals& r : b.base_residuals) {
    EXPECT_EQ(r.seen, 150);
    EXPECT_EQ(r.down_weighted, 0);
    EXPECT_LT(r.rms, 3 * 10 * kUm);  // a 3-vector of 10 um per coordinate: ~17 um
  }
  for (const double e : normalised_leg_errors(b, c)) EXPECT_LT(std::abs(e), kSigmas);
}

TEST(TargetBundle, HeldParametersStayAndPriorsFixTheGauge) {
  const SimulationOptions o = support::tracker_options(80, 4, 3);
  const Case c = make_case(o, false);
  TargetBundleOptions options = options_for(o);
  options.legs.held[2][kOffset] = true;
  options.legs.held[4][kAz] = true;  // allowed: base targets fix the base frame
  const TargetBundle b = fit(c, options);
  const Design d = design();
  EXPECT_EQ(b.calibration.legs[2].offset, d.readings.offset[2]);
  EXPECT_EQ(b.calibration.legs[4].a_base.z(), d.geometry.a_base[4].z());
  EXPECT_EQ(b.calibration.legs[2].sigma[kOffset], 0);
  EXPECT_FALSE(b.calibration.legs[2].free[kOffset]);

  // A joint prior fixes the gauge: no constraint is needed, and none is counted.
  const Case no_base = make_case(support::tracker_options(80, 4, 0), true);
  TargetBundleOptions prior = options_for(o);
  prior.legs.joint_prior_sigma = 1 * kMm;
  const TargetBundle p = fit(no_base, prior);
  EXPECT_TRUE(p.converged) << p.status;
  EXPECT_EQ(p.gauge, 0);
  // At the priors' minimum the joints' rigid fit onto the nominal ones is the identity, as the
  // gauge of the unconstrained fit would make it.
  std::array<Vec3<double>, kLegs> a;
  for (int i = 0; i < kLegs; ++i) a[i] = p.calibration.legs[i].a_base;
  EXPECT_LT(pose_distance(support::onto_nominal(a, d.geometry.a_base), Pose<double>()), 1e-9);
}

void expect_refused(const std::vector<TargetMeasurement>& data, const TargetSurvey& survey,
                    const TargetBundleOptions& options, const std::string& words) {
  try {
    check_target_bundle_input(data, survey, options);
    ADD_FAILURE() << "no error; expected: " << words;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(TargetBundle, RefusesBadInput) {
  const SimulationOptions o = support::tracker_options(20, 4, 0);
  const Case c = make_case(o, false);
  const std::vector<TargetMeasurement>& data = c.sim.target_measurements;
  const TargetBundleOptions ok;
  EXPECT_NO_THROW(check_target_bundle_input(data, c.survey, ok));
  expect_refused({}, c.survey, ok, "no measured poses");

  std::vector<TargetMeasurement> two = data;
  two[4].platform_tracker[0].reset();
  two[4].platform_tracker[3].reset();
  expect_refused(two, c.survey, ok, "pose 5 of the data sees 2 platform targets");

  std::vector<TargetMeasurement> unseen = data;
  for (TargetMeasurement& m : unseen) m.platform_tracker[2].reset();
  expect_refused(unseen, c.survey, ok, "target T3 is not seen at any pose");

  std::vector<TargetMeasurement> three = data;
  for (TargetMeasurement& m : three) m.platform_tracker.pop_back();
  TargetSurvey survey3 = c.survey;
  survey3.platform.pop_back();
  EXPECT_NO_THROW(check_target_bundle_input(three, survey3, ok));
  expect_refused(three, {}, ok, "at least four targets");
  expect_refused(three, c.survey, ok, "the survey gives 4 platform targets, the data 3");

  std::vector<TargetMeasurement> nan = data;
  (*nan[3].platform_tracker[1])[2] = std::nan("");
  expect_refused(nan, c.survey, ok, "pose 4 of the data has a target position that is not finite");

  TargetBundleOptions sigma;
  sigma.target_sigma = 0;
  expect_refused(data, c.survey, sigma, "target noise must be positive");

  TargetBundleOptions held;
  held.legs.held[0][kAy] = true;
  expect_refused(data, c.survey, held, "--hold 1.a_y: without base targets");
  held.legs.held[0][kAy] = false;
  held.legs.held[3][kBz] = true;
  EXPECT_NO_THROW(check_target_bundle_input(data, c.survey, held));  // surveyed: allowed
  expect_refused(data, {}, held, "--hold 4.b_z: without a survey of the targets");

  std::vector<TargetMeasurement> weight = data;
  weight[6].weight = 0;
  expect_refused(weight, c.survey, ok, "pose 7 of the data has weight");
}

}  // namespace
}  // namespace hexapod::target_bundle_test
