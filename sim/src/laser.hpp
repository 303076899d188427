// SPDX-License-Identifier: MIT
#pragma once

// Fast queries against the static walls and the 360° laser built on them.
//
// WallIndex is a uniform grid over the wall segments, built once per world. Each cell keeps two
// lists, both stored as contiguous copies of the segment data so a query walks memory linearly:
//   * its bucket: every segment that touches the cell (used by the ray-cast DDA);
//   * its nearest candidates: every segment that can be the nearest wall of some point in the
//     cell (used by pedestrians' wall force and the robot's contact check, every physics step).
// Candidates of a cell are the segments whose distance to the cell is at most
// min over segments of their farthest distance to the cell; the nearest segment of any point in
// the cell passes that test, so a query never misses it.
//
// The laser casts rays through the grid (Amanatides–Woo traversal) and against pedestrian
// circles. It is the fast path; Box2D's b2World::RayCast is the reference the tests compare to.

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "dgap/sim/random.hpp"
#include "dgap/sim/static_map.hpp"
#include "dgap/sim/world.hpp"

namespace dgap::sim {

/// A circle seen by the laser (pedestrian body or leg) [m].
struct Circle {
  Eigen::Vector2d centre{0.0, 0.0};
  double radius{0.0};
};

/// Closest entry t ≥ 0 of the ray origin + t·dir (dir unit) into the circle, or +inf. A ray that
/// starts inside the circle does not see it (Box2D's convention).
double RayCircle(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir, const Circle& circle);

/// Parameter t ≥ 0 where the ray origin + t·dir meets segment s (two-sided), or +inf. Parallel
/// segments never hit.
double RaySegment(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir, const Segment& s);

class WallIndex {
 public:
  /// @param walls  wall segments [m]
  /// @param min,max extent the grid must cover at least [m] (segments outside extend it)
  /// @param cell_size grid cell edge [m], > 0
  WallIndex(std::span<const Segment> walls, const Eigen::Vector2d& min, const Eigen::Vector2d& max,
            double cell_size);

  /// Distance from p to the nearest wall [m], +inf without walls. Writes the nearest wall point
  /// to `closest` and that wall segment's direction (end − start, not normalised) to `along`
  /// when they are not null (`along` is left alone without walls). Does not allocate.
  double Nearest(const Eigen::Vector2d& p, Eigen::Vector2d* closest,
                 Eigen::Vector2d* along = nullptr) const;

  /// Smallest t in [0, t_max] where origin + t·dir (dir unit) hits a wall, +inf when none.
  double RayCast(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir, double t_max) const;

  std::size_t segment_count() const { return all_.size(); }
  /// Average number of nearest candidates per cell (a cost indicator for benchmarks).
  double MeanCandidates() const;

 private:
  /// Segment a + s·e, s ∈ [0, 1], with 1/|e|² precomputed (0 for a degenerate segment).
  struct Edge {
    double ax, ay, ex, ey, inv_len2;
  };

  static Edge MakeEdge(const Segment& s);
  static double PointEdgeDistance2(double px, double py, const Edge& e, double* qx, double* qy);
  int Cell(int ix, int iy) const { return iy * nx_ + ix; }
  void BuildBuckets();
  void BuildCandidates();
  double BoxMinDistance(int ix, int iy, const Edge& e) const;
  double BoxMaxDistance(int ix, int iy, const Edge& e) const;
  bool EdgeTouchesBox(const Edge& e, double x0, double y0, double x1, double y1) const;

  std::vector<Edge> all_;
  Eigen::Vector2d origin_{0.0, 0.0};  ///< lower-left corner of cell (0, 0)
  double cell_{1.0};
  double inv_cell_{1.0};
  int nx_{0};
  int ny_{0};
  std::vector<std::int32_t> bucket_start_;  ///< nx·ny + 1 offsets into bucket_edges_
  std::vector<Edge> bucket_edges_;
  std::vector<std::int32_t> bucket_ids_;       ///< segment id per bucket entry, build time only
  std::vector<std::int32_t> candidate_start_;  ///< nx·ny + 1 offsets into candidate_edges_
  std::vector<Edge> candidate_edges_;
};

/// The 360° laser: precomputed beam directions, walls through a WallIndex, pedestrians as circles.
class Laser {
 public:
  /// @param noise_seed seed of the Gaussian range noise stream (used only when noise_stddev > 0)
  Laser(const LaserConfig& config, std::uint64_t noise_seed);

  /// Fills `out` for a laser at `origin` with heading `yaw`. Allocates only on the first call.
  void Scan(const WallIndex& walls, std::span<const Circle> circles, const Eigen::Vector2d& origin,
            double yaw, LaserScan* out);

  /// Bearing of beam i relative to the heading [rad].
  double BeamAngle(int i) const;

 private:
  LaserConfig config_;
  std::vector<Eigen::Vector2d> beam_dirs_;   ///< unit directions in the laser frame
  std::vector<Eigen::Vector2d> world_dirs_;  ///< beam directions of the current scan (world)
  Rng noise_;
};

}  // namespace dgap::sim
