// SPDX-License-Identifier: MIT
#include "laser.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>

namespace dgap::sim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// Grids larger than this get coarser cells; a sanity bound for huge or sparse maps.
constexpr long kMaxCells = 4'000'000;

}  // namespace

double RayCircle(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir, const Circle& circle) {
  const double mx = origin.x() - circle.centre.x();
  const double my = origin.y() - circle.centre.y();
  const double c = mx * mx + my * my - circle.radius * circle.radius;
  if (c < 0.0) return kInf;  // starts inside
  const double b = mx * dir.x() + my * dir.y();
  if (b > 0.0) return kInf;  // moving away
  const double disc = b * b - c;
  if (disc < 0.0) return kInf;
  return -b - std::sqrt(disc);
}

double RaySegment(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir, const Segment& s) {
  const double ex = s.b.x() - s.a.x();
  const double ey = s.b.y() - s.a.y();
  const double denom = dir.x() * ey - dir.y() * ex;
  if (denom == 0.0) return kInf;
  const double wx = s.a.x() - origin.x();
  const double wy = s.a.y() - origin.y();
  const double t = (wx * ey - wy * ex) / denom;
  const double u = (wx * dir.y() - wy * dir.x()) / denom;
  return (t >= 0.0 && u >= 0.0 && u <= 1.0) ? t : kInf;
}

// ---------------------------------------------------------------------------------------------
// WallIndex

WallIndex::Edge WallIndex::MakeEdge(const Segment& s) {
  Edge e{s.a.x(), s.a.y(), s.b.x() - s.a.x(), s.b.y() - s.a.y(), 0.0};
  const double len2 = e.ex * e.ex + e.ey * e.ey;
  e.inv_len2 = len2 > 0.0 ? 1.0 / len2 : 0.0;
  return e;
}

double WallIndex::PointEdgeDistance2(double px, double py, const Edge& e, double* qx, double* qy) {
  double s = ((px - e.ax) * e.ex + (py - e.ay) * e.ey) * e.inv_len2;
  s = std::clamp(s, 0.0, 1.0);
  *qx = e.ax + s * e.ex;
  *qy = e.ay + s * e.ey;
  const double dx = px - *qx;
  const double dy = py - *qy;
  return dx * dx + dy * dy;
}

WallIndex::WallIndex(std::span<const Segment> walls, const Eigen::Vector2d& min,
                     const Eigen::Vector2d& max, double cell_size) {
  assert(cell_size > 0.0);
  all_.reserve(walls.size());
  Eigen::Vector2d lo = min.cwiseMin(max);
  Eigen::Vector2d hi = min.cwiseMax(max);
  for (const Segment& s : walls) {
    all_.push_back(MakeEdge(s));
    lo = lo.cwiseMin(s.a).cwiseMin(s.b);
    hi = hi.cwiseMax(s.a).cwiseMax(s.b);
  }
  cell_ = cell_size;
  const auto cells_along = [&](double extent) {
    return static_cast<long>(std::ceil(extent / cell_)) + 2;  // one spare cell each side
  };
  while (cells_along(hi.x() - lo.x()) * cells_along(hi.y() - lo.y()) > kMaxCells) cell_ *= 2.0;
  inv_cell_ = 1.0 / cell_;
  nx_ = static_cast<int>(cells_along(hi.x() - lo.x()));
  ny_ = static_cast<int>(cells_along(hi.y() - lo.y()));
  origin_ = lo - Eigen::Vector2d(cell_, cell_);
  BuildBuckets();
  BuildCandidates();
}

bool WallIndex::EdgeTouchesBox(const Edge& e, double x0, double y0, double x1, double y1) const {
  const double bx = e.ax + e.ex;
  const double by = e.ay + e.ey;
  if (std::max(e.ax, bx) < x0 || std::min(e.ax, bx) > x1) return false;
  if (std::max(e.ay, by) < y0 || std::min(e.ay, by) > y1) return false;
  // Separating axis along the segment normal: all four corners strictly on one side.
  const auto side = [&](double x, double y) { return (x - e.ax) * e.ey - (y - e.ay) * e.ex; };
  const double s0 = side(x0, y0), s1 = side(x1, y0), s2 = side(x1, y1), s3 = side(x0, y1);
  const bool all_pos = s0 > 0.0 && s1 > 0.0 && s2 > 0.0 && s3 > 0.0;
  const bool all_neg = s0 < 0.0 && s1 < 0.0 && s2 < 0.0 && s3 < 0.0;
  return !(all_pos || all_neg);
}

void WallIndex::BuildBuckets() {
  const std::size_t cells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  std::vector<std::vector<std::int32_t>> lists(cells);
  constexpr double kPad = 1e-9;  // conservative: a segment on a cell border belongs to both
  for (std::size_t i = 0; i < all_.size(); ++i) {
    const Edge& e = all_[i];
    const double bx = e.ax + e.ex;
    const double by = e.ay + e.ey;
    const int ix0 = std::clamp(
        static_cast<int>(std::floor((std::min(e.ax, bx) - origin_.x()) * inv_cell_)), 0, nx_ - 1);
    const int ix1 = std::clamp(
        static_cast<int>(std::floor((std::max(e.ax, bx) - origin_.x()) * inv_cell_)), 0, nx_ - 1);
    const int iy0 = std::clamp(
        static_cast<int>(std::floor((std::min(e.ay, by) - origin_.y()) * inv_cell_)), 0, ny_ - 1);
    const int iy1 = std::clamp(
        static_cast<int>(std::floor((std::max(e.ay, by) - origin_.y()) * inv_cell_)), 0, ny_ - 1);
    for (int iy = std::max(iy0 - 1, 0); iy <= std::min(iy1 + 1, ny_ - 1); ++iy) {
      for (int ix = std::max(ix0 - 1, 0); ix <= std::min(ix1 + 1, nx_ - 1); ++ix) {
        const double x0 = origin_.x() + ix * cell_ - kPad;
        const double y0 = origin_.y() + iy * cell_ - kPad;
        if (EdgeTouchesBox(e, x0, y0, x0 + cell_ + 2 * kPad, y0 + cell_ + 2 * kPad)) {
          lists[static_cast<std::size_t>(Cell(ix, iy))].push_back(static_cast<std::int32_t>(i));
        }
      }
    }
  }
  bucket_start_.assign(cells + 1, 0);
  bucket_ids_.clear();
  for (std::size_t c = 0; c < cells; ++c) {
    bucket_start_[c] = static_cast<std::int32_t>(bucket_ids_.size());
    bucket_ids_.insert(bucket_ids_.end(), lists[c].begin(), lists[c].end());
  }
  bucket_start_[cells] = static_cast<std::int32_t>(bucket_ids_.size());
  bucket_edges_.clear();
  bucket_edges_.reserve(bucket_ids_.size());
  for (const std::int32_t id : bucket_ids_)
    bucket_edges_.push_back(all_[static_cast<std::size_t>(id)]);
}

double WallIndex::BoxMaxDistance(int ix, int iy, const Edge& e) const {
  // Distance to a segment is convex in the query point, so its maximum over a box is at a corner.
  const double x0 = origin_.x() + ix * cell_;
  const double y0 = origin_.y() + iy * cell_;
  double qx = 0.0, qy = 0.0, worst = 0.0;
  for (int corner = 0; corner < 4; ++corner) {
    const double x = x0 + ((corner & 1) != 0 ? cell_ : 0.0);
    const double y = y0 + ((corner & 2) != 0 ? cell_ : 0.0);
    worst = std::max(worst, PointEdgeDistance2(x, y, e, &qx, &qy));
  }
  return std::sqrt(worst);
}

double WallIndex::BoxMinDistance(int ix, int iy, const Edge& e) const {
  const double x0 = origin_.x() + ix * cell_;
  const double y0 = origin_.y() + iy * cell_;
  const double x1 = x0 + cell_;
  const double y1 = y0 + cell_;
  if (EdgeTouchesBox(e, x0, y0, x1, y1)) return 0.0;
  // Disjoint convex sets: the closest pair has an endpoint of the segment or a box corner.
  const auto point_box2 = [&](double px, double py) {
    const double dx = std::max({x0 - px, 0.0, px - x1});
    const double dy = std::max({y0 - py, 0.0, py - y1});
    return dx * dx + dy * dy;
  };
  double best = std::min(point_box2(e.ax, e.ay), point_box2(e.ax + e.ex, e.ay + e.ey));
  double qx = 0.0, qy = 0.0;
  for (int corner = 0; corner < 4; ++corner) {
    const double x = x0 + ((corner & 1) != 0 ? cell_ : 0.0);
    const double y = y0 + ((corner & 2) != 0 ? cell_ : 0.0);
    best = std::min(best, PointEdgeDistance2(x, y, e, &qx, &qy));
  }
  return std::sqrt(best);
}

void WallIndex::BuildCandidates() {
  const std::size_t cells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  candidate_start_.assign(cells + 1, 0);
  candidate_edges_.clear();
  if (all_.empty()) return;
  std::vector<std::int32_t> seen(all_.size(), -1);
  std::vector<std::int32_t> found;
  const int max_ring = std::max(nx_, ny_);
  for (int iy = 0; iy < ny_; ++iy) {
    for (int ix = 0; ix < nx_; ++ix) {
      const int cell = Cell(ix, iy);
      candidate_start_[static_cast<std::size_t>(cell)] =
          static_cast<std::int32_t>(candidate_edges_.size());
      found.clear();
      double bound = kInf;  // min over segments of the farthest distance to this cell
      for (int k = 0; k <= max_ring; ++k) {
        for (int dy = -k; dy <= k; ++dy) {
          const int jy = iy + dy;
          if (jy < 0 || jy >= ny_) continue;
          const int dx_step = (dy == -k || dy == k) ? 1 : std::max(2 * k, 1);
          for (int dx = -k; dx <= k; dx += dx_step) {
            const int jx = ix + dx;
            if (jx < 0 || jx >= nx_) continue;
            const auto c = static_cast<std::size_t>(Cell(jx, jy));
            for (std::int32_t b = bucket_start_[c]; b < bucket_start_[c + 1]; ++b) {
              const std::int32_t id = bucket_ids_[static_cast<std::size_t>(b)];
              if (seen[static_cast<std::size_t>(id)] == cell) continue;
              seen[static_cast<std::size_t>(id)] = cell;
              found.push_back(id);
              bound = std::min(bound, BoxMaxDistance(ix, iy, all_[static_cast<std::size_t>(id)]));
            }
          }
        }
        // Cells of ring k+1 are at least k·cell away from this cell.
        if (bound <= k * cell_) break;
      }
      for (const std::int32_t id : found) {
        const Edge& e = all_[static_cast<std::size_t>(id)];
        if (BoxMinDistance(ix, iy, e) <= bound) candidate_edges_.push_back(e);
      }
    }
  }
  candidate_start_[cells] = static_cast<std::int32_t>(candidate_edges_.size());
  bucket_ids_.clear();
  bucket_ids_.shrink_to_fit();
}

double WallIndex::MeanCandidates() const {
  const double cells = static_cast<double>(nx_) * static_cast<double>(ny_);
  return cells > 0.0 ? static_cast<double>(candidate_edges_.size()) / cells : 0.0;
}

double WallIndex::Nearest(const Eigen::Vector2d& p, Eigen::Vector2d* closest,
                          Eigen::Vector2d* along) const {
  if (all_.empty()) {
    if (closest != nullptr) *closest = p;
    return kInf;
  }
  const double fx = std::floor((p.x() - origin_.x()) * inv_cell_);
  const double fy = std::floor((p.y() - origin_.y()) * inv_cell_);
  const Edge* begin = all_.data();
  const Edge* end = all_.data() + all_.size();
  if (fx >= 0.0 && fy >= 0.0 && fx < nx_ && fy < ny_) {
    const auto c = static_cast<std::size_t>(Cell(static_cast<int>(fx), static_cast<int>(fy)));
    begin = candidate_edges_.data() + candidate_start_[c];
    end = candidate_edges_.data() + candidate_start_[c + 1];
  }  // else outside the grid: brute force over all segments (never happens inside a closed map)
  double best = kInf, bx = p.x(), by = p.y(), qx = 0.0, qy = 0.0;
  const Edge* nearest = begin;
  for (const Edge* e = begin; e != end; ++e) {
    const double d2 = PointEdgeDistance2(p.x(), p.y(), *e, &qx, &qy);
    if (d2 < best) {
      best = d2;
      bx = qx;
      by = qy;
      nearest = e;
    }
  }
  if (closest != nullptr) *closest = Eigen::Vector2d(bx, by);
  if (along != nullptr && nearest != end) *along = Eigen::Vector2d(nearest->ex, nearest->ey);
  return std::sqrt(best);
}

double WallIndex::RayCast(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                          double t_max) const {
  const double ox = origin.x(), oy = origin.y(), dx = dir.x(), dy = dir.y();
  // Clip the ray to the grid's box (slab method).
  double t0 = 0.0, t1 = t_max;
  const double lo[2] = {origin_.x(), origin_.y()};
  const double hi[2] = {origin_.x() + nx_ * cell_, origin_.y() + ny_ * cell_};
  const double o[2] = {ox, oy};
  const double d[2] = {dx, dy};
  for (int axis = 0; axis < 2; ++axis) {
    if (d[axis] == 0.0) {
      if (o[axis] < lo[axis] || o[axis] > hi[axis]) return kInf;
      continue;
    }
    double ta = (lo[axis] - o[axis]) / d[axis];
    double tb = (hi[axis] - o[axis]) / d[axis];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (t0 > t1) return kInf;
  int ix = std::clamp(static_cast<int>(std::floor((ox + t0 * dx - lo[0]) * inv_cell_)), 0, nx_ - 1);
  int iy = std::clamp(static_cast<int>(std::floor((oy + t0 * dy - lo[1]) * inv_cell_)), 0, ny_ - 1);
  const int step_x = dx > 0.0 ? 1 : -1;
  const int step_y = dy > 0.0 ? 1 : -1;
  const double delta_x = dx != 0.0 ? cell_ / std::abs(dx) : kInf;
  const double delta_y = dy != 0.0 ? cell_ / std::abs(dy) : kInf;
  double next_x = dx != 0.0 ? (lo[0] + (ix + (dx > 0.0 ? 1 : 0)) * cell_ - ox) / dx : kInf;
  double next_y = dy != 0.0 ? (lo[1] + (iy + (dy > 0.0 ? 1 : 0)) * cell_ - oy) / dy : kInf;
  double best = kInf;
  for (;;) {
    const auto c = static_cast<std::size_t>(Cell(ix, iy));
    const Edge* end = bucket_edges_.data() + bucket_start_[c + 1];
    for (const Edge* e = bucket_edges_.data() + bucket_start_[c]; e != end; ++e) {
      const double denom = dx * e->ey - dy * e->ex;
      if (denom == 0.0) continue;
      const double wx = e->ax - ox;
      const double wy = e->ay - oy;
      const double t = (wx * e->ey - wy * e->ex) / denom;
      if (t < 0.0 || t >= best || t > t_max) continue;
      const double u = (wx * dy - wy * dx) / denom;
      if (u >= 0.0 && u <= 1.0) best = t;
    }
    const double t_exit = std::min(next_x, next_y);
    if (best <= t_exit || t_exit > t1) return best;
    if (next_x < next_y) {
      ix += step_x;
      next_x += delta_x;
      if (ix < 0 || ix >= nx_) return best;
    } else {
      iy += step_y;
      next_y += delta_y;
      if (iy < 0 || iy >= ny_) return best;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Laser

Laser::Laser(const LaserConfig& config, std::uint64_t noise_seed)
    : config_(config), noise_(noise_seed) {
  assert(config.beams > 0);
  world_dirs_.resize(static_cast<std::size_t>(config.beams));
  beam_dirs_.reserve(static_cast<std::size_t>(config.beams));
  for (int i = 0; i < config.beams; ++i) {
    const double angle = BeamAngle(i);
    beam_dirs_.emplace_back(std::cos(angle), std::sin(angle));
  }
}

double Laser::BeamAngle(int i) const {
  return -std::numbers::pi + i * (2.0 * std::numbers::pi / config_.beams);
}

void Laser::Scan(const WallIndex& walls, std::span<const Circle> circles,
                 const Eigen::Vector2d& origin, double yaw, LaserScan* out) {
  const double increment = 2.0 * std::numbers::pi / config_.beams;
  out->angle_min = -std::numbers::pi;
  out->angle_increment = increment;
  out->range_min = config_.range_min;
  out->range_max = config_.range_max;
  out->ranges.resize(beam_dirs_.size());
  const double range = config_.range_max;
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  for (std::size_t i = 0; i < beam_dirs_.size(); ++i) {
    const Eigen::Vector2d& b = beam_dirs_[i];
    world_dirs_[i] = Eigen::Vector2d(c * b.x() - s * b.y(), s * b.x() + c * b.y());
    out->ranges[i] = walls.RayCast(origin, world_dirs_[i], range);
  }
  // Each circle is tested only by the beams inside its angular extent (plus one each side).
  const auto beams = static_cast<long>(beam_dirs_.size());
  for (const Circle& circle : circles) {
    const Eigen::Vector2d to_centre = circle.centre - origin;
    const double distance = to_centre.norm();
    if (distance - circle.radius > range || distance <= circle.radius) continue;
    const double half_width = std::asin(circle.radius / distance);
    const double bearing = std::atan2(to_centre.y(), to_centre.x()) - yaw + std::numbers::pi;
    const auto first = static_cast<long>(std::floor((bearing - half_width) / increment)) - 1;
    const auto last = static_cast<long>(std::ceil((bearing + half_width) / increment)) + 1;
    for (long k = first; k <= std::min(last, first + beams - 1); ++k) {
      const auto i = static_cast<std::size_t>(((k % beams) + beams) % beams);
      out->ranges[i] = std::min(out->ranges[i], RayCircle(origin, world_dirs_[i], circle));
    }
  }
  for (double& r : out->ranges) {
    const bool hit = r <= range;
    if (!hit) r = range;
    if (config_.noise_stddev > 0.0) {
      const double n = noise_.Normal();  // drawn for every beam: the stream ignores the scene
      if (hit) r = std::clamp(r + config_.noise_stddev * n, config_.range_min, range);
    }
  }
}

}  // namespace dgap::sim
