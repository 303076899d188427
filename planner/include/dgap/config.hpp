// SPDX-License-Identifier: MIT
#pragma once

// Every parameter of the dynamic gap planner, in one aggregate nested by concern. SI units;
// field names follow the original ROS parameters where one exists (dynamicgap-ros-notes §10).
// Derived values (r_infl, horizon step count) are computed by the helpers below, never stored.

#include <cmath>
#include <numbers>
#include <string>
#include <type_traits>
#include <vector>

#include "dgap/violation.hpp"

namespace dgap {

/// How the planner models the motion of gaps.
enum class GapModel {
  kDynamic,  ///< dynamic gap: ends tracked with velocities, propagated, feasibility in time
  kStatic,   ///< potential gap (the static predecessor): every gap end is taken as standing still
};

struct PlannerConfig {
  /// Chosen by the planner's name (dgap / pgap), not a tuning key, so VisitFields skips it.
  GapModel gap_model{GapModel::kDynamic};

  struct Robot {
    double robot_radius{0.225};  ///< inscribed robot radius r_inscr [m]
    double inf_ratio{1.0};       ///< inflation ratio: r_infl = robot_radius·inf_ratio [-]
    /// Speed limit v_e of the holonomic robot, per axis of the odometry frame as the robot and
    /// the original clip (notes §9.4): trajectories run up to √2·max_vel_x diagonally [m/s].
    double max_vel_x{1.0};
    /// 0: a holonomic robot. > 0: the yaw-rate limit of a unicycle (differential drive) whose
    /// look-ahead point follows the trajectories (look_ahead.hpp): its speed limit is max_vel_x
    /// on the norm, not per axis, and the time to turn toward a gap's pursuit heading at this
    /// rate counts against the gap's lifespan (a gap behind the robot costs a half turn)
    /// [rad/s]. teb_local_planner's name.
    double max_vel_theta{0.0};
  } robot;

  struct Scan {
    int max_beams{2048};                 ///< capacity of the scan buffers [beams]
    double full_circle_tolerance{1e-3};  ///< |N·increment − 2π| below this: scan wraps [rad]
  } scan;

  struct Detection {
    int max_gaps{128};               ///< capacity of every gap list [gaps]
    double radial_jump_factor{3.0};  ///< range discontinuity threshold, × robot_radius [-]
    double swept_chord_factor{3.0};  ///< min chord of a swept gap, × robot_radius [-]
    double large_swept_span{1.5 * std::numbers::pi};  ///< swept gaps wider than this are kept [rad]
    double merge_clearance_factor{2.0};  ///< merge clearance behind merged ends, × radius [-]
    double swept_merge_factor{3.0};      ///< range match to merge a swept gap, × robot_radius [-]
    double radial_near_angle{0.75 *
                             std::numbers::pi};  ///< near-side angle above which radial [rad]
  } detection;

  struct Association {
    double assoc_thresh{0.5};  ///< max distance of an associated gap-point pair τ_assoc [m]
  } association;

  struct Estimation {
    double initial_position_variance{0.01};  ///< P0 position entries [m²]
    double initial_velocity_variance{0.1};   ///< P0 velocity entries [m²/s²]
    /// Defaults chosen by closed-loop trials (README, "Tuning"): the simulated laser has no
    /// noise, so a gap point's jitter is about one beam spacing (≈ 6 cm at 5 m), and walking
    /// pedestrians turn within a second.
    double Q{2.0};                  ///< white-noise intensity on gap-point velocity [m²/s³]
    double R{0.01};                 ///< measurement noise variance per axis [m²]
    double max_substep{0.01};       ///< longest prediction sub-step [s]
    double max_scan_interval{1.0};  ///< a longer gap between scans restarts every model [s]
    /// Models younger than this report a static world point (the [P24] rule, 2 s there): a
    /// freshly seen point is usually an occlusion edge whose first velocities are transients [s].
    double young_model_age{0.4};
    /// Static-point test: a model whose measurements (in the odometry frame) have stayed within
    /// static_radius of one point for static_window reports a static world point. A wall corner
    /// on a pixel map jumps by a cell between scans, which the filter reads as motion, but it
    /// never leaves a disc this size; a walking pedestrian leaves it within the window.
    /// 0 switches the test off [m].
    double static_radius{0.2};
    double static_window{0.5};  ///< see static_radius [s]
  } estimation;

  struct Propagation {
    double integrate_maxt{5.0};   ///< planning horizon T [s]
    double integrate_stept{0.5};  ///< propagation and trajectory step dt [s]
    /// Resolution of the closing/overlap checks and of the rewind [s]; finer than dt so that
    /// the closing time is not quantised to 0.5 s and short-lived crossings are not stepped over.
    double check_step{0.05};
  } propagation;

  struct Manipulation {
    double rgc_angle{0.9838};          ///< radial gap conversion pivot angle [rad]
    double rgc_max_pivot_speed{0.25};  ///< RGC only when the near point is slower [m/s]
    double goal_fraction{0.5};         ///< κ: gap goal = κ·left + (1−κ)·right [-]
    double goal_offset_factor{1.0};    ///< outward push of the gap goal, × r_infl [-]
  } manipulation;

  struct Trajectory {
    double goal_stop_radius{0.25};           ///< pursuit stops this close to the terminal goal [m]
    double go_to_goal_stop_radius{0.1};      ///< go-to-goal stops this close to the goal [m]
    double waypoint_step{0.1};               ///< sampling of the global path for visibility [m]
    double waypoint_visibility_factor{0.5};  ///< visible if range − factor·radius > distance [-]
    /// A path point is visible only when no return lies within this × robot_radius of the
    /// sight line to it (the robot's centre could drive there straight). The ray test alone
    /// sees past a thick door post at a grazing angle, and the local waypoint then jumps
    /// behind the post. 0: the ray test only [-].
    double sight_line_factor{0.5};
    /// Stall recovery: after standing still this long, a candidate along the visible global
    /// path (to the local waypoint, at stall_speed) is scored with the others until a gap or
    /// go-to-goal trajectory wins again. Beside a narrow door the door's pursuit is a stub
    /// that can never out-score standing still, while the global path runs through the
    /// door's middle [s].
    double stall_time{2.0};
    /// Speed of the stall recovery's path candidate: below max_vel_x, since the path turns
    /// sharply into doorways and a corner cut at full speed grazes the door post [m/s].
    double stall_speed{0.5};
  } trajectory;

  struct Scoring {
    double max_pose_to_scan_dist{0.5};     ///< pose-cost cut-off and terminal pull-in [m]
    double collision_check_spacing{0.05};  ///< collision checks between poses this dense [m]
    double Q{1.0};                         ///< pose-cost scale [-]
    double Q_f{1.0};                       ///< terminal-cost weight [1/m]
    double pen_exp_weight{5.0};            ///< pose-cost decay [1/m]
    double agent_width_factor{4.0};  ///< moving agent: its ends closer than this × r_infl [-]
    double agent_min_speed{0.1};     ///< moving agent: both ends faster than this [m/s]
  } scoring;
};

/// r_infl = robot_radius · inf_ratio [m].
inline double InflatedRadius(const PlannerConfig& c) {
  return c.robot.robot_radius * c.robot.inf_ratio;
}

/// Number of propagation steps in the horizon, ⌊T/dt⌋ (rounded, so 5/0.5 = 10).
inline int HorizonSteps(const PlannerConfig& c) {
  return static_cast<int>(
      std::floor(c.propagation.integrate_maxt / c.propagation.integrate_stept + 1e-9));
}

/// Calls `visit(key, field)` for every field of the config, with key "section.name" and a
/// reference to the double or int. One field list, used for YAML loading, result files and
/// validation messages. Works on const and non-const configs.
template <class Config, class Visitor>
requires std::is_same_v<std::remove_const_t<Config>, PlannerConfig>
void VisitFields(Config& c, Visitor&& visit) {
  visit("robot.robot_radius", c.robot.robot_radius);
  visit("robot.inf_ratio", c.robot.inf_ratio);
  visit("robot.max_vel_x", c.robot.max_vel_x);
  visit("robot.max_vel_theta", c.robot.max_vel_theta);
  visit("scan.max_beams", c.scan.max_beams);
  visit("scan.full_circle_tolerance", c.scan.full_circle_tolerance);
  visit("detection.max_gaps", c.detection.max_gaps);
  visit("detection.radial_jump_factor", c.detection.radial_jump_factor);
  visit("detection.swept_chord_factor", c.detection.swept_chord_factor);
  visit("detection.large_swept_span", c.detection.large_swept_span);
  visit("detection.merge_clearance_factor", c.detection.merge_clearance_factor);
  visit("detection.swept_merge_factor", c.detection.swept_merge_factor);
  visit("detection.radial_near_angle", c.detection.radial_near_angle);
  visit("association.assoc_thresh", c.association.assoc_thresh);
  visit("estimation.initial_position_variance", c.estimation.initial_position_variance);
  visit("estimation.initial_velocity_variance", c.estimation.initial_velocity_variance);
  visit("estimation.Q", c.estimation.Q);
  visit("estimation.R", c.estimation.R);
  visit("estimation.max_substep", c.estimation.max_substep);
  visit("estimation.max_scan_interval", c.estimation.max_scan_interval);
  visit("estimation.young_model_age", c.estimation.young_model_age);
  visit("estimation.static_radius", c.estimation.static_radius);
  visit("estimation.static_window", c.estimation.static_window);
  visit("propagation.integrate_maxt", c.propagation.integrate_maxt);
  visit("propagation.integrate_stept", c.propagation.integrate_stept);
  visit("propagation.check_step", c.propagation.check_step);
  visit("manipulation.rgc_angle", c.manipulation.rgc_angle);
  visit("manipulation.rgc_max_pivot_speed", c.manipulation.rgc_max_pivot_speed);
  visit("manipulation.goal_fraction", c.manipulation.goal_fraction);
  visit("manipulation.goal_offset_factor", c.manipulation.goal_offset_factor);
  visit("trajectory.goal_stop_radius", c.trajectory.goal_stop_radius);
  visit("trajectory.go_to_goal_stop_radius", c.trajectory.go_to_goal_stop_radius);
  visit("trajectory.waypoint_step", c.trajectory.waypoint_step);
  visit("trajectory.waypoint_visibility_factor", c.trajectory.waypoint_visibility_factor);
  visit("trajectory.sight_line_factor", c.trajectory.sight_line_factor);
  visit("trajectory.stall_time", c.trajectory.stall_time);
  visit("trajectory.stall_speed", c.trajectory.stall_speed);
  visit("scoring.max_pose_to_scan_dist", c.scoring.max_pose_to_scan_dist);
  visit("scoring.collision_check_spacing", c.scoring.collision_check_spacing);
  visit("scoring.Q", c.scoring.Q);
  visit("scoring.Q_f", c.scoring.Q_f);
  visit("scoring.pen_exp_weight", c.scoring.pen_exp_weight);
  visit("scoring.agent_width_factor", c.scoring.agent_width_factor);
  visit("scoring.agent_min_speed", c.scoring.agent_min_speed);
}

/// Every violation of the config's constraints, keys as VisitFields names them
/// ({"robot.robot_radius", "must be > 0", "-1"}). Empty when valid.
Violations Validate(const PlannerConfig& config);

/// Throws std::invalid_argument listing every violation, one per line, if any.
void ValidateOrThrow(const PlannerConfig& config);

}  // namespace dgap
