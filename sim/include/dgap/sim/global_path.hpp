// SPDX-License-Identifier: MIT
#pragma once

// Global plan: A* over the static occupancy grid inflated by a clearance radius, 8-connected,
// then shortened by line-of-sight pruning. Deterministic tie-breaking.

#include <Eigen/Core>
#include <vector>

#include "dgap/sim/static_map.hpp"

namespace dgap::sim {

/// Path from start to goal keeping `clearance` [m] from obstacles, as world points including
/// both ends. Empty when no path exists.
std::vector<Eigen::Vector2d> PlanGlobalPath(const StaticMap& map, const Eigen::Vector2d& start,
                                            const Eigen::Vector2d& goal, double clearance);

}  // namespace dgap::sim
