// SPDX-License-Identifier: MIT
#pragma once

// The DWA baseline behind the Controller interface. OnScan keeps the scan's returns in the world
// frame; Plan (at the plan rate, the ROS controller_frequency) cuts the local path out of the
// global path, moves returns and path into F (robot-centred, world-aligned: the robot's
// velocity limits are per world axis) and runs baselines::DwaPlanner; Control holds the last
// command. Yaw stays fixed for the holonomic robot; a diff-drive one gets DWA's (v, ω) window,
// v held along its heading. After construction no call allocates on the heap.

#include <yaml-cpp/yaml.h>

#include <array>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dgap/baselines/dwa_planner.hpp"
#include "dgap/sim/scenario.hpp"
#include "dgap/tools/controller.hpp"
#include "dgap/tools/planner_entry.hpp"

namespace dgap::tools {

/// The local path is the global path from the robot's closest point until it first leaves the
/// planner's local grid (one cell inside its border); its end is the local goal.
struct DwaControllerConfig {
  baselines::DwaConfig dwa;
  int max_scan_points{2048};  ///< scan returns kept per scan (buffer capacity) [-]
  int max_path_points{4096};  ///< local path points kept (buffer capacity) [-]
};

/// Every violated constraint, keys below `planner:` ("dwa.sim_time"; empty when valid).
Violations Validate(const DwaControllerConfig& config);

/// The defaults mapped to the simulated robot: per-axis speed and acceleration limits of both
/// world axes, √2·max_speed as max_vel_trans, the robot radius as footprint.
DwaControllerConfig DefaultDwaConfig(const sim::SimConfig& sim_config);

/// Applies the `dwa` section of the scenario's `planner:` mapping (every field of
/// DwaControllerConfig, flat). Unknown keys inside `dwa` and wrong types are errors; other
/// top-level sections are left to their planners. @throws sim::InputError naming file, line, key.
void ApplyDwaOverrides(const YAML::Node& overrides, const std::string& file,
                       DwaControllerConfig* config);

/// The effective configuration, as written into the episode record ({"dwa": {...}}).
nlohmann::json ToJson(const DwaControllerConfig& config);

/// The registry's entry for dwa.
PlannerEntry DwaPlannerEntry();

class DwaController final : public Controller {
 public:
  /// @throws std::invalid_argument when `config` is invalid (see Validate).
  explicit DwaController(const DwaControllerConfig& config);

  void OnScan(const Observation& obs) override;
  PlanOutcome Plan(const Observation& obs) override;
  sim::VelocityCommand Control(const Observation& obs) override;
  void Report(EpisodeResult* result) const override;
  std::string_view name() const override { return "dwa"; }
  /// Plans at the DWA's controller_frequency (its dynamic window is sized for that period).
  ControllerRates rates() const override {
    ControllerRates r;
    r.plan = config_.dwa.controller_frequency;
    return r;
  }

  /// The last planning result (chosen rollout in F at the last Plan call).
  const baselines::DwaResult* last_result() const { return last_result_; }

 private:
  void CutLocalPath(const Observation& obs);

  DwaControllerConfig config_;
  baselines::DwaPlanner planner_;
  std::vector<Eigen::Vector2d> points_W_;  // returns of the last scan
  std::vector<Eigen::Vector2d> points_F_;  // the same, relative to the robot at Plan
  std::vector<Eigen::Vector2d> path_F_;    // local path relative to the robot
  std::size_t segment_{0};                 // global path segment the robot is on (monotone)
  Eigen::Vector2d v_cmd_W_{0.0, 0.0};
  double forward_cmd_{0.0};                           // diff drive: v of the last plan [m/s]
  double yaw_rate_cmd_{0.0};                          // diff drive: ω of the last plan [rad/s]
  const baselines::DwaResult* last_result_{nullptr};  // owned by planner_

  // Episode statistics.
  std::array<int, baselines::kNumDwaStatus> status_counts_{};
  baselines::DwaRejections rejected_;
};

}  // namespace dgap::tools
