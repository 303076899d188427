// SPDX-License-Identifier: MIT
#include "dgap/sim/global_path.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

#include "segment_geometry.hpp"

namespace dgap::sim {

namespace {

constexpr double kSnapRadius = 0.5;  // [m]; how far start/goal may move out of an obstacle
constexpr double kSqrt2 = 1.4142135623730951;

/// Cells the robot centre may not occupy: occupied cells, and cells whose centre is closer than
/// the effective clearance to a wall segment. The effective clearance adds the worst dip of a
/// straight step between two neighbouring cell centres (length ≤ √2·res), so every step of the
/// grid path itself keeps `clearance`.
std::vector<std::uint8_t> InflatedCells(const StaticMap& map, double clearance) {
  const OccupancyGrid& g = map.grid;
  std::vector<std::uint8_t> blocked = g.cells;
  const double c = std::sqrt(clearance * clearance + 0.5 * g.resolution * g.resolution);
  for (const Segment& s : map.walls) {
    const int r0 = std::max(0, g.CellY(std::min(s.a.y(), s.b.y()) - c));
    const int r1 = std::min(g.height - 1, g.CellY(std::max(s.a.y(), s.b.y()) + c));
    for (int iy = r0; iy <= r1; ++iy) {
      // x-range of the part of the wall within c of this row's centre line, widened by c.
      const double yc = g.CellCenter(0, iy).y();
      double tlo = 0.0;
      double thi = 1.0;
      const double dy = s.b.y() - s.a.y();
      if (dy != 0.0) {
        const double ta = (yc - c - s.a.y()) / dy;
        const double tb = (yc + c - s.a.y()) / dy;
        tlo = std::max(0.0, std::min(ta, tb));
        thi = std::min(1.0, std::max(ta, tb));
        if (tlo > thi) continue;
      } else if (std::abs(s.a.y() - yc) > c) {
        continue;
      }
      const double xa = s.a.x() + tlo * (s.b.x() - s.a.x());
      const double xb = s.a.x() + thi * (s.b.x() - s.a.x());
      const int c0 = std::max(0, g.CellX(std::min(xa, xb) - c));
      const int c1 = std::min(g.width - 1, g.CellX(std::max(xa, xb) + c));
      for (int ix = c0; ix <= c1; ++ix) {
        const std::size_t i = static_cast<std::size_t>(iy) * g.width + ix;
        if (blocked[i] == 0 && geometry::PointSegmentDistance(g.CellCenter(ix, iy), s.a, s.b) < c) {
          blocked[i] = 1;
        }
      }
    }
  }
  return blocked;
}

/// The cell of p when it is free, else the free cell nearest to p within kSnapRadius.
std::optional<int> SnapToFree(const OccupancyGrid& g, const std::vector<std::uint8_t>& blocked,
                              const Eigen::Vector2d& p) {
  const int px = g.CellX(p.x());
  const int py = g.CellY(p.y());
  if (g.InBounds(px, py) && blocked[static_cast<std::size_t>(py) * g.width + px] == 0) {
    return py * g.width + px;
  }
  const int reach = static_cast<int>(std::ceil(kSnapRadius / g.resolution)) + 1;
  std::optional<int> best;
  double best_d = kSnapRadius;
  for (int iy = py - reach; iy <= py + reach; ++iy) {
    for (int ix = px - reach; ix <= px + reach; ++ix) {
      if (!g.InBounds(ix, iy) || blocked[static_cast<std::size_t>(iy) * g.width + ix] != 0)
        continue;
      const double d = (g.CellCenter(ix, iy) - p).norm();
      if (d < best_d || (d == best_d && !best)) {
        best_d = d;
        best = iy * g.width + ix;
      }
    }
  }
  return best;
}

struct OpenEntry {
  double f;
  double h;
  int cell;
};

/// Heap order: smallest f first, then smallest h (deeper nodes), then smallest cell index.
bool PopsLater(const OpenEntry& x, const OpenEntry& y) {
  if (x.f != y.f) return x.f > y.f;
  if (x.h != y.h) return x.h > y.h;
  return x.cell > y.cell;
}

double Octile(int ax, int ay, int bx, int by) {
  const int dx = std::abs(ax - bx);
  const int dy = std::abs(ay - by);
  return (dx + dy) + (kSqrt2 - 2.0) * std::min(dx, dy);
}

/// 8-connected A* in cell units; no corner cutting. Returns the cells from start to goal.
std::vector<int> AStar(const OccupancyGrid& g, const std::vector<std::uint8_t>& blocked, int start,
                       int goal) {
  const std::size_t n = blocked.size();
  std::vector<double> cost(n, std::numeric_limits<double>::infinity());
  std::vector<int> parent(n, -1);
  std::vector<std::uint8_t> closed(n, 0);
  std::vector<OpenEntry> open;
  const int gx = goal % g.width;
  const int gy = goal / g.width;
  const auto free_at = [&](int x, int y) {
    return g.InBounds(x, y) && blocked[static_cast<std::size_t>(y) * g.width + x] == 0;
  };
  cost[start] = 0.0;
  const double h0 = Octile(start % g.width, start / g.width, gx, gy);
  open.push_back({h0, h0, start});
  static constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  while (!open.empty()) {
    std::pop_heap(open.begin(), open.end(), PopsLater);
    const int cell = open.back().cell;
    open.pop_back();
    if (closed[cell] != 0) continue;
    closed[cell] = 1;
    if (cell == goal) break;
    const int x = cell % g.width;
    const int y = cell / g.width;
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kDx[k];
      const int ny = y + kDy[k];
      if (!free_at(nx, ny)) continue;
      const bool diagonal = k >= 4;
      if (diagonal && (!free_at(nx, y) || !free_at(x, ny))) continue;
      const int next = ny * g.width + nx;
      const double c = cost[cell] + (diagonal ? kSqrt2 : 1.0);
      if (closed[next] != 0 || c >= cost[next]) continue;
      cost[next] = c;
      parent[next] = cell;
      const double h = Octile(nx, ny, gx, gy);
      open.push_back({c + h, h, next});
      std::push_heap(open.begin(), open.end(), PopsLater);
    }
  }
  if (closed[goal] == 0) return {};
  std::vector<int> cells;
  for (int c = goal; c != -1; c = parent[c]) cells.push_back(c);
  std::reverse(cells.begin(), cells.end());
  return cells;
}

/// Greedy line-of-sight pruning: from each kept point, jump to the farthest later point still
/// visible with `clearance` (scanning forward, stopping at the first blocked one).
std::vector<Eigen::Vector2d> Shortcut(const StaticMap& map, const std::vector<Eigen::Vector2d>& pts,
                                      double clearance) {
  std::vector<Eigen::Vector2d> out{pts.front()};
  std::size_t i = 0;
  while (i + 1 < pts.size()) {
    std::size_t j = i + 1;
    while (j + 1 < pts.size() && map.SegmentClear(pts[i], pts[j + 1], clearance)) ++j;
    out.push_back(pts[j]);
    i = j;
  }
  return out;
}

}  // namespace

std::vector<Eigen::Vector2d> PlanGlobalPath(const StaticMap& map, const Eigen::Vector2d& start,
                                            const Eigen::Vector2d& goal, double clearance) {
  const OccupancyGrid& g = map.grid;
  if (g.width <= 0 || g.height <= 0 || !(clearance >= 0.0)) return {};
  const std::vector<std::uint8_t> blocked = InflatedCells(map, clearance);
  const std::optional<int> s = SnapToFree(g, blocked, start);
  const std::optional<int> t = SnapToFree(g, blocked, goal);
  if (!s || !t) return {};
  const std::vector<int> cells = AStar(g, blocked, *s, *t);
  if (cells.empty()) return {};

  // The ends are the requested points; a snapped end keeps its cell centre as the next point.
  const auto centre = [&](int cell) { return g.CellCenter(cell % g.width, cell / g.width); };
  const bool start_snapped = g.CellX(start.x()) + g.CellY(start.y()) * g.width != *s ||
                             !g.InBounds(g.CellX(start.x()), g.CellY(start.y()));
  const bool goal_snapped = g.CellX(goal.x()) + g.CellY(goal.y()) * g.width != *t ||
                            !g.InBounds(g.CellX(goal.x()), g.CellY(goal.y()));
  std::vector<Eigen::Vector2d> pts{start};
  for (std::size_t k = start_snapped ? 0 : 1; k + (goal_snapped ? 0 : 1) < cells.size(); ++k) {
    pts.push_back(centre(cells[k]));
  }
  pts.push_back(goal);
  if (cells.size() == 1 && !start_snapped && !goal_snapped) return {start, goal};
  return Shortcut(map, pts, clearance);
}

}  // namespace dgap::sim
