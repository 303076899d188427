// SPDX-License-Identifier: MIT
#include "dgap/sim/static_map.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <limits>

#include "dgap/sim/input_error.hpp"
#include "dgap/sim/yaml_reader.hpp"
#include "segment_geometry.hpp"
#include "static_map_loaders.hpp"

namespace dgap::sim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kBucketSize = 0.5;           // [m]; a few pixel-edge walls per bucket
constexpr long long kMaxBuckets = 4'000'000;  // larger maps get bigger buckets

struct Nearest {
  double distance{kInf};
  Eigen::Vector2d point{0.0, 0.0};
};

bool IndexUsable(const StaticMap& map) {
  return !map.index.Empty() && map.index.wall_count == map.walls.size();
}

int ClampedBucket(double v, double origin, double bucket, int n) {
  const double b = std::floor((v - origin) / bucket);
  return static_cast<int>(std::clamp(b, -1.0, static_cast<double>(n)));
}

/// Calls fn(segment index) for every wall that may meet the box [lo, hi]; stops when fn returns
/// false. Without a usable index it visits every wall.
template <class Fn>
bool ForEachWallNear(const StaticMap& map, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                     Fn&& fn) {
  if (!IndexUsable(map)) {
    for (std::uint32_t i = 0; i < map.walls.size(); ++i) {
      if (!fn(i)) return false;
    }
    return true;
  }
  const SegmentIndex& index = map.index;
  const int x0 = std::max(0, ClampedBucket(lo.x(), index.origin.x(), index.bucket, index.nx));
  const int y0 = std::max(0, ClampedBucket(lo.y(), index.origin.y(), index.bucket, index.ny));
  const int x1 =
      std::min(index.nx - 1, ClampedBucket(hi.x(), index.origin.x(), index.bucket, index.nx));
  const int y1 =
      std::min(index.ny - 1, ClampedBucket(hi.y(), index.origin.y(), index.bucket, index.ny));
  for (int iy = y0; iy <= y1; ++iy) {
    for (int ix = x0; ix <= x1; ++ix) {
      const std::size_t b = static_cast<std::size_t>(iy) * index.nx + ix;
      for (std::uint32_t k = index.first[b]; k < index.first[b + 1]; ++k) {
        if (!fn(index.items[k])) return false;
      }
    }
  }
  return true;
}

void ScanBucket(const StaticMap& map, std::size_t b, const Eigen::Vector2d& p, Nearest& best) {
  for (std::uint32_t k = map.index.first[b]; k < map.index.first[b + 1]; ++k) {
    const Segment& s = map.walls[map.index.items[k]];
    const Eigen::Vector2d q = geometry::ClosestPointOnSegment(p, s.a, s.b);
    const double d = (p - q).norm();
    if (d < best.distance) best = {d, q};
  }
}

/// Nearest wall by growing square rings of buckets around p until no closer wall can remain.
Nearest FindNearestWall(const StaticMap& map, const Eigen::Vector2d& p) {
  Nearest best;
  if (!IndexUsable(map)) {
    for (const Segment& s : map.walls) {
      const Eigen::Vector2d q = geometry::ClosestPointOnSegment(p, s.a, s.b);
      const double d = (p - q).norm();
      if (d < best.distance) best = {d, q};
    }
    return best;
  }
  const SegmentIndex& index = map.index;
  const double fx = std::floor((p.x() - index.origin.x()) / index.bucket);
  const double fy = std::floor((p.y() - index.origin.y()) / index.bucket);
  const long long bx = static_cast<long long>(std::clamp(fx, -1e9, 1e9));
  const long long by = static_cast<long long>(std::clamp(fy, -1e9, 1e9));
  const long long nx = index.nx;
  const long long ny = index.ny;
  const long long k0 = std::max({0LL, -bx, bx - (nx - 1), -by, by - (ny - 1)});
  for (long long k = k0;; ++k) {
    const long long ylo = std::max(0LL, by - k);
    const long long yhi = std::min(ny - 1, by + k);
    for (long long iy = ylo; iy <= yhi; ++iy) {
      const bool edge_row = (iy == by - k || iy == by + k);
      const long long step = edge_row ? 1 : 2 * k;
      for (long long ix = bx - k; ix <= bx + k; ix += std::max(step, 1LL)) {
        if (ix < 0 || ix >= nx) continue;
        const Eigen::Vector2d lo = index.origin + index.bucket * Eigen::Vector2d(ix, iy);
        const Eigen::Vector2d hi = lo + Eigen::Vector2d::Constant(index.bucket);
        if (geometry::PointBoxDistance(p, lo, hi) >= best.distance) continue;
        ScanBucket(map, static_cast<std::size_t>(iy * nx + ix), p, best);
      }
    }
    // Every bucket outside ring k is at least k buckets away from the one holding p.
    const bool covers_all = bx - k <= 0 && by - k <= 0 && bx + k >= nx - 1 && by + k >= ny - 1;
    if (covers_all || best.distance <= static_cast<double>(k) * index.bucket) return best;
  }
}

}  // namespace

int OccupancyGrid::CellX(double x) const {
  return static_cast<int>(
      std::clamp(std::floor((x - origin.x()) / resolution), -1.0, static_cast<double>(width)));
}

int OccupancyGrid::CellY(double y) const {
  return static_cast<int>(
      std::clamp(std::floor((y - origin.y()) / resolution), -1.0, static_cast<double>(height)));
}

Eigen::Vector2d OccupancyGrid::CellCenter(int ix, int iy) const {
  return origin + resolution * Eigen::Vector2d(ix + 0.5, iy + 0.5);
}

void StaticMap::BuildIndex() {
  index = SegmentIndex{};
  Eigen::Vector2d lo = min;
  Eigen::Vector2d hi = max;
  for (const Segment& s : walls) {
    lo = lo.cwiseMin(s.a).cwiseMin(s.b);
    hi = hi.cwiseMax(s.a).cwiseMax(s.b);
  }
  const Eigen::Vector2d size = (hi - lo).cwiseMax(1e-6);
  double bucket = kBucketSize;
  while (std::ceil(size.x() / bucket) * std::ceil(size.y() / bucket) > kMaxBuckets) bucket *= 2.0;
  index.origin = lo;
  index.bucket = bucket;
  index.nx = static_cast<int>(std::ceil(size.x() / bucket)) + 1;
  index.ny = static_cast<int>(std::ceil(size.y() / bucket)) + 1;
  index.wall_count = walls.size();

  // Two passes (count, then fill) give a compact bucket → segments table.
  std::vector<std::uint32_t> counts(static_cast<std::size_t>(index.nx) * index.ny + 1, 0);
  const auto visit = [&](std::uint32_t i, auto&& emit) {
    const Segment& s = walls[i];
    const Eigen::Vector2d slo = s.a.cwiseMin(s.b);
    const Eigen::Vector2d shi = s.a.cwiseMax(s.b);
    const int x0 = ClampedBucket(slo.x(), lo.x(), bucket, index.nx);
    const int y0 = ClampedBucket(slo.y(), lo.y(), bucket, index.ny);
    const int x1 = std::min(index.nx - 1, ClampedBucket(shi.x(), lo.x(), bucket, index.nx));
    const int y1 = std::min(index.ny - 1, ClampedBucket(shi.y(), lo.y(), bucket, index.ny));
    const double eps = 1e-9 * bucket;
    for (int iy = std::max(0, y0); iy <= y1; ++iy) {
      for (int ix = std::max(0, x0); ix <= x1; ++ix) {
        const Eigen::Vector2d blo = lo + bucket * Eigen::Vector2d(ix, iy);
        const Eigen::Vector2d bhi = blo + Eigen::Vector2d::Constant(bucket);
        if (geometry::SegmentTouchesBox(s.a, s.b, blo.array() - eps, bhi.array() + eps)) {
          emit(static_cast<std::size_t>(iy) * index.nx + ix);
        }
      }
    }
  };
  for (std::uint32_t i = 0; i < walls.size(); ++i) {
    visit(i, [&](std::size_t b) { ++counts[b + 1]; });
  }
  for (std::size_t b = 1; b < counts.size(); ++b) counts[b] += counts[b - 1];
  index.first = counts;
  index.items.resize(counts.back());
  for (std::uint32_t i = 0; i < walls.size(); ++i) {
    visit(i, [&](std::size_t b) { index.items[counts[b]++] = i; });
  }
}

double StaticMap::WallDistance(const Eigen::Vector2d& p) const {
  return FindNearestWall(*this, p).distance;
}

Eigen::Vector2d StaticMap::NearestWallPoint(const Eigen::Vector2d& p) const {
  const Nearest nearest = FindNearestWall(*this, p);
  return std::isfinite(nearest.distance) ? nearest.point : p;
}

bool StaticMap::IsFree(const Eigen::Vector2d& p, double clearance) const {
  assert(clearance >= 0.0);
  if (!(p.x() >= min.x() && p.y() >= min.y() && p.x() <= max.x() && p.y() <= max.y())) {
    return false;
  }
  if (!grid.cells.empty() && grid.Occupied(grid.CellX(p.x()), grid.CellY(p.y()))) return false;
  const Eigen::Vector2d r = Eigen::Vector2d::Constant(clearance);
  return ForEachWallNear(*this, p - r, p + r, [&](std::uint32_t i) {
    const double d = geometry::PointSegmentDistance(p, walls[i].a, walls[i].b);
    return d > 0.0 && d >= clearance;
  });
}

bool StaticMap::SegmentClear(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                             double clearance) const {
  assert(clearance >= 0.0);
  const Eigen::Vector2d r = Eigen::Vector2d::Constant(clearance);
  const Eigen::Vector2d lo = a.cwiseMin(b) - r;
  const Eigen::Vector2d hi = a.cwiseMax(b) + r;
  if (!IndexUsable(*this)) {
    return ForEachWallNear(*this, lo, hi, [&](std::uint32_t i) {
      const double d = geometry::SegmentSegmentDistance(a, b, walls[i].a, walls[i].b);
      return d > 0.0 && d >= clearance;
    });
  }
  // Walk only the buckets the inflated segment can reach, not its whole bounding box.
  const SegmentIndex& ix = index;
  const int x0 = std::max(0, ClampedBucket(lo.x(), ix.origin.x(), ix.bucket, ix.nx));
  const int y0 = std::max(0, ClampedBucket(lo.y(), ix.origin.y(), ix.bucket, ix.ny));
  const int x1 = std::min(ix.nx - 1, ClampedBucket(hi.x(), ix.origin.x(), ix.bucket, ix.nx));
  const int y1 = std::min(ix.ny - 1, ClampedBucket(hi.y(), ix.origin.y(), ix.bucket, ix.ny));
  for (int by = y0; by <= y1; ++by) {
    for (int bx = x0; bx <= x1; ++bx) {
      const Eigen::Vector2d blo = ix.origin + ix.bucket * Eigen::Vector2d(bx, by);
      const Eigen::Vector2d bhi = blo + Eigen::Vector2d::Constant(ix.bucket);
      if (!geometry::SegmentTouchesBox(a, b, blo - r, bhi + r)) continue;
      const std::size_t k = static_cast<std::size_t>(by) * ix.nx + bx;
      for (std::uint32_t j = ix.first[k]; j < ix.first[k + 1]; ++j) {
        const Segment& w = walls[ix.items[j]];
        const double d = geometry::SegmentSegmentDistance(a, b, w.a, w.b);
        if (d <= 0.0 || d < clearance) return false;
      }
    }
  }
  return true;
}

StaticMap LoadWorld(const std::string& path) {
  const YAML::Node root = LoadYamlFile(path);
  if (!root.IsMap()) throw InputError(path, LineOf(root), "", "expected a mapping of key: value");
  StaticMap map;
  if (root["image"]) {
    map = LoadRosMap(root, path);
  } else if (root["walls"]) {
    map = LoadDgapWorld(root, path);
  } else {
    throw InputError(path, LineOf(root), "",
                     "not a world file: expected 'walls' (dgap world) or 'image' (ROS map_server "
                     "map)");
  }
  map.source = path;
  map.inputs.insert(map.inputs.begin(), path);
  if (map.index.wall_count != map.walls.size() || map.index.Empty()) map.BuildIndex();
  return map;
}

std::string RenderAscii(const StaticMap& map, double cell) {
  assert(cell > 0.0);
  const Eigen::Vector2d size = map.max - map.min;
  const int cols = std::max(1, static_cast<int>(std::ceil(size.x() / cell - 1e-9)));
  const int rows = std::max(1, static_cast<int>(std::ceil(size.y() / cell - 1e-9)));
  std::vector<char> chars(static_cast<std::size_t>(cols) * rows, '.');
  const auto mark = [&](const Eigen::Vector2d& p) {
    const int c = static_cast<int>(std::floor((p.x() - map.min.x()) / cell));
    const int r = static_cast<int>(std::floor((p.y() - map.min.y()) / cell));
    if (c >= 0 && r >= 0 && c < cols && r < rows)
      chars[static_cast<std::size_t>(r) * cols + c] = '#';
  };
  const OccupancyGrid& g = map.grid;
  for (int iy = 0; iy < g.height; ++iy) {
    for (int ix = 0; ix < g.width; ++ix) {
      if (g.Occupied(ix, iy)) mark(g.CellCenter(ix, iy));
    }
  }
  const double step = 0.25 * std::min(cell, g.width > 0 ? g.resolution : cell);
  for (const Segment& s : map.walls) {
    const int n = 1 + static_cast<int>((s.b - s.a).norm() / step);
    for (int i = 0; i <= n; ++i) mark(s.a + (s.b - s.a) * (static_cast<double>(i) / n));
  }
  std::string out;
  out.reserve(static_cast<std::size_t>(rows) * (cols + 8));
  for (int r = rows - 1; r >= 0; --r) {
    char label[16] = "      ";
    if ((rows - 1 - r) % 4 == 0) {
      std::snprintf(label, sizeof label, "%6.1f", map.min.y() + (r + 1) * cell);
    }
    out += label;
    out.append(&chars[static_cast<std::size_t>(r) * cols], static_cast<std::size_t>(cols));
    out += '\n';
  }
  return out;
}

}  // namespace dgap::sim
