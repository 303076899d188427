// SPDX-License-Identifier: MIT
// Reader for our own YAML world format (see worlds/README section of the project README):
// bounds, grid resolution, walls as segments / polylines / filled rects / filled polygons, and
// free-space hints. Every shape is checked strictly and rasterised into the occupancy grid.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "dgap/sim/input_error.hpp"
#include "dgap/sim/input_limits.hpp"
#include "dgap/sim/yaml_reader.hpp"
#include "segment_geometry.hpp"
#include "static_map_loaders.hpp"

namespace dgap::sim {

namespace {

constexpr double kMinLength = 1e-9;  // [m]; shorter edges are degenerate
using limits::kMaxGridCells;         // 25 M cells, e.g. 250 × 250 m at 0.05 m
using limits::kMaxWallSegments;

enum class ShapeKind { kSegment, kPolyline, kRect, kPolygon };

struct Shape {
  ShapeKind kind{ShapeKind::kSegment};
  std::vector<Eigen::Vector2d> points;  ///< vertices in order (rect: its 4 corners)
  bool closed{false};                   ///< last vertex joins the first
  bool filled{false};                   ///< interior is solid
};

std::string Indexed(const std::string& key, std::size_t i) {
  return key + "[" + std::to_string(i) + "]";
}

class WorldReader {
 public:
  WorldReader(const YAML::Node& root, std::string path)
      : root_(root), top_(root, path), path_(std::move(path)) {}

  StaticMap Read();

 private:
  Eigen::Vector2d ReadPoint(const YAML::Node& node, const std::string& key) const;
  /// `line`: the key's line, for errors about the list as a whole.
  std::vector<Eigen::Vector2d> ReadPoints(const YAML::Node& node, const std::string& key, int line,
                                          std::size_t min_count, const std::string& what) const;
  Shape ReadShape(const YAML::Node& node, const std::string& key) const;
  void CheckEdges(const std::vector<Eigen::Vector2d>& pts, bool closed, const YAML::Node& node,
                  const std::string& key) const;
  void CheckPolygon(const std::vector<Eigen::Vector2d>& pts, const YAML::Node& node,
                    const std::string& key, int line) const;

  YAML::Node root_;
  YamlMap top_;
  std::string path_;
  Eigen::Vector2d min_{0.0, 0.0};
  Eigen::Vector2d max_{0.0, 0.0};
};

Eigen::Vector2d WorldReader::ReadPoint(const YAML::Node& node, const std::string& key) const {
  const Eigen::Vector2d p = ReadVec2(node, path_, key);
  const double tol = 1e-9 * std::max(1.0, (max_ - min_).norm());
  if (p.x() < min_.x() - tol || p.y() < min_.y() - tol || p.x() > max_.x() + tol ||
      p.y() > max_.y() + tol) {
    throw InputError(
        path_, LineOf(node), key,
        "point (" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + ") lies outside bounds");
  }
  return p.cwiseMax(min_).cwiseMin(max_);
}

std::vector<Eigen::Vector2d> WorldReader::ReadPoints(const YAML::Node& node, const std::string& key,
                                                     int line, std::size_t min_count,
                                                     const std::string& what) const {
  if (!node.IsSequence()) {
    throw InputError(path_, line, key, "expected a list of [x, y] points");
  }
  if (node.size() < min_count) {
    throw InputError(path_, line, key,
                     what + " needs at least " + std::to_string(min_count) + " points, got " +
                         std::to_string(node.size()));
  }
  if (node.size() > kMaxWallSegments + 1) {
    throw InputError(path_, line, key,
                     "at most " + std::to_string(kMaxWallSegments) + " wall edges per world (got " +
                         std::to_string(node.size()) + " points)");
  }
  std::vector<Eigen::Vector2d> pts;
  pts.reserve(node.size());
  for (std::size_t i = 0; i < node.size(); ++i) pts.push_back(ReadPoint(node[i], Indexed(key, i)));
  return pts;
}

void WorldReader::CheckEdges(const std::vector<Eigen::Vector2d>& pts, bool closed,
                             const YAML::Node& node, const std::string& key) const {
  const std::size_t n = pts.size();
  const std::size_t edges = closed ? n : n - 1;
  for (std::size_t i = 0; i < edges; ++i) {
    if ((pts[(i + 1) % n] - pts[i]).norm() < kMinLength) {
      throw InputError(path_, LineOf(node[(i + 1) % n]), Indexed(key, (i + 1) % n),
                       "zero-length edge: repeats the previous point");
    }
  }
}

void WorldReader::CheckPolygon(const std::vector<Eigen::Vector2d>& pts, const YAML::Node& node,
                               const std::string& key, int line) const {
  const std::size_t n = pts.size();
  double twice_area = 0.0;
  for (std::size_t i = 0; i < n; ++i) twice_area += geometry::Cross(pts[i], pts[(i + 1) % n]);
  if (std::abs(twice_area) < 1e-12) {
    throw InputError(path_, line, key, "polygon has zero area");
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through the closing edge
      if (geometry::SegmentsIntersect(pts[i], pts[i + 1], pts[j], pts[(j + 1) % n])) {
        throw InputError(path_, LineOf(node[j]), key,
                         "polygon is self-intersecting (edges " + std::to_string(i) + " and " +
                             std::to_string(j) + ")");
      }
    }
  }
}

Shape WorldReader::ReadShape(const YAML::Node& node, const std::string& key) const {
  YamlMap item(node, path_, key);
  const char* kinds[] = {"segment", "polyline", "rect", "polygon"};
  int found = -1;
  for (int k = 0; k < 4; ++k) {
    if (!item.Has(kinds[k])) continue;
    if (found >= 0) {
      item.Fail(kinds[k],
                std::string("a wall has exactly one shape; already has '") + kinds[found] + "'");
    }
    found = k;
  }
  if (found < 0) item.Fail("", "a wall needs one of: segment, polyline, rect, polygon");
  const std::string shape_key = item.KeyPath(kinds[found]);
  const YAML::Node shape_node = item.Node(kinds[found]);
  const int shape_line = item.LineOfKey(kinds[found]);
  Shape shape;
  shape.kind = static_cast<ShapeKind>(found);
  switch (shape.kind) {
    case ShapeKind::kSegment:
      if (shape_node.IsSequence() && shape_node.size() != 2) {
        item.Fail(kinds[found], "a segment is exactly two points [[x0, y0], [x1, y1]]");
      }
      shape.points = ReadPoints(shape_node, shape_key, shape_line, 2, "a segment");
      CheckEdges(shape.points, false, shape_node, shape_key);
      break;
    case ShapeKind::kPolyline:
      shape.closed = item.Get<bool>("closed", false);
      shape.points = ReadPoints(shape_node, shape_key, shape_line, shape.closed ? 3 : 2,
                                shape.closed ? "a closed polyline" : "a polyline");
      CheckEdges(shape.points, shape.closed, shape_node, shape_key);
      break;
    case ShapeKind::kRect: {
      YamlMap rect(shape_node, path_, shape_key);
      const Eigen::Vector2d lo = ReadPoint(rect.Node("min"), rect.KeyPath("min"));
      const Eigen::Vector2d hi = ReadPoint(rect.Node("max"), rect.KeyPath("max"));
      rect.Finish();
      if (!(hi.x() - lo.x() >= kMinLength && hi.y() - lo.y() >= kMinLength)) {
        rect.Fail("max", "rect max must exceed min in both x and y");
      }
      shape.points = {lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}};
      shape.closed = true;
      shape.filled = true;
      break;
    }
    case ShapeKind::kPolygon:
      shape.points = ReadPoints(shape_node, shape_key, shape_line, 3, "a polygon");
      CheckEdges(shape.points, true, shape_node, shape_key);
      CheckPolygon(shape.points, shape_node, shape_key, shape_line);
      shape.closed = true;
      shape.filled = true;
      break;
  }
  item.Finish();
  return shape;
}

/// Marks every cell the segment a-b passes through (its supercover).
void MarkSegmentCells(OccupancyGrid& g, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d u = (a - g.origin) / g.resolution;
  const Eigen::Vector2d v = (b - g.origin) / g.resolution;
  const auto mark_row = [&](int iy, double x0, double x1) {
    if (iy < 0 || iy >= g.height) return;
    const int c0 = std::max(0, static_cast<int>(std::floor(std::min(x0, x1))));
    const int c1 = std::min(g.width - 1, static_cast<int>(std::floor(std::max(x0, x1))));
    for (int ix = c0; ix <= c1; ++ix) g.cells[static_cast<std::size_t>(iy) * g.width + ix] = 1;
  };
  const double ylo = std::min(u.y(), v.y());
  const double yhi = std::max(u.y(), v.y());
  if (yhi - ylo < 1e-12) {
    mark_row(static_cast<int>(std::floor(ylo)), u.x(), v.x());
    return;
  }
  for (int iy = static_cast<int>(std::floor(ylo)); iy <= static_cast<int>(std::floor(yhi)); ++iy) {
    // Part of the segment inside the row's band [iy, iy+1].
    const double t0 = std::clamp((iy - u.y()) / (v.y() - u.y()), 0.0, 1.0);
    const double t1 = std::clamp((iy + 1 - u.y()) / (v.y() - u.y()), 0.0, 1.0);
    mark_row(iy, u.x() + t0 * (v.x() - u.x()), u.x() + t1 * (v.x() - u.x()));
  }
}

/// Marks the cells whose centre lies inside the polygon (even-odd scanline fill).
void FillPolygonCells(OccupancyGrid& g, const std::vector<Eigen::Vector2d>& pts) {
  double ymin = pts[0].y();
  double ymax = pts[0].y();
  for (const Eigen::Vector2d& p : pts) {
    ymin = std::min(ymin, p.y());
    ymax = std::max(ymax, p.y());
  }
  const int r0 = std::max(0, g.CellY(ymin));
  const int r1 = std::min(g.height - 1, g.CellY(ymax));
  std::vector<double> xs;
  for (int iy = r0; iy <= r1; ++iy) {
    const double yc = g.CellCenter(0, iy).y();
    xs.clear();
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const Eigen::Vector2d& p = pts[i];
      const Eigen::Vector2d& q = pts[(i + 1) % pts.size()];
      if ((p.y() <= yc) != (q.y() <= yc)) {
        xs.push_back(p.x() + (yc - p.y()) / (q.y() - p.y()) * (q.x() - p.x()));
      }
    }
    std::sort(xs.begin(), xs.end());
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
      // Cells with centre in [xs[k], xs[k+1]].
      const int c0 =
          std::max(0, static_cast<int>(std::ceil((xs[k] - g.origin.x()) / g.resolution - 0.5)));
      const int c1 =
          std::min(g.width - 1,
                   static_cast<int>(std::floor((xs[k + 1] - g.origin.x()) / g.resolution - 0.5)));
      for (int ix = c0; ix <= c1; ++ix) g.cells[static_cast<std::size_t>(iy) * g.width + ix] = 1;
    }
  }
}

StaticMap WorldReader::Read() {
  StaticMap map;
  map.name = top_.Get<std::string>("name", std::filesystem::path(path_).stem().string());
  {
    YamlMap bounds = top_.Map("bounds");
    min_ = bounds.Get<Eigen::Vector2d>("min");
    max_ = bounds.Get<Eigen::Vector2d>("max");
    bounds.Finish();
    if (!(max_.x() > min_.x() && max_.y() > min_.y())) {
      bounds.Fail("max", "bounds.max must exceed bounds.min in both x and y");
    }
  }
  map.min = min_;
  map.max = max_;

  OccupancyGrid& g = map.grid;
  g.resolution = top_.Get<double>("resolution", 0.05);
  if (!(g.resolution > 0.0)) top_.Fail("resolution", "must be > 0 [m]");
  const Eigen::Vector2d cells = (max_ - min_) / g.resolution;
  if (cells.x() * cells.y() > static_cast<double>(kMaxGridCells)) {
    top_.Fail("resolution", "too fine for these bounds: more than " +
                                std::to_string(kMaxGridCells) + " grid cells");
  }
  g.origin = min_;
  g.width = std::max(1, static_cast<int>(std::ceil(cells.x() - 1e-9)));
  g.height = std::max(1, static_cast<int>(std::ceil(cells.y() - 1e-9)));
  g.cells.assign(static_cast<std::size_t>(g.width) * g.height, 0);

  // Every top-level key is checked before any wall is built: a misspelt key in a large file
  // costs the parse, not the geometry.
  const YAML::Node walls = top_.Node("walls");
  if (!walls.IsSequence()) top_.Fail("walls", "expected a list of shapes");
  YAML::Node hints;
  if (top_.Has("free_hints")) {
    hints = top_.Node("free_hints");
    if (!hints.IsSequence()) top_.Fail("free_hints", "expected a list of [x, y] points");
  } else if (root_["free_hints"]) {
    top_.Fail("free_hints", "expected a list of [x, y] points (omit the key for none)");
  }
  top_.Finish();

  for (std::size_t i = 0; i < walls.size(); ++i) {
    const Shape shape = ReadShape(walls[i], Indexed("walls", i));
    const std::size_t n = shape.points.size();
    const std::size_t edges = shape.closed ? n : n - 1;
    if (map.walls.size() + edges > kMaxWallSegments) {
      throw InputError(path_, LineOf(walls[i]), Indexed("walls", i),
                       "at most " + std::to_string(kMaxWallSegments) + " wall edges per world");
    }
    for (std::size_t e = 0; e < edges; ++e) {
      const Segment s{shape.points[e], shape.points[(e + 1) % n]};
      map.walls.push_back(s);
      MarkSegmentCells(g, s.a, s.b);
    }
    if (shape.filled) FillPolygonCells(g, shape.points);
  }
  for (std::size_t i = 0; hints && i < hints.size(); ++i) {
    map.free_hints.push_back(ReadPoint(hints[i], Indexed("free_hints", i)));
  }

  map.BuildIndex();
  for (std::size_t i = 0; i < map.free_hints.size(); ++i) {
    if (!map.IsFree(map.free_hints[i], 0.0)) {
      throw InputError(path_, LineOf(hints[i]), Indexed("free_hints", i),
                       "hint is not in free space (inside a filled shape or on a wall)");
    }
  }
  return map;
}

}  // namespace

StaticMap LoadDgapWorld(const YAML::Node& root, const std::string& path) {
  return WorldReader(root, path).Read();
}

}  // namespace dgap::sim
