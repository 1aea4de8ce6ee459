// calibrate() (calibration/fit.hpp): the residual written once on core leg_length (instantiated
// here with ceres::Jet by AutoDiffCostFunction), without frames one ceres::Problem per leg and
// with them one problem whose leg blocks ceres eliminates (DENSE_SCHUR) onto the frame blocks;
// priors as a ceres::NormalPrior, held parameters through a ceres::SubsetManifold; then the SVD of
// the Jacobian ceres evaluates at the fit (restricted to the gauge-fixed subspace) for the
// singular values, near-null directions and covariance.
#include "hexapod/calibration/fit.hpp"

#include <ceres/ceres.h>
#include <ceres/normal_prior.h>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <utility>

#include "hexapod/calibration/frame_gauge.hpp"
#include "hexapod/core/kinematics.hpp"

namespace hexapod {
namespace {

using LegVector = Eigen::Matrix<double, kLegParameters, 1>;
constexpr int kFrameParameters = 6;  // translation (m), rotation vector (rad)
using FrameVector = Eigen::Matrix<double, kFrameParameters, 1>;

constexpr std::array<const char*, kLegParameters> kParameterNames = {
    "a_x", "a_y", "a_z", "b_x", "b_y", "b_z", "offset", "gain"};
constexpr std::array<const char*, kFrameParameters> kFrameNames = {"x", "y", "z", "rx", "ry", "rz"};

// A singular value below this fraction of the largest is zero to rounding (the Jacobian's entries
// are O(1) sums over at most a few thousand rows): the covariance leaves its direction out.
constexpr double kRankTolerance = 1e-12;
// A near-null direction carried this much (squared share) by one leg is reported as that leg's;
// components of a coupled one are named from this share.
constexpr double kOneLegShare = 0.9, kNamedShare = 0.05;

// The data as the residuals take it: scale_k = sqrt(weight_k) / reading_sigma, and each reading
// times its leg's nominal gain (m), so that the fitted gain is the ratio gamma to the nominal.
struct FitData {
  const std::vector<Measurement>* measured;
  std::vector<double> scale;
  std::vector<Vec6<double>> nominal_lengths;
};

template <typename T>
Pose<T> frame_pose(const T* f) {
  return {rotation_from_vector(Vec3<T>(f[3], f[4], f[5])), Vec3<T>(f[0], f[1], f[2])};
}

FrameVector frame_vector(const Pose<double>& pose) {
  const Eigen::AngleAxisd turn(pose.rotation);
  FrameVector f;
  f << pose.translation, turn.angle() * turn.axis();
  return f;
}

// The residuals of leg `leg` at the poses [begin, end), in units of reading_sigma, the pose of
// pose k in the base frame given by pose_of(k).
template <typename T, typename PoseOf>
void leg_residuals(const FitData& d, int leg, int begin, int end, const T* p, const PoseOf& pose_of,
                   T* residual) {
  const Vec3<T> a_base(p[kAx], p[kAy], p[kAz]);
  const Vec3<T> b_platform(p[kBx], p[kBy], p[kBz]);
  for (int k = begin; k < end; ++k)
    residual[k - begin] = d.scale[k] * (leg_length(pose_of(k), a_base, b_platform) - p[kOffset] -
                                        p[kGain] * d.nominal_lengths[k][leg]);
}

// Without frames: the measured pose is the pose. Without a loss the whole leg is one residual
// block (one call per evaluation); a robust loss acts on each block's squared norm, so then each
// pose is a block of its own.
struct LegLengthResiduals {
  const FitData* data;
  int leg, begin, end;

  template <typename T>
  bool operator()(const T* p, T* residual) const {
    leg_residuals(
        *data, leg, begin, end, p,
        [&](int k) -> const Pose<double>& { return (*data->measured)[k].base_T_platform; },
        residual);
    return true;
  }
};

// With frames: |B M_k P^-1 b - a| = |M_k (P^-1 b) - B^-1 a| (B is rigid), B and P the two frame
// blocks: the joints are carried into the instrument's frames once per block, and each measured
// pose stays in doubles (9 Jet-by-double products per pose, as without frames).
struct FramedLegLengthResiduals {
  const FitData* data;
  int leg, begin, end;

  template <typename T>
  bool operator()(const T* p, const T* metrology, const T* measured, T* residual) const {
    const Vec3<T> a_metrology = frame_pose(metrology).inverse() * Vec3<T>(p[kAx], p[kAy], p[kAz]);
    const Vec3<T> b_measured = frame_pose(measured).inverse() * Vec3<T>(p[kBx], p[kBy], p[kBz]);
    const T q[kLegParameters] = {a_metrology[0], a_metrology[1], a_metrology[2], b_measured[0],
                                 b_measured[1],  b_measured[2],  p[kOffset],     p[kGain]};
    leg_residuals(
        *data, leg, begin, end, q,
        [&](int k) -> const Pose<double>& { return (*data->measured)[k].base_T_platform; },
        residual);
    return true;
  }
};

// e_ik in m, without weight, loss or reading_sigma; p with the gain as the ratio.
double model_residual(const FitData& d, int k, int leg, const LegVector& p,
                      const Pose<double>& base_T_platform) {
  return leg_length(base_T_platform, Vec3<double>(p.segment<3>(kAx)),
                    Vec3<double>(p.segment<3>(kBx))) -
         p[kOffset] - p[kGain] * d.nominal_lengths[k][leg];
}

std::unique_ptr<ceres::LossFunction> make_loss(Loss loss, double scale_m, double reading_sigma) {
  const double scale = scale_m / reading_sigma;  // in residual units
  switch (loss) {
    case Loss::kNone:
      return nullptr;
    case Loss::kHuber:
      return std::make_unique<ceres::HuberLoss>(scale);
    case Loss::kCauchy:
      return std::make_unique<ceres::CauchyLoss>(scale);
  }
  return nullptr;
}

// What the fit varies: per leg its parameters (the gain as a ratio), and the two frames.
struct FitState {
  std::array<LegVector, kLegs> legs;
  FrameVector metrology = FrameVector::Zero(), measured = FrameVector::Zero();
};

// Whether the residuals go through the frames, and which frame blocks the solver varies.
struct FrameUse {
  bool in_model = false;
  bool vary_metrology = false, vary_measured = false;
};

// One least-squares problem over the legs `legs` of `state` (held by pointer), with the frames
// as `frames` says, with or without the loss, the legs held when `frames_only`.
struct CalibrationProblem {
  ceres::Problem problem;
  int residual_rows = 0;
  std::vector<double*> varied;  // the blocks not held constant, legs first: the Jacobian's columns
  std::vector<double*> frame_blocks;

  // `nominal`: the legs' nominal parameters (the gain ratio 1), the priors' centre.
  CalibrationProblem(const FitData& data, const CalibrationOptions& options,
                     const std::array<LegVector, kLegs>& nominal, const std::vector<int>& legs,
                     FrameUse frames, bool frames_only, ceres::LossFunction* loss, FitState* state)
      : problem(problem_options()) {
    const int poses = static_cast<int>(data.scale.size());
    const int block = loss == nullptr ? poses : 1;
    for (const int leg : legs) {
      double* p = state->legs[leg].data();
      for (int begin = 0; begin < poses; begin += block) {
        if (frames.in_model) {
          problem.AddResidualBlock(
              new ceres::AutoDiffCostFunction<FramedLegLengthResiduals, ceres::DYNAMIC,
                                              kLegParameters, kFrameParameters, kFrameParameters>(
                  new FramedLegLengthResiduals{&data, leg, begin, begin + block}, block),
              loss, p, state->metrology.data(), state->measured.data());
        } else {
          problem.AddResidualBlock(
              new ceres::AutoDiffCostFunction<LegLengthResiduals, ceres::DYNAMIC, kLegParameters>(
                  new LegLengthResiduals{&data, leg, begin, begin + block}, block),
              loss, p);
        }
      }
      residual_rows += poses;
      const std::array<bool, kLegParameters> free = free_parameters(options, leg);
      std::vector<int> priors, held;
      for (int j = 0; j < kLegParameters; ++j) {
        if (!free[j])
          held.push_back(j);
        else if (calibration_prior_sigma(options, j) > 0)
          priors.push_back(j);
      }
      if (!priors.empty()) {
        ceres::Matrix stiffness =
            ceres::Matrix::Zero(static_cast<int>(priors.size()), kLegParameters);
        for (std::size_t r = 0; r < priors.size(); ++r)
          stiffness(r, priors[r]) = 1 / calibration_prior_sigma(options, priors[r]);
        problem.AddResidualBlock(new ceres::NormalPrior(stiffness, nominal[leg]), nullptr, p);
        residual_rows += static_cast<int>(priors.size());
      }
      if (frames_only || held.size() == kLegParameters) {
        problem.SetParameterBlockConstant(p);
        continue;
      }
      if (!held.empty()) problem.SetManifold(p, new ceres::SubsetManifold(kLegParameters, held));
      varied.push_back(p);
    }
    for (const auto& [vary, block] : {std::pair{frames.vary_metrology, state->metrology.data()},
                                      std::pair{frames.vary_measured, state->measured.data()}}) {
      if (!frames.in_model) continue;
      if (!vary) {
        problem.SetParameterBlockConstant(block);
        continue;
      }
      frame_blocks.push_back(block);
      varied.push_back(block);
    }
  }

  bool is_frame(const double* block) const {
    return std::find(frame_blocks.begin(), frame_blocks.end(), block) != frame_blocks.end();
  }

  static ceres::Problem::Options problem_options() {
    ceres::Problem::Options o;
    o.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;  // one loss serves every block
    return o;
  }
};

// The record of one ceres solve.
struct Stage {
  FitStop stop = FitStop::kConverged;
  std::string status;
  int iterations = 0;
  double last_step = 0;
};

Stage solve(CalibrationProblem* p, const CalibrationOptions& options, bool schur) {
  ceres::Solver::Options o;
  o.minimizer_type = ceres::TRUST_REGION;
  o.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  o.linear_solver_type = ceres::DENSE_QR;  // at most 8 columns per leg
  if (schur) {
    // The leg blocks share no residual: eliminated first, onto the 12 frame parameters.
    auto ordering = std::make_shared<ceres::ParameterBlockOrdering>();
    for (double* block : p->varied) ordering->AddElementToGroup(block, p->is_frame(block) ? 1 : 0);
    o.linear_solver_type = ceres::DENSE_SCHUR;
    o.linear_solver_ordering = ordering;
  }
  o.max_num_iterations = options.max_iterations;
  o.function_tolerance = 1e-12;
  o.parameter_tolerance = 1e-12;
  o.gradient_tolerance = 1e-12;
  o.num_threads = 1;
  o.logging_type = ceres::SILENT;
  o.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve(o, &p->problem, &summary);
  Stage stage;
  stage.status = summary.message;
  stage.iterations = static_cast<int>(summary.iterations.size()) - 1;
  for (const ceres::IterationSummary& it : summary.iterations)
    if (it.step_is_successful && it.iteration > 0) stage.last_step = it.step_norm;
  if (summary.termination_type == ceres::NO_CONVERGENCE)
    stage.stop = FitStop::kIterationLimit;
  else if (summary.termination_type != ceres::CONVERGENCE)
    stage.stop = FitStop::kFailure;
  return stage;
}

// The worse of two stages' ends (a failure over a limit over convergence).
void record_worst(const Stage& stage, Stage* worst) {
  if (static_cast<int>(stage.stop) >= static_cast<int>(worst->stop)) *worst = stage;
}

// The Jacobian ceres evaluates over the varied blocks (rows scaled by sqrt(rho') where the loss
// bends; columns their free parameters, in order) as a dense matrix, and the cost.
Eigen::MatrixXd evaluate_jacobian(CalibrationProblem* p, double* cost) {
  ceres::Problem::EvaluateOptions options;
  options.parameter_blocks = p->varied;
  ceres::CRSMatrix crs;
  if (!p->problem.Evaluate(options, cost, nullptr, nullptr, &crs))
    throw std::runtime_error("calibrate: ceres could not evaluate the Jacobian at the fit");
  Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
  for (int r = 0; r < crs.num_rows; ++r)
    for (int k = crs.rows[r]; k < crs.rows[r + 1]; ++k) jacobian(r, crs.cols[k]) = crs.values[k];
  return jacobian;
}

// The columns of the joint problem's Jacobian: (leg, parameter) for the free leg parameters,
// (kMetrologyFrameBlock or kMeasuredFrameBlock, 0..5) for the frames.
std::vector<std::array<int, 2>> joint_columns(const CalibrationOptions& options) {
  std::vector<std::array<int, 2>> columns;
  for (int i = 0; i < kLegs; ++i) {
    const std::array<bool, kLegParameters> free = free_parameters(options, i);
    for (int j = 0; j < kLegParameters; ++j)
      if (free[j]) columns.push_back({i, j});
  }
  for (const int block : {kMetrologyFrameBlock, kMeasuredFrameBlock})
    for (int j = 0; j < kFrameParameters; ++j) columns.push_back({block, j});
  return columns;
}

// The covariance and near-null directions of the joint problem: J restricted to the null space N
// of the gauge constraints G (N = I without any), J N = U S V^T.
struct JointUncertainty {
  Eigen::MatrixXd covariance;  // over the columns
  Eigen::MatrixXd null_directions;
  int gauge_rank = 0;
  bool full_rank = true;
};

JointUncertainty joint_uncertainty(const Eigen::MatrixXd& jacobian, const Eigen::MatrixXd& gauge) {
  const int n = static_cast<int>(jacobian.cols());
  Eigen::MatrixXd basis = Eigen::MatrixXd::Identity(n, n);
  JointUncertainty out;
  if (gauge.rows() > 0) {
    const Eigen::JacobiSVD<Eigen::MatrixXd> g(gauge, Eigen::ComputeFullV);
    out.gauge_rank = static_cast<int>(g.rank());
    basis = g.matrixV().rightCols(n - out.gauge_rank);
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(jacobian * basis, Eigen::ComputeThinV);
  const Eigen::VectorXd& s = svd.singularValues();
  const Eigen::MatrixXd directions = basis * svd.matrixV();
  out.covariance = Eigen::MatrixXd::Zero(n, n);
  std::vector<int> null;
  for (int c = static_cast<int>(s.size()) - 1; c >= 0; --c) {
    if (s[c] > kRankTolerance * s[0])
      out.covariance += directions.col(c) * directions.col(c).transpose() / (s[c] * s[c]);
    else
      out.full_rank = false;
    if (s[c] < kIdentifiableRatio * s[0]) null.push_back(c);
  }
  out.null_directions.resize(n, static_cast<int>(null.size()));
  for (std::size_t k = 0; k < null.size(); ++k)
    out.null_directions.col(static_cast<int>(k)) = directions.col(null[k]);
  return out;
}

// The unit vector with its largest component positive.
Eigen::VectorXd oriented(Eigen::VectorXd d) {
  d.normalize();
  Eigen::Index biggest = 0;
  d.cwiseAbs().maxCoeff(&biggest);
  return d[biggest] < 0 ? Eigen::VectorXd(-d) : d;
}

}  // namespace

void check_calibration_input(const std::vector<Measurement>& data,
                             const CalibrationOptions& options) {
  if (!(options.reading_sigma > 0) || !std::isfinite(options.reading_sigma))
    throw std::invalid_argument("calibrate: reading_sigma must be positive (m)");
  if (options.loss != Loss::kNone && options.loss_scale &&
      (!(*options.loss_scale > 0) || !std::isfinite(*options.loss_scale)))
    throw std::invalid_argument("calibrate: loss_scale must be positive (m)");
  for (const double s :
       {options.joint_prior_sigma, options.offset_prior_sigma, options.gain_prior_sigma}) {
    if (!(s >= 0) || !std::isfinite(s))
      throw std::invalid_argument("calibrate: a prior sigma must be 0 (no prior) or positive");
  }
  if (options.max_iterations < 1)
    throw std::invalid_argument("calibrate: max_iterations must be at least 1");
  if (data.empty()) throw std::invalid_argument("calibrate: the data has no measured poses");
  for (int i = 0; i < kLegs; ++i) {
    const std::array<bool, kLegParameters> free = free_parameters(options, i);
    const int count = static_cast<int>(std::count(free.begin(), free.end(), true));
    if (static_cast<int>(data.size()) < count)
      throw std::invalid_argument(
          "calibrate: leg " + std::to_string(i + 1) + " has " + std::to_string(count) +
          " free parameters but the data has only " + std::to_string(data.size()) +
          " poses; measure at least " + std::to_string(count) +
          " poses (many more, spread over the range of motion, for a useful fit) or hold "
          "parameters");
  }
  for (std::size_t k = 0; k < data.size(); ++k) {
    const Measurement& m = data[k];
    const std::string where = "calibrate: pose " + std::to_string(k + 1) + " of the data";
    if (!(m.weight > 0) || !std::isfinite(m.weight))
      throw std::invalid_argument(where + " has weight " + std::to_string(m.weight) +
                                  "; weights must be positive and finite");
    if (!m.base_T_platform.rotation.allFinite() || !m.base_T_platform.translation.allFinite() ||
        !m.readings.allFinite())
      throw std::invalid_argument(where + " has a value that is not finite");
  }
}

double robust_spread_of(std::vector<double> magnitudes) {
  std::nth_element(magnitudes.begin(), magnitudes.begin() + magnitudes.size() / 2,
                   magnitudes.end());
  return kMadToSigma * magnitudes[magnitudes.size() / 2];
}

double calibration_prior_sigma(const CalibrationOptions& options, int parameter) {
  if (parameter == kOffset) return options.offset_prior_sigma;
  if (parameter == kGain) return options.gain_prior_sigma;
  return options.joint_prior_sigma;
}

std::array<bool, kLegParameters> free_parameters(const CalibrationOptions& options, int leg) {
  std::array<bool, kLegParameters> free{};
  for (int j = 0; j < kLegParameters; ++j)
    free[j] = !options.held[leg][j] && (j != kGain || options.fit_gains);
  return free;
}

LegUncertainty leg_uncertainty(const Eigen::MatrixXd& jacobian,
                               const std::array<bool, kLegParameters>& free) {
  LegUncertainty out;
  out.free = free;
  out.free_parameters = static_cast<int>(std::count(free.begin(), free.end(), true));
  if (out.free_parameters == 0 || jacobian.cols() != out.free_parameters ||
      jacobian.rows() < jacobian.cols())
    throw std::invalid_argument(
        "leg_uncertainty: the Jacobian needs one column per free parameter and at least as many "
        "rows");
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(jacobian, Eigen::ComputeThinV);
  out.singular_values = svd.singularValues();
  const Eigen::MatrixXd& v = svd.matrixV();
  const double largest = out.singular_values[0];
  std::vector<int> free_index;
  for (int j = 0; j < kLegParameters; ++j)
    if (free[j]) free_index.push_back(j);
  std::vector<LegVector> null;
  for (int c = out.free_parameters - 1; c >= 0; --c) {
    LegVector d = LegVector::Zero();  // the singular vector in the leg's eight parameters
    for (int f = 0; f < out.free_parameters; ++f) d[free_index[f]] = v(f, c);
    const double s = out.singular_values[c];
    if (s > kRankTolerance * largest)
      out.covariance += d * d.transpose() / (s * s);
    else
      out.covariance_full_rank = false;
    if (s < kIdentifiableRatio * largest) {
      Eigen::Index biggest = 0;
      d.cwiseAbs().maxCoeff(&biggest);
      null.push_back(d[biggest] < 0 ? LegVector(-d) : d);
    }
  }
  out.null_directions.resize(kLegParameters, static_cast<int>(null.size()));
  for (std::size_t c = 0; c < null.size(); ++c) out.null_directions.col(c) = null[c];
  for (int j = 0; j < kLegParameters; ++j)
    if (free[j]) out.sigma[j] = std::sqrt(out.covariance(j, j));
  return out;
}

const char* leg_parameter_name(int parameter) {
  if (parameter < 0 || parameter >= kLegParameters)
    throw std::invalid_argument("leg_parameter_name: no parameter " + std::to_string(parameter));
  return kParameterNames[parameter];
}

Pose<double> measured_in_base(const Measurement& m, const FrameFit* frames) {
  if (frames == nullptr) return m.base_T_platform;
  return frames->metrology.pose * m.base_T_platform * frames->measured.pose.inverse();
}

const char* frame_parameter_name(int parameter) {
  if (parameter < 0 || parameter >= kFrameParameters)
    throw std::invalid_argument("frame_parameter_name: no parameter " + std::to_string(parameter));
  return kFrameNames[parameter];
}

namespace {

// Leg i's parameters under `state` as the fit reports them, with the residuals at the fit.
void fill_leg(const FitData& d, const FitState& state, const FrameFit* frames,
              const LegVector& nominal, double gain, int leg, ceres::LossFunction* loss,
              double reading_sigma, LegCalibration* out) {
  const LegVector& p = state.legs[leg];
  out->a_base = p.segment<3>(kAx);
  out->b_platform = p.segment<3>(kBx);
  out->offset = p[kOffset];
  out->gain = p[kGain] * gain;
  const int poses = static_cast<int>(d.scale.size());
  Eigen::VectorXd before(poses), after(poses);
  out->robust_weights.assign(poses, 1.0);
  for (int k = 0; k < poses; ++k) {
    const Measurement& m = (*d.measured)[k];
    before[k] = model_residual(d, k, leg, nominal, m.base_T_platform);
    after[k] = model_residual(d, k, leg, p, measured_in_base(m, frames));
    if (loss != nullptr) {
      const double e = std::sqrt(m.weight) * after[k] / reading_sigma;
      double rho[3];
      loss->Evaluate(e * e, rho);
      out->robust_weights[k] = rho[1];
    }
  }
  out->residuals_after.assign(after.data(), after.data() + poses);
  out->rms_before = std::sqrt(before.squaredNorm() / poses);
  out->max_before = before.cwiseAbs().maxCoeff();
  out->rms_after = std::sqrt(after.squaredNorm() / poses);
  out->max_after = after.cwiseAbs().maxCoeff();
}

// 1.4826 median over every leg and pose of sqrt(weight) |e_ik| (m).
double robust_spread(const FitData& d, const FitState& state, const FrameFit* frames) {
  std::vector<double> e;
  for (std::size_t k = 0; k < d.scale.size(); ++k) {
    const Measurement& m = (*d.measured)[k];
    const Pose<double> pose = measured_in_base(m, frames);
    for (int i = 0; i < kLegs; ++i)
      e.push_back(std::sqrt(m.weight) *
                  std::abs(model_residual(d, static_cast<int>(k), i, state.legs[i], pose)));
  }
  return robust_spread_of(std::move(e));
}

FrameFit frames_of(const FitState& state) {
  FrameFit f;
  f.metrology.pose = frame_pose(state.metrology.data());
  f.measured.pose = frame_pose(state.measured.data());
  return f;
}

// Whether every joint coordinate of a side (0: base a_i, 3: platform b_i) is free.
bool side_free(const CalibrationOptions& options, int first) {
  for (int i = 0; i < kLegs; ++i) {
    const std::array<bool, kLegParameters> free = free_parameters(options, i);
    for (int j = first; j < first + 3; ++j)
      if (!free[j]) return false;
  }
  return true;
}

// Moves the joints and frames of `state` to the gauge (calibration/frame_gauge.hpp).
void fix_state_gauge(const Geometry<double>& nominal, GaugeSides sides, FitState* state) {
  std::array<Vec3<double>, kLegs> a, b;
  for (int i = 0; i < kLegs; ++i) {
    a[i] = state->legs[i].segment<3>(kAx);
    b[i] = state->legs[i].segment<3>(kBx);
  }
  Pose<double> metrology = frame_pose(state->metrology.data());
  Pose<double> measured = frame_pose(state->measured.data());
  fix_gauge(nominal, sides, &a, &b, &metrology, &measured);
  for (int i = 0; i < kLegs; ++i) {
    state->legs[i].segment<3>(kAx) = a[i];
    state->legs[i].segment<3>(kBx) = b[i];
  }
  state->metrology = frame_vector(metrology);
  state->measured = frame_vector(measured);
}

// Distributes the joint problem's uncertainty over the legs and frames of `out`.
void joint_uncertainty_into(const JointUncertainty& u,
                            const std::vector<std::array<int, 2>>& columns,
                            const CalibrationOptions& options, Calibration* out) {
  std::array<std::vector<Eigen::VectorXd>, kLegs> leg_null;
  for (int i = 0; i < kLegs; ++i) {
    LegCalibration& leg = out->legs[i];
    leg.free = free_parameters(options, i);
    leg.free_parameters = static_cast<int>(std::count(leg.free.begin(), leg.free.end(), true));
    leg.covariance_full_rank = u.full_rank;
  }
  for (std::size_t r = 0; r < columns.size(); ++r) {
    const auto [block, parameter] = columns[r];
    const double sigma = std::sqrt(std::max(0.0, u.covariance(r, r)));
    if (block < kLegs) {
      out->legs[block].sigma[parameter] = sigma;
      for (std::size_t c = 0; c < columns.size(); ++c)
        if (columns[c][0] == block)
          out->legs[block].covariance(parameter, columns[c][1]) = u.covariance(r, c);
    } else {
      FrameEstimate& f =
          block == kMetrologyFrameBlock ? out->frames->metrology : out->frames->measured;
      f.sigma[parameter] = sigma;
    }
  }
  for (int k = 0; k < u.null_directions.cols(); ++k) {
    const Eigen::VectorXd d = oriented(u.null_directions.col(k));
    std::array<double, kLegs + 2> share{};
    for (std::size_t r = 0; r < columns.size(); ++r) share[columns[r][0]] += d[r] * d[r];
    const int owner =
        static_cast<int>(std::max_element(share.begin(), share.end()) - share.begin());
    if (owner < kLegs && share[owner] >= kOneLegShare) {
      Eigen::VectorXd leg_d = Eigen::VectorXd::Zero(kLegParameters);
      for (std::size_t r = 0; r < columns.size(); ++r)
        if (columns[r][0] == owner) leg_d[columns[r][1]] = d[r];
      leg_null[owner].push_back(oriented(leg_d));
      continue;
    }
    std::vector<CoupledComponent> components;
    for (std::size_t r = 0; r < columns.size(); ++r)
      if (d[r] * d[r] >= kNamedShare) components.push_back({columns[r][0], columns[r][1], d[r]});
    std::sort(components.begin(), components.end(),
              [](const auto& x, const auto& y) { return std::abs(x.value) > std::abs(y.value); });
    out->coupled_null_directions.push_back(components);
  }
  for (int i = 0; i < kLegs; ++i) {
    Eigen::MatrixXd& n = out->legs[i].null_directions;
    n.resize(kLegParameters, static_cast<int>(leg_null[i].size()));
    for (std::size_t c = 0; c < leg_null[i].size(); ++c)
      n.col(static_cast<int>(c)) = leg_null[i][c];
  }
}

// The smallest sigma of a leg's free parameters (scaled where finite): the yardstick of a step.
double smallest_sigma(const LegCalibration& leg) {
  double smallest = std::numeric_limits<double>::infinity();
  for (int j = 0; j < kLegParameters; ++j)
    if (leg.free[j])
      smallest = std::min(smallest,
                          std::isfinite(leg.sigma_scaled[j]) ? leg.sigma_scaled[j] : leg.sigma[j]);
  return smallest;
}

void record_stop(const Stage& stage, double yardstick, LegCalibration* leg) {
  leg->stop = stage.stop;
  if (stage.stop == FitStop::kIterationLimit && stage.last_step < kConvergedStepSigmas * yardstick)
    leg->stop = FitStop::kConvergedAtLimit;
  leg->converged = leg->stop == FitStop::kConverged || leg->stop == FitStop::kConvergedAtLimit;
  leg->status = stage.status;
  leg->iterations = stage.iterations;
  leg->last_step = stage.last_step;
}

}  // namespace

Calibration calibrate(const Geometry<double>& nominal,
                      const std::array<double, kLegs>& nominal_offsets,
                      const std::array<double, kLegs>& nominal_gains,
                      const std::vector<Measurement>& data, const CalibrationOptions& options) {
  check_calibration_input(data, options);
  for (int i = 0; i < kLegs; ++i)
    if (!(std::abs(nominal_gains[i]) > 0) || !std::isfinite(nominal_gains[i]))
      throw std::invalid_argument("calibrate: leg " + std::to_string(i + 1) +
                                  "'s nominal gain must be nonzero and finite");
  const int poses = static_cast<int>(data.size());
  FitData d{&data, std::vector<double>(poses), std::vector<Vec6<double>>(poses)};
  for (int k = 0; k < poses; ++k) {
    d.scale[k] = std::sqrt(data[k].weight) / options.reading_sigma;
    for (int i = 0; i < kLegs; ++i)
      d.nominal_lengths[k][i] = nominal_gains[i] * data[k].readings[i];
  }
  std::array<LegVector, kLegs> nominal_p;
  for (int i = 0; i < kLegs; ++i)
    nominal_p[i] << nominal.a_base[i], nominal.b_platform[i], nominal_offsets[i], 1.0;
  FitState state;
  state.legs = nominal_p;
  const bool frames = options.fit_frames;
  const std::vector<int> all_legs = {0, 1, 2, 3, 4, 5};
  std::array<Stage, kLegs> stages;
  Stage joint_stage;
  const auto free_count = [&](int i) {
    const std::array<bool, kLegParameters> f = free_parameters(options, i);
    return static_cast<int>(std::count(f.begin(), f.end(), true));
  };
  // A side whose joint coordinates are all free and carry no prior has a frame that is pure
  // gauge: the joints absorb any rigid motion of it. It is held at the identity in the solve and
  // set by the gauge fix after it; with both sides so, the legs are fitted one by one.
  const GaugeSides sides{side_free(options, kAx), side_free(options, kBx)};
  const bool no_joint_prior = options.joint_prior_sigma == 0;
  const FrameUse use{frames && !(sides.base && sides.platform && no_joint_prior),
                     !(sides.base && no_joint_prior), !(sides.platform && no_joint_prior)};
  // Solves every leg (or the joint problem) under `loss`; the frames alone first when asked.
  const auto solve_all = [&](ceres::LossFunction* loss, bool frames_first) {
    if (use.in_model) {
      if (frames_first) {
        CalibrationProblem p(d, options, nominal_p, all_legs, use, true, loss, &state);
        record_worst(solve(&p, options, false), &joint_stage);
      }
      CalibrationProblem p(d, options, nominal_p, all_legs, use, false, loss, &state);
      // The Schur complement onto the frames is positive definite with joint priors; held
      // coordinates alone leave part of a side's gauge free, which only QR's damped system takes.
      record_worst(solve(&p, options, !no_joint_prior && p.varied.size() > p.frame_blocks.size()),
                   &joint_stage);
      return;
    }
    for (const int i : all_legs) {
      if (free_count(i) == 0) continue;
      CalibrationProblem p(d, options, nominal_p, {i}, FrameUse{}, false, loss, &state);
      record_worst(solve(&p, options, false), &stages[i]);
    }
  };
  solve_all(nullptr, true);

  Calibration out;
  out.geometry = nominal;
  if (frames) out.frames = frames_of(state);
  out.robust_spread = robust_spread(d, state, out.frames ? &*out.frames : nullptr);
  std::unique_ptr<ceres::LossFunction> loss;
  if (options.loss != Loss::kNone) {
    out.loss_scale_from_data = !options.loss_scale;
    out.loss_scale = options.loss_scale.value_or(
        kLossScaleSpreads * (out.robust_spread > 0 ? out.robust_spread : options.reading_sigma));
    loss = make_loss(options.loss, out.loss_scale, options.reading_sigma);
    solve_all(loss.get(), false);
  }
  if (frames) {
    fix_state_gauge(nominal, sides, &state);
    out.frames = frames_of(state);
    out.base_gauge = sides.base;
    out.platform_gauge = sides.platform;
  }
  const FrameFit* fitted_frames = out.frames ? &*out.frames : nullptr;

  // The uncertainty at the fit, and the variance factor over everything fitted.
  double cost_sum = 0;
  if (frames) {
    CalibrationProblem p(d, options, nominal_p, all_legs, FrameUse{true, true, true}, false,
                         loss.get(), &state);
    double cost = 0;
    const Eigen::MatrixXd j = evaluate_jacobian(&p, &cost);
    const std::vector<std::array<int, 2>> columns = joint_columns(options);
    if (j.cols() != static_cast<int>(columns.size()))
      throw std::logic_error("calibrate: the Jacobian's columns do not match the parameters");
    std::vector<std::array<int, 2>> joints;
    for (const auto& [block, parameter] : columns)
      joints.push_back(block < kLegs && parameter < kOffset ? std::array<int, 2>{block, parameter}
                                                            : std::array<int, 2>{-1, 0});
    const JointUncertainty u = joint_uncertainty(
        j, gauge_constraints(nominal, {out.base_gauge, out.platform_gauge}, joints));
    joint_uncertainty_into(u, columns, options, &out);
    cost_sum = cost;
    out.residual_rows = p.residual_rows;
    out.free_parameters = static_cast<int>(columns.size()) - u.gauge_rank;
  } else {
    for (const int i : all_legs) {
      LegCalibration& leg = out.legs[i];
      leg.free = free_parameters(options, i);
      leg.free_parameters = free_count(i);
      out.residual_rows += poses;
      if (leg.free_parameters == 0) continue;
      CalibrationProblem p(d, options, nominal_p, {i}, FrameUse{}, false, loss.get(), &state);
      double cost = 0;
      static_cast<LegUncertainty&>(leg) = leg_uncertainty(evaluate_jacobian(&p, &cost), leg.free);
      const int dof = p.residual_rows - leg.free_parameters;
      leg.variance_factor = dof > 0 ? 2 * cost / dof : std::numeric_limits<double>::infinity();
      cost_sum += cost;
      out.residual_rows += p.residual_rows - poses;
      out.free_parameters += leg.free_parameters;
    }
  }
  const int dof = out.residual_rows - out.free_parameters;
  out.variance_factor = dof > 0 ? 2 * cost_sum / dof : std::numeric_limits<double>::infinity();
  const double scale = std::sqrt(out.variance_factor);
  if (out.frames)
    for (FrameEstimate* f : {&out.frames->metrology, &out.frames->measured})
      f->sigma_scaled = f->sigma * scale;

  out.converged = true;
  for (const int i : all_legs) {
    LegCalibration& leg = out.legs[i];
    for (int j = 0; j < kLegParameters; ++j) leg.sigma_scaled[j] = leg.sigma[j] * scale;
    fill_leg(d, state, fitted_frames, nominal_p[i], nominal_gains[i], i, loss.get(),
             options.reading_sigma, &leg);
    if (frames) {
      double e2 = 0;
      for (int k = 0; k < poses; ++k) e2 += std::pow(d.scale[k] * leg.residuals_after[k], 2);
      leg.variance_factor = poses > leg.free_parameters ? e2 / (poses - leg.free_parameters)
                                                        : std::numeric_limits<double>::infinity();
    }
    out.geometry.a_base[i] = leg.a_base;
    out.geometry.b_platform[i] = leg.b_platform;
    out.offsets[i] = leg.offset;
    out.gains[i] = leg.gain;
  }
  double joint_yardstick = std::numeric_limits<double>::infinity();
  for (const LegCalibration& leg : out.legs)
    joint_yardstick = std::min(joint_yardstick, smallest_sigma(leg));
  for (const int i : all_legs) {
    LegCalibration& leg = out.legs[i];
    if (!use.in_model && leg.free_parameters == 0) {
      leg.converged = true;
      leg.status = "every parameter held";
      continue;
    }
    record_stop(use.in_model ? joint_stage : stages[i],
                use.in_model ? joint_yardstick : smallest_sigma(leg), &leg);
    out.converged = out.converged && leg.converged;
  }
  return out;
}

}  // namespace hexapod
