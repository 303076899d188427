// SPDX-License-Identifier: MIT
#include "dgap/mpc/mpc_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <stdexcept>

#include "../ipopt_solver.hpp"
#include "dgap/mpc/ipopt_qp_backend.hpp"

namespace dgap::mpc {
namespace {

// dst[k] = src at fractional block index k + shift (linear interpolation, clamped at the
// last block), for `count` blocks of `block` doubles each.
void ShiftBlocks(const double* src, double* dst, int count, int block, double shift) {
  for (int k = 0; k < count; ++k) {
    const double pos = k + shift;
    const int i = std::min(static_cast<int>(pos), count - 1);
    const int i1 = std::min(i + 1, count - 1);
    const double f = std::clamp(pos - i, 0.0, 1.0);
    for (int c = 0; c < block; ++c) {
      dst[k * block + c] = (1.0 - f) * src[i * block + c] + f * src[i1 * block + c];
    }
  }
}

Eigen::Vector2d ClipBox(const Eigen::Vector2d& v, double limit) {
  return v.cwiseMax(-limit).cwiseMin(limit);
}

const MpcConfig& Validated(const MpcConfig& config) {
  ThrowIfInvalid("MPC", Validate(config));
  return config;
}

}  // namespace

MpcSolver::MpcSolver(const MpcConfig& config)
    : config_(Validated(config)),
      qp_(config_),
      active_set_(&qp_, config_.active_set_changes),
      backend_(std::make_unique<IpoptQpBackend>(config_, &qp_)),
      model_(config_.dt) {
  const int n = config_.horizon_steps;
  start_.Resize(qp_.num_variables(), qp_.num_constraints());
  solution_.Resize(qp_.num_variables(), qp_.num_constraints());
  p_des_.assign(n, Eigen::Vector2d::Zero());
  result_.states.assign(n + 1, State::Zero());
  result_.inputs.assign(n, Input::Zero());
}

MpcSolver::~MpcSolver() = default;

void MpcSolver::Reset() noexcept {
  have_previous_ = false;
  active_set_.ClearWorkingSet();
}

bool MpcSolver::SetIpoptOption(std::string_view name, std::string_view value) {
  return backend_->SetOption(name, value);
}

bool MpcSolver::InputsAreValid(const MpcInputs& in) const {
  if (!in.x0.allFinite() || !in.v_prev_cmd.allFinite()) return false;
  if (!std::isfinite(in.dt_control) || in.dt_control <= 0.0) return false;
  if (in.p_des.empty()) return false;
  for (const Eigen::Vector2d& p : in.p_des) {
    if (!p.allFinite()) return false;
  }
  if (in.gap && !(in.gap->p_left.allFinite() && in.gap->p_right.allFinite())) return false;
  return true;
}

const MpcResult& MpcSolver::Solve(const MpcInputs& inputs) noexcept {
  const auto t_begin = std::chrono::steady_clock::now();
  result_.iterations = 0;
  result_.objective = 0.0;
  result_.cone_steps = 0;
  result_.barrier_points = 0;
  result_.warm_started = false;
  result_.active_set = false;
  result_.active_set_changes = 0;

  if (!InputsAreValid(inputs)) {
    FillFallback(inputs, MpcStatus::kInvalidInput);
  } else {
    const int n = config_.horizon_steps;
    const int given = static_cast<int>(inputs.p_des.size());
    for (int k = 0; k < n; ++k) p_des_[k] = inputs.p_des[std::min(k, given - 1)];
    qp_.Update(inputs.x0, p_des_, inputs.gap ? &*inputs.gap : nullptr, inputs.obstacles);
    result_.cone_steps = qp_.cone_steps();
    result_.barrier_points = qp_.active_barriers();

    MpcStatus status = MpcStatus::kSolved;
    result_.active_set = config_.active_set_changes > 0 && active_set_.Solve(&solution_);
    result_.active_set_changes = active_set_.changes();
    if (!result_.active_set) {
      // A proved-infeasible QP skips Ipopt, which would only confirm it after its whole
      // iteration budget (909 such calls in the 75 benchmark episodes, 1 converged).
      status = active_set_.proved_infeasible() ? MpcStatus::kInfeasible
                                               : SolveWithIpopt(inputs.x0, inputs.dt_control);
    }
    if (HasSolution(status) && !ExtractSolution(inputs)) status = MpcStatus::kFailed;
    have_previous_ = HasSolution(status);
    if (!have_previous_) {
      active_set_.ClearWorkingSet();
    } else if (!result_.active_set) {
      active_set_.SeedFrom(solution_);  // the next shortcut starts from Ipopt's active set
    }
    if (have_previous_) {
      result_.status = status;
      result_.objective = solution_.objective;
    } else {
      FillFallback(inputs, status);
    }
  }
  result_.solve_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_begin).count();
  return result_;
}

MpcStatus MpcSolver::SolveWithIpopt(const State& x0, double dt_control) {
  const bool warm = have_previous_;
  BuildWarmStart(x0, warm ? dt_control : 0.0);
  if (!warm) {
    start_.z_lower.setZero();
    start_.z_upper.setZero();
    start_.lambda.setZero();
  }
  result_.warm_started = warm;
  QpSolveOutcome outcome;
  try {
    outcome = backend_->Solve(start_, warm, &solution_);
  } catch (const std::exception&) {
    outcome.status = QpSolveStatus::kFailed;  // e.g. bad_alloc inside Ipopt/MUMPS
  }
  result_.iterations = outcome.iterations;
  return detail::ToStatus<MpcStatus>(outcome.status);
}

void MpcSolver::BuildWarmStart(const State& x0, double shift_time) {
  const int n = config_.horizon_steps;
  const double shift = shift_time / config_.dt;
  const int u0 = qp_.InputIndex(0);
  const int x1 = qp_.StateIndex(1);
  if (have_previous_) {
    // Inputs and all multipliers: the previous solution advanced by one control period.
    ShiftBlocks(&solution_.z[u0], &start_.z[u0], n, 2, shift);
    ShiftBlocks(&solution_.z_lower[u0], &start_.z_lower[u0], n, 2, shift);
    ShiftBlocks(&solution_.z_upper[u0], &start_.z_upper[u0], n, 2, shift);
    ShiftBlocks(&solution_.z_lower[x1], &start_.z_lower[x1], n, 4, shift);
    ShiftBlocks(&solution_.z_upper[x1], &start_.z_upper[x1], n, 4, shift);
    ShiftBlocks(&solution_.lambda[qp_.DynamicsRow(0)], &start_.lambda[qp_.DynamicsRow(0)], n, 4,
                shift);
    ShiftBlocks(&solution_.lambda[qp_.ConeRow(1, 0)], &start_.lambda[qp_.ConeRow(1, 0)], n, 2,
                shift);
    for (int j = 0; j < qp_.num_barrier_slots(); ++j) {
      const int row = qp_.BarrierRow(j, 0);
      ShiftBlocks(&solution_.lambda[row], &start_.lambda[row], n, 1, shift);
    }
  } else {
    start_.z.segment(u0, 2 * n).setZero();
  }
  // States: roll the (shifted) inputs out from the measured x_0, so the start satisfies the
  // dynamics exactly whatever the disturbance since the last solve.
  State x = x0;
  for (int k = 0; k < n; ++k) {
    const Input u = start_.z.segment<2>(qp_.InputIndex(k));
    x = model_.Step(x, u);
    start_.z.segment<4>(qp_.StateIndex(k + 1)) = x;
  }
}

bool MpcSolver::ExtractSolution(const MpcInputs& inputs) {
  const int n = config_.horizon_steps;
  if (!solution_.z.allFinite()) return false;
  result_.states[0] = inputs.x0;
  for (int k = 0; k < n; ++k) {
    result_.inputs[k] = solution_.z.segment<2>(qp_.InputIndex(k));
    result_.states[k + 1] = solution_.z.segment<4>(qp_.StateIndex(k + 1));
  }
  const Eigen::Vector2d v_cmd = inputs.x0.tail<2>() + result_.inputs[0] * inputs.dt_control;
  result_.v_cmd = ClipBox(v_cmd, config_.v_max);
  return result_.v_cmd.allFinite() && std::isfinite(solution_.objective);
}

void MpcSolver::FillFallback(const MpcInputs& inputs, MpcStatus status) {
  result_.status = status;
  const double dt_c = (std::isfinite(inputs.dt_control) && inputs.dt_control > 0.0)
                          ? inputs.dt_control
                          : config_.dt;
  Eigen::Vector2d v = inputs.v_prev_cmd.allFinite() ? inputs.v_prev_cmd : Eigen::Vector2d::Zero();
  v = ClipBox(v, config_.v_max);
  const double speed = v.norm();
  const double braked = std::max(0.0, speed - config_.a_max * dt_c);
  result_.v_cmd = speed > 0.0 ? Eigen::Vector2d(v * (braked / speed)) : Eigen::Vector2d::Zero();
  const State x0 = inputs.x0.allFinite() ? inputs.x0 : State::Zero();
  std::fill(result_.states.begin(), result_.states.end(), x0);
  std::fill(result_.inputs.begin(), result_.inputs.end(), Input::Zero());
  result_.objective = 0.0;
}

}  // namespace dgap::mpc
