// SPDX-License-Identifier: MIT
#include "dgap/baselines/learned_features.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace dgap::baselines {

void EncodeRlca(std::span<const double> scans, double range_max, double goal_distance,
                double goal_bearing, const Eigen::Vector2d& v_R, double max_speed,
                std::span<float> out) {
  using L = RlcaLayout;
  assert(scans.size() == static_cast<std::size_t>(L::kFrames * L::kBeams));
  assert(out.size() == static_cast<std::size_t>(L::kSize));
  for (std::size_t i = 0; i < scans.size(); ++i) {
    out[i] = static_cast<float>(std::min(scans[i], range_max) / range_max - 0.5);
  }
  float* extra = out.data() + L::kFrames * L::kBeams;
  extra[0] = static_cast<float>(std::min(goal_distance, L::kGoalScale) / L::kGoalScale);
  extra[1] = static_cast<float>(std::cos(goal_bearing));
  extra[2] = static_cast<float>(std::sin(goal_bearing));
  extra[3] = static_cast<float>(v_R.x() / max_speed);
  extra[4] = static_cast<float>(v_R.y() / max_speed);
}

void EncodeTrail(std::span<const double> scans, double range_max,
                 std::span<const double> pedestrians_R, const Eigen::Vector2d& subgoal_R,
                 std::span<float> out) {
  using L = TrailLayout;
  constexpr int kPerSector = L::kBeams / L::kSectors;
  constexpr int kRows = 2 * L::kFrames;
  constexpr int kCells = L::kGrid * L::kGrid;
  assert(scans.size() == static_cast<std::size_t>(L::kFrames * L::kBeams));
  assert(pedestrians_R.size() % 4 == 0);
  assert(out.size() == static_cast<std::size_t>(L::kSize));
  std::fill(out.begin(), out.end(), 0.0f);
  float* lidar = out.data();
  for (int f = 0; f < L::kFrames; ++f) {
    for (int s = 0; s < L::kSectors; ++s) {
      const double* r = scans.data() + f * L::kBeams + s * kPerSector;
      double lo = range_max, sum = 0.0;
      for (int k = 0; k < kPerSector; ++k) {
        const double v = std::min(r[k], range_max);
        lo = std::min(lo, v);
        sum += v;
      }
      const float lo_n = static_cast<float>(2.0 * lo / range_max - 1.0);
      const float mean_n = static_cast<float>(2.0 * (sum / kPerSector) / range_max - 1.0);
      for (int row = 2 * f; row < L::kGrid; row += kRows) {
        lidar[row * L::kGrid + s] = lo_n;
        lidar[(row + 1) * L::kGrid + s] = mean_n;
      }
    }
  }
  float* vx = out.data() + kCells;
  float* vy = out.data() + 2 * kCells;
  const double half = 0.5 * L::kGrid * L::kCell;
  for (std::size_t n = 0; n + 3 < pedestrians_R.size(); n += 4) {
    const double i = std::floor((pedestrians_R[n] + half) / L::kCell);
    const double j = std::floor((pedestrians_R[n + 1] + half) / L::kCell);
    if (!(i >= 0.0 && i < L::kGrid && j >= 0.0 && j < L::kGrid)) continue;
    const int cell = static_cast<int>(i) * L::kGrid + static_cast<int>(j);
    vx[cell] = static_cast<float>(0.5 * pedestrians_R[n + 2]);
    vy[cell] = static_cast<float>(0.5 * pedestrians_R[n + 3]);
  }
  out[L::kMapSize] = static_cast<float>(0.5 * subgoal_R.x());
  out[L::kMapSize + 1] = static_cast<float>(0.5 * subgoal_R.y());
}

Eigen::Vector2d PathLookahead(std::span<const Eigen::Vector2d> path_W, const Eigen::Vector2d& p_W,
                              double lookahead) {
  if (path_W.empty()) return p_W;
  if (path_W.size() == 1) return path_W.front();
  // Closest point over all segments (first one on ties, so the result is reproducible).
  std::size_t best_segment = 0;
  double best_t = 0.0, best_d2 = INFINITY;
  for (std::size_t k = 0; k + 1 < path_W.size(); ++k) {
    const Eigen::Vector2d ab = path_W[k + 1] - path_W[k];
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p_W - path_W[k]).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const double d2 = (path_W[k] + t * ab - p_W).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best_segment = k;
      best_t = t;
    }
  }
  Eigen::Vector2d at =
      path_W[best_segment] + best_t * (path_W[best_segment + 1] - path_W[best_segment]);
  double left = lookahead;
  for (std::size_t k = best_segment + 1; k < path_W.size(); ++k) {
    const double step = (path_W[k] - at).norm();
    if (step >= left) return at + (left / step) * (path_W[k] - at);
    left -= step;
    at = path_W[k];
  }
  return path_W.back();
}

}  // namespace dgap::baselines
