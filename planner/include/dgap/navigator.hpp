// SPDX-License-Identifier: MIT
#pragma once

// The dynamic gap controller: the paper's whole pipeline behind the Controller interface.
// OnScan feeds the planner's perception, Plan runs one planning cycle and keeps the followed
// trajectory and its gap in the world frame, Control tracks it with the MPC and passes every
// command through the projection operator. The world frame W serves as the planner's odometry
// frame O. MPC and filter work in F: robot-centred, world-aligned axes (the robot's velocity
// limits are per world axis). After construction, no call allocates on the heap.

#include <yaml-cpp/yaml.h>

#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dgap/config.hpp"
#include "dgap/mpc/mpc_config.hpp"
#include "dgap/mpc/mpc_solver.hpp"
#include "dgap/planner.hpp"
#include "dgap/projection_operator.hpp"
#include "dgap/tools/controller.hpp"

namespace dgap::tools {

/// Everything the dynamic gap controller needs, one section per module.
struct DgapControllerConfig {
  PlannerConfig planner;
  mpc::MpcConfig mpc;
  ProjectionConfig projection;
  /// Control period assumed before two Control calls have been seen; afterwards the measured
  /// period is used (the episode runner owns the rate) [s].
  double control_period{0.1};
  /// The MPC is solved on every mpc_every-th control step; in between, the command follows
  /// the last solution's first stage, v_0 + a_0·t (its stage is 0.5 s long), and the safety
  /// filter still runs on every step with the latest scan [-]. Must be ≥ 1. 1 (the MPC and the
  /// filter at the control rate, as the paper's pipeline) is the default; 2 measured the same
  /// success over the 75 committed scenarios at ≈ 30 % less wall time (README, Tuning).
  int mpc_every{1};
  /// Final approach: when the planner would stand still (or has no trajectory) but the goal is
  /// at most this far and in clear line of sight in the scan (a corridor r_infl wide), track a
  /// straight line to it instead. The planner only offers go-to-goal inside a gap, and with
  /// walls within laser range behind the goal no gap contains it; 0 disables [m].
  double goal_approach_range{3.0};
  /// Scan points kept per scan (buffer capacity); extra returns are dropped [-].
  int max_scan_points{2048};
  /// Control and solve-time samples kept for the episode statistics (buffer capacity) [-].
  int max_timing_samples{1 << 15};
};

/// Every violated constraint of every section (empty if valid).
std::vector<std::string> Validate(const DgapControllerConfig& config);

/// The defaults, adapted to the simulated robot (radius, speed and acceleration limits).
DgapControllerConfig DefaultDgapConfig(const sim::SimConfig& sim_config);

/// Applies the scenario's `planner:` overrides, a mapping with the optional sections `dgap`
/// (PlannerConfig, nested by section), `mpc`, `projection` and `controller`. Unknown keys and
/// wrong types inside them are errors; other top-level sections are left to other planners. @throws
/// sim::InputError naming file, line and key.
void ApplyOverrides(const YAML::Node& overrides, const std::string& file,
                    DgapControllerConfig* config);

/// The effective configuration, as written into the episode record.
nlohmann::json ToJson(const DgapControllerConfig& config);

class DgapController final : public Controller {
 public:
  /// @throws std::invalid_argument when `config` is invalid (see Validate).
  explicit DgapController(const DgapControllerConfig& config);

  void OnScan(const Observation& obs) override;
  PlanStatus Plan(const Observation& obs) override;
  sim::VelocityCommand Control(const Observation& obs) override;
  void Report(EpisodeResult* result) const override;
  /// "dgap", or "pgap" for the potential gap baseline (planner.gap_model == kStatic).
  std::string_view name() const override;
  const dgap::PlanResult* last_plan() const override { return last_plan_; }
  std::span<const Eigen::Vector2d> mpc_prediction_W() const override { return prediction_W_; }

  /// How the last command was made.
  enum class CommandSource { kNone, kMpc, kMpcFallback, kRepulsion };
  CommandSource last_source() const { return last_source_; }
  /// Counts of Plan results by dgap::PlanStatus value.
  static constexpr int kNumPlanStatus = 7;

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
  bool GoalInSight(const Observation& obs) const;
  void FillGoalApproach(const Observation& obs);
  Eigen::Vector2d TrackTrajectory(const Observation& obs, double dt_control);
  /// The command at `time` from the last solve (its first stage), or its braking fallback.
  Eigen::Vector2d HeldCommand(double time, double dt_control) const;

  DgapControllerConfig config_;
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

  std::vector<TrajectoryPose> trajectory_W_;  // followed trajectory, absolute times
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

  // Episode statistics.
  std::array<int, mpc::kNumMpcStatus> mpc_status_counts_{};
  std::array<int, kNumPlanStatus> plan_status_counts_{};
  int filter_active_{0};
  int filter_clipped_{0};
  int filter_moving_active_{0};
  int filter_escape_active_{0};
  int repulsion_commands_{0};
  int held_commands_{0};      // commands from the last MPC solution between solves
  int active_set_solves_{0};  // MPC solves settled by the exact active-set shortcut
  int nonfinite_commands_{0};
  int scans_rejected_{0};
  int goal_approaches_{0};
  std::vector<double> mpc_times_;
  std::vector<double> perception_times_;
};

}  // namespace dgap::tools
