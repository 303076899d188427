// SPDX-License-Identifier: MIT
#pragma once

// Tracking MPC of spec §6: a convex QP over a double-integrator horizon, solved with Ipopt,
// warm-started from the shifted previous solution. Every position (state, desired path, gap
// points, scan points) is in one caller-chosen frame F: the robot frame (p_0 = 0) or an
// odometry frame; only x_0 says where the robot is. Not thread-safe, and no two solvers may
// solve concurrently in one process: MUMPS inside Debian's Ipopt 3.11 has global state.

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "dgap/mpc/active_set_qp.hpp"
#include "dgap/mpc/double_integrator.hpp"
#include "dgap/mpc/mpc_config.hpp"
#include "dgap/mpc/mpc_qp.hpp"
#include "dgap/solve_status.hpp"

namespace dgap::mpc {

/// Outcome of one solve: the planners' one status enum (dgap/solve_status.hpp). Only
/// kSolved and kAcceptable carry a solution; every other value means the command is the
/// braking fallback.
using MpcStatus = SolveStatus;

/// Number of MpcStatus values, for per-status counters.
inline constexpr int kNumMpcStatus = kNumSolveStatus;

using dgap::HasSolution;
using dgap::ToString;

/// One solve's inputs. Spans must stay valid during Solve only.
struct MpcInputs {
  /// Measured state x_0 = [p, v] in frame F [m, m/s].
  State x0{State::Zero()};
  /// Desired positions p_1^des..p_N^des in F, spaced by `dt` [m]. If fewer than N are given,
  /// the last one is held; at least one is required.
  std::span<const Eigen::Vector2d> p_des;
  /// The selected gap, if any: adds the velocity cone (see GapCone).
  std::optional<GapCone> gap;
  /// Scan points (obstacle points) in F [m]. Non-finite points are skipped.
  std::span<const Eigen::Vector2d> obstacles;
  /// Command sent at the previous control step, braked along on failure [m/s].
  Eigen::Vector2d v_prev_cmd{Eigen::Vector2d::Zero()};
  /// Control period Δt: the command is v_0 + a_0·Δt, and the next solve's warm start is the
  /// current solution shifted by Δt [s]. Must be > 0.
  double dt_control{0.1};
};

/// One solve's outputs. All numbers are finite, whatever the status.
struct MpcResult {
  MpcStatus status{MpcStatus::kFailed};
  /// Velocity command in F for the next control period [m/s]: v_0 + a_0·Δt when solved,
  /// otherwise the previous command braked by a_max·Δt toward zero.
  Eigen::Vector2d v_cmd{Eigen::Vector2d::Zero()};
  /// Predicted states x_0..x_N (N + 1 entries) when solved; x_0 repeated otherwise.
  std::vector<State> states;
  /// Planned inputs u_0..u_{N−1} (N entries) when solved; zero otherwise [m/s²].
  std::vector<Input> inputs;
  /// Ipopt iterations of this solve (0 when not called, e.g. solved by the shortcut) [-].
  int iterations{0};
  /// Wall-clock time of the whole Solve call, for metrics only [s].
  double solve_time{0.0};
  /// Objective value when solved [-].
  double objective{0.0};
  /// Steps of the horizon that carried the gap-cone constraint [-].
  int cone_steps{0};
  /// Scan points that got barrier half-planes [-].
  int barrier_points{0};
  /// Whether Ipopt started from the shifted previous solution.
  bool warm_started{false};
  /// Whether the exact active-set shortcut solved the QP (Ipopt was not called).
  bool active_set{false};
  /// Working-set changes the shortcut made, whether or not it succeeded [-].
  int active_set_changes{0};
};

class IpoptQpBackend;
struct IpoptQpSettings;

/// The tracking MPC's Ipopt settings: tolerance and budgets from `config`, the warm start,
/// refinement and problem-adapter choices measured with bench/mpc_bench.cpp.
IpoptQpSettings IpoptQpSettingsOf(const MpcConfig& config);

/// Receding-horizon tracking MPC. Construct once per process; call Solve every control step.
class MpcSolver final {
 public:
  /// `r_infl`: the robot's inflated radius [m] (MpcQp). @throws std::invalid_argument listing
  /// every violation of Validate(config), or for an r_infl that is negative or not finite.
  MpcSolver(const MpcConfig& config, double r_infl);
  ~MpcSolver();
  MpcSolver(const MpcSolver&) = delete;
  MpcSolver& operator=(const MpcSolver&) = delete;

  /// Solves one MPC problem. Never throws; returns a reference to a result owned by the
  /// solver, valid until the next Solve. Cost: usually a few dense solves of the condensed
  /// 2N-input QP (ActiveSetQp, no allocation); when its working set does not settle, a few
  /// Ipopt iterations of the (6N)-variable sparse QP (no allocation in the NLP callbacks).
  const MpcResult& Solve(const MpcInputs& inputs) noexcept;

  /// Forgets the warm start: the next solve starts cold (call at episode start).
  void Reset() noexcept;

  /// Overrides one Ipopt option (numeric values are parsed as such), for tuning and
  /// benchmarks. Returns false if Ipopt rejects it.
  bool SetIpoptOption(std::string_view name, std::string_view value);

  const MpcConfig& config() const { return config_; }
  /// The QP of the last solve (structure, bounds, Jacobian), for tests and debugging.
  const MpcQp& qp() const { return qp_; }

 private:
  void FillFallback(const MpcInputs& inputs, MpcStatus status);
  bool InputsAreValid(const MpcInputs& inputs) const;
  /// Warm-starts and runs Ipopt on the current QP; writes solution_ and the iterations.
  MpcStatus SolveWithIpopt(const State& x0, double dt_control);
  void BuildWarmStart(const State& x0, double dt_control);
  bool ExtractSolution(const MpcInputs& inputs);

  MpcConfig config_;
  MpcQp qp_;                                 ///< problem data, rebuilt in place each solve
  ActiveSetQp active_set_;                   ///< exact shortcut tried before Ipopt
  std::unique_ptr<IpoptQpBackend> backend_;  ///< Ipopt application + TNLP, created once
  DoubleIntegrator model_;                   ///< prediction model at `dt`
  QpPoint start_;                            ///< starting point handed to Ipopt
  QpPoint solution_;                         ///< last solution (primal and dual)
  bool have_previous_{false};                ///< solution_ may seed a warm start
  std::vector<Eigen::Vector2d> p_des_;       ///< desired positions padded to N
  MpcResult result_;                         ///< returned by reference from Solve
};

}  // namespace dgap::mpc
