// plan_calibration and predict_calibration (calibration/plan.hpp): Eigen only, the rows
// written out analytically (tests compare them with the Jacobian ceres evaluates for calibrate).
#include "hexapod/calibration/plan.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "hexapod/core/kinematics.hpp"
#include "hexapod/core/leg_readings.hpp"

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
Eigen::MatrixXd data_rows(const Geometry<double>& g, double offset, int leg,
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
    full << -n, n_platform, -1, -(length - offset);  // the gain as its ratio to the nominal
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

// The per-leg state of the search: the candidates' rows, the prior and the ridge.
struct LegSearch {
  Eigen::MatrixXd rows;        // free x candidates
  Eigen::MatrixXd prior;       // P_i
  double ridge = 0;            // delta_i
  bool exchange_ridge = true;  // whether the exchange keeps the ridge (the greedy start does)

  // M: P + sum of rows.col(c) rows.col(c)^T over `chosen` leaving out chosen[skip] (-1: none),
  // plus delta I when `with_ridge`.
  Eigen::MatrixXd information(const std::vector<int>& chosen, bool with_ridge,
                              int skip = -1) const {
    Eigen::MatrixXd m = prior;
    if (with_ridge) m.diagonal().array() += ridge;
    for (std::size_t k = 0; k < chosen.size(); ++k)
      if (static_cast<int>(k) != skip)
        m.noalias() += rows.col(chosen[k]) * rows.col(chosen[k]).transpose();
    return m;
  }

  // log(1 + j_c^T M^-1 j_c) for every candidate c, and log det M, from the Cholesky factor of M
  // (Z = L^-1 J: d_c = |z_c|^2, no cancellation); every entry -infinity when M is not positive
  // definite.
  Eigen::ArrayXd log_gain(const Eigen::MatrixXd& m, double* log_det) const {
    const Eigen::LLT<Eigen::MatrixXd> llt(m);
    if (llt.info() != Eigen::Success) {
      *log_det = -std::numeric_limits<double>::infinity();
      return Eigen::ArrayXd::Constant(rows.cols(), *log_det);
    }
    const Eigen::MatrixXd z = llt.matrixL().solve(rows);
    *log_det = 2 * llt.matrixLLT().diagonal().array().log().sum();
    return (1 + z.colwise().squaredNorm().array().transpose()).log();
  }
};

}  // namespace

std::vector<Measurement> nominal_measurements(const Geometry<double>& g,
                                              const std::array<double, kLegs>& offsets,
                                              const std::array<double, kLegs>& gains,
                                              const std::vector<Pose<double>>& poses) {
  const LegReadings readings{offsets, gains};
  std::vector<Measurement> data;
  for (const Pose<double>& pose : poses) {
    Measurement m;
    m.base_T_platform = pose;
    m.readings = leg_readings_from_lengths(readings, leg_lengths(g, pose));
    data.push_back(m);
  }
  return data;
}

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
    const Eigen::MatrixXd data =
        data_rows(nominal, nominal_offsets[i], i, poses, model, options.reading_sigma);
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
    s.rows = data_rows(nominal, nominal_offsets[i], i, candidates, model, options.reading_sigma);
    s.ridge = kRidge * s.rows.squaredNorm() / n;
    s.prior = Eigen::MatrixXd(model.prior.asDiagonal());
    // The exchange drops the ridge unless one pose less could leave M singular: near a
    // degeneracy the smallest eigenvalue of M can be as small as the ridge, which would then bias
    // the criterion.
    s.exchange_ridge =
        count <= static_cast<int>(model.columns.size()) && !(model.prior.minCoeff() > 0);
    legs.push_back(std::move(s));
  }

  CalibrationPlan plan;
  std::vector<char> is_chosen(n, 0);
  std::vector<int>& chosen = plan.chosen;
  // Greedy: the largest sum_i log(1 + j^T M_i^-1 j).
  for (int step = 0; step < count; ++step) {
    Eigen::ArrayXd gain = Eigen::ArrayXd::Zero(n);
    for (const LegSearch& s : legs) {
      double log_det = 0;
      gain += s.log_gain(s.information(chosen, true), &log_det);
    }
    int best = -1;
    for (int c = 0; c < n; ++c)
      if (!is_chosen[c] && (best < 0 || gain[c] > gain[best])) best = c;
    chosen.push_back(best);
    is_chosen[best] = 1;
  }
  // Exchange: the best swap while it improves. Swapping chosen k for c gives, per leg,
  // log det(M_k + j_c j_c^T) = log det M_k + log(1 + j_c^T M_k^-1 j_c) with M_k the information
  // without pose k, formed and factorised afresh: the update formula in terms of M alone,
  // (1 + d(c)) (1 - d(k)) + d(k, c)^2, cancels catastrophically when pose k's leverage d(k) is
  // near 1 (few poses more than parameters), and then misses swaps that do improve.
  plan.converged = false;
  while (max_exchanges < 0 || plan.exchanges < max_exchanges) {
    double current = 0;
    for (const LegSearch& s : legs) {
      const Eigen::LLT<Eigen::MatrixXd> llt(s.information(chosen, s.exchange_ridge));
      current += llt.info() == Eigen::Success ? 2 * llt.matrixLLT().diagonal().array().log().sum()
                                              : -std::numeric_limits<double>::infinity();
    }
    double best = current + kPlanImprovement;
    int best_k = -1, best_c = -1;
    for (int k = 0; k < count; ++k) {
      Eigen::ArrayXd swapped = Eigen::ArrayXd::Zero(n);  // sum_i log det after swapping k for c
      for (const LegSearch& s : legs) {
        double log_det = 0;
        swapped += s.log_gain(s.information(chosen, s.exchange_ridge, k), &log_det);
        swapped += log_det;
      }
      for (int c = 0; c < n; ++c) {
        if (is_chosen[c] || !(swapped[c] > best)) continue;
        best = swapped[c];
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
