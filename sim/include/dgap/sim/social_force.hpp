// SPDX-License-Identifier: MIT
#pragma once

// The pedestrians' social force, public so that readers of a world (the episode metrics) can
// evaluate the push one body exerts on a pedestrian with the model the crowd itself uses.

#include <Eigen/Core>

namespace dgap::sim {

/// Moussaïd social force on an agent at p_i with velocity v_i from a neighbour at p_j, v_j
/// (unweighted; the caller multiplies by the social factor) [m/s²]. Zero at coincident
/// positions.
Eigen::Vector2d SocialForce(const Eigen::Vector2d& p_i, const Eigen::Vector2d& v_i,
                            const Eigen::Vector2d& p_j, const Eigen::Vector2d& v_j);

}  // namespace dgap::sim
