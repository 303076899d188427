// SPDX-License-Identifier: MIT
#include "dgap/mpc/mpc_qp.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "dgap/angles.hpp"

namespace dgap::mpc {
namespace {

// Bound that makes an inactive inequality row "0 ≥ −1": trivially true, with the slack
// strictly inside its bound so the interior-point iteration is unaffected.
constexpr double kInactiveLower = -1.0;

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

Eigen::Vector2d Unit(double angle) { return {std::cos(angle), std::sin(angle)}; }

}  // namespace

void QpPoint::Resize(int num_variables, int num_constraints) {
  z = Eigen::VectorXd::Zero(num_variables);
  z_lower = Eigen::VectorXd::Zero(num_variables);
  z_upper = Eigen::VectorXd::Zero(num_variables);
  lambda = Eigen::VectorXd::Zero(num_constraints);
  objective = 0.0;
}

MpcQp::MpcQp(const MpcConfig& config, double r_infl)
    : config_(config),
      n_(config.horizon_steps),
      m_(config.num_barrier_points),
      r_barrier_(r_infl * config.inflation_margin) {
  const int nv = num_variables();
  const int nc = num_constraints();
  const double dt = config_.dt;

  // Hessian: 2R on inputs, 2Q (2Q_f at k = N) on positions, nothing on velocities.
  hess_diag_.assign(nv, 0.0);
  for (int k = 0; k < n_; ++k) {
    hess_diag_[InputIndex(k)] = hess_diag_[InputIndex(k) + 1] = 2.0 * config_.r_acceleration;
  }
  for (int k = 1; k <= n_; ++k) {
    const double w = (k == n_ ? config_.qf_position : config_.q_position);
    hess_diag_[StateIndex(k)] = hess_diag_[StateIndex(k) + 1] = 2.0 * w;
  }
  for (int i = 0; i < nv; ++i) {
    if (hess_diag_[i] != 0.0) hess_index_.push_back(i);
  }
  linear_cost_.assign(nv, 0.0);

  // Dynamics x_{k+1} − A x_k − B u_k = (A x_0 for k = 0, else 0); constant coefficients.
  const int nnz_estimate = 14 * n_ + 4 * n_ + m_ * (4 * n_);
  jac_rows_.reserve(nnz_estimate);
  jac_cols_.reserve(nnz_estimate);
  jac_values_.reserve(nnz_estimate);
  for (int k = 0; k < n_; ++k) {
    const int row = DynamicsRow(k);
    const int next = StateIndex(k + 1);
    const int u = InputIndex(k);
    for (int axis = 0; axis < 2; ++axis) {
      AddJacobianEntry(row + axis, next + axis, 1.0);
      AddJacobianEntry(row + axis, u + axis, -0.5 * dt * dt);
      AddJacobianEntry(row + 2 + axis, next + 2 + axis, 1.0);
      AddJacobianEntry(row + 2 + axis, u + axis, -dt);
      if (k > 0) {
        const int cur = StateIndex(k);
        AddJacobianEntry(row + axis, cur + axis, -1.0);
        AddJacobianEntry(row + axis, cur + 2 + axis, -dt);
        AddJacobianEntry(row + 2 + axis, cur + 2 + axis, -1.0);
      }
    }
  }
  // Cone rows n·v_k ≥ 0: coefficients written by Update.
  cone_nz_.resize(2 * n_);
  for (int k = 1; k <= n_; ++k) {
    for (int side = 0; side < 2; ++side) {
      const int row = ConeRow(k, side);
      cone_nz_[2 * (k - 1) + side] = AddJacobianEntry(row, StateIndex(k) + 2, 0.0);
      AddJacobianEntry(row, StateIndex(k) + 3, 0.0);
    }
  }
  // Barrier rows n·p_{k+1} − (1 − γ) n·p_k ≥ γ (n·o + r) (+ (1 − γ) n·p_0 at k = 0).
  barrier_nz_.resize(m_ * n_);
  for (int j = 0; j < m_; ++j) {
    for (int k = 0; k < n_; ++k) {
      const int row = BarrierRow(j, k);
      barrier_nz_[j * n_ + k] = AddJacobianEntry(row, StateIndex(k + 1), 0.0);
      AddJacobianEntry(row, StateIndex(k + 1) + 1, 0.0);
      if (k > 0) {
        AddJacobianEntry(row, StateIndex(k), 0.0);
        AddJacobianEntry(row, StateIndex(k) + 1, 0.0);
      }
    }
  }

  // Variable bounds: |u| ≤ a_max, |v| ≤ v_max per axis, positions free.
  z_lower_.assign(nv, -kQpInfinity);
  z_upper_.assign(nv, kQpInfinity);
  for (int k = 0; k < n_; ++k) {
    for (int axis = 0; axis < 2; ++axis) {
      z_lower_[InputIndex(k) + axis] = -config_.a_max;
      z_upper_[InputIndex(k) + axis] = config_.a_max;
      z_lower_[StateIndex(k + 1) + 2 + axis] = -config_.v_max;
      z_upper_[StateIndex(k + 1) + 2 + axis] = config_.v_max;
    }
  }
  g_lower_.assign(nc, 0.0);
  g_upper_.assign(nc, 0.0);
  for (int row = 4 * n_; row < nc; ++row) {
    g_lower_[row] = kInactiveLower;
    g_upper_[row] = kQpInfinity;
  }

  barrier_points_.assign(m_, Eigen::Vector2d::Zero());
  barrier_normals_.assign(m_, Eigen::Vector2d::Zero());
  barrier_distance_.assign(m_, 0.0);
  barrier_active_.assign(m_, 0);
}

int MpcQp::AddJacobianEntry(int row, int col, double value) {
  jac_rows_.push_back(row);
  jac_cols_.push_back(col);
  jac_values_.push_back(value);
  return static_cast<int>(jac_values_.size()) - 1;
}

void MpcQp::Update(const State& x0, std::span<const Eigen::Vector2d> p_des, const GapCone* gap,
                   std::span<const Eigen::Vector2d> obstacles) {
  assert(static_cast<int>(p_des.size()) == n_);
  // Tracking cost Σ w_k ‖p_k − d_k‖² = Σ w_k (‖p_k‖² − 2 d_k·p_k + ‖d_k‖²).
  constant_cost_ = 0.0;
  for (int k = 1; k <= n_; ++k) {
    const int i = StateIndex(k);
    const double w = 0.5 * hess_diag_[i];
    linear_cost_[i] = -2.0 * w * p_des[k - 1].x();
    linear_cost_[i + 1] = -2.0 * w * p_des[k - 1].y();
    constant_cost_ += w * p_des[k - 1].squaredNorm();
  }
  // x_1 = A x_0 + B u_0: the known part moves to the bounds of the first dynamics block.
  const Eigen::Vector4d ax0 = DoubleIntegrator(config_.dt).A * x0;
  for (int i = 0; i < 4; ++i) g_lower_[DynamicsRow(0) + i] = g_upper_[DynamicsRow(0) + i] = ax0[i];

  UpdateCone(x0, p_des, gap);
  SelectBarrierPoints(x0.head<2>(), obstacles, p_des);
  UpdateBarriers(x0.head<2>());
}

void MpcQp::UpdateCone(const State& x0, std::span<const Eigen::Vector2d> p_des,
                       const GapCone* gap) {
  cone_steps_ = 0;
  Eigen::Vector2d n_right = Eigen::Vector2d::Zero();
  Eigen::Vector2d n_left = Eigen::Vector2d::Zero();
  const Eigen::Vector2d p0 = x0.head<2>();
  if (gap != nullptr) {
    const Eigen::Vector2d to_right = gap->p_right - p0;
    const Eigen::Vector2d to_left = gap->p_left - p0;
    const Eigen::Vector2d chord = gap->p_left - gap->p_right;
    constexpr double kMinDistance = 1e-6;
    if (to_right.norm() > kMinDistance && to_left.norm() > kMinDistance &&
        Cross(chord, p0 - gap->p_right) > 0.0) {
      const double beta_r = std::atan2(to_right.y(), to_right.x());
      const double beta_l = std::atan2(to_left.y(), to_left.x());
      const double alpha = CcwAngle(beta_r, beta_l);
      if (alpha < kPi) {
        n_right = Unit(beta_r + 0.5 * kPi);
        n_left = Unit(beta_l - 0.5 * kPi);
      } else {
        n_right = n_left = Unit(beta_r + 0.5 * alpha);
      }
      // Velocities v_1..v_{K−1} lead up to the first desired position past the gap line.
      int k_past = n_ + 1;
      for (int k = 1; k <= n_; ++k) {
        if (Cross(chord, p_des[k - 1] - gap->p_right) <= 0.0) {
          k_past = k;
          break;
        }
      }
      cone_steps_ = k_past - 1;
    }
  }
  for (int k = 1; k <= n_; ++k) {
    const bool active = k <= cone_steps_;
    for (int side = 0; side < 2; ++side) {
      const Eigen::Vector2d& n = (side == 0 ? n_right : n_left);
      const int nz = cone_nz_[2 * (k - 1) + side];
      jac_values_[nz] = active ? n.x() : 0.0;
      jac_values_[nz + 1] = active ? n.y() : 0.0;
      g_lower_[ConeRow(k, side)] = active ? 0.0 : kInactiveLower;
    }
  }
}

void MpcQp::SelectBarrierPoints(const Eigen::Vector2d& p0,
                                std::span<const Eigen::Vector2d> obstacles,
                                std::span<const Eigen::Vector2d> p_des) {
  std::fill(barrier_active_.begin(), barrier_active_.end(), 0);
  std::fill(barrier_distance_.begin(), barrier_distance_.end(),
            std::numeric_limits<double>::infinity());
  active_barriers_ = 0;
  if (m_ == 0) return;
  const double sector_width = kTwoPi / m_;
  constexpr double kMinDistance = 1e-6;  // a point at p_0 has no normal
  for (const Eigen::Vector2d& o : obstacles) {
    if (!o.allFinite()) continue;
    const Eigen::Vector2d rel = o - p0;
    const double d = rel.norm();
    if (d > config_.barrier_range || d < kMinDistance) continue;
    const double bearing = std::atan2(rel.y(), rel.x()) + kPi;  // [0, 2π]
    const int sector = std::min(m_ - 1, static_cast<int>(bearing / sector_width));
    if (d < barrier_distance_[sector]) {
      barrier_distance_[sector] = d;
      barrier_points_[sector] = o;
      barrier_active_[sector] = 1;
    }
  }
  for (int j = 0; j < m_; ++j) {
    if (barrier_active_[j] == 0) continue;
    barrier_normals_[j] = BarrierNormal(p0, barrier_points_[j], barrier_distance_[j], p_des);
    ++active_barriers_;
  }
}

Eigen::Vector2d MpcQp::BarrierNormal(const Eigen::Vector2d& p0, const Eigen::Vector2d& o, double d0,
                                     std::span<const Eigen::Vector2d> p_des) const {
  const double r = r_barrier_;
  const Eigen::Vector2d radial = (p0 - o) / d0;
  if (d0 <= r) return radial;  // p_0 inside the margin: no tangent contains it
  // Tangents with h(p_0) > 0 turn less than acos(r/d_0) from the radial direction; sampled
  // at kSamples − 1 interior offsets, tried from the radial one outward.
  constexpr int kSamples = 32;
  const double alpha = std::acos(r / d0);
  Eigen::Vector2d best = radial;
  double best_margin = -std::numeric_limits<double>::infinity();
  for (int step = 0; step < kSamples - 1; ++step) {
    const int i = kSamples / 2 + (step % 2 == 0 ? step / 2 : -(step + 1) / 2);
    const double offset = alpha * (2.0 * i / kSamples - 1.0);
    const double c = std::cos(offset), s = std::sin(offset);
    const Eigen::Vector2d n(c * radial.x() - s * radial.y(), s * radial.x() + c * radial.y());
    double margin = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector2d& d : p_des) margin = std::min(margin, n.dot(d - o) - r);
    if (margin >= 0.0) return n;
    if (margin > best_margin) {
      best_margin = margin;
      best = n;
    }
  }
  return best;
}

void MpcQp::UpdateBarriers(const Eigen::Vector2d& p0) {
  const double gamma = config_.barrier_gamma;
  for (int j = 0; j < m_; ++j) {
    const bool active = barrier_active_[j] != 0;
    const Eigen::Vector2d n = active ? barrier_normals_[j] : Eigen::Vector2d::Zero();
    const double offset = active ? n.dot(barrier_points_[j]) + r_barrier_ : 0.0;
    for (int k = 0; k < n_; ++k) {
      const int nz = barrier_nz_[j * n_ + k];
      jac_values_[nz] = n.x();
      jac_values_[nz + 1] = n.y();
      if (k > 0) {
        jac_values_[nz + 2] = -(1.0 - gamma) * n.x();
        jac_values_[nz + 3] = -(1.0 - gamma) * n.y();
      }
      double lower = gamma * offset;
      if (k == 0) lower += (1.0 - gamma) * n.dot(p0);
      g_lower_[BarrierRow(j, k)] = active ? lower : kInactiveLower;
    }
  }
}

CondensableQp MpcQp::Condensable() const {
  return {.num_inputs = 2 * n_,
          .num_states = 4 * n_,
          .num_constraints = num_constraints(),
          .hess_diag = hess_diag_,
          .hess_index = hess_index_,
          .linear = linear_cost_,
          .constant = &constant_cost_,
          .jac_rows = jac_rows_,
          .jac_cols = jac_cols_,
          .jac_values = jac_values_,
          .z_lower = z_lower_,
          .z_upper = z_upper_,
          .g_lower = g_lower_,
          .g_upper = g_upper_};
}

}  // namespace dgap::mpc
