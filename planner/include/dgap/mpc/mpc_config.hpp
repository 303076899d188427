// SPDX-License-Identifier: MIT
#pragma once

// Configuration of the tracking MPC (spec §6): a double-integrator QP over a horizon of
// `horizon_steps` steps of `dt`, solved with Ipopt. All quantities SI; limits are per axis
// (box), matching the holonomic robot whose velocity controller clips each axis separately.

#include <string>
#include <type_traits>
#include <vector>

#include "dgap/violation.hpp"

namespace dgap::mpc {

/// Tracking-MPC parameters. Defaults are the values used by the reference runs.
struct MpcConfig {
  /// Horizon length N: number of predicted steps [-]. Must be > 0.
  int horizon_steps{10};
  /// Prediction step of the discretised double integrator [s].
  double dt{0.5};

  /// Stage position weight Q on ‖p_k − p_k^des‖², k = 1..N−1 [1/m²]. Isotropic, so the cost
  /// is the same in any frame the caller chooses.
  double q_position{1.0};
  /// Terminal position weight Q_f on ‖p_N − p_N^des‖² [1/m²].
  double qf_position{5.0};
  /// Input weight R on ‖u_k‖², k = 0..N−1 [s⁴/m²].
  double r_acceleration{0.1};

  /// Speed limit per axis, |v_x|, |v_y| ≤ v_max on predicted states x_1..x_N [m/s].
  double v_max{1.0};
  /// Planning acceleration limit per axis, |a_x|, |a_y| ≤ a_max [m/s²]. Below the robot's
  /// 5 m/s² so that tracking error and the projection operator keep some authority. Also the
  /// deceleration of the braking fallback.
  double a_max{2.0};

  /// Zeroing-barrier rate γ in h_{k+1} ≥ (1 − γ)·h_k, in (0, 1] [-]. γ = 1 is a plain
  /// keep-out constraint; small γ slows approach early.
  double barrier_gamma{0.3};
  /// Number M of scan points that get barrier half-planes: the nearest point in each of M
  /// equal bearing sectors around the robot [-]. Fixes the QP size (M·N rows).
  int num_barrier_points{8};
  /// Scan points farther than this from the robot get no barrier [m].
  double barrier_range{3.0};
  /// Margin of the barriers over the robot's inflated radius r_infl, which the MPC is built
  /// with (the planner's dgap.robot.robot_radius · dgap.robot.inf_ratio): each barrier keeps
  /// inflation_margin · r_infl from its scan point. 1.2 keeps the clearance the MPC was tuned
  /// with (0.27 m for the 0.225 m robot at inf_ratio 1) [-].
  double inflation_margin{1.2};

  /// Working-set changes the exact active-set shortcut may make before the QP goes to Ipopt
  /// (ActiveSetQp: starts from the previous solve's active constraints, accepts only a KKT
  /// point, i.e. the QP's minimiser) [-]. 0 sends every solve to Ipopt.
  int active_set_changes{100};
  /// Ipopt iteration budget per solve [-]. Warm solves need 4–6; infeasible problems hit it.
  int max_iter{40};
  /// Ipopt CPU-time budget per solve [s] (Ipopt 3.11 has no wall-time limit). A last-resort
  /// guard only: a budget that binds makes the result depend on machine load, so episodes
  /// would no longer replay bit for bit. max_iter is the budget that shapes behaviour.
  double max_cpu_time{0.5};
  /// Ipopt convergence tolerance `tol` [-]; also bounds the constraint violation of the
  /// returned trajectory (1e-4 m is far below any geometric margin).
  double tol{1e-4};
};

/// Every violated constraint on `config`, one human-readable message each (empty if valid),
/// e.g. "mpc.horizon_steps must be > 0 (got 0)".
/// Calls `visit(key, field)` for every field (one list for YAML, JSON and messages).
template <class Config, class Visitor>
requires std::is_same_v<std::remove_const_t<Config>, MpcConfig>
void VisitFields(Config& c, Visitor&& visit) {
  visit("horizon_steps", c.horizon_steps);
  visit("dt", c.dt);
  visit("q_position", c.q_position);
  visit("qf_position", c.qf_position);
  visit("r_acceleration", c.r_acceleration);
  visit("v_max", c.v_max);
  visit("a_max", c.a_max);
  visit("barrier_gamma", c.barrier_gamma);
  visit("num_barrier_points", c.num_barrier_points);
  visit("barrier_range", c.barrier_range);
  visit("inflation_margin", c.inflation_margin);
  visit("active_set_changes", c.active_set_changes);
  visit("max_iter", c.max_iter);
  visit("max_cpu_time", c.max_cpu_time);
  visit("tol", c.tol);
}

/// Every violated constraint, keys as VisitFields names them (empty when valid).
Violations Validate(const MpcConfig& config);

}  // namespace dgap::mpc
