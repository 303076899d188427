// SPDX-License-Identifier: MIT
#pragma once

// One episode's setup: which world, where the robot starts and must go, the pedestrians and
// their waypoints, the root seed and the timeout. Loaded from our YAML scenario files or
// imported from Arena-Rosnav JSON scenarios with a ROS map.

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "dgap/sim/input_limits.hpp"

namespace dgap::sim {

/// How a pedestrian reacts to the robot (README "Pedestrian behaviours"; parameters in
/// sim.pedestrians.behaviors).
enum class Behavior { kRegular, kImpassive, kSurprised, kCurious, kScared, kThreatening };

/// The order in which a pedestrian visits its waypoints 0 … N−1.
enum class WaypointLoop {
  kCycle,    ///< 0, 1, …, N−1, 0, 1, … (with two waypoints: back and forth)
  kShuttle,  ///< 0, 1, …, N−1, N−2, …, 0, 1, …
  kOnce,     ///< 0, 1, …, N−1, then stands at the last one
};

/// Behavior and WaypointLoop as the scenario format spells them.
const char* ToString(Behavior behavior);
const char* ToString(WaypointLoop loop);

/// One pedestrian: starts at waypoints[0] and walks its waypoints in `loop` order. Every field
/// but the waypoints is optional; unset ones take the sim.pedestrians defaults, which keep the
/// motion of files that set none of them unchanged.
struct AgentSpec {
  std::vector<Eigen::Vector2d> waypoints;  ///< world frame [m], at least 1
  /// Time it stands at waypoint k on each arrival [s], one per waypoint; empty = no waits.
  std::vector<double> waits;
  WaypointLoop loop{WaypointLoop::kCycle};
  std::optional<double> speed;   ///< its walking desired speed [m/s]; unset: pedestrians.v0
  std::optional<double> radius;  ///< its body radius [m]; unset: pedestrians.radius
  /// Its reaction to the robot; unset: regular with pedestrians.react_to_robot, else impassive.
  std::optional<Behavior> behavior;
  /// Members of one group (same non-empty id) walk together; "" = alone.
  std::string group;
};

struct Scenario {
  std::string name;                 ///< e.g. "hospital_07"
  std::string source;               ///< file it was loaded from ("" when generated)
  std::string world;                ///< world file path, resolved relative to the scenario file
  Eigen::Vector2d start{0.0, 0.0};  ///< robot start position [m]
  double start_yaw{0.0};            ///< robot start heading [rad]
  Eigen::Vector2d goal{0.0, 0.0};   ///< robot goal position [m]
  double goal_yaw{0.0};             ///< goal heading [rad]; informational, the goal test
                                    ///< ignores heading (Arena's yaw tolerance is 2π)
  std::vector<AgentSpec> agents;    ///< pedestrians
  std::uint64_t seed{0};            ///< root seed of the episode
  double timeout{300.0};            ///< episode time limit [s]
  /// The file's `planner:` mapping as YAML text, for the tools that read it (the simulator
  /// never does): the file's text with every line outside the block emptied and the key
  /// blanked, so a parse of it names the file's own lines and columns. "" when there is none.
  std::string planner_yaml;
  /// Planner overrides the tools add (`--set`, `--config`), YAML mapping texts merged over
  /// planner_yaml in order (sim::Merged).
  std::vector<std::string> planner_overrides;
  /// 1-based source line of each point's key path ("robot.start", "agents[2].waypoints[1]"),
  /// for geometry errors found once the world is loaded; absent when unknown.
  std::map<std::string, int> lines;

  /// The source file's own key path of each of our key paths where they differ (an Arena
  /// JSON's "robots[0].start" for "robot.start"), so errors name what the user wrote.
  std::map<std::string, std::string> source_keys;

  /// The line of `key` in the source file, 0 when unknown.
  int LineOf(const std::string& key) const {
    const auto it = lines.find(key);
    return it == lines.end() ? 0 : it->second;
  }
  /// `key` as the source file spells it (see source_keys).
  std::string KeyOf(const std::string& key) const {
    const auto it = source_keys.find(key);
    return it == source_keys.end() ? key : it->second;
  }
};

// Limits on a scenario's size (bounded cost on hostile files), one table for every format.
using limits::kMaxAgents;
using limits::kMaxCoordinate;
using limits::kMaxTimeout;
using limits::kMaxWaypoints;

/// The predicted work of one episode in committed episodes (15 agents for 300 s at a 0.005 s
/// physics step): physics steps × (1 + agents/15) × (1 + agents/100), the pedestrian
/// interactions growing with agents².
double EpisodeCost(const Scenario& scenario, double physics_dt);

/// The cost guard, one rule for every way an episode is started: above
/// limits::kMaxEpisodeCost an InputError naming the estimate (unless `allow_long`), above
/// limits::kWarnEpisodeCost a one-line warning; "" for ordinary scenarios.
std::string CheckEpisodeCost(const Scenario& scenario, double physics_dt, bool allow_long);

/// Loads our YAML scenario. @throws InputError (file, line, key) on bad input, also when `path`
/// ends in `.json` (an Arena scenario needs a map: use the two-argument overload).
/// Geometry (start/goal/waypoints inside walls or outside the map) is checked by World once
/// the world is loaded.
Scenario LoadScenario(const std::string& path);

/// Loads either kind of scenario: an Arena JSON file (`path` ends in `.json`) is imported
/// against `arena_map_yaml`, which is then required; any other file is our YAML format, and
/// `arena_map_yaml` must be empty (our files name their world themselves).
/// @throws InputError on bad input.
Scenario LoadScenario(const std::string& path, const std::string& arena_map_yaml);

/// Imports an Arena-Rosnav scenario JSON against a ROS map YAML: robots[0] start and goal
/// (with yaw), each dynamic obstacle's waypoints (x, y; z ignored). `world` = the map path,
/// `name` = "<json parent folder>/<json stem>" (e.g. "factory/7"), `seed` =
/// Mix64(FNV-1a 64 of the JSON file's bytes), timeout = the default.
/// @throws InputError on bad input: malformed JSON (with its line), missing keys, wrong types,
/// non-finite numbers, more than one robot, static or interactive obstacles (not supported:
/// they are Gazebo/flatland models), agents without exactly two waypoints, `pos` differing
/// from the first waypoint, unknown keys.
Scenario ImportArenaScenario(const std::string& json_path, const std::string& map_yaml_path);

/// Writes a scenario as YAML that LoadScenario reads back identically (shortest round-trip
/// decimal for every double; `world` written relative to the output file's folder).
/// @throws InputError when the file cannot be written.
void WriteScenario(const Scenario& scenario, const std::string& path);

}  // namespace dgap::sim
