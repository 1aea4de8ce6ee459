// calibrate() (calibration/fit.hpp): one ceres::Problem per leg, its residual written once on
// core leg_length (instantiated here with ceres::Jet by AutoDiffCostFunction), the priors as a
// ceres::NormalPrior, held parameters through a ceres::SubsetManifold; then the SVD of the
// Jacobian ceres evaluates at the fit for the singular values, near-null directions and covariance.
#include "hexapod/calibration/fit.hpp"

#include <ceres/ceres.h>
#include <ceres/normal_prior.h>

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "hexapod/core/kinematics.hpp"

namespace hexapod {
namespace {

using LegVector = Eigen::Matrix<double, kLegParameters, 1>;

constexpr std::array<const char*, kLegParameters> kParameterNames = {
    "a_x", "a_y", "a_z", "b_x", "b_y", "b_z", "offset", "gain"};

// A singular value below this fraction of the largest is zero to rounding (the Jacobian's entries
// are O(1) sums over at most a few thousand rows): the covariance leaves its direction out.
constexpr double kRankTolerance = 1e-12;

// The model's residuals for the poses [begin, end) of the data, in units of reading_sigma:
// scale[k] = sqrt(weight_k) / reading_sigma. p = (a_base, b_platform, offset, gain) of the leg.
// Without a loss the whole leg is one residual block (one call per evaluation); a robust loss
// acts on each block's squared norm, so then each pose is a block of its own.
struct LegLengthResiduals {
  const std::vector<Measurement>* data;
  int leg, begin, end;
  const std::vector<double>* scale;

  template <typename T>
  bool operator()(const T* p, T* residual) const {
    const Vec3<T> a_base(p[kAx], p[kAy], p[kAz]);
    const Vec3<T> b_platform(p[kBx], p[kBy], p[kBz]);
    for (int k = begin; k < end; ++k) {
      const Measurement& m = (*data)[k];
      residual[k - begin] = (*scale)[k] * (leg_length(m.base_T_platform, a_base, b_platform) -
                                           p[kOffset] - p[kGain] * m.readings[leg]);
    }
    return true;
  }
};

// e_ik in m, without weight, loss or reading_sigma.
double model_residual(const Measurement& m, int leg, const LegVector& p) {
  const Vec3<double> a_base = p.segment<3>(kAx), b_platform = p.segment<3>(kBx);
  return leg_length(m.base_T_platform, a_base, b_platform) - p[kOffset] -
         p[kGain] * m.readings[leg];
}

std::unique_ptr<ceres::LossFunction> make_loss(const CalibrationOptions& options) {
  const double scale = options.loss_scale / options.reading_sigma;  // in residual units
  switch (options.loss) {
    case Loss::kNone:
      return nullptr;
    case Loss::kHuber:
      return std::make_unique<ceres::HuberLoss>(scale);
    case Loss::kCauchy:
      return std::make_unique<ceres::CauchyLoss>(scale);
  }
  return nullptr;
}

// One leg's least-squares problem over `p` (which it holds by pointer), with or without the loss.
struct LegProblem {
  ceres::Problem problem;
  int residual_rows = 0;

  // `scale` (see LegLengthResiduals) must outlive the problem.
  LegProblem(int leg, const std::vector<Measurement>& data, const std::vector<double>& scale,
             const CalibrationOptions& options, const LegVector& nominal,
             const std::array<bool, kLegParameters>& free, ceres::LossFunction* loss, double* p)
      : problem(problem_options()) {
    const int poses = static_cast<int>(data.size());
    const int block = loss == nullptr ? poses : 1;
    for (int begin = 0; begin < poses; begin += block) {
      auto* cost =
          new ceres::AutoDiffCostFunction<LegLengthResiduals, ceres::DYNAMIC, kLegParameters>(
              new LegLengthResiduals{&data, leg, begin, begin + block, &scale}, block);
      problem.AddResidualBlock(cost, loss, p);
    }
    residual_rows = poses;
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
      problem.AddResidualBlock(new ceres::NormalPrior(stiffness, nominal), nullptr, p);
      residual_rows += static_cast<int>(priors.size());
    }
    if (!held.empty()) problem.SetManifold(p, new ceres::SubsetManifold(kLegParameters, held));
  }

  static ceres::Problem::Options problem_options() {
    ceres::Problem::Options o;
    o.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;  // one loss serves every block
    return o;
  }
};

ceres::Solver::Summary solve(ceres::Problem* problem, const CalibrationOptions& options) {
  ceres::Solver::Options o;
  o.minimizer_type = ceres::TRUST_REGION;
  o.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  o.linear_solver_type = ceres::DENSE_QR;  // at most 8 columns
  o.max_num_iterations = options.max_iterations;
  o.function_tolerance = 1e-14;
  o.parameter_tolerance = 1e-14;
  o.gradient_tolerance = 1e-14;
  o.num_threads = 1;
  o.logging_type = ceres::SILENT;
  o.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve(o, problem, &summary);
  return summary;
}

// The Jacobian ceres evaluates (rows scaled by sqrt(rho') where the loss bends; columns the free
// parameters, in order) as a dense matrix, and the cost.
Eigen::MatrixXd evaluate_jacobian(ceres::Problem* problem, double* cost) {
  ceres::CRSMatrix crs;
  if (!problem->Evaluate(ceres::Problem::EvaluateOptions(), cost, nullptr, nullptr, &crs))
    throw std::runtime_error("calibrate: ceres could not evaluate the Jacobian at the fit");
  Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
  for (int r = 0; r < crs.num_rows; ++r)
    for (int k = crs.rows[r]; k < crs.rows[r + 1]; ++k) jacobian(r, crs.cols[k]) = crs.values[k];
  return jacobian;
}

}  // namespace

void check_calibration_input(const std::vector<Measurement>& data,
                             const CalibrationOptions& options) {
  if (!(options.reading_sigma > 0) || !std::isfinite(options.reading_sigma))
    throw std::invalid_argument("calibrate: reading_sigma must be positive (m)");
  if (options.loss != Loss::kNone &&
      (!(options.loss_scale > 0) || !std::isfinite(options.loss_scale)))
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

namespace {

LegCalibration calibrate_leg(int leg, const LegVector& nominal,
                             const std::vector<Measurement>& data,
                             const CalibrationOptions& options, ceres::LossFunction* loss) {
  LegCalibration out;
  out.free = free_parameters(options, leg);
  out.free_parameters = static_cast<int>(std::count(out.free.begin(), out.free.end(), true));
  const int poses = static_cast<int>(data.size());
  LegVector p = nominal;
  std::vector<double> scale(poses);
  for (int k = 0; k < poses; ++k) scale[k] = std::sqrt(data[k].weight) / options.reading_sigma;
  Eigen::VectorXd before(poses), after(poses);
  for (int k = 0; k < poses; ++k) before[k] = model_residual(data[k], leg, p);

  out.converged = true;
  out.status = "every parameter held";
  if (out.free_parameters > 0) {
    // A robust fit starts from the least-squares fit.
    std::vector<ceres::LossFunction*> stages = {nullptr};
    if (loss != nullptr) stages.push_back(loss);
    for (ceres::LossFunction* stage : stages) {
      LegProblem lp(leg, data, scale, options, nominal, out.free, stage, p.data());
      const ceres::Solver::Summary summary = solve(&lp.problem, options);
      out.converged = out.converged && summary.termination_type == ceres::CONVERGENCE;
      out.status = summary.message;
      if (stage != stages.back()) continue;
      double cost = 0;
      static_cast<LegUncertainty&>(out) =
          leg_uncertainty(evaluate_jacobian(&lp.problem, &cost), out.free);
      const int dof = lp.residual_rows - out.free_parameters;
      out.variance_factor = dof > 0 ? 2 * cost / dof : std::numeric_limits<double>::infinity();
      for (int j = 0; j < kLegParameters; ++j)
        out.sigma_scaled[j] = out.sigma[j] * std::sqrt(out.variance_factor);
    }
  }

  out.a_base = p.segment<3>(kAx);
  out.b_platform = p.segment<3>(kBx);
  out.offset = p[kOffset];
  out.gain = p[kGain];
  out.robust_weights.assign(poses, 1.0);
  for (int k = 0; k < poses; ++k) {
    after[k] = model_residual(data[k], leg, p);
    if (loss != nullptr) {
      const double e = std::sqrt(data[k].weight) * after[k] / options.reading_sigma;
      double rho[3];
      loss->Evaluate(e * e, rho);
      out.robust_weights[k] = rho[1];
    }
  }
  out.residuals_after.assign(after.data(), after.data() + poses);
  out.rms_before = std::sqrt(before.squaredNorm() / poses);
  out.max_before = before.cwiseAbs().maxCoeff();
  out.rms_after = std::sqrt(after.squaredNorm() / poses);
  out.max_after = after.cwiseAbs().maxCoeff();
  return out;
}

}  // namespace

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

Calibration calibrate(const Geometry<double>& nominal,
                      const std::array<double, kLegs>& nominal_offsets,
                      const std::array<double, kLegs>& nominal_gains,
                      const std::vector<Measurement>& data, const CalibrationOptions& options) {
  check_calibration_input(data, options);
  const std::unique_ptr<ceres::LossFunction> loss = make_loss(options);
  Calibration out;
  out.geometry = nominal;
  for (int i = 0; i < kLegs; ++i) {
    LegVector p;
    p << nominal.a_base[i], nominal.b_platform[i], nominal_offsets[i], nominal_gains[i];
    out.legs[i] = calibrate_leg(i, p, data, options, loss.get());
    out.geometry.a_base[i] = out.legs[i].a_base;
    out.geometry.b_platform[i] = out.legs[i].b_platform;
    out.offsets[i] = out.legs[i].offset;
    out.gains[i] = out.legs[i].gain;
  }
  return out;
}

}  // namespace hexapod
