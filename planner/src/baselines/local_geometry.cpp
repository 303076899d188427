// SPDX-License-Identifier: MIT
#include "dgap/baselines/local_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dgap::baselines {

double ProjectOntoPath(std::span<const Eigen::Vector2d> path, const Eigen::Vector2d& p,
                       int* segment) {
  const int last = static_cast<int>(path.size()) - 1;
  if (last <= 0) {
    *segment = 0;
    return 0.0;
  }
  *segment = std::clamp(*segment, 0, last - 1);
  double s_begin = 0.0;  // arc length at the start of segment i
  for (int i = 0; i < *segment; ++i) s_begin += (path[i + 1] - path[i]).norm();
  double best_distance = std::numeric_limits<double>::infinity();
  double best_s = s_begin;
  int best_segment = *segment;
  for (int i = *segment; i < last; ++i) {
    const Eigen::Vector2d ab = path[i + 1] - path[i];
    const double length = ab.norm();
    const double t =
        length > 0.0 ? std::clamp((p - path[i]).dot(ab) / (length * length), 0.0, 1.0) : 0.0;
    const double d = (path[i] + t * ab - p).norm();
    // Ties go to the later segment: at a vertex the robot has reached the next one.
    if (d <= best_distance) {
      best_distance = d;
      best_s = s_begin + t * length;
      best_segment = i;
    }
    s_begin += length;
  }
  *segment = best_segment;
  return best_s;
}

Eigen::Vector2d PointAtArcLength(std::span<const Eigen::Vector2d> path, double s) {
  if (path.empty()) return Eigen::Vector2d::Zero();
  if (s <= 0.0) return path.front();
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const double length = (path[i + 1] - path[i]).norm();
    if (s <= length && length > 0.0) return path[i] + (s / length) * (path[i + 1] - path[i]);
    s -= length;
  }
  return path.back();
}

double PathLength(std::span<const Eigen::Vector2d> path) {
  double length = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) length += (path[i + 1] - path[i]).norm();
  return length;
}

void SelectNearestPoints(const Eigen::Vector2d& p, std::span<const Eigen::Vector2d> points,
                         int count, double min_spacing, double cutoff,
                         std::vector<Eigen::Vector2d>* out) {
  out->clear();
  // Repeated selection of the nearest remaining point: `count` is small (a few), so this
  // beats sorting and needs no scratch memory.
  double previous = -1.0;
  const double spacing2 = min_spacing * min_spacing;
  while (static_cast<int>(out->size()) < count) {
    double best = cutoff;
    const Eigen::Vector2d* chosen = nullptr;
    for (const Eigen::Vector2d& q : points) {
      if (!q.allFinite()) continue;
      const double d = (q - p).norm();
      if (d < previous - 1e-9 || d > best) continue;
      bool crowded = false;
      for (const Eigen::Vector2d& c : *out) {
        if ((c - q).squaredNorm() < spacing2 || c == q) {
          crowded = true;
          break;
        }
      }
      if (crowded) continue;
      best = d;
      chosen = &q;
    }
    if (chosen == nullptr) return;
    out->push_back(*chosen);
    previous = best;
  }
}

}  // namespace dgap::baselines
