// SPDX-License-Identifier: MIT
#include "dgap/gap_estimator.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace dgap {

void GapPointEkf::Init(const PlannerConfig::Estimation& c, const Eigen::Vector2d& z_R,
                       const Eigen::Vector2d& v_ego_R) {
  x_ << z_R, -v_ego_R;
  P_.setZero();
  P_.diagonal() << c.initial_position_variance, c.initial_position_variance,
      c.initial_velocity_variance, c.initial_velocity_variance;
}

void GapPointEkf::Predict(const PlannerConfig::Estimation& c, double dt, double omega,
                          const Eigen::Vector2d& a_ego_R) {
  if (!(dt > 0.0)) return;
  const int steps = std::max(1, static_cast<int>(std::ceil(dt / c.max_substep)));
  const double h = dt / steps;
  // Over a sub-step the frame turns by ω·h, so vectors fixed in the world turn by −ω·h in it.
  const Eigen::Matrix2d rot = Eigen::Rotation2Dd(-omega * h).toRotationMatrix();
  Matrix4 phi = Matrix4::Zero();
  phi.topLeftCorner<2, 2>() = rot;
  phi.topRightCorner<2, 2>() = h * rot;
  phi.bottomRightCorner<2, 2>() = rot;
  // Velocity white noise of intensity Q: the discretised covariance is rotation invariant.
  Matrix4 qd = Matrix4::Zero();
  const double q = c.Q;
  qd.topLeftCorner<2, 2>().diagonal().setConstant(q * h * h * h / 3.0);
  qd.topRightCorner<2, 2>().diagonal().setConstant(q * h * h / 2.0);
  qd.bottomLeftCorner<2, 2>().diagonal().setConstant(q * h * h / 2.0);
  qd.bottomRightCorner<2, 2>().diagonal().setConstant(q * h);
  // Input −a_e, integrated with the frame rotation sampled inside the sub-step.
  const Eigen::Vector2d dp =
      -(0.5 * h * h) * (Eigen::Rotation2Dd(-omega * h * 2.0 / 3.0) * a_ego_R);
  const Eigen::Vector2d dv = -h * (Eigen::Rotation2Dd(-omega * h * 0.5) * a_ego_R);
  for (int k = 0; k < steps; ++k) {
    x_ = phi * x_;
    x_.head<2>() += dp;
    x_.tail<2>() += dv;
    P_ = phi * P_ * phi.transpose() + qd;
  }
}

void GapPointEkf::Update(const PlannerConfig::Estimation& c, const Eigen::Vector2d& z_R) {
  // H = [I 0]: S = P_pp + R, K = P[:, p]·S⁻¹. Gain first, then the correction (the original
  // corrected with the previous step's gain).
  const Eigen::Matrix2d s = P_.topLeftCorner<2, 2>() + c.R * Eigen::Matrix2d::Identity();
  const Eigen::Matrix<double, 4, 2> k = P_.leftCols<2>() * s.inverse();
  x_ += k * (z_R - x_.head<2>());
  // Joseph form keeps P symmetric positive definite.
  Matrix4 i_kh = Matrix4::Identity();
  i_kh.leftCols<2>() -= k;
  P_ = i_kh * P_ * i_kh.transpose() + c.R * k * k.transpose();
}

GapEstimator::GapEstimator(const PlannerConfig& config)
    : config_(config.estimation),
      associator_(config.association.assoc_thresh, 2 * config.detection.max_gaps) {
  const auto n = static_cast<std::size_t>(2 * config.detection.max_gaps);
  current_.reserve(n);
  previous_.reserve(n);
  measured_.reserve(n);
  previous_measured_.reserve(n);
  match_.resize(n);
}

void GapEstimator::Reset() {
  current_.clear();
  previous_.clear();
  measured_.clear();
  previous_measured_.clear();
  has_previous_ = false;
}

void GapEstimator::Update(std::span<Gap> gaps, const EgoState& ego, double time) {
  std::swap(current_, previous_);
  std::swap(measured_, previous_measured_);
  current_.clear();
  measured_.clear();
  for (const Gap& g : gaps) {
    measured_.push_back(g.left.p_R);
    measured_.push_back(g.right.p_R);
  }
  const double dt = time - previous_time_;
  const bool continues = has_previous_ && dt >= 0.0 && dt <= config_.max_scan_interval;
  const std::span<int> match(match_.data(), measured_.size());
  const Transform2 X_OC = Transform2::FromPose(ego.p_OR, ego.yaw_OR);
  if (continues) {
    // Previous robot frame → current robot frame through the odometry frame.
    const Transform2 X_OP = Transform2::FromPose(previous_ego_.p_OR, previous_ego_.yaw_OR);
    const Transform2 X_CO = X_OC.Inverse();
    Transform2 X_CP;
    X_CP.rotation = X_CO.rotation * X_OP.rotation;
    X_CP.translation = X_CO * X_OP.translation;
    associator_.Associate(measured_, previous_measured_, X_CP, match);
  } else {
    std::fill(match.begin(), match.end(), -1);
  }
  // Ego inputs over the interval: the mean of its two end samples.
  const double omega = 0.5 * (previous_ego_.yaw_rate + ego.yaw_rate);
  const Eigen::Vector2d accel = 0.5 * (previous_ego_.a_R + ego.a_R);
  for (std::size_t i = 0; i < measured_.size(); ++i) {
    PointModel m;
    const Eigen::Vector2d z_O = X_OC * measured_[i];
    if (match[i] >= 0) {
      m = previous_[static_cast<std::size_t>(match[i])];
      m.ekf.Predict(config_, dt, omega, accel);
      m.ekf.Update(config_, measured_[i]);
      if ((z_O - m.anchor_O).norm() > config_.static_radius) {
        m.anchor_O = z_O;
        m.settled = time;
      }
    } else {
      m.id = next_id_++;
      m.born = time;
      m.ekf.Init(config_, measured_[i], ego.v_R);
      m.anchor_O = z_O;
      m.settled = time;
    }
    current_.push_back(m);
    GapPoint& p = (i % 2 == 0) ? gaps[i / 2].left : gaps[i / 2].right;
    p.model_id = m.id;
    const bool young = time - m.born < config_.young_model_age;
    // A wall corner on a pixel map jumps between cells from scan to scan, which the filter
    // reads as motion; in the odometry frame it stays put.
    const bool still = config_.static_radius > 0.0 && time - m.settled >= config_.static_window;
    p.v_R = young || still ? Eigen::Vector2d::Zero()
                           : Eigen::Vector2d(m.ekf.relative_velocity() + ego.v_R);
  }
  has_previous_ = true;
  previous_time_ = time;
  previous_ego_ = ego;
}

}  // namespace dgap
