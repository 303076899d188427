// SPDX-License-Identifier: MIT
#pragma once

// Feasibility by parallel navigation (spec §4): the robot at speed v_e keeps the line of sight
// to the moving gap goal at a constant bearing. With K = v_e/|v_g| and θ_g the goal velocity's
// heading relative to the line of sight λ:
//   θ_e = asin(sin θ_g / K),  t* = |p_g| / (|v_g|·(K cos θ_e − cos θ_g)),  heading λ + θ_e.

#include <Eigen/Core>

#include "dgap/config.hpp"
#include "dgap/gap_manipulator.hpp"
#include "dgap/gap_propagator.hpp"
#include "dgap/types.hpp"

namespace dgap {

struct Intercept {
  bool feasible{false};
  double time{0.0};     ///< t* [s]
  double heading{0.0};  ///< robot heading λ + θ_e [rad]
  double speed{0.0};    ///< robot speed v_e of the pursuit [m/s]
};

/// Shape of the robot's linear speed limit.
enum class SpeedLimitShape {
  kNorm,  ///< |v| ≤ v_max: the constant-speed robot of the paper (Experiment 1)
  kBox,   ///< |v_x|, |v_y| ≤ v_max along fixed axes: the original's clip (notes §9.4), our robot
};

/// The robot's speed limit as the planning frame sees it.
struct SpeedLimit {
  SpeedLimitShape shape{SpeedLimitShape::kNorm};
  double v_max{1.0};     ///< [m/s]
  double axes_yaw{0.0};  ///< kBox: bearing of the box's x axis in the planning frame [rad]

  /// The fastest speed along `heading` (planning frame) [m/s]: v_max for kNorm, up to √2·v_max
  /// diagonally for kBox.
  double Along(double heading) const;
};

/// Closed-form intercept of a target at p (velocity v) by a robot at the origin with `speed`.
Intercept ParallelNavigation(const Eigen::Vector2d& p, const Eigen::Vector2d& v, double speed);

struct GapFeasibility {
  RejectReason reject{RejectReason::kNone};
  Intercept intercept;
  Eigen::Vector2d terminal_goal{0.0, 0.0};  ///< p_g + v_g·min(t*, lifespan), inside the scan
};

/// Checks a manipulated gap: an intercept must exist, the gap must not close before it, and
/// neither moving end (before inflation) may come within r_infl of the robot on its way to
/// the intercept — inflation is angular at t = 0 only, so an end moving across the pursuit line
/// would otherwise be hit. `scan` may be null (no pull-in, e.g. Experiment 1).
/// The pursuit runs at the fastest speed `limit` allows along its heading (the heading depends
/// on the speed: a fixed-point step, falling back to the norm speed v_max, which every heading
/// allows). Without `limit`: the norm at config.robot.max_vel_x.
GapFeasibility CheckFeasibility(const PlannerConfig& config, const ManipulatedGap& gap,
                                const GapLifespan& life, const ScanData* scan);
GapFeasibility CheckFeasibility(const PlannerConfig& config, const ManipulatedGap& gap,
                                const GapLifespan& life, const ScanData* scan,
                                const SpeedLimit& limit);

}  // namespace dgap
