#include "hexapod/calibration/target_residuals.hpp"

#include <cmath>

#include "hexapod/calibration/fit.hpp"
#include "hexapod/core/rotation.hpp"

namespace hexapod {
namespace {

// Below this |w| the coefficients of J(w) are their series to th^2 (the next terms, th^4 / 720
// and th^4 / 5040, are below 1e-19).
constexpr double kSeriesAngle = 1e-4;

using Row6 = Eigen::Matrix<double, 1, 6>;
using RowMajor3x6 = Eigen::Matrix<double, 3, 6, Eigen::RowMajor>;
using RowMajor3x3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

Vec3<double> block_translation(const double* block) { return {block[3], block[4], block[5]}; }
Vec3<double> block_turn(const double* block) { return {block[0], block[1], block[2]}; }

}  // namespace

Mat3<double> block_rotation(const double* block, const Mat3<double>& r0) {
  return rotation_from_vector(block_turn(block)) * r0;
}

Mat3<double> rotation_left_jacobian(const Vec3<double>& w) {
  const double angle = w.norm();
  const Mat3<double> k = skew(w);
  double a = 0, b = 0;
  if (angle < kSeriesAngle) {
    a = 0.5 - angle * angle / 24;
    b = 1.0 / 6 - angle * angle / 120;
  } else {
    a = (1 - std::cos(angle)) / (angle * angle);
    b = (angle - std::sin(angle)) / (angle * angle * angle);
  }
  return Mat3<double>::Identity() + a * k + b * k * k;
}

bool LegTerm::evaluate(const double* const* parameters, double* residual,
                       double** jacobians) const {
  const double* frame = parameters[0];
  const double* pose = parameters[1];
  const double* leg = parameters[2];
  const Mat3<double> r_frame = block_rotation(frame, *frame_r0);
  const Mat3<double> r_pose = block_rotation(pose, *pose_r0);
  const Vec3<double> a_base(leg[kAx], leg[kAy], leg[kAz]), b_platform(leg[kBx], leg[kBy], leg[kBz]);
  const Vec3<double> turned_b = r_pose * b_platform;                      // R_k b
  const Vec3<double> joint_tracker = turned_b + block_translation(pose);  // T_k b
  const Vec3<double> turned_joint = r_frame * joint_tracker;              // R_W T_k b
  const Vec3<double> leg_base = turned_joint + block_translation(frame) - a_base;
  const double length = leg_base.norm();
  residual[0] = scale * (length - leg[kOffset] - leg[kGain] * reading);
  if (jacobians == nullptr) return true;
  const Vec3<double> u = leg_base / length;  // the leg's direction, base frame
  const Vec3<double> u_tracker = r_frame.transpose() * u;
  if (jacobians[0] != nullptr) {
    Eigen::Map<Row6> j(jacobians[0]);
    j.head<3>() =
        scale * turned_joint.cross(u).transpose() * rotation_left_jacobian(block_turn(frame));
    j.tail<3>() = scale * u.transpose();
  }
  if (jacobians[1] != nullptr) {
    Eigen::Map<Row6> j(jacobians[1]);
    j.head<3>() =
        scale * turned_b.cross(u_tracker).transpose() * rotation_left_jacobian(block_turn(pose));
    j.tail<3>() = scale * u_tracker.transpose();
  }
  if (jacobians[2] != nullptr) {
    Eigen::Map<Eigen::Matrix<double, 1, kLegParameters>> j(jacobians[2]);
    j.segment<3>(kAx) = -scale * u.transpose();
    j.segment<3>(kBx) = scale * (r_pose.transpose() * u_tracker).transpose();
    j[kOffset] = -scale;
    j[kGain] = -scale * reading;
  }
  return true;
}

bool SurveyedTargetTerm::evaluate(const double* const* parameters, double* residuals,
                                  double** jacobians) const {
  const double* pose = parameters[0];
  const Vec3<double> turned = block_rotation(pose, *pose_r0) * target_platform;
  Eigen::Map<Vec3<double>> out(residuals);
  out = scale * (turned + block_translation(pose) - measured_tracker);
  if (jacobians != nullptr && jacobians[0] != nullptr) {
    Eigen::Map<RowMajor3x6> j(jacobians[0]);
    j.leftCols<3>() = -scale * skew(turned) * rotation_left_jacobian(block_turn(pose));
    j.rightCols<3>() = scale * Mat3<double>::Identity();
  }
  return true;
}

bool EstimatedTargetTerm::evaluate(const double* const* parameters, double* residuals,
                                   double** jacobians) const {
  const double* pose = parameters[0];
  const Vec3<double> target_platform(parameters[1][0], parameters[1][1], parameters[1][2]);
  const Mat3<double> r_pose = block_rotation(pose, *pose_r0);
  const Vec3<double> turned = r_pose * target_platform;
  Eigen::Map<Vec3<double>> out(residuals);
  out = scale * (turned + block_translation(pose) - measured_tracker);
  if (jacobians == nullptr) return true;
  if (jacobians[0] != nullptr) {
    Eigen::Map<RowMajor3x6> j(jacobians[0]);
    j.leftCols<3>() = -scale * skew(turned) * rotation_left_jacobian(block_turn(pose));
    j.rightCols<3>() = scale * Mat3<double>::Identity();
  }
  if (jacobians[1] != nullptr) {
    Eigen::Map<RowMajor3x3> j(jacobians[1]);
    j = scale * r_pose;
  }
  return true;
}

bool BaseTargetTerm::evaluate(const double* const* parameters, double* residuals,
                              double** jacobians) const {
  const double* frame = parameters[0];
  const Mat3<double> r_frame = block_rotation(frame, *frame_r0);
  const Vec3<double> from_origin = target_base - block_translation(frame);  // c - t_W
  Eigen::Map<Vec3<double>> out(residuals);
  out = scale * (r_frame.transpose() * from_origin - measured_tracker);
  if (jacobians != nullptr && jacobians[0] != nullptr) {
    // W^-1 c = R0^T exp(-w) (c - t_W): d/dw = R0^T [exp(-w) (c - t_W)]x J(-w).
    const Vec3<double> w = block_turn(frame);
    const Vec3<double> unturned = rotation_from_vector(Vec3<double>(-w)) * from_origin;
    Eigen::Map<RowMajor3x6> j(jacobians[0]);
    j.leftCols<3>() =
        scale * frame_r0->transpose() * skew(unturned) * rotation_left_jacobian(Vec3<double>(-w));
    j.rightCols<3>() = -scale * r_frame.transpose();
  }
  return true;
}

}  // namespace hexapod
