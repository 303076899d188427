// SPDX-License-Identifier: MIT
#pragma once

// Classical baseline: a timed-elastic-band (TEB) local planner after Rösmann et al.
// (rst-tu-dortmund/teb_local_planner), with homotopy classes, in two forms (robot_model).
// A band is a sequence of positions p_0..p_n (p_0 = robot, p_n = the global path's point at
// `max_global_plan_lookahead_dist` ahead) with time intervals ΔT_0..ΔT_{n−1}.
// holonomic: yaw-free, so poses carry no orientation and there are no kinematic edges; the
// terms below, on the banded or the Ceres backend.
// diff_drive: poses (x, y, θ) as teb_local_planner's; the band (always on Ceres, automatic
// derivatives, teb_diff_drive.cpp) carries the original's differential-drive edges: the
// non-holonomic kinematics edge (consecutive poses on a common arc, weight_kinematics_nh), the
// forward-drive penalty (weight_kinematics_forward_drive), velocity limits on the signed speed
// v ∈ [−max_vel_x_backwards, max_vel_x] and |ω| ≤ max_vel_theta, accelerations acc_lim_x and
// acc_lim_theta (start from the measured (v, ω), stop at the final goal);
// min_turning_radius 0 (no car-like edge). The command (v, ω) is teb_local_planner's
// extractVelocity of the band segment at that time, saturated to the limits.
// Each band is a sparse nonlinear least-squares problem on Ceres (as the original's g2o
// graph): positions and intervals are parameter blocks (p_0, p_n fixed), every term a residual
// block of weight·penalty² like the original's edges: time optimality ΔT_i, per-axis velocity
// beyond max_vel_x − penalty_epsilon, acceleration beyond acc_lim_x − penalty_epsilon (from the
// measured velocity at the start, to rest at the final goal), and obstacle distance below
// robot_radius + min_obstacle_dist + penalty_epsilon to the scan points associated with each
// pose. Levenberg-Marquardt, no_inner_iterations steps per solve.
// Each call: update the kept bands (new start, prune passed poses, move the goal); sort the
// scan into obstacle clusters; give every band its homotopy class (winding angles about the
// clusters); add the global-path band and, from a sampled roadmap, one band per new class up to
// max_number_classes; optimise each (no_outer_iterations × {resize to keep ΔT within
// dt_ref ± dt_hysteresis, associate obstacles, solve}); select the cheapest with hysteresis.
// All positions in one caller-chosen frame. Deterministic: fixed iteration counts, one thread.

#include <Eigen/Core>
#include <memory>
#include <span>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "dgap/baselines/solve_status.hpp"
#include "dgap/look_ahead.hpp"
#include "dgap/violation.hpp"

namespace dgap::baselines {

/// TEB parameters (names and, where the robot allows, defaults of teb_local_planner).
struct TebConfig {
  /// Kinematics of the band: "holonomic" (positions only, per-axis limits) or "diff_drive"
  /// (poses with heading, teb_local_planner's differential-drive edges). Not a
  /// teb_local_planner parameter: the original is diff-drive unless max_vel_y > 0 [-].
  std::string robot_model{"holonomic"};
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
  /// Per-axis speed limit, a soft penalty as in the original (Arena's rto: 1.0) [m/s].
  double max_vel_x{1.0};
  /// Per-axis acceleration limit, a soft penalty (Arena's rto: 5.0, §5.1); diff_drive: of the
  /// forward speed v [m/s²].
  double acc_lim_x{5.0};
  /// diff_drive: largest reverse speed, v ≥ −max_vel_x_backwards (original 0.2; the robot's
  /// −min_speed) [m/s].
  double max_vel_x_backwards{0.2};
  /// diff_drive: yaw-rate limit |ω| (original 0.3; the robot's max_yaw_rate) [rad/s].
  double max_vel_theta{1.0};
  /// diff_drive: yaw-acceleration limit (original 0.5; the robot's max_yaw_accel) [rad/s²].
  double acc_lim_theta{5.0};
  /// diff_drive: smallest turning radius; 0 (the original's default) is a differential drive
  /// that may turn in place, the only value implemented (no car-like edge) [m].
  double min_turning_radius{0.0};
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
  /// Weight of the squared per-axis speed excess (original 2) [s²/m²].
  double weight_max_vel_x{2.0};
  /// Weight of Σ |p_{i+1} − p_i|² (original 0). Not 0 here: with per-axis speed limits, time
  /// optimality leaves sideways motion free, and the band would zig-zag [1/m²].
  double weight_shortest_path{0.2};
  /// Weight of the squared acceleration excess per axis (original 1) [s⁴/m²].
  double weight_acc_lim_x{1.0};
  /// diff_drive: weight of the squared yaw-rate excess (original 1) [s²].
  double weight_max_vel_theta{1.0};
  /// diff_drive: weight of the squared yaw-acceleration excess (original 1) [s⁴].
  double weight_acc_lim_theta{1.0};
  /// diff_drive: weight of the squared non-holonomic error of each segment,
  /// (cos θ_i + cos θ_{i+1})·Δy − (sin θ_i + sin θ_{i+1})·Δx, zero when both poses lie on a
  /// common arc (original 1000) [1/m²].
  double weight_kinematics_nh{1000.0};
  /// diff_drive: weight of the squared backward motion of each segment, max(0, −Δp·h_i)
  /// (original 1; the robot presets set 1000 when the robot cannot reverse) [1/m²].
  double weight_kinematics_forward_drive{1.0};
  /// Weight of the squared obstacle-distance shortfall (original 50) [1/m²].
  double weight_obstacle{50.0};
  /// A second, weaker margin beyond the robot radius: a pose nearer than this to one of its
  /// associated points pays weight_inflation·(robot_radius + inflation_dist − d)², no
  /// penalty_epsilon (original 0.6; it acts only when above min_obstacle_dist) [m].
  double inflation_dist{0.6};
  /// Weight of that shortfall (original 0.1; 0 turns the term off). Off here: with 0.1 on all
  /// 150 episodes our hospital fell to 13/3/9 (inflation_dist 0.6) and 10/7/8 (0.4) from
  /// 19/3/3 — the margin holds the band out of the doors (README) [1/m²].
  double weight_inflation{0.0};
  /// Outer iteration k solves with weight_obstacle·weight_adapt_factor^k (original 2): the
  /// band is pushed out of obstacles harder after each resize (1 keeps the weight) [-].
  double weight_adapt_factor{2.0};
  /// Outer iterations per call and band: resize, re-associate, solve (original 4) [-].
  int no_outer_iterations{4};
  /// Levenberg-Marquardt iterations per outer iteration (original 5). As in the original the
  /// band after this many iterations is used even if not converged (status kMaxIter). With
  /// no_outer_iterations and max_number_classes this bounds the work of a call [-].
  int no_inner_iterations{5};
  /// Least-squares backend of every band: "banded" (Levenberg-Marquardt on a banded LDLᵀ of
  /// JᵀJ, no allocation per call) or "ceres" (Ceres' LM, sparse normal Cholesky). Not in the
  /// original, which uses g2o [-].
  std::string solver{"banded"};
  /// Explore homotopy classes: several bands, the best one followed (original true). On all
  /// 150 episodes: hospitals 18/3/4 (ours) and 18/6/1 (Arena's) against 18/5/2 and 14/9/2
  /// with one band (README) [-].
  bool enable_homotopy_class_planning{true};
  /// Most bands (classes) per call, the global-path band included (original 5) [-].
  int max_number_classes{4};
  /// A band's cost is multiplied by this while it is the one followed: others must be
  /// cheaper by that margin to take over (original 1.0, i.e. off) [-].
  double selection_cost_hysteresis{0.8};
  /// Factor on the cost of the band seeded from the global path (original 0.95) [-].
  double selection_prefer_initial_plan{0.95};
  /// Factor on the obstacle terms in the selection cost (original 100) [-].
  double selection_obst_cost_scale{100.0};
  /// Selection compares weight_optimaltime × the band's duration instead of Σ ΔT², and
  /// weight_shortest_path × its length instead of Σ |Δp|²: both sums shrink as a band gets
  /// more poses (original false) [-].
  bool selection_alternative_time_cost{true};
  /// Samples of the exploration roadmap (original 15) [-].
  int roadmap_graph_no_samples{15};
  /// Width of the start → goal rectangle the roadmap samples (original 5) [m].
  double roadmap_graph_area_width{5.0};
  /// Length of that rectangle over the start → goal distance (original 1) [-].
  double roadmap_graph_area_length_scale{1.0};
  /// Roadmap edges must point forward: cosine to the start → goal direction above this
  /// (original 0.45) [-].
  double obstacle_heading_threshold{0.45};
  /// Bands taking more than this times the best band's duration are dropped (original 3) [-].
  double max_ratio_detours_duration_best_duration{3.0};
};

/// Calls `visit(key, field)` for every field (one list for YAML, JSON and messages).
template <class Config, class Visitor>
void VisitFields(Config& c,
                 Visitor&& visit) requires std::is_same_v<std::remove_const_t<Config>, TebConfig> {
  visit("robot_model", c.robot_model);
  visit("dt_ref", c.dt_ref);
  visit("dt_hysteresis", c.dt_hysteresis);
  visit("min_samples", c.min_samples);
  visit("max_samples", c.max_samples);
  visit("max_global_plan_lookahead_dist", c.max_global_plan_lookahead_dist);
  visit("force_reinit_new_goal_dist", c.force_reinit_new_goal_dist);
  visit("max_vel_x", c.max_vel_x);
  visit("acc_lim_x", c.acc_lim_x);
  visit("max_vel_x_backwards", c.max_vel_x_backwards);
  visit("max_vel_theta", c.max_vel_theta);
  visit("acc_lim_theta", c.acc_lim_theta);
  visit("min_turning_radius", c.min_turning_radius);
  visit("robot_radius", c.robot_radius);
  visit("min_obstacle_dist", c.min_obstacle_dist);
  visit("penalty_epsilon", c.penalty_epsilon);
  visit("obstacles_per_pose", c.obstacles_per_pose);
  visit("obstacle_spacing", c.obstacle_spacing);
  visit("obstacle_cutoff_dist", c.obstacle_cutoff_dist);
  visit("weight_optimaltime", c.weight_optimaltime);
  visit("weight_max_vel_x", c.weight_max_vel_x);
  visit("weight_shortest_path", c.weight_shortest_path);
  visit("weight_acc_lim_x", c.weight_acc_lim_x);
  visit("weight_max_vel_theta", c.weight_max_vel_theta);
  visit("weight_acc_lim_theta", c.weight_acc_lim_theta);
  visit("weight_kinematics_nh", c.weight_kinematics_nh);
  visit("weight_kinematics_forward_drive", c.weight_kinematics_forward_drive);
  visit("weight_obstacle", c.weight_obstacle);
  visit("inflation_dist", c.inflation_dist);
  visit("weight_inflation", c.weight_inflation);
  visit("weight_adapt_factor", c.weight_adapt_factor);
  visit("no_outer_iterations", c.no_outer_iterations);
  visit("no_inner_iterations", c.no_inner_iterations);
  visit("solver", c.solver);
  visit("enable_homotopy_class_planning", c.enable_homotopy_class_planning);
  visit("max_number_classes", c.max_number_classes);
  visit("selection_cost_hysteresis", c.selection_cost_hysteresis);
  visit("selection_prefer_initial_plan", c.selection_prefer_initial_plan);
  visit("selection_obst_cost_scale", c.selection_obst_cost_scale);
  visit("selection_alternative_time_cost", c.selection_alternative_time_cost);
  visit("roadmap_graph_no_samples", c.roadmap_graph_no_samples);
  visit("roadmap_graph_area_width", c.roadmap_graph_area_width);
  visit("roadmap_graph_area_length_scale", c.roadmap_graph_area_length_scale);
  visit("obstacle_heading_threshold", c.obstacle_heading_threshold);
  visit("max_ratio_detours_duration_best_duration", c.max_ratio_detours_duration_best_duration);
}

/// Every violated constraint, keys as VisitFields names them (empty if valid).
Violations Validate(const TebConfig& config);

/// The band's kinematics, from TebConfig::robot_model.
enum class TebRobotModel { kHolonomic, kDiffDrive };
/// @pre Validate(config) is empty.
TebRobotModel RobotModelOf(const TebConfig& config);

/// One call's inputs; spans must stay valid during Plan only.
struct TebInputs {
  Eigen::Vector2d p{Eigen::Vector2d::Zero()};  ///< measured robot position [m]
  Eigen::Vector2d v{Eigen::Vector2d::Zero()};  ///< measured robot velocity [m/s]
  /// Global path, start to goal, at least one point [m].
  std::span<const Eigen::Vector2d> path;
  /// Obstacle (scan) points [m]; non-finite ones are skipped.
  std::span<const Eigen::Vector2d> obstacles;
  double yaw{0.0};       ///< diff_drive: measured heading [rad]
  double yaw_rate{0.0};  ///< diff_drive: measured yaw rate [rad/s]
};

/// One call's outputs. All numbers finite, whatever the status.
struct TebResult {
  /// Of the selected band: kSolved when every outer solve converged, kMaxIter when an inner
  /// budget was used up (band still followed, see TebBandUsable), otherwise the failure that
  /// caused braking (no band usable).
  SolveStatus status{SolveStatus::kFailed};
  /// Band positions p_0..p_n (a braking profile on failure) [m].
  std::vector<Eigen::Vector2d> poses;
  /// Band time intervals ΔT_0..ΔT_{n−1} [s].
  std::vector<double> time_diffs;
  /// diff_drive: band headings θ_0..θ_n (empty for a holonomic band) [rad].
  std::vector<double> yaws;
  int iterations{0};          ///< solver iterations over all bands and outer iterations [-]
  bool reinitialised{false};  ///< the bands were dropped and rebuilt in this call
  double objective{0.0};      ///< Σ weight·penalty² of the selected band [-]
  int classes{0};             ///< bands (distinct homotopy classes) optimised in this call [-]
  bool switched{false};       ///< the selected band is not the one selected last call

  /// Velocity of the band segment `elapsed` [s] after the call (the first segment at 0),
  /// clipped per axis to `max_vel` [m/s]; zero past the band's end.
  Eigen::Vector2d VelocityAt(double elapsed, double max_vel) const;
  /// diff_drive: (v, ω) of the band segment `elapsed` [s] after the call, as teb_local_planner
  /// extracts it (v = sign(Δp·h_i)·|Δp|/ΔT, ω = wrap(θ_{i+1} − θ_i)/ΔT), clipped to
  /// [−max_vel_x_backwards, max_vel_x] and |ω| ≤ max_vel_theta; zero past the band's end.
  UnicycleCommand UnicycleAt(double elapsed, const TebConfig& config) const;
};

/// Whether a TEB status leaves a band to follow: converged, or the inner iteration budget
/// used up (the original's fixed-iteration semantics). Every other status brakes.
inline bool TebBandUsable(SolveStatus status) {
  return HasSolution(status) || status == SolveStatus::kMaxIter;
}

struct TebBand;
class TebSolver;
class TebRoadmap;
class TebPointGrid;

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

  const TebConfig& config() const { return config_; }

 private:
  bool InputsAreValid(const TebInputs& in) const;
  /// Band `slot` along the global path from the robot to the local goal.
  void InitBandAlongPath(int slot, const TebInputs& in, double s_robot, double s_goal);
  /// Band `slot` along the polyline `polyline_` (robot first, local goal last).
  void InitBandAlongPolyline(int slot);
  void UpdateBand(int slot, const TebInputs& in, const Eigen::Vector2d& goal);
  void ResizeBand(int slot);
  /// no_outer_iterations × {resize, associate, solve}; drops the band if unusable.
  void Optimise(int slot, const TebInputs& in);
  /// Winding angles of band `slot` about the obstacle clusters into its signature.
  void Sign(int slot);
  /// Whether band `slot`'s class equals that of one of the active bands other than it.
  bool ClassTaken(int slot) const;
  int FreeSlot() const;
  void FillFallback(const TebInputs& in, SolveStatus status);
  void FillDiffDriveFallback(const TebInputs& in);
  /// diff_drive: headings and intervals of band `slot` from its positions (start_yaw_ first,
  /// goal_yaw_ last, the direction of travel between).
  void InitHeadings(int slot);

  TebConfig config_;
  TebRobotModel model_;
  /// max_number_classes + 1 band slots (one scratch slot for a candidate), each with its own
  /// solver (Ceres problem reused while the band's size stays).
  std::vector<std::unique_ptr<TebBand>> bands_;
  std::vector<std::unique_ptr<TebSolver>> solvers_;
  std::unique_ptr<TebRoadmap> roadmap_;
  std::vector<Eigen::Vector2d> clusters_;  ///< representative point of each obstacle cluster
  std::vector<Eigen::Vector2d> polyline_;  ///< a candidate start path
  std::vector<double> costs_;              ///< selection cost per slot
  std::vector<bool> optimised_;            ///< per slot: optimised in this call
  std::vector<Eigen::Vector2d> scratch_;   ///< SelectNearestPoints output
  std::unique_ptr<TebPointGrid> grid_;     ///< the call's scan points bucketed for association
  std::vector<int> indices_;               ///< grid candidates of one pose
  std::vector<std::pair<double, int>> candidates_;  ///< those within the cutoff: (d², index)
  int selected_{-1};                                ///< slot followed since the last call, or −1
  int path_segment_{0};
  Eigen::Vector2d goal_{Eigen::Vector2d::Zero()};
  double start_yaw_{0.0};  ///< diff_drive: of this call's start pose [rad]
  double goal_yaw_{0.0};   ///< diff_drive: of this call's local goal, the path direction [rad]
  TebResult result_;
};

}  // namespace dgap::baselines
