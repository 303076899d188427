// SPDX-License-Identifier: MIT
#pragma once

// Control of a unicycle (differential-drive robot) through a look-ahead point, the non-holonomic
// mode of DynamicGap HEAD (dynamicgap-ros-notes §9.5). The point L sits l ahead of the axle
// centre A on the heading h = (cos ψ, sin ψ):
//
//   p_L = p_A + l·h,   ṗ_L = v·h + l·ω·n   (n = (−sin ψ, cos ψ)),
//
// so [v, ω] = diag(1, 1/l)·R(−ψ)·u gives ṗ_L = u exactly: L is a holonomic point, and every
// holonomic planner, MPC and safety filter can drive it. What that keeps of a holonomic safety
// guarantee: L obeys the holonomic law exactly while (v, ω) stay inside the robot's limits, and
// the axle is always exactly l from L, so the body disc (radius r about A) lies inside the disc of
// radius r + l about L. A guarantee that L keeps a clearance c from every obstacle therefore holds
// for the body with c = r + l: L must be inflated by r + l, not by r. When a limit saturates
// (a turn faster than ω_max, reverse below v_min) L leaves the holonomic law and the bound no
// longer follows; TurnToward below takes over when u points behind a forward-only robot.

#include <Eigen/Core>

namespace dgap {

/// The unicycle's limits as the controller sees them.
struct UnicycleLimits {
  double max_speed{0.4};     ///< forward speed limit [m/s]
  double min_speed{0.0};     ///< lowest forward speed, ≤ 0 (reverse) [m/s]
  double max_yaw_rate{0.8};  ///< |ω| limit [rad/s]
};

/// A command of the unicycle.
struct UnicycleCommand {
  double v{0.0};  ///< forward speed [m/s]
  double w{0.0};  ///< yaw rate [rad/s]
};

/// Position and velocity of the look-ahead point at distance `l` [m] ahead of an axle at `p_A`
/// with heading `yaw` [rad], forward speed `v` [m/s] and yaw rate `w` [rad/s].
struct LookAheadPoint {
  Eigen::Vector2d p{0.0, 0.0};  ///< [m]
  Eigen::Vector2d v{0.0, 0.0};  ///< [m/s]
};
LookAheadPoint LookAheadOf(const Eigen::Vector2d& p_A, double yaw, double v, double w, double l);

/// The command that moves the look-ahead point at velocity `u` (same frame as `yaw`):
/// [v, ω] = diag(1, 1/l)·R(−yaw)·u, then clipped to `limits` (v into [min_speed, max_speed],
/// |ω| ≤ max_yaw_rate). When the robot cannot reverse (min_speed 0) and u points behind it, it
/// turns in place toward u at max_yaw_rate instead (the linearisation would stand still with
/// ω = 0 for u straight behind). @pre l > 0.
UnicycleCommand FeedbackLinearise(const Eigen::Vector2d& u, double yaw, double l,
                                  const UnicycleLimits& limits);

/// Time a unicycle turning at `max_yaw_rate` needs to face `heading` from `yaw` [s]; 0 when
/// max_yaw_rate is 0 (a holonomic robot does not turn to move).
double TurnTime(double yaw, double heading, double max_yaw_rate);

}  // namespace dgap
