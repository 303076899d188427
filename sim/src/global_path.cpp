// SPDX-License-Identifier: MIT
#include "dgap/sim/global_path.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>

#include "segment_geometry.hpp"

namespace dgap::sim {

namespace {

constexpr double kSnapRadius = 0.5;  // [m]; how far start/goal may move out of an obstacle
constexpr double kSqrt2 = 1.4142135623730951;

/// Per cell, the distance from its centre to the nearest wall segment, computed exactly for
/// cells within `reach` of a wall and +inf beyond; occupied cells get 0. (A cell a little
/// beyond `reach` may get its exact distance too: each segment visits the cells of a box
/// around it, row by row.)
///
/// The cost is the cells of those boxes, ~(2 reach / res)² per edge of a pixel map, so the work
/// per visit is kept small: the squared distance is compared (the square root, monotonic, is
/// taken once per cell at the end: the same float as the minimum of the rounded distances), and
/// the exact distance is computed only when the distance to the segment's bounding box, a lower
/// bound, does not already exceed the cell's best (occupied cells, at 0, are never recomputed).
std::vector<float> WallDistances(const StaticMap& map, double reach) {
  const OccupancyGrid& g = map.grid;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> best2(g.cells.size(), kInf);
  for (std::size_t i = 0; i < g.cells.size(); ++i) {
    if (g.cells[i] != 0) best2[i] = 0.0;
  }
  // Only a clearly larger bound skips: the exact squared distance carries rounding errors of
  // ~1e-16 relative to it and to the coordinates' magnitude squared.
  constexpr double kBoundMargin = 1.0 - 1e-9;
  const double scale =
      std::max({1.0, map.min.cwiseAbs().maxCoeff(), map.max.cwiseAbs().maxCoeff()});
  const double tolerance2 = 1e-12 * scale * scale;
  const double c = reach;
  for (const Segment& s : map.walls) {
    const double sx0 = std::min(s.a.x(), s.b.x());
    const double sx1 = std::max(s.a.x(), s.b.x());
    const double sy0 = std::min(s.a.y(), s.b.y());
    const double sy1 = std::max(s.a.y(), s.b.y());
    const int r0 = std::max(0, g.CellY(sy0 - c));
    const int r1 = std::min(g.height - 1, g.CellY(sy1 + c));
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
      const double gap_y = std::max({0.0, sy0 - yc, yc - sy1});
      for (int ix = c0; ix <= c1; ++ix) {
        const std::size_t i = static_cast<std::size_t>(iy) * g.width + ix;
        if (best2[i] == 0.0) continue;
        // CellCenter(ix, iy), the same arithmetic inline.
        const Eigen::Vector2d p(g.origin.x() + g.resolution * (ix + 0.5), yc);
        const double gap_x = std::max({0.0, sx0 - p.x(), p.x() - sx1});
        if (best2[i] < (gap_x * gap_x + gap_y * gap_y) * kBoundMargin - tolerance2) continue;
        const double d2 = (p - geometry::ClosestPointOnSegment(p, s.a, s.b)).squaredNorm();
        if (d2 < best2[i]) best2[i] = d2;
      }
    }
  }
  std::vector<float> dist(best2.size());
  for (std::size_t i = 0; i < best2.size(); ++i) dist[i] = static_cast<float>(std::sqrt(best2[i]));
  return dist;
}

/// The cost field of the search: per cell, a step-length multiplier ≥ 1, or 0 where the robot
/// centre may not be. Blocked: occupied cells, and cells whose centre is closer than the
/// effective clearance to a wall. The effective clearance adds the worst dip of a straight step
/// between two neighbouring cell centres (length ≤ √2·res), so every step of the grid path itself
/// keeps `clearance`. Between the clearance and the preferred clearance the multiplier rises
/// linearly to 1 + proximity_cost at the clearance.
struct CostField {
  std::vector<float> distance;    ///< WallDistances, capped at the preferred clearance
  std::vector<float> multiplier;  ///< 0 = blocked
};

CostField MakeCostField(const StaticMap& map, const GlobalPathConfig& config) {
  const double res = map.grid.resolution;
  const double hard = std::sqrt(config.clearance * config.clearance + 0.5 * res * res);
  const double soft = std::max(config.preferred_clearance, hard);
  CostField field{WallDistances(map, soft), {}};
  field.multiplier.resize(field.distance.size());
  for (std::size_t i = 0; i < field.distance.size(); ++i) {
    const double d = field.distance[i];
    if (d < hard) {
      field.multiplier[i] = 0.0F;
    } else if (d < soft) {
      field.multiplier[i] =
          static_cast<float>(1.0 + config.proximity_cost * (soft - d) / (soft - hard));
    } else {
      field.multiplier[i] = 1.0F;
    }
  }
  return field;
}

/// The geometry and costs a CostField is made from, copied, so that a memoised field is served
/// only for exactly the same inputs.
struct FieldInputs {
  std::vector<Segment> walls;
  OccupancyGrid grid;
  Eigen::Vector2d min;
  Eigen::Vector2d max;
  GlobalPathConfig config;

  bool Matches(const StaticMap& map, const GlobalPathConfig& c) const {
    const auto same_segment = [](const Segment& x, const Segment& y) {
      return x.a == y.a && x.b == y.b;
    };
    const OccupancyGrid& g = map.grid;
    return config.clearance == c.clearance && config.preferred_clearance == c.preferred_clearance &&
           config.proximity_cost == c.proximity_cost && min == map.min && max == map.max &&
           grid.resolution == g.resolution && grid.origin == g.origin && grid.width == g.width &&
           grid.height == g.height && grid.cells == g.cells &&
           std::equal(walls.begin(), walls.end(), map.walls.begin(), map.walls.end(), same_segment);
  }
};

/// MakeCostField, memoised for the last few (map, config) inputs of this process: a batch worker
/// or a learning loop plans on the same few maps over and over, and the field is most of the
/// planning work. A pure function's memo: the field returned is the one MakeCostField would
/// compute, so results cannot depend on what ran before. Comparing the inputs costs a copy-sized
/// compare, small against the field.
std::shared_ptr<const CostField> CostFieldOf(const StaticMap& map, const GlobalPathConfig& config) {
  struct Entry {
    FieldInputs inputs;
    std::shared_ptr<const CostField> field;
  };
  constexpr std::size_t kEntries = 4;
  static std::mutex mutex;
  static std::vector<Entry> memo;  // most recently used last
  {
    const std::lock_guard<std::mutex> lock(mutex);
    for (auto it = memo.begin(); it != memo.end(); ++it) {
      if (!it->inputs.Matches(map, config)) continue;
      std::rotate(it, it + 1, memo.end());
      return memo.back().field;
    }
  }
  auto field = std::make_shared<const CostField>(MakeCostField(map, config));
  const std::lock_guard<std::mutex> lock(mutex);
  if (memo.size() == kEntries) memo.erase(memo.begin());
  memo.push_back({{map.walls, map.grid, map.min, map.max, config}, field});
  return field;
}

/// The cell of p when it is free, else the free cell nearest to p within kSnapRadius.
std::optional<int> SnapToFree(const OccupancyGrid& g, const std::vector<float>& multiplier,
                              const Eigen::Vector2d& p) {
  const auto blocked = [&](std::size_t i) { return multiplier[i] == 0.0F; };
  const int px = g.CellX(p.x());
  const int py = g.CellY(p.y());
  if (g.InBounds(px, py) && !blocked(static_cast<std::size_t>(py) * g.width + px)) {
    return py * g.width + px;
  }
  const int reach = static_cast<int>(std::ceil(kSnapRadius / g.resolution)) + 1;
  std::optional<int> best;
  double best_d = kSnapRadius;
  for (int iy = py - reach; iy <= py + reach; ++iy) {
    for (int ix = px - reach; ix <= px + reach; ++ix) {
      if (!g.InBounds(ix, iy) || blocked(static_cast<std::size_t>(iy) * g.width + ix)) continue;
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

/// Heap order: smallest f first, then smallest h (deeper nodes), then smallest cell index. A
/// total order on distinct entries, so the pops do not depend on the heap's layout. A function
/// object, so that the heap operations inline it.
struct PopsLater {
  bool operator()(const OpenEntry& x, const OpenEntry& y) const {
    if (x.f != y.f) return x.f > y.f;
    if (x.h != y.h) return x.h > y.h;
    return x.cell > y.cell;
  }
};

double Octile(int ax, int ay, int bx, int by) {
  const int dx = std::abs(ax - bx);
  const int dy = std::abs(ay - by);
  return (dx + dy) + (kSqrt2 - 2.0) * std::min(dx, dy);
}

/// 8-connected A* in cell units, a step costing its length times the mean multiplier of its two
/// cells; no corner cutting. The octile heuristic stays admissible (multipliers ≥ 1). Returns the
/// cells from start to goal.
std::vector<int> AStar(const OccupancyGrid& g, const std::vector<float>& multiplier, int start,
                       int goal) {
  const std::size_t n = multiplier.size();
  std::vector<double> cost(n, std::numeric_limits<double>::infinity());
  std::vector<int> parent(n, -1);
  std::vector<std::uint8_t> closed(n, 0);
  std::vector<OpenEntry> open;
  const int gx = goal % g.width;
  const int gy = goal / g.width;
  const auto free_at = [&](int x, int y) {
    return g.InBounds(x, y) && multiplier[static_cast<std::size_t>(y) * g.width + x] != 0.0F;
  };
  cost[start] = 0.0;
  const double h0 = Octile(start % g.width, start / g.width, gx, gy);
  open.push_back({h0, h0, start});
  static constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  while (!open.empty()) {
    std::pop_heap(open.begin(), open.end(), PopsLater{});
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
      const double step = 0.5 * (static_cast<double>(multiplier[cell]) + multiplier[next]);
      const double c = cost[cell] + (diagonal ? kSqrt2 : 1.0) * step;
      if (closed[next] != 0 || c >= cost[next]) continue;
      cost[next] = c;
      parent[next] = cell;
      const double h = Octile(nx, ny, gx, gy);
      open.push_back({c + h, h, next});
      std::push_heap(open.begin(), open.end(), PopsLater{});
    }
  }
  if (closed[goal] == 0) return {};
  std::vector<int> cells;
  for (int c = goal; c != -1; c = parent[c]) cells.push_back(c);
  std::reverse(cells.begin(), cells.end());
  return cells;
}

/// Greedy line-of-sight pruning: from each kept point, jump to the farthest later point still
/// visible (scanning forward, stopping at the first blocked one). A shortcut must keep the
/// smaller of the preferred clearance and the least clearance the grid path had over the
/// stretch it replaces (never less than `clearance`), so pruning does not pull the path out of
/// the middle of a doorway onto its corner.
std::vector<Eigen::Vector2d> Shortcut(const StaticMap& map, const std::vector<Eigen::Vector2d>& pts,
                                      const std::vector<double>& keep, double clearance) {
  std::vector<Eigen::Vector2d> out{pts.front()};
  std::size_t i = 0;
  while (i + 1 < pts.size()) {
    std::size_t j = i + 1;
    double need = std::min(keep[i], keep[j]);
    while (j + 1 < pts.size()) {
      const double next_need = std::min(need, keep[j + 1]);
      if (!map.SegmentClear(pts[i], pts[j + 1], std::max(clearance, next_need))) break;
      need = next_need;
      ++j;
    }
    out.push_back(pts[j]);
    i = j;
  }
  return out;
}

/// PlanGlobalPath's search and shortcutting on the cost field of `map` and `config`.
std::vector<Eigen::Vector2d> PlanOnField(const StaticMap& map, const CostField& field,
                                         const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                                         const GlobalPathConfig& config) {
  const OccupancyGrid& g = map.grid;
  const std::optional<int> s = SnapToFree(g, field.multiplier, start);
  const std::optional<int> t = SnapToFree(g, field.multiplier, goal);
  if (!s || !t) return {};
  const std::vector<int> cells = AStar(g, field.multiplier, *s, *t);
  if (cells.empty()) return {};

  // The ends are the requested points; a snapped end keeps its cell centre as the next point.
  // Each point carries the clearance a shortcut through it must keep (see Shortcut): its cell's
  // wall distance less half a cell diagonal, capped at the preferred clearance.
  const auto centre = [&](int cell) { return g.CellCenter(cell % g.width, cell / g.width); };
  const double slack = std::sqrt(0.5) * g.resolution;
  const auto keep_at = [&](int cell) {
    return std::min(config.preferred_clearance,
                    static_cast<double>(field.distance[static_cast<std::size_t>(cell)]) - slack);
  };
  const bool start_snapped = g.CellX(start.x()) + g.CellY(start.y()) * g.width != *s ||
                             !g.InBounds(g.CellX(start.x()), g.CellY(start.y()));
  const bool goal_snapped = g.CellX(goal.x()) + g.CellY(goal.y()) * g.width != *t ||
                            !g.InBounds(g.CellX(goal.x()), g.CellY(goal.y()));
  std::vector<Eigen::Vector2d> pts{start};
  std::vector<double> keep{keep_at(*s)};
  for (std::size_t k = start_snapped ? 0 : 1; k + (goal_snapped ? 0 : 1) < cells.size(); ++k) {
    pts.push_back(centre(cells[k]));
    keep.push_back(keep_at(cells[k]));
  }
  pts.push_back(goal);
  keep.push_back(keep_at(*t));
  if (cells.size() == 1 && !start_snapped && !goal_snapped) return {start, goal};
  return Shortcut(map, pts, keep, config.clearance);
}

/// The path between two exact points on one memoised field (so on the same geometry and costs).
struct PathEntry {
  std::shared_ptr<const CostField> field;
  Eigen::Vector2d start;
  Eigen::Vector2d goal;
  GlobalPathConfig config;
  std::vector<Eigen::Vector2d> path;

  bool Matches(const CostField* f, const Eigen::Vector2d& s, const Eigen::Vector2d& t,
               const GlobalPathConfig& c) const {
    return field.get() == f && start == s && goal == t && config.clearance == c.clearance &&
           config.preferred_clearance == c.preferred_clearance &&
           config.proximity_cost == c.proximity_cost;
  }
};

/// The last paths planned in this process. A benchmark runs every scenario once per planner on
/// the same world, so the same start and goal come back; a pure function's memo, as CostFieldOf.
class PathMemo {
 public:
  std::optional<std::vector<Eigen::Vector2d>> Find(const CostField* field,
                                                   const Eigen::Vector2d& start,
                                                   const Eigen::Vector2d& goal,
                                                   const GlobalPathConfig& config) {
    const std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = entries_.begin(); it != entries_.end(); ++it) {
      if (!it->Matches(field, start, goal, config)) continue;
      std::rotate(it, it + 1, entries_.end());
      return entries_.back().path;
    }
    return std::nullopt;
  }

  void Add(PathEntry entry) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (entries_.size() == kEntries) entries_.erase(entries_.begin());
    entries_.push_back(std::move(entry));
  }

 private:
  static constexpr std::size_t kEntries = 256;
  std::mutex mutex_;
  std::vector<PathEntry> entries_;  // most recently used last
};

}  // namespace

std::vector<Eigen::Vector2d> PlanGlobalPath(const StaticMap& map, const Eigen::Vector2d& start,
                                            const Eigen::Vector2d& goal,
                                            const GlobalPathConfig& config) {
  const OccupancyGrid& g = map.grid;
  if (g.width <= 0 || g.height <= 0 || !(config.clearance >= 0.0) ||
      !(config.preferred_clearance >= 0.0) || !(config.proximity_cost >= 0.0)) {
    return {};
  }
  static PathMemo paths;
  std::shared_ptr<const CostField> field = CostFieldOf(map, config);
  if (auto path = paths.Find(field.get(), start, goal, config)) return *std::move(path);
  std::vector<Eigen::Vector2d> path = PlanOnField(map, *field, start, goal, config);
  paths.Add(PathEntry{std::move(field), start, goal, config, path});
  return path;
}

std::vector<Eigen::Vector2d> PlanGlobalPath(const StaticMap& map, const Eigen::Vector2d& start,
                                            const Eigen::Vector2d& goal, double clearance) {
  GlobalPathConfig config;
  config.clearance = clearance;
  return PlanGlobalPath(map, start, goal, config);
}

}  // namespace dgap::sim
