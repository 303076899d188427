// SPDX-License-Identifier: MIT
#pragma once

// Classical baseline: a timed-elastic-band (TEB) local planner after Rösmann et al.
// (rst-tu-dortmund/teb_local_planner), for the holonomic robot, one homotopy class.
// The band is a sequence of positions p_0..p_n (p_0 = robot, p_n = the global path's point
// at `max_global_plan_lookahead_dist` ahead) with time intervals ΔT_0..ΔT_{n−1}. Holonomic
// and yaw-free, so poses carry no orientation and there are no kinematic edges.
// Optimisation with Ipopt, mixing hard and soft terms:
//   * hard (linear) per-axis velocity limits |p_{i+1} − p_i| ≤ max_vel_x·ΔT_i;
//   * soft, like the original's g2o edges (weight·error², Gauss-Newton Hessian):
//     time optimality ΔT_i², acceleration beyond acc_lim_x − penalty_epsilon (from the
//     measured velocity at the start, to rest at the final goal), and obstacle distance
//     below robot_radius + min_obstacle_dist + penalty_epsilon to the scan points associated
//     with each pose (the nearest few).
// Each call: update the band (new start, prune passed poses, move the goal), then
// no_outer_iterations × {resize to keep ΔT within dt_ref ± dt_hysteresis, associate
// obstacles, Ipopt solve}. All positions in one caller-chosen frame. Not thread-safe (MUMPS).

#include <Eigen/Core>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "dgap/baselines/solve_status.hpp"

namespace dgap::baselines {

/// TEB parameters (names and, where the robot allows, defaults of teb_local_planner).
struct TebConfig {
  /// Desired time resolution of the band (original 0.3) [s].
  double dt_ref{0.3};
  /// Resizing hysteresis: a ΔT above dt_ref + dt_hysteresis is split, one below
  /// dt_ref − dt_hysteresis merged (original 0.1) [s].
  double dt_hysteresis{0.1};
  /// Fewest band poses, start and goal included (original 3) [-].
  int min_samples{3};
  /// Most band poses (original 500; bounded so buffers are sized once) [-].
  int max_samples{60};
  /// Local goal: the global path point this far ahead of the robot's projection (original
  /// 3.0; here about the laser range, 5 m) [m].
  double max_global_plan_lookahead_dist{5.0};
  /// The band is re-initialised along the global path when the local goal jumps farther
  /// than this between calls (original force_reinit_new_goal_dist 1.0) [m].
  double force_reinit_new_goal_dist{1.0};
  /// Per-axis speed limit, a hard constraint [m/s].
  double max_vel_x{1.0};
  /// Per-axis acceleration limit, a soft penalty (original 0.5 for its robot) [m/s²].
  double acc_lim_x{2.0};
  /// Robot disc radius [m].
  double robot_radius{0.225};
  /// Clearance beyond the robot radius to every obstacle point (original 0.5) [m].
  double min_obstacle_dist{0.3};
  /// Margin added inside the soft bounds: penalties start at limit − epsilon (speed,
  /// acceleration) or distance + epsilon (obstacles) (original 0.1) [m or m/s²].
  double penalty_epsilon{0.1};
  /// Scan points associated with each pose: the nearest ones [-].
  int obstacles_per_pose{4};
  /// Minimum spacing between the points associated with one pose [m].
  double obstacle_spacing{0.3};
  /// Scan points farther than this from a pose are not associated with it [m].
  double obstacle_cutoff_dist{2.0};
  /// Weight of Σ ΔT_i² (original 1) [1/s²].
  double weight_optimaltime{1.0};
  /// Weight of the squared acceleration excess per axis (original 1) [s⁴/m²].
  double weight_acc_lim_x{1.0};
  /// Weight of the squared obstacle-distance shortfall (original 50) [1/m²].
  double weight_obstacle{50.0};
  /// Outer iterations per call: resize, re-associate, solve (original 4; 2 here to stay
  /// within ~10 ms per call, see bench/classic_bench.cpp) [-].
  int no_outer_iterations{2};
  /// Ipopt iterations per outer iteration (original: 5 g2o iterations; 4 here, ~1 ms of
  /// Ipopt each). As in the original the band after this many iterations is used even if
  /// not converged (status kMaxIter); Ipopt's iterates stay feasible for the linear
  /// velocity rows [-].
  int no_inner_iterations{4};
  /// Ipopt convergence tolerance `tol` [-].
  double tol{1e-3};
  /// Ipopt CPU-time guard per solve [s]. A last resort: if it binds, results depend on
  /// machine load and episodes no longer replay bit for bit.
  double max_cpu_time{0.5};
};

/// Calls `visit(key, field)` for every field (one list for YAML, JSON and messages).
template <class Config, class Visitor>
void VisitFields(Config& c,
                 Visitor&& visit) requires std::is_same_v<std::remove_const_t<Config>, TebConfig> {
  visit("dt_ref", c.dt_ref);
  visit("dt_hysteresis", c.dt_hysteresis);
  visit("min_samples", c.min_samples);
  visit("max_samples", c.max_samples);
  visit("max_global_plan_lookahead_dist", c.max_global_plan_lookahead_dist);
  visit("force_reinit_new_goal_dist", c.force_reinit_new_goal_dist);
  visit("max_vel_x", c.max_vel_x);
  visit("acc_lim_x", c.acc_lim_x);
  visit("robot_radius", c.robot_radius);
  visit("min_obstacle_dist", c.min_obstacle_dist);
  visit("penalty_epsilon", c.penalty_epsilon);
  visit("obstacles_per_pose", c.obstacles_per_pose);
  visit("obstacle_spacing", c.obstacle_spacing);
  visit("obstacle_cutoff_dist", c.obstacle_cutoff_dist);
  visit("weight_optimaltime", c.weight_optimaltime);
  visit("weight_acc_lim_x", c.weight_acc_lim_x);
  visit("weight_obstacle", c.weight_obstacle);
  visit("no_outer_iterations", c.no_outer_iterations);
  visit("no_inner_iterations", c.no_inner_iterations);
  visit("tol", c.tol);
  visit("max_cpu_time", c.max_cpu_time);
}

/// Every violated constraint, one message each (empty if valid).
std::vector<std::string> Validate(const TebConfig& config);

/// One call's inputs; spans must stay valid during Plan only.
struct TebInputs {
  Eigen::Vector2d p{Eigen::Vector2d::Zero()};  ///< measured robot position [m]
  Eigen::Vector2d v{Eigen::Vector2d::Zero()};  ///< measured robot velocity [m/s]
  /// Global path, start to goal, at least one point [m].
  std::span<const Eigen::Vector2d> path;
  /// Obstacle (scan) points [m]; non-finite ones are skipped.
  std::span<const Eigen::Vector2d> obstacles;
};

/// One call's outputs. All numbers finite, whatever the status.
struct TebResult {
  /// kSolved when every outer solve converged, kMaxIter when an inner budget was used up
  /// (band still followed, see TebBandUsable), otherwise the failure that caused braking.
  SolveStatus status{SolveStatus::kFailed};
  /// Band positions p_0..p_n (a braking profile on failure) [m].
  std::vector<Eigen::Vector2d> poses;
  /// Band time intervals ΔT_0..ΔT_{n−1} [s].
  std::vector<double> time_diffs;
  int iterations{0};          ///< Ipopt iterations over all outer iterations [-]
  bool reinitialised{false};  ///< the band was rebuilt along the global path in this call
  double objective{0.0};      ///< of the last outer solve [-]

  /// Velocity of the band segment `elapsed` [s] after the call (the first segment at 0),
  /// clipped per axis to `max_vel` [m/s]; zero past the band's end.
  Eigen::Vector2d VelocityAt(double elapsed, double max_vel) const;
};

/// Whether a TEB status leaves a band to follow: converged, or the inner iteration budget
/// used up (the original's fixed-iteration semantics). Every other status brakes.
inline bool TebBandUsable(SolveStatus status) {
  return HasSolution(status) || status == SolveStatus::kMaxIter;
}

class TebIpopt;
struct TebProblem;

/// The TEB planner. One per controller; Plan every planning cycle.
class TebPlanner final {
 public:
  /// @throws std::invalid_argument listing every violation of Validate(config).
  explicit TebPlanner(const TebConfig& config);
  ~TebPlanner();
  TebPlanner(const TebPlanner&) = delete;
  TebPlanner& operator=(const TebPlanner&) = delete;

  /// Updates and optimises the band. Never throws; the result is owned by the planner and
  /// valid until the next Plan.
  const TebResult& Plan(const TebInputs& inputs) noexcept;

  /// Drops the band and the path progress (call at episode start).
  void Reset() noexcept;

  bool SetIpoptOption(std::string_view name, std::string_view value);
  const TebConfig& config() const { return config_; }

 private:
  bool InputsAreValid(const TebInputs& in) const;
  void InitBand(const TebInputs& in, double s_robot, double s_goal);
  void UpdateBand(const TebInputs& in, const Eigen::Vector2d& goal);
  void ResizeBand();
  void FillFallback(const TebInputs& in, SolveStatus status);

  TebConfig config_;
  std::unique_ptr<TebProblem> problem_;
  std::unique_ptr<TebIpopt> backend_;
  bool have_band_{false};
  int path_segment_{0};
  Eigen::Vector2d goal_{Eigen::Vector2d::Zero()};
  TebResult result_;
};

}  // namespace dgap::baselines
