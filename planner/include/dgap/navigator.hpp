// SPDX-License-Identifier: MIT
#pragma once

// The dynamic gap navigator: the paper's whole closed loop in one class, for any host (the
// simulator's episode loop, a ROS node, a script). OnScan feeds the planner's perception and
// keeps the scan's returns in the world frame, Plan runs one planning cycle and keeps the
// followed trajectory and its gap in the world frame, Control tracks it with the MPC (or
// approaches a goal in sight, or repels from the scan when there is no trajectory) and passes
// every command through the projection operator. The world frame W serves as the planner's
// odometry frame O. MPC and filter work in F: robot-centred, world-aligned axes (the robot's
// velocity limits are per world axis). Plain inputs, no simulator types. After construction, no
// call allocates on the heap.
//
// A unicycle (differential drive; dgap.robot.max_vel_theta > 0): the planner still plans for a
// holonomic point from the axle, and Control drives the look-ahead point L at
// l = r_infl = robot_radius·inf_ratio ahead of the axle (look_ahead.hpp). The MPC's double
// integrator is L's model — under feedback linearisation L is exactly holonomic — with state
// (p_L, ṗ_L) and reference the trajectory shifted l along its direction of travel (where L of a
// robot driving along it would be); its barriers and the projection operator keep L away from
// the scan points, the barriers at r + l (the disc about L that holds the body, look_ahead.hpp)
// times mpc.inflation_margin. The filtered velocity of L becomes (v, ω) by feedback
// linearisation, clipped to the unicycle's limits.

#include <array>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "dgap/config.hpp"
#include "dgap/mpc/mpc_config.hpp"
#include "dgap/mpc/mpc_solver.hpp"
#include "dgap/planner.hpp"
#include "dgap/projection_operator.hpp"
#include "dgap/violation.hpp"

namespace dgap {

/// Everything the navigator needs, one section per module; the navigator's own fields are
/// the `controller` section.
struct NavigatorConfig {
  PlannerConfig planner;
  mpc::MpcConfig mpc;
  ProjectionConfig projection;
  /// Laser rate the navigator expects: its host calls OnScan at this rate [Hz].
  double scan_rate{25.0};
  /// Planning rate: the host calls Plan at this rate (the original's controller rate) [Hz].
  double plan_rate{5.0};
  /// Control period: the host calls Control every control_period; it is also the period
  /// assumed before two Control calls have been seen, afterwards the measured one is used [s].
  double control_period{0.1};
  /// The MPC is solved on every mpc_every-th control step; in between, the command follows
  /// the last solution's first stage, v_0 + a_0·t (its stage is 0.5 s long), and the safety
  /// filter still runs on every step with the latest scan [-]. Must be ≥ 1. 1 (the MPC and the
  /// filter at the control rate, as the paper's pipeline) is the default; 2 measured the same
  /// success over the 75 committed scenarios at ≈ 30 % less wall time (README, Tuning).
  int mpc_every{1};
  /// Final approach: when the planner would stand still (or has no trajectory) but the goal is
  /// at most this far and in clear line of sight in the scan (a corridor as wide as the MPC's
  /// barrier radius, mpc.inflation_margin · r_infl, on each side), track a
  /// straight line to it instead. The planner only offers go-to-goal inside a gap, and with
  /// walls within laser range behind the goal no gap contains it; 0 disables [m].
  double goal_approach_range{5.0};
  /// How long the MPC's reference runs on past the followed trajectory's end at the velocity of
  /// its last segment [s]. The original tracks a point ahead at constant speed and never brakes
  /// for a trajectory's end; stopping there (0) makes the 5 s horizon brake for an end the next
  /// plan, 0.2 s later, moves on. Trajectories ending at the goal (go-to-goal, goal approach)
  /// and stand-still are never extended. 1 s: see docs/tuning.md (issue 30).
  double trajectory_extension{1.0};
  /// Recovery from a freeze: when the robot has stayed within recovery_stuck_radius of one
  /// point for recovery_stuck_time (and the goal is not within that radius), it backs out for
  /// recovery_backout_time along the most open direction of the scan at
  /// dgap.trajectory.stall_speed, then plans afresh — the move_base recovery the original left
  /// to move_base_flex. recovery_stuck_time 0 disables [s].
  double recovery_stuck_time{20.0};
  double recovery_stuck_radius{0.5};  ///< [m]
  double recovery_backout_time{3.0};  ///< [s]
  /// Unicycle only (dgap.robot.max_vel_theta > 0): the lowest forward speed command, ≤ 0; 0
  /// never reverses, a look-ahead velocity behind the robot then turns it in place [m/s].
  double min_vel_x{0.0};
  /// Scan points kept per scan (buffer capacity); extra returns are dropped [-].
  int max_scan_points{2048};
  /// Control and solve-time samples kept for the episode statistics (buffer capacity) [-].
  int max_timing_samples{1 << 15};
};

/// Calls `visit(key, field)` for every field of the `controller` section (one list for YAML,
/// JSON and messages). The rates are not keys: the host's schedule is fixed by the defaults.
template <class Config, class Visitor>
requires std::is_same_v<std::remove_const_t<Config>, NavigatorConfig>
void VisitFields(Config& c, Visitor&& visit) {
  visit("control_period", c.control_period);
  visit("mpc_every", c.mpc_every);
  visit("goal_approach_range", c.goal_approach_range);
  visit("trajectory_extension", c.trajectory_extension);
  visit("recovery_stuck_time", c.recovery_stuck_time);
  visit("recovery_stuck_radius", c.recovery_stuck_radius);
  visit("recovery_backout_time", c.recovery_backout_time);
  visit("min_vel_x", c.min_vel_x);
  visit("max_scan_points", c.max_scan_points);
  visit("max_timing_samples", c.max_timing_samples);
}

/// Every violated constraint of every section, each with its key path below the planner
/// overrides ({"projection.r_zero", "must be > r_unity", "-1"}); empty if valid.
Violations Validate(const NavigatorConfig& config);

/// What the navigator observes at one instant. Views only: the caller owns the data.
struct NavigatorInput {
  double time{0.0};                                ///< [s]
  ScanView scan;                                   ///< latest scan, robot frame
  Eigen::Vector2d p_W{0.0, 0.0};                   ///< robot position [m]
  double yaw{0.0};                                 ///< robot heading in W [rad]
  Eigen::Vector2d v_W{0.0, 0.0};                   ///< robot velocity [m/s]
  Eigen::Vector2d a_W{0.0, 0.0};                   ///< robot acceleration [m/s²]
  double yaw_rate{0.0};                            ///< [rad/s]
  std::span<const Eigen::Vector2d> global_path_W;  ///< start to goal [m]
  Eigen::Vector2d goal_W{0.0, 0.0};                ///< [m]
};

/// How a command was made.
enum class CommandSource { kNone, kMpc, kMpcFallback, kRepulsion };

/// The navigator's episode statistics: counts by status and per event, and timing samples.
struct NavigatorStats {
  std::array<int, mpc::kNumMpcStatus> mpc_status{};  ///< MPC solves by mpc::MpcStatus
  std::array<int, kNumPlanStatus> plan_status{};     ///< Plan calls by dgap::PlanStatus
  int filter_active{0};
  int filter_clipped{0};
  int filter_moving_active{0};
  int filter_escape_active{0};
  int repulsion_commands{0};
  int held_commands{0};      ///< commands from the last MPC solution between solves
  int active_set_solves{0};  ///< MPC solves settled by the exact active-set shortcut
  int nonfinite_commands{0};
  int scans_rejected{0};
  int goal_approaches{0};
  int recoveries{0};                     ///< back-outs started by the freeze recovery
  int turn_in_place_commands{0};         ///< unicycle: look-ahead velocity behind, turned in place
  std::vector<double> mpc_times;         ///< wall time per MPC solve [s]
  std::vector<double> perception_times;  ///< wall time per OnScan [s]
};

/// What Plan decided: the planner's status, and whether the navigator approaches the goal.
struct NavigatorPlan {
  PlanStatus status{PlanStatus::kNoScan};
  bool goal_approach{false};  ///< the planner stood still; the goal in sight is approached
};

class Navigator final {
 public:
  /// @throws std::invalid_argument when `config` is invalid (see Validate).
  explicit Navigator(const NavigatorConfig& config);
  Navigator(const Navigator&) = delete;
  Navigator& operator=(const Navigator&) = delete;

  /// Perception, at scan_rate.
  void OnScan(const NavigatorInput& in);
  /// One planning cycle, at plan_rate.
  NavigatorPlan Plan(const NavigatorInput& in);
  /// The velocity command in W [m/s], every control_period. For a unicycle it lies along the
  /// heading (forward speed v times the heading) and yaw_rate_command() holds ω.
  Eigen::Vector2d Control(const NavigatorInput& in);
  /// The yaw rate of the last Control [rad/s]: ω for a unicycle, 0 for a holonomic robot.
  double yaw_rate_command() const { return yaw_rate_cmd_; }
  /// Whether the robot is a unicycle driven through its look-ahead point.
  bool unicycle() const { return config_.planner.robot.max_vel_theta > 0.0; }
  /// The look-ahead distance l = r_infl for a unicycle, 0 for a holonomic robot [m].
  double look_ahead_distance() const;

  const NavigatorConfig& config() const { return config_; }
  const NavigatorStats& stats() const { return stats_; }
  /// The last Plan's result (debug record); null before the first Plan. Valid until the next
  /// OnScan or Plan.
  const PlanResult* last_plan() const { return last_plan_; }
  /// Positions the MPC predicted at its last solve [m]; valid until the next Control.
  std::span<const Eigen::Vector2d> mpc_prediction_W() const { return prediction_W_; }
  /// The MPC's clearance from scan points: mpc.inflation_margin × the planner's inflated
  /// radius (InflatedRadius); for a unicycle × (robot_radius + l), about the look-ahead point [m].
  double mpc_barrier_radius() const { return solver_.qp().barrier_radius(); }
  CommandSource last_source() const { return last_source_; }

 private:
  /// The followed gap, identified by its ends' model ids; ends in W at `time`.
  struct FollowedGap {
    std::int64_t left_id{-1}, right_id{-1};
    bool valid{false};  ///< ends below are current (the gap was found in the last plan)
    Eigen::Vector2d p_left_W{0.0, 0.0}, p_right_W{0.0, 0.0};
    Eigen::Vector2d v_left_W{0.0, 0.0}, v_right_W{0.0, 0.0};
    double time{0.0};
  };

  void TrackGap(const PlanResult& plan);
  Eigen::Vector2d TrajectoryPositionAt(double time) const;
  /// What the controlled point tracks at `time`: the trajectory's position; for a unicycle, its
  /// look-ahead point, l further along the direction of travel (the heading `yaw` when the
  /// trajectory stands still there).
  Eigen::Vector2d ReferenceAt(double time, double yaw) const;
  /// The holonomic pipeline (MPC or repulsion, then the filter) for the controlled point in `in`.
  Eigen::Vector2d ControlPoint(const NavigatorInput& in);
  /// Velocity of the trajectory's last segment; zero when it ends at the goal.
  Eigen::Vector2d TailVelocity(const Eigen::Vector2d& goal_W) const;
  /// Whether the freeze recovery backs out now (starting a back-out when stuck).
  bool Recovering(const NavigatorInput& in);
  /// Picks the back-out line in W: along the scan's most open direction.
  void StartBackOut(const NavigatorInput& in);
  /// The followed trajectory is the back-out line.
  void FillBackOut();
  bool GoalInSight(const NavigatorInput& in) const;
  void FillGoalApproach(const NavigatorInput& in);
  Eigen::Vector2d TrackTrajectory(const NavigatorInput& in, double dt_control);
  /// The command at `time` from the last solve (its first stage), or its braking fallback.
  Eigen::Vector2d HeldCommand(double time, double dt_control) const;

  NavigatorConfig config_;
  Planner planner_;
  mpc::MpcSolver solver_;

  // Last scan: pose it was taken from, and its returns in W.
  Eigen::Vector2d scan_p_W_{0.0, 0.0};
  double scan_yaw_{0.0};
  std::vector<Eigen::Vector2d> points_W_;
  std::vector<Eigen::Vector2d> points_F_;  // the same, relative to the robot now
  double scan_time_{0.0};
  std::vector<MovingReturn> moving_W_;  // its moving returns (positions, velocities) in W
  std::vector<MovingReturn> moving_F_;  // predicted to now, relative to the robot

  std::vector<TrajectoryPose> trajectory_W_;             // followed trajectory, absolute times
  Eigen::Vector2d tail_v_W_{Eigen::Vector2d::Zero()};    // reference velocity past its end
  Eigen::Vector2d anchor_p_W_{Eigen::Vector2d::Zero()};  // freeze recovery: where it stayed
  double anchor_time_{-1.0};                             // ... since then [s]
  double backout_until_{-1.0};                           // back-out ends at [s]
  Eigen::Vector2d backout_start_p_W_{Eigen::Vector2d::Zero()};
  Eigen::Vector2d backout_v_W_{Eigen::Vector2d::Zero()};
  double backout_start_time_{0.0};
  double backout_duration_{0.0};
  FollowedGap gap_;
  const PlanResult* last_plan_{nullptr};  // owned by planner_
  std::vector<Eigen::Vector2d> p_des_F_;
  std::vector<Eigen::Vector2d> prediction_W_;  // MPC positions x_0..x_N of the last solve
  Eigen::Vector2d v_prev_cmd_W_{0.0, 0.0};
  double last_control_time_{-1.0};
  // The last MPC solve: when, its status and first stage (W-aligned), control steps since.
  double solve_time_{0.0};
  bool solve_ok_{false};
  bool have_solve_{false};
  int controls_since_solve_{0};
  Eigen::Vector2d solve_v0_{0.0, 0.0}, solve_a0_{0.0, 0.0}, solve_fallback_{0.0, 0.0};
  CommandSource last_source_{CommandSource::kNone};
  double yaw_rate_cmd_{0.0};
  NavigatorStats stats_;
};

}  // namespace dgap
