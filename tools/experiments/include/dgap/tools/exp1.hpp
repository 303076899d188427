// SPDX-License-Identifier: MIT
#pragma once

// Experiment 1 (spec §8): Monte Carlo validation of gap propagation, manipulation, feasibility
// and trajectory generation in ideal conditions. One random gap around a robot at the origin,
// an ideal holonomic constant-speed robot following the planner library's pursuit trajectory,
// judged geometrically against the moving, un-inflated gap points.
//
// Exp1Robot::kDiffDrive runs the same trials for a unicycle in the look-ahead model
// (dgap/look_ahead.hpp): the holonomic point is the look-ahead point L, l = robot_radius ·
// inf_ratio ahead of the axle, at the origin with a random heading; it follows the pursuit
// trajectory exactly (feedback linearisation, limits not applied), the axle follows it, and the
// body disc about the axle is judged. The planner inflates by robot_radius + l (the disc about
// L that holds the body), and a gap with a point inside that disc at t = 0 counts as too narrow.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "dgap/config.hpp"
#include "dgap/gap_feasibility.hpp"
#include "dgap/gap_manipulator.hpp"
#include "dgap/gap_propagator.hpp"
#include "dgap/types.hpp"

namespace dgap::tools {

enum class Exp1Outcome {
  kSuccess,                  ///< passed through the gap without touching a gap point
  kKinematicallyInfeasible,  ///< no intercept, the gap closes before it, or an end crosses the path
  kTooNarrow,                ///< inflation by the robot radius closes the gap
  kCollision,                ///< the robot disc touched a moving gap point before passing
  kNotThrough,               ///< feasible and collision-free, but not through by the horizon
};
inline constexpr int kExp1OutcomeCount = 5;
std::string_view Exp1OutcomeName(Exp1Outcome o);

/// The robot whose gaps are judged.
enum class Exp1Robot {
  kHolonomic,  ///< the paper's: the robot centre is the holonomic point
  kDiffDrive,  ///< a unicycle driven through its look-ahead point
};
std::string_view Exp1RobotName(Exp1Robot r);

/// The choices the paper leaves open (written to the result file).
struct Exp1Options {
  Exp1Robot robot{Exp1Robot::kHolonomic};
  int trials{10000};
  std::uint64_t seed{1};
  double robot_radius{0.2};       ///< [m], handled by inflation (inf_ratio 1)
  double robot_speed{1.0};        ///< constant robot speed v_e [m/s]
  double horizon{5.0};            ///< planning horizon T [s] (integrate_maxt)
  double goal_stop_radius{0.01};  ///< the robot follows the pursuit line to the intercept [m]
  double judge_step{0.002};       ///< sampling of the "passed through" test [s]
  /// kDiffDrive: the look-ahead distance l = robot_radius · look_ahead_ratio (DynamicGap HEAD's
  /// inf_ratio of its TurtleBot2 block) [-].
  double look_ahead_ratio{1.25};
};

/// l for kDiffDrive, 0 for kHolonomic [m].
double LookAheadDistance(const Exp1Options& options);

/// Everything about one trial, for counting and for drawing.
struct Exp1Trial {
  Exp1Outcome outcome{Exp1Outcome::kSuccess};
  Gap gap;  ///< sampled gap (points and velocities at t = 0)
  GapLifespan life;
  ManipulatedGap inflated;
  GapFeasibility feasibility;
  RejectReason infeasible_reason{RejectReason::kNone};  ///< for kKinematicallyInfeasible
  /// Robot poses: the library's pursuit trajectory, continued at constant velocity to the
  /// horizon (empty if rejected).
  std::vector<TrajectoryPose> trajectory;
  double pass_time{-1.0};     ///< when the robot passed the gap [s], −1 if it did not
  double min_clearance{0.0};  ///< closest robot-centre to gap-point distance before passing [m]
  double start_yaw{0.0};      ///< kDiffDrive: initial heading [rad]
  /// kDiffDrive: axle positions at the judge samples up to the pass time (or the end) [m].
  std::vector<Eigen::Vector2d> axle;
  double max_yaw_rate{0.0};  ///< kDiffDrive: largest |ω| the look-ahead control asked [rad/s]
};

struct Exp1Summary {
  std::array<int, kExp1OutcomeCount> counts{};
  std::array<int, 8> infeasible_by_reason{};  ///< kKinematicallyInfeasible split by RejectReason
  double seconds{0.0};                        ///< wall time of the trials [s]
  double max_yaw_rate{0.0};  ///< kDiffDrive: largest |ω| over the trials that pass [rad/s]
};

/// The planner config the experiment uses (defaults plus the options above).
PlannerConfig Exp1PlannerConfig(const Exp1Options& options);

/// Runs trial `index` of the seed's stream (deterministic, independent of other trials).
Exp1Trial RunExp1Trial(const Exp1Options& options, const PlannerConfig& config,
                       std::uint64_t index);

/// Runs every trial and counts the outcomes.
Exp1Summary RunExp1(const Exp1Options& options);

}  // namespace dgap::tools
