// SPDX-License-Identifier: MIT
#pragma once

// The interface every local planner drives the simulated robot through. The episode runner
// calls OnScan at the laser rate, Plan at the planning rate and Control at the control rate,
// always in that order within one physics step. Implementations see only what a real robot
// would: the scan, its own state and the global path (no ground-truth pedestrian states).

#include <Eigen/Core>
#include <span>
#include <string_view>

#include "dgap/sim/world.hpp"

namespace dgap::tools {

/// What a controller may observe at one instant.
struct Observation {
  double time{0.0};                              ///< simulated time [s]
  const sim::RobotState* robot{nullptr};         ///< robot state in the world frame
  const sim::LaserScan* scan{nullptr};           ///< latest scan (robot frame)
  std::span<const Eigen::Vector2d> global_path;  ///< world frame, start to goal
  Eigen::Vector2d goal{0.0, 0.0};                ///< world frame [m]
};

/// Expected runtime outcomes of a planning call, counted per episode.
enum class PlanStatus { kOk, kNoTrajectory, kFallback };

class Controller {
 public:
  virtual ~Controller() = default;
  /// Perception at the scan rate (default: nothing).
  virtual void OnScan(const Observation& /*obs*/) {}
  /// Planning at the planning rate (default: nothing).
  virtual PlanStatus Plan(const Observation& /*obs*/) { return PlanStatus::kOk; }
  /// The velocity command at the control rate.
  virtual sim::VelocityCommand Control(const Observation& obs) = 0;
  virtual std::string_view name() const = 0;
};

}  // namespace dgap::tools
