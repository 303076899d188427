// SPDX-License-Identifier: MIT
#pragma once

// The static world: wall segments for Box2D and the laser, plus an occupancy grid for the global
// planner and free-space queries. World frame W: x right, y up, metres. Grid row 0 is the
// bottom row (y = origin.y), unlike image row 0.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace dgap::sim {

/// A wall edge in the world frame [m].
struct Segment {
  Eigen::Vector2d a;
  Eigen::Vector2d b;
};

/// Occupancy grid: cells_[iy * width + ix] != 0 means obstacle.
struct OccupancyGrid {
  double resolution{0.05};           ///< cell edge [m]
  Eigen::Vector2d origin{0.0, 0.0};  ///< world position of the bottom-left corner of cell (0,0) [m]
  int width{0};                      ///< cells along x
  int height{0};                     ///< cells along y
  std::vector<std::uint8_t> cells;   ///< width*height, row-major from the bottom row

  bool InBounds(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < width && iy < height; }
  /// Out-of-bounds cells count as occupied.
  bool Occupied(int ix, int iy) const {
    return !InBounds(ix, iy) || cells[static_cast<std::size_t>(iy) * width + ix] != 0;
  }
  int CellX(double x) const;
  int CellY(double y) const;
  Eigen::Vector2d CellCenter(int ix, int iy) const;
};

/// Uniform-grid bucket index of wall segments, built once at load time (StaticMap::BuildIndex).
/// Each bucket lists the segments that touch it, so the free-space queries only look at walls
/// near the query instead of all of them. Chosen over a distance transform on the grid because it
/// gives exact distances to the zero-thickness wall segments at any resolution.
struct SegmentIndex {
  Eigen::Vector2d origin{0.0, 0.0};  ///< lower-left corner of bucket (0,0) [m]
  double bucket{0.5};                ///< bucket edge [m]
  int nx{0};                         ///< buckets along x
  int ny{0};                         ///< buckets along y
  std::size_t wall_count{0};         ///< walls.size() when built; a mismatch means stale
  std::vector<std::uint32_t> first;  ///< nx*ny+1 offsets into `items`, row-major from the bottom
  std::vector<std::uint32_t> items;  ///< segment indices per bucket, ascending

  bool Empty() const { return nx == 0 || ny == 0; }
};

/// Static geometry of one world, whatever file it came from.
struct StaticMap {
  std::string name;               ///< world name, e.g. "hospital"
  std::string source;             ///< path of the file it was loaded from
  /// Every file the map was read from: `source`, then a ROS map's image (for caches that must
  /// notice an edit).
  std::vector<std::string> inputs;
  Eigen::Vector2d min{0.0, 0.0};  ///< lower-left corner of the map's extent [m]
  Eigen::Vector2d max{0.0, 0.0};  ///< upper-right corner of the map's extent [m]
  std::vector<Segment> walls;     ///< every wall edge (solid for robot, pedestrians, laser)
  OccupancyGrid grid;             ///< rasterised obstacles (walls and filled shapes)
  std::vector<Eigen::Vector2d> free_hints;  ///< points known to be in free space (may be empty)
  SegmentIndex index;                       ///< bucket index of `walls` (see BuildIndex)

  /// (Re)builds `index` from `walls` and the extent. LoadWorld calls it; call it again after
  /// editing `walls` by hand. Queries fall back to a linear scan while the index is stale.
  void BuildIndex();

  /// Distance from p to the nearest wall segment [m]; +inf when there are none.
  double WallDistance(const Eigen::Vector2d& p) const;
  /// Nearest point on any wall to p (p itself when there are none).
  Eigen::Vector2d NearestWallPoint(const Eigen::Vector2d& p) const;
  /// True when p is inside the extent, not in an occupied cell, and at least `clearance` from
  /// every wall (a point on a wall is never free, even for clearance 0).
  bool IsFree(const Eigen::Vector2d& p, double clearance) const;
  /// True when the straight segment a→b keeps at least `clearance` from every wall and touches
  /// none. Only walls are tested: neither the extent nor the grid.
  bool SegmentClear(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double clearance) const;
};

/// Loads a world: our YAML world format (has `walls`) or a ROS map_server YAML (has `image`).
/// @throws InputError on any malformed or missing input, naming file, line and key.
StaticMap LoadWorld(const std::string& path);

/// Debug picture of the map, top row first: one character per `cell` × `cell` metres, '#' when
/// any occupied grid cell or wall falls in it, '.' otherwise; a y label every 4 rows.
std::string RenderAscii(const StaticMap& map, double cell);

}  // namespace dgap::sim
