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
GapFeasibility CheckFeasibility(const PlannerConfig& config, const ManipulatedGap& gap,
                                const GapLifespan& life, const ScanData* scan);

}  // namespace dgap
