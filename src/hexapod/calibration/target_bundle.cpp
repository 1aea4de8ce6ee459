// target_bundle() (calibration/target_bundle.hpp): one ceres::Problem over every pose, the legs,
// the tracker frame and the estimated targets, its residuals those of target_residuals.hpp with
// their analytic Jacobians (as ceres::SizedCostFunctions, only here), solved by
// Levenberg-Marquardt with DENSE_SCHUR (the pose blocks first in the elimination order); then the
// gauge fixed and the covariance of calibration/schur_covariance.hpp from the Jacobian ceres
// evaluates at the fit.
#include "hexapod/calibration/target_bundle.hpp"

#include <ceres/ceres.h>
#include <ceres/normal_prior.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <utility>

#include "hexapod/calibration/calibration_run.hpp"
#include "hexapod/calibration/schur_covariance.hpp"
#include "hexapod/calibration/target_residuals.hpp"
#include "hexapod/calibration/target_start.hpp"
#include "hexapod/core/rigid_fit.hpp"
#include "hexapod/core/rotation.hpp"

namespace hexapod {
namespace {

using Block6 = std::array<double, kPoseBlock>;
using LegBlock = std::array<double, kLegParameters>;
using Vec8 = Eigen::Matrix<double, kLegParameters, 1>;

// A term of target_residuals.hpp as a ceres cost function.
template <typename Term, int Residuals, int... Blocks>
class TermCost final : public ceres::SizedCostFunction<Residuals, Blocks...> {
 public:
  explicit TermCost(const Term& term) : term_(term) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    return term_.evaluate(parameters, residuals, jacobians);
  }

 private:
  Term term_;
};

using LegCost = TermCost<LegTerm, 1, kPoseBlock, kPoseBlock, kLegParameters>;
using SurveyedCost = TermCost<SurveyedTargetTerm, 3, kPoseBlock>;
using EstimatedCost = TermCost<EstimatedTargetTerm, 3, kPoseBlock, 3>;
using BaseCost = TermCost<BaseTargetTerm, 3, kPoseBlock>;

Pose<double> block_pose(const Block6& block, const Mat3<double>& r0) {
  return {block_rotation(block.data(), r0), Vec3<double>(block[3], block[4], block[5])};
}

// Every unknown: the blocks ceres changes and the rotations they turn.
struct BundleState {
  Mat3<double> frame_r0 = Mat3<double>::Identity();
  Block6 frame{};
  std::vector<Mat3<double>> pose_r0;
  std::vector<Block6> poses;
  std::array<LegBlock, kLegs> legs{};
  std::vector<std::array<double, 3>> targets;  // platform frame

  Pose<double> base_T_tracker() const { return block_pose(frame, frame_r0); }
  Pose<double> tracker_T_platform(std::size_t k) const { return block_pose(poses[k], pose_r0[k]); }
  static void set(const Pose<double>& pose, Block6* block, Mat3<double>* r0) {
    *r0 = pose.rotation;
    *block = {0, 0, 0, pose.translation[0], pose.translation[1], pose.translation[2]};
  }
  // The turns folded into the rotations: every w back to zero, the poses unchanged.
  void recentre() {
    set(base_T_tracker(), &frame, &frame_r0);
    for (std::size_t k = 0; k < poses.size(); ++k)
      set(tracker_T_platform(k), &poses[k], &pose_r0[k]);
  }
  Vec3<double> a(int i) const { return {legs[i][kAx], legs[i][kAy], legs[i][kAz]}; }
  Vec3<double> b(int i) const { return {legs[i][kBx], legs[i][kBy], legs[i][kBz]}; }
  void set_joints(int i, const Vec3<double>& a_base, const Vec3<double>& b_platform) {
    for (int c = 0; c < 3; ++c) {
      legs[i][kAx + c] = a_base[c];
      legs[i][kBx + c] = b_platform[c];
    }
  }
  Vec3<double> target(std::size_t j) const { return {targets[j][0], targets[j][1], targets[j][2]}; }
};

// e_ik in m, without weight, loss or sigma.
double leg_model_residual(const BundleState& s, const TargetMeasurement& m, int k, int i) {
  const Vec3<double> joint = s.base_T_tracker() * (s.tracker_T_platform(k) * s.b(i));
  return (joint - s.a(i)).norm() - s.legs[i][kOffset] - s.legs[i][kGain] * m.readings[i];
}

// What the problem is built of, beside the state.
struct BundleSetup {
  const std::vector<TargetMeasurement>* data;
  const TargetSurvey* survey;
  const TargetBundleOptions* options;
  LegBlock nominal[kLegs];
  std::array<bool, kLegParameters> free[kLegs];
  int targets = 0;  // platform targets
  bool estimated = false;
  bool base_gauge = false, platform_gauge = false;
};

bool leg_held(const BundleSetup& setup, int i) {
  return std::none_of(setup.free[i].begin(), setup.free[i].end(), [](bool f) { return f; });
}

// The losses of a stage (null: least squares).
struct StageLosses {
  std::unique_ptr<ceres::LossFunction> leg, target;
};

// loss_scale: m, where the leg loss bends.
StageLosses robust_losses(const CalibrationOptions& legs, double loss_scale) {
  StageLosses losses;
  losses.target = std::make_unique<ceres::CauchyLoss>(kTargetLossScale);
  const double scale = loss_scale / legs.reading_sigma;
  if (legs.loss == Loss::kHuber) losses.leg = std::make_unique<ceres::HuberLoss>(scale);
  if (legs.loss == Loss::kCauchy) losses.leg = std::make_unique<ceres::CauchyLoss>(scale);
  return losses;
}

// One problem over the state's blocks; `variable`: nothing held for the gauge (the evaluation at
// the fit), else the frame (pose 0) held when the gauge leaves the base (platform) frame free.
struct BundleProblem {
  ceres::Problem problem;
  std::vector<double*> pose_blocks, global_blocks;  // the evaluation's column order
  int residual_rows = 0;

  BundleProblem(const BundleSetup& setup, BundleState* s, const StageLosses& losses, bool variable)
      : problem(problem_options()) {
    const std::vector<TargetMeasurement>& data = *setup.data;
    const TargetBundleOptions& o = *setup.options;
    for (std::size_t k = 0; k < data.size(); ++k) {
      const TargetMeasurement& m = data[k];
      const double root_weight = std::sqrt(m.weight);
      double* pose = s->poses[k].data();
      for (int i = 0; i < kLegs; ++i) {
        problem.AddResidualBlock(new LegCost({&s->frame_r0, &s->pose_r0[k], m.readings[i],
                                              root_weight / o.legs.reading_sigma}),
                                 losses.leg.get(), s->frame.data(), pose, s->legs[i].data());
      }
      residual_rows += kLegs;
      const double target_scale = root_weight / o.target_sigma;
      for (std::size_t j = 0; j < m.platform_tracker.size(); ++j) {
        if (!m.platform_tracker[j]) continue;
        if (setup.estimated)
          problem.AddResidualBlock(
              new EstimatedCost({&s->pose_r0[k], *m.platform_tracker[j], target_scale}),
              losses.target.get(), pose, s->targets[j].data());
        else
          problem.AddResidualBlock(new SurveyedCost({&s->pose_r0[k], setup.survey->platform[j],
                                                     *m.platform_tracker[j], target_scale}),
                                   losses.target.get(), pose);
        residual_rows += 3;
      }
      for (std::size_t c = 0; c < m.base_tracker.size(); ++c) {
        if (!m.base_tracker[c]) continue;
        problem.AddResidualBlock(
            new BaseCost({&s->frame_r0, setup.survey->base[c], *m.base_tracker[c], target_scale}),
            losses.target.get(), s->frame.data());
        residual_rows += 3;
      }
      pose_blocks.push_back(pose);
    }
    global_blocks.push_back(s->frame.data());
    for (int i = 0; i < kLegs; ++i) add_leg(setup, i, s->legs[i].data());
    if (setup.estimated)
      for (std::array<double, 3>& t : s->targets) global_blocks.push_back(t.data());
    if (!variable) {
      if (setup.base_gauge) problem.SetParameterBlockConstant(s->frame.data());
      if (setup.platform_gauge) problem.SetParameterBlockConstant(pose_blocks[0]);
    }
  }

  static ceres::Problem::Options problem_options() {
    ceres::Problem::Options o;
    o.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;  // one loss serves every block
    return o;
  }

 private:
  // The leg's priors, and its held parameters (every one held: constant, and no columns).
  void add_leg(const BundleSetup& setup, int i, double* p) {
    std::vector<int> priors, held;
    for (int j = 0; j < kLegParameters; ++j) {
      if (!setup.free[i][j])
        held.push_back(j);
      else if (calibration_prior_sigma(setup.options->legs, j) > 0)
        priors.push_back(j);
    }
    if (held.size() == kLegParameters) {
      problem.SetParameterBlockConstant(p);
      return;
    }
    global_blocks.push_back(p);
    if (!priors.empty()) {
      ceres::Matrix stiffness =
          ceres::Matrix::Zero(static_cast<int>(priors.size()), kLegParameters);
      for (std::size_t r = 0; r < priors.size(); ++r)
        stiffness(r, priors[r]) = 1 / calibration_prior_sigma(setup.options->legs, priors[r]);
      const Eigen::Map<const Vec8> nominal(setup.nominal[i].data());
      problem.AddResidualBlock(new ceres::NormalPrior(stiffness, nominal), nullptr, p);
      residual_rows += static_cast<int>(priors.size());
    }
    if (!held.empty()) problem.SetManifold(p, new ceres::SubsetManifold(kLegParameters, held));
  }
};

// How a solve ended, as a leg's fit records it (fit.hpp).
FitStop bundle_stop(const ceres::Solver::Summary& summary) {
  if (summary.termination_type == ceres::CONVERGENCE) return FitStop::kConverged;
  return summary.termination_type == ceres::NO_CONVERGENCE ? FitStop::kIterationLimit
                                                           : FitStop::kFailure;
}

// 1.4826 median over every leg and pose of sqrt(weight) |e_ik| (m).
double leg_spread(const BundleState& s, const std::vector<TargetMeasurement>& data) {
  std::vector<double> e;
  for (std::size_t k = 0; k < data.size(); ++k)
    for (int i = 0; i < kLegs; ++i)
      e.push_back(std::sqrt(data[k].weight) *
                  std::abs(leg_model_residual(s, data[k], static_cast<int>(k), i)));
  return robust_spread_of(std::move(e));
}

ceres::Solver::Summary solve_bundle(BundleProblem* bp, const CalibrationOptions& options) {
  ceres::Solver::Options o;
  o.minimizer_type = ceres::TRUST_REGION;
  o.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  o.linear_solver_type = ceres::DENSE_SCHUR;
  auto ordering = std::make_shared<ceres::ParameterBlockOrdering>();
  for (double* p : bp->pose_blocks) ordering->AddElementToGroup(p, 0);
  for (double* p : bp->global_blocks) ordering->AddElementToGroup(p, 1);
  o.linear_solver_ordering = ordering;
  // The start is close (closed form): nearly Gauss-Newton steps from the first (ceres's default
  // radius, 1e4, took 17 to 21 iterations where this takes 5, on 200 poses).
  o.initial_trust_region_radius = 1e10;
  o.max_num_iterations = options.max_iterations;
  // The cost of a few thousand residuals is exact to about 1e-12 relative (measured: steps at the
  // optimum change it by +-2e-12), and a step of 1e-10 relative to the parameters' norm (metres
  // and radians, |x| ~ 30 for 200 poses) is a few nm: tighter tolerances only spend iterations
  // on rejected steps of rounding size.
  o.function_tolerance = 1e-12;
  o.parameter_tolerance = 1e-10;
  o.gradient_tolerance = 1e-14;
  o.num_threads = 1;
  o.logging_type = ceres::SILENT;
  o.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve(o, &bp->problem, &summary);
  return summary;
}

// The sightings' residuals in units of their noise (|e| sqrt(w) / sigma): does any call for the
// robust stage?
bool beyond_loss_scale(const BundleSetup& setup, const BundleState& s) {
  const std::vector<TargetMeasurement>& data = *setup.data;
  for (std::size_t k = 0; k < data.size(); ++k) {
    const double scale = std::sqrt(data[k].weight) / setup.options->target_sigma;
    const Pose<double> pose = s.tracker_T_platform(k);
    for (std::size_t j = 0; j < data[k].platform_tracker.size(); ++j)
      if (data[k].platform_tracker[j] &&
          scale * (pose * s.target(j) - *data[k].platform_tracker[j]).norm() > kTargetLossScale)
        return true;
    const Pose<double> tracker_T_base = s.base_T_tracker().inverse();
    for (std::size_t c = 0; c < data[k].base_tracker.size(); ++c)
      if (data[k].base_tracker[c] &&
          scale * (tracker_T_base * setup.survey->base[c] - *data[k].base_tracker[c]).norm() >
              kTargetLossScale)
        return true;
  }
  return false;
}

// The gauge fixed (target_bundle.hpp): the base joints onto the nominal ones with the frame, the
// platform joints onto theirs with the targets and poses.
void fix_gauge(const BundleSetup& setup, BundleState* s) {
  std::vector<Vec3<double>> fitted, nominal;
  if (setup.base_gauge) {
    for (int i = 0; i < kLegs; ++i) {
      fitted.push_back(s->a(i));
      nominal.emplace_back(setup.nominal[i][kAx], setup.nominal[i][kAy], setup.nominal[i][kAz]);
    }
    const Pose<double> g = *rigid_fit(fitted, nominal);
    for (int i = 0; i < kLegs; ++i) s->set_joints(i, g * s->a(i), s->b(i));
    BundleState::set(g * s->base_T_tracker(), &s->frame, &s->frame_r0);
  }
  if (setup.platform_gauge) {
    fitted.clear();
    nominal.clear();
    for (int i = 0; i < kLegs; ++i) {
      fitted.push_back(s->b(i));
      nominal.emplace_back(setup.nominal[i][kBx], setup.nominal[i][kBy], setup.nominal[i][kBz]);
    }
    const Pose<double> h = *rigid_fit(fitted, nominal);
    const Pose<double> h_inverse = h.inverse();
    for (int i = 0; i < kLegs; ++i) s->set_joints(i, s->a(i), h * s->b(i));
    for (std::size_t j = 0; j < s->targets.size(); ++j) {
      const Vec3<double> t = h * s->target(j);
      s->targets[j] = {t[0], t[1], t[2]};
    }
    for (std::size_t k = 0; k < s->poses.size(); ++k)
      BundleState::set(s->tracker_T_platform(k) * h_inverse, &s->poses[k], &s->pose_r0[k]);
  }
  s->recentre();
}

// The evaluation's global columns: the frame, each leg's free parameters, the targets.
struct GlobalColumns {
  int frame = 0;
  std::array<int, kLegs> leg{};  // first column, or -1 for a leg with every parameter held
  int targets = 0;
  int count = 0;
};

GlobalColumns global_columns(const BundleSetup& setup) {
  GlobalColumns c;
  int next = kPoseBlock;
  for (int i = 0; i < kLegs; ++i) {
    c.leg[i] = leg_held(setup, i) ? -1 : next;
    next += static_cast<int>(std::count(setup.free[i].begin(), setup.free[i].end(), true));
  }
  c.targets = next;
  c.count = next + (setup.estimated ? 3 * static_cast<int>(setup.targets) : 0);
  return c;
}

// How many of a leg's free parameters come before `parameter`: its column within the leg.
int free_before(const std::array<bool, kLegParameters>& free, int parameter) {
  return static_cast<int>(std::count(free.begin(), free.begin() + parameter, true));
}

// The linearised rigid fits that fix the gauge (target_bundle.hpp), over the global columns.
Eigen::MatrixXd gauge_constraints(const BundleSetup& setup, const GlobalColumns& columns) {
  const int rows = kPoseBlock * ((setup.base_gauge ? 1 : 0) + (setup.platform_gauge ? 1 : 0));
  Eigen::MatrixXd constraints = Eigen::MatrixXd::Zero(rows, columns.count);
  int row = 0;
  for (const int first : {static_cast<int>(kAx), static_cast<int>(kBx)}) {
    if (!(first == kAx ? setup.base_gauge : setup.platform_gauge)) continue;
    Vec3<double> centre = Vec3<double>::Zero();
    for (int i = 0; i < kLegs; ++i)
      centre += Eigen::Map<const Vec3<double>>(setup.nominal[i].data() + first) / kLegs;
    for (int i = 0; i < kLegs; ++i) {
      const int column = columns.leg[i] + free_before(setup.free[i], first);
      const Vec3<double> arm =
          Eigen::Map<const Vec3<double>>(setup.nominal[i].data() + first) - centre;
      constraints.block<3, 3>(row, column) = Mat3<double>::Identity();
      constraints.block<3, 3>(row + 3, column) = skew(arm);
    }
    row += kPoseBlock;
  }
  return constraints;
}

// The Jacobian ceres evaluates at the state (rows scaled by sqrt(rho') where a loss bends),
// columns the poses then the globals.
Eigen::SparseMatrix<double, Eigen::RowMajor> bundle_jacobian(BundleProblem* bp) {
  ceres::Problem::EvaluateOptions o;
  o.parameter_blocks = bp->pose_blocks;
  o.parameter_blocks.insert(o.parameter_blocks.end(), bp->global_blocks.begin(),
                            bp->global_blocks.end());
  ceres::CRSMatrix crs;
  if (!bp->problem.Evaluate(o, nullptr, nullptr, nullptr, &crs))
    throw std::runtime_error("target bundle: ceres could not evaluate the Jacobian at the fit");
  const Eigen::Map<const Eigen::SparseMatrix<double, Eigen::RowMajor>> map(
      crs.num_rows, crs.num_cols, static_cast<int>(crs.values.size()), crs.rows.data(),
      crs.cols.data(), crs.values.data());
  return map;
}

// A leg's a priori uncertainty from its marginal covariance (its block of Q_g, the free
// parameters): leg_uncertainty of the square-root information V diag(q)^-1/2 V^T, so that the
// singular values and near-null directions say how well the leg is determined with every other
// unknown free. A direction of zero variance (the pseudo-inverse's, where the whole problem is
// rank-deficient) counts as determined 1e12 times better than the best; the undetermined
// directions of the whole problem through this leg come first among its null directions.
LegUncertainty bundle_leg_uncertainty(const Eigen::MatrixXd& covariance,
                                      const std::array<bool, kLegParameters>& free,
                                      const std::vector<Vec8>& undetermined) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(covariance);
  const Eigen::VectorXd& q = eigen.eigenvalues();
  const double floor = std::max(q.maxCoeff() * 1e-24, std::numeric_limits<double>::min());
  const Eigen::MatrixXd root =
      q.cwiseMax(floor).cwiseSqrt().cwiseInverse().asDiagonal() * eigen.eigenvectors().transpose();
  LegUncertainty u = leg_uncertainty(root, free);
  if (!undetermined.empty()) {
    u.covariance_full_rank = false;
    Eigen::MatrixXd null(kLegParameters, undetermined.size() + u.null_directions.cols());
    for (std::size_t c = 0; c < undetermined.size(); ++c) null.col(c) = undetermined[c];
    null.rightCols(u.null_directions.cols()) = u.null_directions;
    u.null_directions = null;
  }
  return u;
}

// Fraction of an undetermined direction's squared length on a leg for it to count as the leg's.
constexpr double kUndeterminedShare = 0.01;

// The parts of the whole problem's undetermined directions on leg i, as unit 8-vectors with the
// largest component positive.
std::vector<Vec8> leg_parts(const Eigen::MatrixXd& undetermined, const GlobalColumns& columns,
                            const std::array<bool, kLegParameters>& free, int i) {
  std::vector<Vec8> parts;
  for (int c = 0; c < undetermined.cols(); ++c) {
    Vec8 d = Vec8::Zero();
    int column = columns.leg[i];
    for (int j = 0; j < kLegParameters; ++j)
      if (free[j]) d[j] = undetermined(column++, c);
    if (d.squaredNorm() < kUndeterminedShare) continue;
    d.normalize();
    Eigen::Index biggest = 0;
    d.cwiseAbs().maxCoeff(&biggest);
    parts.push_back(d[biggest] < 0 ? Vec8(-d) : d);
  }
  return parts;
}

// 1-sigma of a pose's origin and turn (base frame) from the covariance of [T_k; W] (each
// (w, t)): d theta = dw_W + R_W dw_k, d origin = -[R_W t_k]x dw_W + R_W dt_k + dt_W.
Vec6<double> base_pose_sigma(const Pose<double>& base_T_tracker,
                             const Pose<double>& tracker_T_platform,
                             const Eigen::Matrix<double, 12, 12>& covariance) {
  Eigen::Matrix<double, 6, 12> l = Eigen::Matrix<double, 6, 12>::Zero();
  const Mat3<double>& r = base_T_tracker.rotation;
  l.block<3, 3>(0, 3) = r;
  l.block<3, 3>(0, 6) = -skew(Vec3<double>(r * tracker_T_platform.translation));
  l.block<3, 3>(0, 9) = Mat3<double>::Identity();
  l.block<3, 3>(3, 0) = r;
  l.block<3, 3>(3, 6) = Mat3<double>::Identity();
  return (l * covariance * l.transpose()).diagonal().cwiseMax(0).cwiseSqrt();
}

// The residual statistics of a target's sightings: lengths (m) and robust weights per pose.
TargetResiduals summarise(const std::vector<std::optional<double>>& lengths,
                          const std::vector<double>& weights) {
  TargetResiduals r;
  for (std::size_t k = 0; k < lengths.size(); ++k) {
    if (!lengths[k]) continue;
    ++r.seen;
    r.rms += *lengths[k] * *lengths[k];
    r.max = std::max(r.max, *lengths[k]);
    if (weights[k] < kOutlierWeight) {
      if (r.down_weighted++ == 0) r.first_down_weighted = static_cast<int>(k);
    }
  }
  if (r.seen > 0) r.rms = std::sqrt(r.rms / r.seen);
  return r;
}

// rho'(e^2) of a loss at a residual of squared length e2 (1 without a loss).
double robust_weight(const ceres::LossFunction* loss, double e2) {
  if (loss == nullptr) return 1;
  double rho[3];
  loss->Evaluate(e2, rho);
  return rho[1];
}

}  // namespace

void check_target_bundle_input(const std::vector<TargetMeasurement>& data,
                               const TargetSurvey& survey, const TargetBundleOptions& options) {
  if (data.empty()) throw std::invalid_argument("calibrate: the data has no measured poses");
  const std::size_t targets = data[0].platform_tracker.size();
  const bool estimated = survey.platform.empty();
  std::vector<Measurement> legs;
  for (const TargetMeasurement& m : data) {
    Measurement leg;
    leg.readings = m.readings;
    leg.weight = m.weight;
    legs.push_back(leg);
  }
  check_calibration_input(legs, options.legs);
  if (!(options.target_sigma > 0) || !std::isfinite(options.target_sigma))
    throw std::invalid_argument("calibrate: the target noise must be positive (m)");
  if (targets < (estimated ? 4u : 3u))
    throw std::invalid_argument(
        estimated ? "calibrate: estimating the targets' positions needs at least four targets"
                  : "calibrate: the pose of the platform needs at least three targets");
  if (!estimated && survey.platform.size() != targets)
    throw std::invalid_argument("calibrate: the survey gives " +
                                std::to_string(survey.platform.size()) +
                                " platform targets, the data " + std::to_string(targets));
  if (!survey.base.empty() && survey.base.size() < 3)
    throw std::invalid_argument("calibrate: base targets fix the tracker frame only from three on");
  std::vector<int> seen(targets, 0), base_seen(survey.base.size(), 0);
  for (std::size_t k = 0; k < data.size(); ++k) {
    const TargetMeasurement& m = data[k];
    const std::string where = "calibrate: pose " + std::to_string(k + 1) + " of the data";
    if (m.platform_tracker.size() != targets || m.base_tracker.size() != survey.base.size())
      throw std::invalid_argument(where + " has another number of targets");
    int visible = 0;
    for (std::size_t j = 0; j < targets; ++j) {
      if (!m.platform_tracker[j]) continue;
      if (!m.platform_tracker[j]->allFinite())
        throw std::invalid_argument(where + " has a target position that is not finite");
      ++visible;
      ++seen[j];
    }
    if (visible < 3)
      throw std::invalid_argument(where + " sees " + std::to_string(visible) +
                                  " platform targets; a pose needs at least three");
    for (std::size_t c = 0; c < m.base_tracker.size(); ++c) {
      if (!m.base_tracker[c]) continue;
      if (!m.base_tracker[c]->allFinite())
        throw std::invalid_argument(where + " has a base target position that is not finite");
      ++base_seen[c];
    }
  }
  for (std::size_t j = 0; j < targets; ++j)
    if (seen[j] == 0)
      throw std::invalid_argument("calibrate: target T" + std::to_string(j + 1) +
                                  " is not seen at any pose");
  for (std::size_t c = 0; c < base_seen.size(); ++c)
    if (base_seen[c] == 0)
      throw std::invalid_argument("calibrate: base target B" + std::to_string(c + 1) +
                                  " is not seen at any pose");
  for (const Vec3<double>& p : survey.platform)
    if (!p.allFinite()) throw std::invalid_argument("calibrate: a surveyed target is not finite");
  for (const Vec3<double>& p : survey.base)
    if (!p.allFinite())
      throw std::invalid_argument("calibrate: a surveyed base target is not finite");
  const bool prior = options.legs.joint_prior_sigma > 0;
  for (int i = 0; i < kLegs; ++i)
    for (int c = 0; c < 3; ++c) {
      if (survey.base.empty() && !prior && options.legs.held[i][kAx + c])
        throw std::invalid_argument(
            std::string("calibrate: --hold ") + std::to_string(i + 1) + "." +
            leg_parameter_name(kAx + c) +
            ": without base targets (or a joint prior) the base frame is that of the fitted base "
            "joints' rigid fit onto the nominal ones, so a base joint coordinate cannot be held");
      if (estimated && !prior && options.legs.held[i][kBx + c])
        throw std::invalid_argument(
            std::string("calibrate: --hold ") + std::to_string(i + 1) + "." +
            leg_parameter_name(kBx + c) +
            ": without a survey of the targets (or a joint prior) the platform frame is that of "
            "the fitted platform joints' rigid fit onto the nominal ones, so a platform joint "
            "coordinate cannot be held");
    }
}

TargetBundle target_bundle(const Geometry<double>& nominal, const LegReadings& readings,
                           const std::vector<TargetMeasurement>& read, const TargetSurvey& survey,
                           const TargetBundleOptions& options) {
  check_target_bundle_input(read, survey, options);
  const TargetStart start = target_start(nominal, readings, read, survey);
  // The gain is fitted as its ratio to the nominal gain g0_i, as calibrate does (fit.hpp): the
  // bundle sees the readings as the lengths g0_i r_ik, and a gain of 1.
  std::vector<TargetMeasurement> data = read;
  for (TargetMeasurement& m : data)
    for (int i = 0; i < kLegs; ++i) m.readings[i] *= readings.gain[i];
  const int poses = static_cast<int>(data.size());
  BundleSetup setup;
  setup.data = &data;
  setup.survey = &survey;
  setup.options = &options;
  setup.targets = static_cast<int>(data[0].platform_tracker.size());
  setup.estimated = survey.platform.empty();
  const bool prior = options.legs.joint_prior_sigma > 0;
  setup.base_gauge = survey.base.empty() && !prior;
  setup.platform_gauge = setup.estimated && !prior;

  BundleState state;
  BundleState::set(start.base_T_tracker, &state.frame, &state.frame_r0);
  state.poses.resize(poses);
  state.pose_r0.resize(poses);
  for (int k = 0; k < poses; ++k)
    BundleState::set(start.tracker_T_platform[k], &state.poses[k], &state.pose_r0[k]);
  for (int i = 0; i < kLegs; ++i) {
    state.set_joints(i, nominal.a_base[i], nominal.b_platform[i]);
    state.legs[i][kOffset] = readings.offset[i];
    state.legs[i][kGain] = 1;
    setup.nominal[i] = state.legs[i];
    setup.free[i] = free_parameters(options.legs, i);
  }
  for (const Vec3<double>& t : start.targets_platform) state.targets.push_back({t[0], t[1], t[2]});

  TargetBundle out;
  for (int i = 0; i < kLegs; ++i)
    for (int k = 0; k < poses; ++k)
      out.residuals_before[i].push_back(leg_model_residual(state, data[k], k, i));

  // Least squares, then the robust stage when called for.
  const StageLosses least_squares;
  StageLosses robust;
  ceres::Solver::Summary summary;
  {
    BundleProblem bp(setup, &state, least_squares, false);
    summary = solve_bundle(&bp, options.legs);
  }
  FitStop stop = bundle_stop(summary);
  Calibration& fit = out.calibration;
  fit.robust_spread = leg_spread(state, data);
  out.robust = options.legs.loss != Loss::kNone || beyond_loss_scale(setup, state);
  if (out.robust) {
    if (options.legs.loss != Loss::kNone) {
      fit.loss_scale_from_data = !options.legs.loss_scale;
      fit.loss_scale = options.legs.loss_scale.value_or(
          kLossScaleSpreads *
          (fit.robust_spread > 0 ? fit.robust_spread : options.legs.reading_sigma));
    }
    state.recentre();
    robust = robust_losses(options.legs, fit.loss_scale);
    BundleProblem bp(setup, &state, robust, false);
    summary = solve_bundle(&bp, options.legs);
    stop = std::max(stop, bundle_stop(summary));
  }
  out.converged = stop == FitStop::kConverged;
  out.status = summary.message;
  fix_gauge(setup, &state);

  const StageLosses& losses = out.robust ? robust : least_squares;
  BundleProblem evaluation(setup, &state, losses, true);
  const Eigen::SparseMatrix<double, Eigen::RowMajor> jacobian = bundle_jacobian(&evaluation);
  const GlobalColumns columns = global_columns(setup);
  const SchurCovariance covariance =
      schur_covariance(jacobian, poses, gauge_constraints(setup, columns));
  out.covariance_full_rank = covariance.full_rank();
  out.residual_rows = evaluation.residual_rows;
  out.unknowns = static_cast<int>(jacobian.cols());
  out.gauge = kPoseBlock * ((setup.base_gauge ? 1 : 0) + (setup.platform_gauge ? 1 : 0));

  // The tracker frame and the targets.
  out.base_T_tracker = state.base_T_tracker();
  out.frame_from_base_targets = !survey.base.empty();
  const Eigen::Matrix<double, 6, 6> frame_covariance =
      covariance.globals.block<6, 6>(columns.frame, columns.frame);
  out.frame_sigma << frame_covariance.diagonal().tail<3>(), frame_covariance.diagonal().head<3>();
  out.frame_sigma = out.frame_sigma.cwiseMax(0).cwiseSqrt();
  out.targets_estimated = setup.estimated;
  for (int j = 0; j < setup.targets; ++j) {
    out.targets_platform.push_back(state.target(j));
    Vec3<double> sigma = Vec3<double>::Zero();
    if (setup.estimated)
      sigma = covariance.globals.block<3, 3>(columns.targets + 3 * j, columns.targets + 3 * j)
                  .diagonal()
                  .cwiseMax(0)
                  .cwiseSqrt();
    out.target_sigmas.push_back(sigma);
  }

  // The poses, and the sightings' residuals and robust weights.
  std::vector<std::vector<std::optional<double>>> lengths(setup.targets),
      base_lengths(survey.base.size());
  std::vector<std::vector<double>> weights(setup.targets), base_weights(survey.base.size());
  const Pose<double> tracker_T_base = out.base_T_tracker.inverse();
  for (int k = 0; k < poses; ++k) {
    const Pose<double> tracker_T_platform = state.tracker_T_platform(k);
    Eigen::Matrix<double, 12, 12> joint;
    joint.topLeftCorner<6, 6>() = covariance.poses[k];
    joint.topRightCorner<6, 6>() = covariance.pose_globals[k].middleCols<6>(columns.frame);
    joint.bottomLeftCorner<6, 6>() = joint.topRightCorner<6, 6>().transpose();
    joint.bottomRightCorner<6, 6>() = frame_covariance;
    out.poses.push_back({out.base_T_tracker * tracker_T_platform,
                         base_pose_sigma(out.base_T_tracker, tracker_T_platform, joint)});
    const double scale = std::sqrt(data[k].weight) / options.target_sigma;
    out.target_weights.emplace_back(setup.targets, 1.0);
    for (int j = 0; j < setup.targets; ++j) {
      std::optional<double> length;
      double weight = 1;
      if (data[k].platform_tracker[j]) {
        length = (tracker_T_platform * state.target(j) - *data[k].platform_tracker[j]).norm();
        weight = robust_weight(losses.target.get(), std::pow(scale * *length, 2));
      }
      lengths[j].push_back(length);
      weights[j].push_back(weight);
      out.target_weights[k][j] = weight;
    }
    for (std::size_t c = 0; c < survey.base.size(); ++c) {
      std::optional<double> length;
      double weight = 1;
      if (data[k].base_tracker[c]) {
        length = (tracker_T_base * survey.base[c] - *data[k].base_tracker[c]).norm();
        weight = robust_weight(losses.target.get(), std::pow(scale * *length, 2));
      }
      base_lengths[c].push_back(length);
      base_weights[c].push_back(weight);
    }
  }
  for (int j = 0; j < setup.targets; ++j)
    out.platform_residuals.push_back(summarise(lengths[j], weights[j]));
  for (std::size_t c = 0; c < survey.base.size(); ++c)
    out.base_residuals.push_back(summarise(base_lengths[c], base_weights[c]));

  // The legs, as calibrate gives them.
  fit.geometry = nominal;
  for (int i = 0; i < kLegs; ++i) {
    LegCalibration& leg = fit.legs[i];
    const std::array<bool, kLegParameters>& free = setup.free[i];
    if (columns.leg[i] >= 0) {
      const int n = static_cast<int>(std::count(free.begin(), free.end(), true));
      static_cast<LegUncertainty&>(leg) =
          bundle_leg_uncertainty(covariance.globals.block(columns.leg[i], columns.leg[i], n, n),
                                 free, leg_parts(covariance.undetermined, columns, free, i));
    } else {
      leg.free = free;
    }
    leg.a_base = state.a(i);
    leg.b_platform = state.b(i);
    leg.offset = state.legs[i][kOffset];
    leg.gain = readings.gain[i] * state.legs[i][kGain];
    leg.stop = stop;
    leg.converged = out.converged;
    leg.status = out.status;
    leg.iterations = static_cast<int>(summary.iterations.size()) - 1;
    for (const ceres::IterationSummary& it : summary.iterations)
      if (it.step_is_successful && it.iteration > 0) leg.last_step = it.step_norm;
    const double leg_scale = 1 / options.legs.reading_sigma;
    double before2 = 0, after2 = 0;
    for (int k = 0; k < poses; ++k) {
      const double e = leg_model_residual(state, data[k], k, i);
      leg.residuals_after.push_back(e);
      leg.robust_weights.push_back(
          robust_weight(losses.leg.get(), data[k].weight * std::pow(leg_scale * e, 2)));
      const double e0 = out.residuals_before[i][k];
      before2 += e0 * e0;
      after2 += e * e;
      leg.max_before = std::max(leg.max_before, std::abs(e0));
      leg.max_after = std::max(leg.max_after, std::abs(e));
    }
    leg.rms_before = std::sqrt(before2 / poses);
    leg.rms_after = std::sqrt(after2 / poses);
    fit.geometry.a_base[i] = leg.a_base;
    fit.geometry.b_platform[i] = leg.b_platform;
    fit.offsets[i] = leg.offset;
    fit.gains[i] = leg.gain;
  }

  // The variance factor from the residuals the fit keeps: those a loss down-weights (weight below
  // kOutlierWeight) are left out of the sum and of the rows.
  double sum2 = 0;
  int rows = 0;
  for (int k = 0; k < poses; ++k) {
    const double leg_scale2 = data[k].weight / std::pow(options.legs.reading_sigma, 2);
    const double target_scale2 = data[k].weight / std::pow(options.target_sigma, 2);
    for (const LegCalibration& leg : fit.legs)
      if (leg.robust_weights[k] >= kOutlierWeight) {
        sum2 += leg_scale2 * std::pow(leg.residuals_after[k], 2);
        ++rows;
      }
    for (int j = 0; j < setup.targets; ++j)
      if (lengths[j][k] && weights[j][k] >= kOutlierWeight) {
        sum2 += target_scale2 * std::pow(*lengths[j][k], 2);
        rows += 3;
      }
    for (std::size_t c = 0; c < survey.base.size(); ++c)
      if (base_lengths[c][k] && base_weights[c][k] >= kOutlierWeight) {
        sum2 += target_scale2 * std::pow(*base_lengths[c][k], 2);
        rows += 3;
      }
  }
  for (int i = 0; i < kLegs; ++i)
    for (int j = 0; j < kLegParameters; ++j) {
      const double sigma = calibration_prior_sigma(options.legs, j);
      if (!setup.free[i][j] || !(sigma > 0)) continue;
      sum2 += std::pow((state.legs[i][j] - setup.nominal[i][j]) / sigma, 2);
      ++rows;
    }
  const int dof = rows - out.unknowns + out.gauge;
  out.variance_factor = dof > 0 ? sum2 / dof : std::numeric_limits<double>::infinity();
  fit.variance_factor = out.variance_factor;
  fit.residual_rows = out.residual_rows;
  fit.free_parameters = out.unknowns - out.gauge;
  fit.converged = out.converged;
  fit.base_gauge = setup.base_gauge;
  fit.platform_gauge = setup.platform_gauge;
  for (LegCalibration& leg : fit.legs) {
    if (leg.free_parameters == 0) continue;
    leg.variance_factor = out.variance_factor;
    for (int j = 0; j < kLegParameters; ++j)
      leg.sigma_scaled[j] = leg.sigma[j] * std::sqrt(out.variance_factor);
  }
  return out;
}

}  // namespace hexapod
