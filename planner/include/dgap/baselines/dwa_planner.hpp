// SPDX-License-Identifier: MIT
#pragma once

// Dynamic Window Approach baseline in the manner of ROS `dwa_local_planner` (peers-notes §3.1),
// for a holonomic disc robot that keeps its yaw fixed. Plain data in, plain data out: no
// simulator, no costmap, no clock.
//
// Frame F: centred on the robot, axes along the velocity command's axes (for the simulator the
// world axes, so the caller rotates the laser returns by the robot's yaw). Everything passed in
// and out is in F except `p_odom`, a fixed-frame position used only to reset the oscillation
// latches.
//
// One Plan call: sample (v_x, v_y) on a grid inside the dynamic window
// [v − acc_lim/controller_frequency, v + acc_lim/controller_frequency] ∩ limits, roll each
// constant velocity out for sim_time (a straight segment, since yaw is fixed and the footprint is
// a disc), reject samples that are too fast, too slow, flip an oscillation latch, end in a cell
// the wavefronts do not reach or bring an obstacle inside the (speed-scaled) footprint, and
// score the rest as
//   path_distance_bias·d(end, local path) + goal_distance_bias·d(end, local goal)
//   + occdist_scale·inflation_cost(clearance).
// The lowest cost wins; ties keep the first sample in lattice order (v_x outer, v_y inner).
//
// Mapping from the ROS planner (costmap cells × resolution are metres here):
//  * path / goal distance: as ROS's MapGrid, a 4-connected wavefront over a rolling local grid
//    (local_costmap_size wide, local_costmap_resolution cells) from the cells of the local path
//    and from the local goal (the path's last point); cells within robot_radius of a scan return
//    block it (costmap "inscribed"). The rollout's end cell gives cells × resolution [m]; an end
//    cell outside the grid, blocked or unreachable rejects the sample.
//  * obstacle cost: the costmap inflation cost of the centre cell, from the distance d between
//    the rollout segment and the nearest scan return: 252·exp(−cost_scaling_factor·(d − r)) for
//    r < d ≤ inflation_radius, 0 beyond (max over the rollout, i.e. at the closest approach).
//    A return within the footprint radius r·scale(|v|) rejects the sample (lethal). The check is
//    continuous along the segment, where ROS samples poses every sim_granularity.
//  * oscillation: ROS latches "positive only" / "negative only" for x when the chosen v_x flips
//    sign, and for y only while |v_x| ≤ min_vel_trans (a forward-driving base). Both axes of this
//    robot are equal, so each axis latches on its own; the latches clear once the robot has moved
//    oscillation_reset_dist from where the last one was set.
//  * not mapped: twirling, goal-front/alignment critics and the stop-and-rotate behaviour;
//    use_dwa = false (always the dynamic window).
//
// A differential-drive robot (max_vel_theta > 0) is sampled as ROS samples one: (v, ω) on a
// vx_samples × vth_samples grid inside [v ± acc_lim_x/f] ∩ [min_vel_x, max_vel_x] and
// [ω ± acc_lim_theta/f] ∩ [−max_vel_theta, max_vel_theta], each rolled out for sim_time as the
// arc from the robot's heading yaw_F (the clearance taken along kArcChords chords of it); a
// sample slower than min_vel_trans is kept only when it turns at min_vel_theta or more (turning
// in place), and the latches are on v and ω.
// After construction no call allocates on the heap.

#include <Eigen/Core>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "dgap/violation.hpp"

namespace dgap::baselines {

struct DwaConfig {
  // Velocity and acceleration limits, per command axis (ROS local_planner_limits).
  double max_vel_x{1.0};                     ///< [m/s]; ROS 0.55 (robot's per-axis limit here)
  double min_vel_x{-1.0};                    ///< [m/s]; ROS 0 (this robot drives backwards as well)
  double max_vel_y{1.0};                     ///< [m/s]; ROS 0.1
  double min_vel_y{-1.0};                    ///< [m/s]; ROS −0.1
  double max_vel_trans{1.4142135623730951};  ///< max |v| [m/s]; ROS 0.55 (√2·axis limit here)
  double min_vel_trans{0.1};  ///< samples slower than this are rejected [m/s]; ROS 0.1
  double acc_lim_x{5.0};      ///< [m/s²]; ROS 2.5 (robot's per-axis limit here)
  double acc_lim_y{5.0};      ///< [m/s²]; ROS 2.5
  /// Planning rate; the dynamic window is acc_lim/controller_frequency wide on each side [Hz].
  /// ROS 20; here the episode's plan rate.
  double controller_frequency{5.0};

  // Forward simulation.
  double sim_time{1.7};           ///< rollout horizon [s]; ROS 1.7
  double sim_granularity{0.025};  ///< pose spacing of the reported best rollout [m]; ROS 0.025
  int vx_samples{10};  ///< samples over the window in x [-]; ROS 3 (y's 10 for both axes here)
  int vy_samples{10};  ///< samples over the window in y [-]; ROS 10
  /// 0: the holonomic robot, (v_x, v_y) sampled in F. > 0: a differential-drive robot, (v, ω)
  /// sampled with |ω| ≤ this [rad/s]; ROS 1.0.
  double max_vel_theta{0.0};
  double min_vel_theta{
      0.4};  ///< diff drive: slowest turn kept below min_vel_trans [rad/s]; ROS 0.4
  double acc_lim_theta{3.2};  ///< diff drive: [rad/s²]; ROS 3.2
  int vth_samples{20};        ///< diff drive: samples over the ω window [-]; ROS 20

  // Scoring.
  double path_distance_bias{0.6};  ///< weight of the endpoint's distance to the path [1/m]
  double goal_distance_bias{0.8};  ///< weight of the endpoint's distance to the local goal [1/m]
  double occdist_scale{0.01};      ///< weight of the obstacle cost (0–252) [-]
  double oscillation_reset_dist{0.05};  ///< travel that clears the oscillation latches [m]
  double scaling_speed{0.25};           ///< footprint scaling starts above this speed [m/s]
  double max_scaling_factor{0.2};  ///< footprint grows by up to this fraction at max_vel_trans [-]

  // Footprint and inflation (costmap_2d inflation layer defaults).
  double robot_radius{0.225};        ///< disc footprint, also the inscribed radius [m]
  double inflation_radius{0.55};     ///< obstacle cost is zero beyond this distance [m]
  double cost_scaling_factor{10.0};  ///< decay of the inflation cost [1/m]

  double xy_goal_tolerance{0.1};  ///< within this distance of the goal: stop [m]

  // Rolling local grid of the path and goal wavefronts (ROS local costmap).
  double local_costmap_size{5.0};         ///< side of the square grid centred on the robot [m]
  double local_costmap_resolution{0.05};  ///< cell side [m]
};

/// Cells per side of the local grid, ⌈size/resolution⌉ [-].
int LocalGridCells(const DwaConfig& config);

/// Calls `visit(key, field)` for every field (one list for YAML, JSON and messages).
template <class Config, class Visitor>
requires std::is_same_v<std::remove_const_t<Config>, DwaConfig>
void VisitFields(Config& c, Visitor&& visit) {
  visit("max_vel_x", c.max_vel_x);
  visit("min_vel_x", c.min_vel_x);
  visit("max_vel_y", c.max_vel_y);
  visit("min_vel_y", c.min_vel_y);
  visit("max_vel_trans", c.max_vel_trans);
  visit("min_vel_trans", c.min_vel_trans);
  visit("acc_lim_x", c.acc_lim_x);
  visit("acc_lim_y", c.acc_lim_y);
  visit("controller_frequency", c.controller_frequency);
  visit("sim_time", c.sim_time);
  visit("sim_granularity", c.sim_granularity);
  visit("vx_samples", c.vx_samples);
  visit("vy_samples", c.vy_samples);
  visit("max_vel_theta", c.max_vel_theta);
  visit("min_vel_theta", c.min_vel_theta);
  visit("acc_lim_theta", c.acc_lim_theta);
  visit("vth_samples", c.vth_samples);
  visit("path_distance_bias", c.path_distance_bias);
  visit("goal_distance_bias", c.goal_distance_bias);
  visit("occdist_scale", c.occdist_scale);
  visit("oscillation_reset_dist", c.oscillation_reset_dist);
  visit("scaling_speed", c.scaling_speed);
  visit("max_scaling_factor", c.max_scaling_factor);
  visit("robot_radius", c.robot_radius);
  visit("inflation_radius", c.inflation_radius);
  visit("cost_scaling_factor", c.cost_scaling_factor);
  visit("xy_goal_tolerance", c.xy_goal_tolerance);
  visit("local_costmap_size", c.local_costmap_size);
  visit("local_costmap_resolution", c.local_costmap_resolution);
}

/// Every violated constraint, keys as VisitFields names them (empty when valid).
Violations Validate(const DwaConfig& config);

/// One planning call's inputs; the spans must stay valid during the call only.
struct DwaInputs {
  Eigen::Vector2d v_F{0.0, 0.0};                 ///< current robot velocity [m/s]
  Eigen::Vector2d p_odom{0.0, 0.0};              ///< robot position in a fixed frame [m]
  std::span<const Eigen::Vector2d> obstacles_F;  ///< scan returns [m]
  /// The local part of the global path, from near the robot forwards, inside the local grid;
  /// its last point is the local goal. May be empty: then `goal_F` is the local goal and the path
  /// cost is zero [m].
  std::span<const Eigen::Vector2d> path_F;
  Eigen::Vector2d goal_F{0.0, 0.0};  ///< final goal [m]
  double yaw_F{0.0};                 ///< diff drive: the robot's heading in F [rad]
  double yaw_rate{0.0};              ///< diff drive: its current yaw rate [rad/s]
};

enum class DwaStatus {
  kOk,                 ///< a valid sample was chosen
  kGoalReached,        ///< within xy_goal_tolerance: zero command
  kNoValidTrajectory,  ///< every sample was rejected: zero command
};
inline constexpr int kNumDwaStatus = 3;
const char* ToString(DwaStatus status);

/// Why samples were rejected, summed over a call.
struct DwaRejections {
  int speed{0};        ///< |v| outside [min_vel_trans, max_vel_trans]
  int oscillation{0};  ///< against a latched direction
  int collision{0};    ///< an obstacle inside the footprint along the rollout
  int unreachable{0};  ///< end cell outside the grid, blocked or cut off from path or goal
};

struct DwaResult {
  DwaStatus status{DwaStatus::kNoValidTrajectory};
  Eigen::Vector2d v_cmd{0.0, 0.0};  ///< velocity command [m/s]; diff drive: v along yaw_F
  double yaw_rate_cmd{0.0};         ///< diff drive: ω of the command, else 0 [rad/s]
  double cost{0.0};                 ///< total cost of the chosen sample [-]
  double path_distance{0.0};        ///< its endpoint's distance to the local path [m]
  double goal_distance{0.0};        ///< its endpoint's distance to the local goal [m]
  double obstacle_cost{0.0};        ///< its inflation cost, 0–252 [-]
  int samples{0};                   ///< samples evaluated [-]
  DwaRejections rejected;
  /// Poses of the chosen rollout at equal time steps over sim_time, from the robot [m]; empty
  /// unless status is kOk.
  std::vector<Eigen::Vector2d> trajectory_F;
};

class DwaPlanner {
 public:
  /// @throws std::invalid_argument when `config` is invalid (see Validate).
  explicit DwaPlanner(const DwaConfig& config);

  /// Chooses the command for the next period. The result stays valid until the next call.
  const DwaResult& Plan(const DwaInputs& inputs);
  /// Clears the oscillation latches (a new episode).
  void Reset();

  const DwaConfig& config() const { return config_; }

 private:
  enum class Direction { kNone, kPositive, kNegative };
  /// Oscillation memory of one command axis.
  struct AxisLatch {
    Direction last{Direction::kNone};  ///< sign of the last chosen command
    Direction only{Direction::kNone};  ///< latched: only this sign is allowed
  };
  struct Score {
    double total, path, goal, obstacle;
  };

  static Direction SignOf(double v);
  /// Records the chosen command on one axis; true when it latched a reversal.
  static bool Latch(double v, AxisLatch* latch);
  static bool Forbidden(double v, const AxisLatch& latch);

  void SampleAxis(double v, double lo_limit, double hi_limit, double acc, int n,
                  std::vector<double>* out) const;
  /// The sample's score, or false when it is rejected (counted in result_.rejected).
  bool ScoreSample(const Eigen::Vector2d& v, const DwaInputs& in, Score* score);
  /// Diff drive: the (v, ω) sample's score, or false when rejected.
  bool ScoreArc(double v, double w, const DwaInputs& in, Score* score);
  /// The cell of a rollout's end, or −1 (counted) when it is outside the grid, blocked or cut
  /// off from the path or the goal.
  int ReachableCell(const Eigen::Vector2d& end);
  /// The score of a rollout ending in `cell` with obstacle clearance `clearance` at speed
  /// `speed`, or false when an obstacle is inside the footprint (shared by both robots).
  bool ScoreAt(int cell, double clearance, double speed, Score* score);
  /// Diff drive: the best (v, ω) sample into result_; false when none is valid.
  bool PlanArcs(const DwaInputs& in);
  void UpdateLatches(const Eigen::Vector2d& v, const Eigen::Vector2d& p_odom);
  void FillTrajectory(const Eigen::Vector2d& v);
  /// Diff drive: the chosen arc's poses.
  void FillArc(double v, double w, double yaw);
  /// Cell index of a point of F, or −1 outside the grid.
  int CellOf(const Eigen::Vector2d& p_F) const;
  /// Cell index of the grid cell nearest to a point of F (inside the grid).
  int ClampedCellOf(const Eigen::Vector2d& p_F) const;
  void BlockObstacles(std::span<const Eigen::Vector2d> obstacles_F);
  /// Wavefront over free cells from the seeded cells of `field` (0 = seed, others unreached).
  void Propagate(std::vector<int>* field);
  void SeedPath(std::span<const Eigen::Vector2d> path_F, std::vector<int>* field) const;

  DwaConfig config_;
  std::vector<double> vx_;  // samples of the current window
  std::vector<double> vy_;
  std::vector<double> vth_;
  int cells_{0};                        // grid cells per side
  std::vector<unsigned char> blocked_;  // 1: within robot_radius of a return
  std::vector<int> path_cells_;         // wavefront distance from the local path [cells]
  std::vector<int> goal_cells_;         // wavefront distance from the local goal [cells]
  std::vector<int> queue_;              // wavefront FIFO
  bool has_path_field_{false};          // some path cell seeded path_cells_ this call
  AxisLatch latch_x_, latch_y_;
  Eigen::Vector2d latch_position_{0.0, 0.0};
  DwaResult result_;
};

}  // namespace dgap::baselines
