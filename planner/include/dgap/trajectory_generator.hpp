// SPDX-License-Identifier: MIT
#pragma once

// Candidate trajectories (spec §5), in the robot frame of the scan with times relative to the
// scan: straight constant-speed lines sampled every integrate_stept, in closed form (the
// original integrated them with odeint). Output vectors are filled up to their capacity.

#include <Eigen/Core>
#include <vector>

#include "dgap/config.hpp"
#include "dgap/gap_feasibility.hpp"
#include "dgap/gap_manipulator.hpp"
#include "dgap/types.hpp"

namespace dgap {

/// Poses a trajectory of `config` can have: ⌊T/dt⌋ + 2 (grid plus one exact stop pose).
int MaxTrajectoryPoses(const PlannerConfig& config);

/// Pursuit of a feasible gap at the intercept's speed along the intercept heading, up to
/// min(lifespan, T); stops within goal_stop_radius of the terminal goal or once farther than both
/// (moving) inflated ends, i.e. past the gap.
void GeneratePursuit(const PlannerConfig& config, const ManipulatedGap& gap,
                     const GapFeasibility& feasibility, double lifespan,
                     std::vector<TrajectoryPose>* out);

/// Straight to `goal_R` at v_e, stopping within go_to_goal_stop_radius of it, up to T.
void GenerateGoToGoal(const PlannerConfig& config, const Eigen::Vector2d& goal_R,
                      std::vector<TrajectoryPose>* out);
/// The same at `speed` [m/s].
void GenerateGoToGoal(const PlannerConfig& config, const Eigen::Vector2d& goal_R, double speed,
                      std::vector<TrajectoryPose>* out);

/// Stays at the origin for the horizon.
void GenerateStandStill(const PlannerConfig& config, std::vector<TrajectoryPose>* out);

}  // namespace dgap
