// SPDX-License-Identifier: MIT
#pragma once

// One episode's setup: which world, where the robot starts and must go, the pedestrians and
// their waypoints, the root seed and the timeout. Loaded from our YAML scenario files or
// imported from Arena-Rosnav JSON scenarios with a ROS map.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace dgap::sim {

/// One pedestrian: starts at waypoints[0] and shuttles between its waypoints.
struct AgentSpec {
  std::vector<Eigen::Vector2d> waypoints;  ///< world frame [m], at least 2
};

struct Scenario {
  std::string name;                    ///< e.g. "hospital_07"
  std::string source;                  ///< file it was loaded from ("" when generated)
  std::string world;                   ///< world file path, resolved relative to the scenario file
  Eigen::Vector2d start{0.0, 0.0};     ///< robot start position [m]
  double start_yaw{0.0};               ///< robot start heading [rad]
  Eigen::Vector2d goal{0.0, 0.0};      ///< robot goal position [m]
  std::vector<AgentSpec> agents;       ///< pedestrians
  std::uint64_t seed{0};               ///< root seed of the episode
  double timeout{300.0};               ///< episode time limit [s]
  YAML::Node planner;                  ///< planner overrides, passed through untouched (may be null)
};

/// Loads our YAML scenario. @throws InputError (file, line, key) on bad input.
/// Geometry (start/goal/waypoints inside walls or outside the map) is checked by
/// ValidateScenarioGeometry once the world is loaded.
Scenario LoadScenario(const std::string& path);

/// Imports an Arena-Rosnav scenario JSON against a ROS map YAML.
/// @throws InputError on bad input.
Scenario ImportArenaScenario(const std::string& json_path, const std::string& map_yaml_path);

/// Writes a scenario as YAML that LoadScenario reads back identically.
void WriteScenario(const Scenario& scenario, const std::string& path);

}  // namespace dgap::sim
