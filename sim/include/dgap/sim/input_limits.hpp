// SPDX-License-Identifier: MIT
#pragma once

// The one table of limits that bound what a hostile input can cost. Every reader (scenario
// YAML, world YAML, ROS map YAML and image, Arena JSON, results JSONL, the Python entry points)
// checks against these constants; `InputLimitTable()` lists them for the README's contract
// section and for the Python package (`dgap.LIMITS`), and a test keeps the README in step.

#include <cstddef>
#include <cstdint>
#include <span>

namespace dgap::sim::limits {

inline constexpr std::uintmax_t kMaxYamlBytes = 64u << 20;  ///< any YAML file [bytes]
inline constexpr std::uintmax_t kMaxJsonBytes = 16u << 20;  ///< an Arena JSON scenario [bytes]
inline constexpr int kMaxNesting = 64;                      ///< YAML/JSON nesting levels [-]
/// YAML nodes per file, counted before any node is built: a node costs the reader a few
/// hundred bytes, so this bounds its memory whatever the file's layout [-].
inline constexpr std::size_t kMaxYamlNodes = 500'000;
inline constexpr std::size_t kMaxAgents = 1000;      ///< pedestrians per scenario, any format [-]
inline constexpr std::size_t kMaxWaypoints = 10000;  ///< waypoints per pedestrian [-]
inline constexpr double kMaxTimeout = 86400.0;       ///< episode time limit [s] (one day)
inline constexpr double kMaxCoordinate = 1e6;        ///< |x|, |y| of any point [m]
inline constexpr std::size_t kMaxWallSegments = 100'000;  ///< wall edges of a world or map [-]
inline constexpr long long kMaxGridCells = 25'000'000;    ///< occupancy-grid cells of a world [-]
inline constexpr long long kMaxPixels = 25'000'000;       ///< pixels of a ROS map image [-]
inline constexpr double kMinMapResolution = 1e-3;         ///< ROS map resolution, lower [m/px]
inline constexpr double kMaxMapResolution = 1000.0;       ///< ROS map resolution, upper [m/px]
/// The cost guard, in committed episodes (15 agents for 300 s at physics_dt 0.005 s; the work
/// grows with physics steps × agents²): above the first a warning, above the second the episode
/// is refused unless --allow-long (Python: allow_long=True) [-].
inline constexpr double kWarnEpisodeCost = 8.0;
inline constexpr double kMaxEpisodeCost = 500.0;
inline constexpr int kMaxScanStack = 64;  ///< Python: scans kept per observation [-]
inline constexpr int kMaxEnvs = 256;      ///< Python: slots of one VecEnv [-]

/// One row of the limits table.
struct InputLimit {
  const char* name;     ///< the key Python's dgap.LIMITS uses
  double value;         ///< in `unit`
  const char* unit;     ///< "" when a count
  const char* applies;  ///< what it bounds, for people
};

/// Every limit above, in the order the README lists them.
std::span<const InputLimit> InputLimitTable();

}  // namespace dgap::sim::limits
