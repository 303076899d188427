// SPDX-License-Identifier: MIT
#include "dgap/mpc/mpc_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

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

double ValidatedRadius(double r_infl) {
  if (!(std::isfinite(r_infl) && r_infl >= 0.0)) {
    throw std::invalid_argument("MpcSolver: the inflated radius must be >= 0 and finite (got " +
                                std::to_string(r_infl) + ")");
  }
  return r_infl;
}

}  // namespace

IpoptQpSettings IpoptQpSettingsOf(const MpcConfig& config) {
  IpoptQpSettings s;
  s.tol = config.tol;
  s.max_iter = config.max_iter;
  s.max_cpu_time = config.max_cpu_time;
  // Small: the shifted solution is already near-central. 1e-5 rather than smaller: fewer
  // iterations on the bench replay (4.16 vs 4.43 at 1e-6; 1e-7 and 1e-4 both need more).
  s.warm_mu_init = 1e-5;
  // MUMPS dominates the solve (≈ 85 % of instructions), at a near-fixed cost per call: one
  // back-solve costs a third of a factorisation on this 300-row KKT system. By default
  // Ipopt always does one refinement solve per step; with 0 it still computes the residual
  // and refines only if that is above residual_ratio_max, which a direct solve of this
  // system never is. Same iteration counts on the replay, ≈ 20 % fewer instructions.
  s.min_refinement_steps = 0;
  // The QP's structure is fixed (MpcQp), so Ipopt's problem adapter is kept between solves.
  // warm_start_same_structure would also skip re-reading the sparsity and MUMPS' setup, but
  // saves under 1 % and freezes the NLP scaling at the first solve's.
  s.reoptimize = true;
  return s;
}

MpcSolver::MpcSolver(const MpcConfig& config, double r_infl)
    : config_(Validated(config)),
      qp_(config_, ValidatedRadius(r_infl)),
      active_set_(&qp_, config_.active_set_changes),
      backend_(std::make_unique<IpoptQpBackend>(IpoptQpSettingsOf(config_), qp_.Condensable())),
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
  // Never throws: IpoptSolver turns an exception inside Ipopt or MUMPS into kFailed.
  const SolveOutcome outcome = backend_->Solve(start_, warm, &solution_);
  result_.iterations = outcome.iterations;
  return outcome.status;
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
