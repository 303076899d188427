// SPDX-License-Identifier: MIT
#pragma once

// Classical baseline: an MPC local planner in the manner of mpc_local_planner (Rösmann et al.,
// rst-tu-dortmund), in two forms (robot_model).
//
// diff_drive: mpc_local_planner's unicycle model, state (x, y, θ), controls (v, ω),
// x_{k+1} = x_k + dt·v_k·cos θ_k, y_{k+1} = y_k + dt·v_k·sin θ_k, θ_{k+1} = θ_k + dt·ω_k (forward
// Euler, its default collocation), with v ∈ [−max_vel_x_backwards, max_vel_x], |ω| ≤
// max_vel_theta, acceleration rows on both controls (acc_lim_x, acc_lim_theta), the same
// obstacle half-planes on the positions, and the quadratic cost of the holonomic form plus
// mpc_local_planner's heading terms (weight_yaw, weight_terminal_yaw toward the path's
// direction; weight_yaw_rate on ω). The dynamics are linearised about the nominal trajectory
// (the shifted previous controls rolled out from the measured state with the exact model) and
// one QP solved per call: a real-time iteration of the sequential QP; the nominal point
// satisfies the linearised dynamics exactly. The active-set solver's constants are rebuilt
// for each call's dynamics (ActiveSetQp::Relinearise, which allocates); Ipopt takes over as in
// the holonomic form. A unicycle cannot back off sideways, so an obstacle half-plane is relaxed
// to what braking straight on allows instead of the holonomic recovery_speed.
//
// holonomic: full discretisation over `grid_size_ref` stages
// of `dt_ref`, single-integrator model p_{k+1} = p_k + dt·v_k (state p, control v: the robot
// takes velocity commands), per-axis speed bounds, per-axis acceleration bounds on successive
// controls (the first one against the measured velocity), and a minimum distance
// robot_radius + min_obstacle_dist to the scan points near each predicted position as
// linearised half-planes (linearised at the previous plan shifted by the time since it was
// computed). Quadratic cost tracking reference positions that advance along the global path
// at `reference_speed`. A strictly convex QP, solved exactly by the project's dual
// active-set method on the condensed QP (mpc::ActiveSetQp, 40 inputs for N = 20) started from
// the previous working set; when that gives up (budget, degenerate working set) Ipopt solves
// the same sparse QP, warm-started from the shifted previous primal-dual point. Every
// position (state, path, scan points) is in one caller-chosen frame; the velocity limits are
// per axis of that frame. Not thread-safe: no two Ipopt solvers may run concurrently in one
// process (MUMPS in Debian's Ipopt 3.11 has global state).

#include <Eigen/Core>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "dgap/baselines/solve_status.hpp"
#include "dgap/look_ahead.hpp"
#include "dgap/violation.hpp"

namespace dgap::mpc {
class IpoptQpBackend;
}  // namespace dgap::mpc

namespace dgap::baselines {

/// MPC local planner parameters (names follow mpc_local_planner where one exists).
struct MpcLocalConfig {
  /// Model: "holonomic" (single integrator, per-axis limits) or "diff_drive"
  /// (mpc_local_planner's unicycle) [-].
  std::string robot_model{"holonomic"};
  /// Number of control stages N (mpc_local_planner `grid_size_ref`, 20) [-].
  int grid_size_ref{20};
  /// Stage duration (mpc_local_planner `dt_ref`, 0.3) [s]. Horizon = N·dt_ref = 6 s.
  double dt_ref{0.3};
  /// Per-axis speed limit |v_x|, |v_y| ≤ max_vel_x [m/s].
  double max_vel_x{1.0};
  /// Per-axis acceleration limit |v_k − v_{k−1}| ≤ acc_lim_x·dt_ref (mpc_local_planner
  /// `acc_lim_x`/`dec_lim_x`, 5.0 as Arena ran it, = the robot's limit) [m/s²].
  double acc_lim_x{5.0};
  /// diff_drive: reverse limit v ≥ −max_vel_x_backwards (mpc_local_planner 0.2; the robot's
  /// −min_speed) [m/s].
  double max_vel_x_backwards{0.2};
  /// diff_drive: yaw-rate limit |ω| (mpc_local_planner 0.3; the robot's max_yaw_rate) [rad/s].
  double max_vel_theta{1.0};
  /// diff_drive: |ω_k − ω_{k−1}| ≤ acc_lim_theta·dt_ref (mpc_local_planner 0.2; the robot's
  /// max_yaw_accel) [rad/s²].
  double acc_lim_theta{5.0};
  /// Robot disc radius [m].
  double robot_radius{0.225};
  /// Required clearance beyond the robot radius: centre distance to every selected scan
  /// point ≥ robot_radius + min_obstacle_dist [m].
  double min_obstacle_dist{0.3};
  /// Scan points farther than this from a predicted position get no constraint at that
  /// stage (mpc_local_planner `obstacle cutoff_dist`, 2.5) [m].
  double obstacle_cutoff_dist{2.5};
  /// Scan points constrained per stage: the nearest ones to the predicted position [-].
  int obstacles_per_stage{4};
  /// Minimum spacing between the points selected for one stage, so that one dense wall does
  /// not take every slot [m].
  double obstacle_spacing{0.3};
  /// When the measured position already violates a half-plane (a pedestrian came close),
  /// the required distance at stage k is relaxed to the current one plus
  /// k·dt_ref·recovery_speed, so the QP stays feasible while the robot backs off. holonomic
  /// only: a unicycle's rows are relaxed to what braking straight on allows [m/s].
  double recovery_speed{0.5};
  /// Speed at which the reference positions advance along the global path [m/s].
  double reference_speed{1.0};
  /// Stage position weight on ‖p_k − p_k^ref‖², k = 1..N−1 (mpc_local_planner Q = 2) [1/m²].
  double weight_position{2.0};
  /// Terminal position weight on ‖p_N − p_N^ref‖² (mpc_local_planner Q_f = 10) [1/m²].
  double weight_terminal{10.0};
  /// Control weight on ‖v_k‖², k = 0..N−1 (mpc_local_planner R = 0.1) [s²/m²].
  double weight_velocity{0.1};
  /// diff_drive: stage heading weight on (θ_k − θ_k^ref)², θ^ref the path's direction at the
  /// reference point (mpc_local_planner Q = 0.25) [1/rad²].
  double weight_yaw{0.25};
  /// diff_drive: terminal heading weight (mpc_local_planner Q_f = 0.5) [1/rad²].
  double weight_terminal_yaw{0.5};
  /// diff_drive: control weight on ω_k² (mpc_local_planner R = 0.05) [s²/rad²].
  double weight_yaw_rate{0.05};
  /// Ipopt convergence tolerance `tol` (mpc_local_planner 1e-4) [-].
  double tol{1e-4};
  /// Ipopt iteration budget per solve (mpc_local_planner 100); the budget that shapes
  /// behaviour: warm solves need a handful of iterations [-].
  int max_iter{100};
  /// Ipopt CPU-time guard per solve [s]. A last resort: if it binds, results depend on
  /// machine load and episodes no longer replay bit for bit.
  double max_cpu_time{0.5};
  /// Working-set changes the exact active-set solver (mpc::ActiveSetQp on the condensed QP)
  /// may make per QP before Ipopt takes that QP over; 0 = Ipopt only [-].
  int active_set_changes{400};
};

/// Calls `visit(key, field)` for every field (one list for YAML, JSON and messages).
template <class Config, class Visitor>
void VisitFields(Config& c, Visitor&& visit) requires
    std::is_same_v<std::remove_const_t<Config>, MpcLocalConfig> {
  visit("robot_model", c.robot_model);
  visit("grid_size_ref", c.grid_size_ref);
  visit("dt_ref", c.dt_ref);
  visit("max_vel_x", c.max_vel_x);
  visit("acc_lim_x", c.acc_lim_x);
  visit("max_vel_x_backwards", c.max_vel_x_backwards);
  visit("max_vel_theta", c.max_vel_theta);
  visit("acc_lim_theta", c.acc_lim_theta);
  visit("robot_radius", c.robot_radius);
  visit("min_obstacle_dist", c.min_obstacle_dist);
  visit("obstacle_cutoff_dist", c.obstacle_cutoff_dist);
  visit("obstacles_per_stage", c.obstacles_per_stage);
  visit("obstacle_spacing", c.obstacle_spacing);
  visit("recovery_speed", c.recovery_speed);
  visit("reference_speed", c.reference_speed);
  visit("weight_position", c.weight_position);
  visit("weight_terminal", c.weight_terminal);
  visit("weight_velocity", c.weight_velocity);
  visit("weight_yaw", c.weight_yaw);
  visit("weight_terminal_yaw", c.weight_terminal_yaw);
  visit("weight_yaw_rate", c.weight_yaw_rate);
  visit("tol", c.tol);
  visit("max_iter", c.max_iter);
  visit("max_cpu_time", c.max_cpu_time);
  visit("active_set_changes", c.active_set_changes);
}

/// Every violated constraint, keys as VisitFields names them (empty if valid), e.g.
/// {"grid_size_ref", "must be in [1, 100]", "0"}.
Violations Validate(const MpcLocalConfig& config);

/// The planner's model, from MpcLocalConfig::robot_model.
enum class MpcRobotModel { kHolonomic, kDiffDrive };
/// @pre Validate(config) is empty.
MpcRobotModel RobotModelOf(const MpcLocalConfig& config);

/// One solve's inputs; spans must stay valid during Solve only.
struct MpcLocalInputs {
  Eigen::Vector2d p{Eigen::Vector2d::Zero()};  ///< measured robot position [m]
  Eigen::Vector2d v{Eigen::Vector2d::Zero()};  ///< measured robot velocity [m/s]
  /// Global path, start to goal, at least one point [m].
  std::span<const Eigen::Vector2d> path;
  /// Obstacle (scan) points [m]; non-finite ones are skipped.
  std::span<const Eigen::Vector2d> obstacles;
  /// Time of this solve, for the warm-start shift (only differences matter) [s].
  double time{0.0};
  double yaw{0.0};       ///< diff_drive: measured heading [rad]
  double yaw_rate{0.0};  ///< diff_drive: measured yaw rate [rad/s]
};

/// One solve's outputs. All numbers finite, whatever the status.
struct MpcLocalResult {
  SolveStatus status{SolveStatus::kFailed};
  /// Planned controls v_0..v_{N−1} when solved; the braking profile otherwise [m/s].
  std::vector<Eigen::Vector2d> velocities;
  /// Predicted positions p_0..p_N (N + 1 entries) [m].
  std::vector<Eigen::Vector2d> positions;
  /// diff_drive: planned controls (v_k, ω_k), k = 0..N−1, when solved; the braking profile
  /// otherwise (empty for the holonomic model).
  std::vector<UnicycleCommand> commands;
  /// diff_drive: predicted headings θ_0..θ_N, unwrapped from the measured one [rad].
  std::vector<double> yaws;
  int iterations{0};            ///< Ipopt iterations of this solve [-]
  int ipopt_solves{0};          ///< QPs handed to Ipopt (the active-set solver gave up) [-]
  int active_set_changes{0};    ///< working-set changes of the active-set solver [-]
  int obstacle_constraints{0};  ///< half-plane rows in use [-]
  bool warm_started{false};     ///< started from the shifted previous solution
  double objective{0.0};        ///< when solved [-]

  /// The command at `elapsed` [s] after the solve: the planned control of that stage.
  Eigen::Vector2d VelocityAt(double elapsed, double dt_ref) const;
  /// diff_drive: the planned (v, ω) of the stage at `elapsed` [s] after the solve.
  UnicycleCommand UnicycleAt(double elapsed, double dt_ref) const;
};

/// Receding-horizon MPC local planner. One per controller; Solve every planning cycle.
class MpcLocalPlanner final {
 public:
  /// @throws std::invalid_argument listing every violation of Validate(config).
  explicit MpcLocalPlanner(const MpcLocalConfig& config);
  ~MpcLocalPlanner();
  MpcLocalPlanner(const MpcLocalPlanner&) = delete;
  MpcLocalPlanner& operator=(const MpcLocalPlanner&) = delete;

  /// Solves one problem. Never throws; the result is owned by the planner and valid until
  /// the next Solve. No heap allocation in this class's code (Ipopt allocates internally).
  const MpcLocalResult& Solve(const MpcLocalInputs& inputs) noexcept;

  /// Forgets the warm start and the path progress (call at episode start).
  void Reset() noexcept;

  /// Overrides one Ipopt option, for tests and benchmarks. False if Ipopt rejects it.
  bool SetIpoptOption(std::string_view name, std::string_view value);

  const MpcLocalConfig& config() const { return config_; }

 private:
  struct Problem;
  struct UnicycleProblem;
  bool InputsAreValid(const MpcLocalInputs& in) const;
  void BuildReference(const MpcLocalInputs& in);
  void BuildStart(const MpcLocalInputs& in, bool warm);
  void BuildObstacleRows(const MpcLocalInputs& in);
  bool ExtractSolution(const MpcLocalInputs& in);
  /// One QP: exact active set first, Ipopt (warm from problem_->start when `warm`) after.
  SolveStatus SolveQp(bool warm);
  void FillFallback(const MpcLocalInputs& in, SolveStatus status);
  /// diff_drive: the whole call on unicycle_.
  const MpcLocalResult& SolveUnicycle(const MpcLocalInputs& in) noexcept;
  void BuildUnicycleReference(const MpcLocalInputs& in);
  void BuildUnicycleStart(const MpcLocalInputs& in, bool warm);
  bool ExtractUnicycleSolution(const MpcLocalInputs& in);
  void FillUnicycleFallback(const MpcLocalInputs& in, SolveStatus status);

  MpcLocalConfig config_;
  std::unique_ptr<Problem> problem_;           ///< holonomic
  std::unique_ptr<UnicycleProblem> unicycle_;  ///< diff_drive
  std::unique_ptr<mpc::IpoptQpBackend> backend_;
  int path_segment_{0};
  bool have_previous_{false};
  double previous_time_{0.0};
  std::vector<Eigen::Vector2d> reference_;  ///< p_1^ref..p_N^ref
  std::vector<Eigen::Vector2d> anchor_;     ///< linearisation points p̄_1..p̄_N
  std::vector<Eigen::Vector2d> selected_;   ///< scratch for SelectNearestPoints
  /// Scan point behind each obstacle row (stage-major, K per stage) at the last call, NaN
  /// for an unused row: a row keeps the point it had, so the warm working set stays valid.
  std::vector<Eigen::Vector2d> slot_points_;
  MpcLocalResult result_;
};

}  // namespace dgap::baselines
