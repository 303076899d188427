// SPDX-License-Identifier: MIT
#pragma once

// The interface every local planner drives the simulated robot through. The episode runner
// calls OnScan at the laser rate, Plan at the planning rate and Control at the control rate,
// always in that order within one physics step. Implementations see only what a real robot
// would: the scan, its own state and the global path (no ground-truth pedestrian states).

#include <Eigen/Core>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "dgap/planner.hpp"
#include "dgap/sim/world.hpp"
#include "dgap/violation.hpp"

namespace dgap::tools {

struct EpisodeResult;

/// What a controller may observe at one instant.
struct Observation {
  double time{0.0};                              ///< simulated time [s]
  const sim::RobotState* robot{nullptr};         ///< robot state in the world frame
  const sim::LaserScan* scan{nullptr};           ///< latest scan (robot frame)
  std::span<const Eigen::Vector2d> global_path;  ///< world frame, start to goal
  Eigen::Vector2d goal{0.0, 0.0};                ///< world frame [m]
  /// Ground-truth pedestrian states, world frame: read only by the trail baseline, whose
  /// DRL-VO original gets them from a tracker; every other controller ignores them.
  std::span<const sim::PedestrianState> pedestrians;
};

/// The rates a controller is driven at: the episode loop schedules OnScan, Plan and Control
/// from them (each period a whole number of physics steps).
struct ControllerRates {
  double scan{25.0};     ///< laser rate, OnScan [Hz]
  double plan{5.0};      ///< planning rate, Plan (the original's controller rate) [Hz]
  double control{10.0};  ///< control rate, Control (MPC + safety filter) [Hz]
};

/// Every violation of `rates` against the physics step `physics_dt` [s] (empty when valid); keys
/// scan_rate, plan_rate, control_rate.
Violations Validate(const ControllerRates& rates, double physics_dt);

/// Physics steps of `dt` [s] in one period of `rate` [Hz]; 0 when that is not a positive whole
/// number.
int StepsPerPeriod(double rate, double dt);

/// Appends a violation of `name` to `errors` when StepsPerPeriod(rate, physics_dt) is 0.
void CheckRate(const char* name, double rate, double physics_dt, Violations* errors);

/// Expected runtime outcomes of a controller's planning call, counted per episode (the harness's
/// view of any planner; dgap::PlanStatus is the dynamic gap planner's own mode).
enum class PlanOutcome { kOk, kNoTrajectory, kFallback };

class Controller {
 public:
  virtual ~Controller() = default;
  /// The rates this controller is designed for (default: the dynamic gap paper's).
  virtual ControllerRates rates() const { return {}; }
  /// Perception at the scan rate (default: nothing).
  virtual void OnScan(const Observation& /*obs*/) {}
  /// Planning at the planning rate (default: nothing).
  virtual PlanOutcome Plan(const Observation& /*obs*/) { return PlanOutcome::kOk; }
  /// The velocity command at the control rate.
  virtual sim::VelocityCommand Control(const Observation& obs) = 0;
  /// Adds the controller's own metrics and effective config to the episode result, once at
  /// the end of the episode (default: nothing).
  virtual void Report(EpisodeResult* /*result*/) const {}
  virtual std::string_view name() const = 0;

  /// The result of the last Plan call, for recorders (renderer); null when the controller has no
  /// dynamic gap planner or has not planned yet. Valid until the next OnScan or Plan call.
  virtual const dgap::PlanResult* last_plan() const { return nullptr; }
  /// Positions the MPC predicted at its last solve, world frame [m]; empty without an MPC.
  /// Valid until the next Control call.
  virtual std::span<const Eigen::Vector2d> mpc_prediction_W() const { return {}; }
};

}  // namespace dgap::tools
