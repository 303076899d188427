// SPDX-License-Identifier: MIT
#pragma once

// Export of any world as a ROS map_server map (YAML + PGM), so that ROS and Arena-Rosnav users
// can load our worlds and so that the benchmark can be run on a pixel version of them.

#include <string>

#include "dgap/sim/static_map.hpp"

namespace dgap::sim {

/// Rasterises `map` at `resolution` [m/pixel] over its extent (grid origin = map.min). A pixel
/// is an obstacle when more than half of the map's own grid cells whose centres fall in it are
/// occupied (the inside of solid shapes) or a wall edge passes through its interior (a wall is
/// never lost; solid shapes' edges on pixel boundaries stay where they are). A zero-thickness
/// wall along pixel boundaries becomes the one-pixel row above / column right of it.
/// @throws InputError when resolution is not > 0 or the grid would be too large.
OccupancyGrid RasteriseMap(const StaticMap& map, double resolution);

/// Writes `grid` as `yaml_path` plus the PGM beside it (same stem, `.pgm`): P5, 0 = obstacle,
/// 254 = free, row 0 on top; YAML with image, resolution, origin [x, y, 0], negate 0,
/// occupied_thresh 0.65, free_thresh 0.196. LoadWorld reads the result back.
/// @throws InputError when a file cannot be written.
void WriteRosMap(const OccupancyGrid& grid, const std::string& yaml_path);

}  // namespace dgap::sim
