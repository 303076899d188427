// SPDX-License-Identifier: MIT
#pragma once

// The Arena-Rosnav suite: the benchmark's own 3 ROS maps × 25 JSON scenarios, read from an
// external data folder (never committed). `dgap bench --suite arena` runs it; `dgap check`
// re-runs its committed dynamic gap episodes when the folder is there.

#include <array>
#include <string>
#include <vector>

#include "dgap/tools/bench.hpp"

namespace dgap::tools {

/// The suite's maps, also its world labels: `DIR/maps/NAME/map.yaml` with the scenarios
/// `DIR/scenarios/NAME/*.json`.
inline constexpr std::array<const char*, 3> kArenaMaps{"map_empty", "factory",
                                                       "arena_hospital_large"};

/// The data folder: `option` when given, else the environment variable DGAP_ARENA_DIR, else
/// `../shared/arena` beside the source tree.
std::string ArenaDir(const std::string& option);

/// Whether `dir` holds the suite (every map YAML and scenario folder).
bool HasArenaSuite(const std::string& dir);

/// One source per map. @throws sim::InputError (one line, naming the folder and how to point
/// at another one) when the folder does not hold the suite.
std::vector<ScenarioSource> ArenaSuiteSources(const std::string& dir);

/// The episode `world/scenario` of the suite (for re-running committed records).
/// @throws sim::InputError when the world is not one of kArenaMaps or the file is missing.
EpisodeSpec ArenaEpisode(const std::string& dir, const std::string& planner,
                         const std::string& world, const std::string& scenario);

}  // namespace dgap::tools
