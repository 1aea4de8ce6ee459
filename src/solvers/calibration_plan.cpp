// plan_calibration and predict_calibration (solvers/calibration_plan.hpp): Eigen only, the rows
// written out analytically (tests compare them with the Jacobian ceres evaluates for calibrate).
#include "solvers/calibration_plan.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/kinematics.hpp"

namespace hexapod {
namespace {

constexpr double kRidge = 1e-9;  // of a candidate's mean information, see the header

struct LegModel {
  std::array<bool, kLegParameters> free;
  std::vector<int> columns;  // the free parameters in order
  Eigen::VectorXd prior;     // diag(1 / sigma_prior^2) over the free columns (0: none)
};

LegModel leg_model(const CalibrationOptions& options, int leg) {
  LegModel m;
  m.free = free_parameters(options, leg);
  for (int j = 0; j < kLegParameters; ++j)
    if (m.free[j]) m.columns.push_back(j);
  m.prior = Eigen::VectorXd::Zero(static_cast<int>(m.columns.size()));
  for (std::size_t c = 0; c < m.columns.size(); ++c) {
    const double sigma = calibration_prior_sigma(options, m.columns[c]);
    if (sigma > 0) m.prior[static_cast<int>(c)] = 1 / (sigma * sigma);
  }
  return m;
}

// Columns: j_ik over the poses (free rows only), see the header.
Eigen::MatrixXd data_rows(const Geometry<double>& g, double offset, double gain, int leg,
                          const std::vector<Pose<double>>& poses, const LegModel& model,
                          double reading_sigma) {
  Eigen::MatrixXd rows(static_cast<int>(model.columns.size()), static_cast<int>(poses.size()));
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const Pose<double>& pose = poses[k];
    const Vec3<double> leg_base = pose * g.b_platform[leg] - g.a_base[leg];
    const double length = leg_base.norm();
    if (!(length > 0) || !std::isfinite(length))
      throw std::invalid_argument("plan-calibration: candidate pose " + std::to_string(k + 1) +
                                  " gives leg " + std::to_string(leg + 1) + " no length");
    const Vec3<double> n = leg_base / length;
    const Vec3<double> n_platform = pose.rotation.transpose() * n;
    Eigen::Matrix<double, kLegParameters, 1> full;
    full << -n, n_platform, -1, -(length - offset) / gain;
    for (std::size_t c = 0; c < model.columns.size(); ++c)
      rows(static_cast<int>(c), static_cast<int>(k)) = full[model.columns[c]] / reading_sigma;
  }
  return rows;
}

// The whitened Jacobian of calibrate at the nominal parameters: data rows, then prior rows.
Eigen::MatrixXd stacked_jacobian(const Eigen::MatrixXd& data, const LegModel& model) {
  std::vector<int> priors;
  for (int c = 0; c < model.prior.size(); ++c)
    if (model.prior[c] > 0) priors.push_back(c);
  Eigen::MatrixXd j =
      Eigen::MatrixXd::Zero(data.cols() + static_cast<int>(priors.size()), data.rows());
  j.topRows(data.cols()) = data.transpose();
  for (std::size_t r = 0; r < priors.size(); ++r)
    j(data.cols() + static_cast<int>(r), priors[r]) = std::sqrt(model.prior[priors[r]]);
  return j;
}

std::vector<Measurement> nominal_measurements(const Geometry<double>& g,
                                              const std::array<double, kLegs>& offsets,
                                              const std::array<double, kLegs>& gains,
                                              const std::vector<Pose<double>>& poses) {
  std::vector<Measurement> data;
  for (const Pose<double>& pose : poses) {
    Measurement m;
    m.base_T_platform = pose;
    const Vec6<double> lengths = leg_lengths(g, pose);
    for (int i = 0; i < kLegs; ++i) m.readings[i] = (lengths[i] - offsets[i]) / gains[i];
    data.push_back(m);
  }
  return data;
}

// The per-leg state of the search: the candidates' rows and the information of the chosen ones.
struct LegSearch {
  Eigen::MatrixXd rows;  // free x candidates
  Eigen::MatrixXd base;  // priors + ridge
  Eigen::MatrixXd inverse;

  void refresh(const std::vector<int>& chosen) {
    Eigen::MatrixXd m = base;
    for (const int c : chosen) m.noalias() += rows.col(c) * rows.col(c).transpose();
    inverse = m.llt().solve(Eigen::MatrixXd::Identity(m.rows(), m.cols()));
  }
};

}  // namespace

std::array<LegUncertainty, kLegs> predict_calibration(
    const Geometry<double>& nominal, const std::array<double, kLegs>& nominal_offsets,
    const std::array<double, kLegs>& nominal_gains, const std::vector<Pose<double>>& poses,
    const CalibrationOptions& options) {
  check_calibration_input(nominal_measurements(nominal, nominal_offsets, nominal_gains, poses),
                          options);
  std::array<LegUncertainty, kLegs> out;
  for (int i = 0; i < kLegs; ++i) {
    const LegModel model = leg_model(options, i);
    if (model.columns.empty()) {
      out[i].free = model.free;
      continue;
    }
    const Eigen::MatrixXd data = data_rows(nominal, nominal_offsets[i], nominal_gains[i], i, poses,
                                           model, options.reading_sigma);
    out[i] = leg_uncertainty(stacked_jacobian(data, model), model.free);
  }
  return out;
}

double log_det_information(const std::array<LegUncertainty, kLegs>& predicted) {
  double sum = 0;
  for (const LegUncertainty& leg : predicted)
    for (int k = 0; k < leg.singular_values.size(); ++k)
      sum += 2 * std::log(leg.singular_values[k]);
  return std::isnan(sum) ? -std::numeric_limits<double>::infinity() : sum;
}

CalibrationPlan plan_calibration(const Geometry<double>& nominal,
                                 const std::array<double, kLegs>& nominal_offsets,
                                 const std::array<double, kLegs>& nominal_gains,
                                 const std::vector<Pose<double>>& candidates, int count,
                                 const CalibrationOptions& options, int max_exchanges) {
  const int n = static_cast<int>(candidates.size());
  if (count > n)
    throw std::invalid_argument("plan-calibration: " + std::to_string(count) +
                                " poses asked for but only " + std::to_string(n) +
                                " candidate poses: sample more candidates or ask for fewer");
  // Checks the options and that count covers every leg's free parameters.
  check_calibration_input(nominal_measurements(nominal, nominal_offsets, nominal_gains,
                                               {candidates.begin(), candidates.begin() + count}),
                          options);
  std::vector<LegSearch> legs;
  for (int i = 0; i < kLegs; ++i) {
    const LegModel model = leg_model(options, i);
    if (model.columns.empty()) continue;
    LegSearch s;
    s.rows = data_rows(nominal, nominal_offsets[i], nominal_gains[i], i, candidates, model,
                       options.reading_sigma);
    const double ridge = kRidge * s.rows.squaredNorm() / n;
    s.base = Eigen::MatrixXd(model.prior.asDiagonal());
    s.base.diagonal().array() += ridge;
    legs.push_back(std::move(s));
  }

  CalibrationPlan plan;
  std::vector<char> is_chosen(n, 0);
  std::vector<int>& chosen = plan.chosen;
  // Greedy: the largest sum_i log(1 + j^T M_i^-1 j).
  for (int step = 0; step < count; ++step) {
    Eigen::ArrayXd gain = Eigen::ArrayXd::Zero(n);
    for (LegSearch& s : legs) {
      s.refresh(chosen);
      const Eigen::MatrixXd w = s.inverse * s.rows;
      gain += (1 + s.rows.cwiseProduct(w).colwise().sum().array().transpose()).log();
    }
    int best = -1;
    for (int c = 0; c < n; ++c)
      if (!is_chosen[c] && (best < 0 || gain[c] > gain[best])) best = c;
    chosen.push_back(best);
    is_chosen[best] = 1;
  }
  // Exchange: the best swap while it improves.
  plan.converged = false;
  while (max_exchanges < 0 || plan.exchanges < max_exchanges) {
    Eigen::ArrayXXd ratio = Eigen::ArrayXXd::Ones(count, n);  // det ratio of swapping (s, c)
    for (LegSearch& s : legs) {
      s.refresh(chosen);
      const Eigen::MatrixXd w = s.inverse * s.rows;
      const Eigen::ArrayXd d = s.rows.cwiseProduct(w).colwise().sum().array().transpose();
      Eigen::MatrixXd cross(count, n);  // d(s, c)
      for (int k = 0; k < count; ++k) cross.row(k) = w.col(chosen[k]).transpose() * s.rows;
      for (int k = 0; k < count; ++k)
        ratio.row(k) *= ((1 + d.transpose()) * (1 - d[chosen[k]]) + cross.row(k).array().square());
    }
    double best = kPlanImprovement;
    int best_k = -1, best_c = -1;
    for (int k = 0; k < count; ++k)
      for (int c = 0; c < n; ++c) {
        if (is_chosen[c] || !(ratio(k, c) > 0)) continue;
        const double change = std::log(ratio(k, c));
        if (change > best) {
          best = change;
          best_k = k;
          best_c = c;
        }
      }
    if (best_k < 0) {
      plan.converged = true;
      break;
    }
    is_chosen[chosen[best_k]] = 0;
    is_chosen[best_c] = 1;
    chosen[best_k] = best_c;
    ++plan.exchanges;
  }
  std::sort(chosen.begin(), chosen.end());
  std::vector<Pose<double>> poses;
  for (const int c : chosen) poses.push_back(candidates[c]);
  plan.predicted = predict_calibration(nominal, nominal_offsets, nominal_gains, poses, options);
  plan.log_det = log_det_information(plan.predicted);
  return plan;
}

}  // namespace hexapod
