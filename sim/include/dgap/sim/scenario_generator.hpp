// SPDX-License-Identifier: MIT
#pragma once

// Seeded scenario generation following the Arena-Rosnav DGap protocol (arena-benchmark-notes
// §1.5): robot start and goal 18–38 m apart in free space with a robot path between them, and
// 15 pedestrians shuttling between two waypoints. Unlike the original files, every pedestrian
// segment is in line of sight, so generated pedestrians never walk into walls.

#include <cstdint>
#include <string>
#include <vector>

#include "dgap/sim/scenario.hpp"
#include "dgap/sim/static_map.hpp"

namespace dgap::sim {

enum class BehaviorMix { kNone, kMix };

struct GeneratorConfig {
  double min_start_goal_distance{18.0};  ///< straight-line robot start→goal distance, lower [m]
  double max_start_goal_distance{38.0};  ///< upper bound of the same [m]
  double robot_radius{0.225};            ///< clearance of the robot's global path [m]
  double clearance{0.4};                 ///< distance of every start, goal and waypoint from
                                         ///< the nearest wall [m] (Arena's smallest: 0.40)
  int agent_count{15};                   ///< pedestrians per scenario
  double pedestrian_radius{0.3};         ///< pedestrian body radius [m]
  double line_of_sight_margin{0.05};     ///< a waypoint segment keeps pedestrian_radius plus
                                         ///< this from every wall [m]
  double min_agent_segment{2.0};         ///< waypoint-to-waypoint distance, lower [m]
  double max_agent_segment{30.0};        ///< upper bound of the same [m]
  double min_agent_robot_distance{2.0};  ///< first waypoints from the robot start [m]
  double min_agent_spacing{0.7};         ///< first waypoints from each other [m]
  double timeout{300.0};                 ///< episode time limit written into the scenario [s]
  double coordinate_step{0.01};          ///< sampled points are snapped to this grid before
                                         ///< they are checked, so files stay readable [m]
  int max_point_attempts{20000};         ///< random draws per free point before giving up
  int max_robot_attempts{200};           ///< start-goal distances tried (each costs ≤ 1 A*)
  int max_goal_draws{1000};              ///< start/direction pairs drawn per distance
  int max_agent_attempts{2000};          ///< waypoint pairs tried per pedestrian
  /// Behaviours of the pedestrians: kNone leaves them unset (the sim's default), kMix draws
  /// each uniformly from the six (README "Pedestrian behaviours").
  BehaviorMix behaviors{BehaviorMix::kNone};
  /// Groups formed from the pedestrians (issue 29): group g's leader is pedestrian 3g, and the
  /// next one or two (drawn) become its followers, started within group_spread of the leader's
  /// start. The pedestrian count stays agent_count.
  int groups{0};
  double group_spread{1.0};  ///< followers start at most this far from their leader [m]

  /// Every violated bound, one sentence each (empty when valid).
  std::vector<std::string> Validate() const;
};

/// Generates scenario `index` of the series with root `seed` in `map`: a start-goal distance
/// uniform in [min, max], then starts uniform in the free space and uniform directions until
/// the goal is free too (then it must be reachable); each waypoint pair uniform in the free
/// space. All sampling uses Rng(SplitSeed(seed, Stream::kScenario, index)); that value is
/// also the scenario's seed.
/// Name "<map.name>_<NN>" (NN = index, two digits at least), world = map.source, start_yaw 0
/// as in the Arena files. Every first waypoint is also reachable from the robot start with the
/// robot's clearance, so no pedestrian is wasted in a sealed-off part of the map.
/// Behaviours and groups draw from a stream of their own (SplitSeed(scenario seed,
/// Stream::kScenario, 1)), so they never move the sampled points.
/// Same map, config, seed and index → identical scenario.
/// @throws InputError when the config is invalid or the world is too cramped for the
/// constraints (after the bounded number of attempts).
Scenario GenerateScenario(const StaticMap& map, const GeneratorConfig& config, std::uint64_t seed,
                          int index);

/// Every way `scenario` breaks the generator's constraints in `map` (empty when it meets them
/// all), one readable sentence each. Used by tests and `dgap scenarios check`.
std::vector<std::string> CheckGeneratorConstraints(const StaticMap& map,
                                                   const GeneratorConfig& config,
                                                   const Scenario& scenario);

}  // namespace dgap::sim
