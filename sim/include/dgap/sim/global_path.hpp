// SPDX-License-Identifier: MIT
#pragma once

// Global plan: A* over the static occupancy grid, 8-connected, with a hard clearance from the
// walls and, like a ROS costmap's inflation layer, a cost that rises near them, so the path runs
// through the middle of corridors and doorways and prefers wide passages; then shortened by
// line-of-sight pruning that keeps that clearance. Deterministic tie-breaking.

#include <Eigen/Core>
#include <vector>

#include "dgap/sim/static_map.hpp"

namespace dgap::sim {

struct GlobalPathConfig {
  double clearance{0.225};          ///< the robot centre never comes closer to a wall [m]
  double preferred_clearance{0.6};  ///< closer than this to a wall costs extra [m]
  /// Extra cost per metre travelled at `clearance`, falling linearly to 0 at the preferred
  /// clearance: a step there costs (1 + proximity_cost) times its length [-].
  double proximity_cost{3.0};
};

/// Path from start to goal, as world points including both ends. Empty when no path exists (or
/// a config value is negative or NaN).
std::vector<Eigen::Vector2d> PlanGlobalPath(const StaticMap& map, const Eigen::Vector2d& start,
                                            const Eigen::Vector2d& goal,
                                            const GlobalPathConfig& config);

/// The same with the default costs and the given hard clearance [m].
std::vector<Eigen::Vector2d> PlanGlobalPath(const StaticMap& map, const Eigen::Vector2d& start,
                                            const Eigen::Vector2d& goal, double clearance);

}  // namespace dgap::sim
