// SPDX-License-Identifier: MIT
#include "dgap/sim/input_limits.hpp"

#include <array>

namespace dgap::sim::limits {

namespace {

constexpr std::array kTable{
    InputLimit{"yaml_bytes", static_cast<double>(kMaxYamlBytes), "bytes", "any YAML file"},
    InputLimit{"json_bytes", static_cast<double>(kMaxJsonBytes), "bytes", "an Arena JSON file"},
    InputLimit{"nesting", kMaxNesting, "", "YAML and JSON nesting levels"},
    InputLimit{"yaml_nodes", static_cast<double>(kMaxYamlNodes), "", "YAML nodes per file"},
    InputLimit{"agents", static_cast<double>(kMaxAgents), "", "pedestrians per scenario"},
    InputLimit{"waypoints", static_cast<double>(kMaxWaypoints), "", "waypoints per pedestrian"},
    InputLimit{"timeout", kMaxTimeout, "s", "episode time limit"},
    InputLimit{"coordinate", kMaxCoordinate, "m", "|x|, |y| of any point"},
    InputLimit{"wall_segments", static_cast<double>(kMaxWallSegments), "",
               "wall edges of a world or ROS map"},
    InputLimit{"grid_cells", static_cast<double>(kMaxGridCells), "", "occupancy-grid cells"},
    InputLimit{"pixels", static_cast<double>(kMaxPixels), "", "pixels of a ROS map image"},
    InputLimit{"min_map_resolution", kMinMapResolution, "m/px", "ROS map resolution, lower"},
    InputLimit{"max_map_resolution", kMaxMapResolution, "m/px", "ROS map resolution, upper"},
    InputLimit{"warn_episode_cost", kWarnEpisodeCost, "episodes",
               "predicted work that warns, in committed episodes"},
    InputLimit{"max_episode_cost", kMaxEpisodeCost, "episodes",
               "predicted work refused without --allow-long"},
    InputLimit{"scan_stack", kMaxScanStack, "", "Python: scans per observation"},
    InputLimit{"envs", kMaxEnvs, "", "Python: slots of one VecEnv"},
};

}  // namespace

std::span<const InputLimit> InputLimitTable() { return kTable; }

}  // namespace dgap::sim::limits
