// SPDX-License-Identifier: MIT
#pragma once

// Point-cloud scenes and a kinematic closed loop for the classical baseline planners' tests.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace dgap::baselines::test {

/// Points every `spacing` metres on the boundary of the box [min, max].
inline void AddBoxOutline(const Eigen::Vector2d& min, const Eigen::Vector2d& max, double spacing,
                          std::vector<Eigen::Vector2d>* points) {
  for (double x = min.x(); x <= max.x() + 1e-9; x += spacing) {
    points->emplace_back(x, min.y());
    points->emplace_back(x, max.y());
  }
  for (double y = min.y() + spacing; y < max.y() - 1e-9; y += spacing) {
    points->emplace_back(min.x(), y);
    points->emplace_back(max.x(), y);
  }
}

/// A 20 m corridor between walls at y = 0.5 and y = 3.5 with a block [9, 10] × [0.5, 2.0]
/// against its south wall, and the path a global planner would produce around it.
struct CorridorScene {
  std::vector<Eigen::Vector2d> points;
  std::vector<Eigen::Vector2d> path{{2.0, 1.2}, {8.5, 2.6}, {10.5, 2.6}, {18.0, 1.2}};
  Eigen::Vector2d start{2.0, 1.2};
  Eigen::Vector2d goal{18.0, 1.2};

  CorridorScene() {
    for (double x = 0.0; x <= 20.0; x += 0.05) {
      points.emplace_back(x, 0.5);
      points.emplace_back(x, 3.5);
    }
    AddBoxOutline({9.0, 0.5}, {10.0, 2.0}, 0.05, &points);
  }
};

/// Smallest distance from `p` to any of `points` [m].
inline double NearestDistance(const Eigen::Vector2d& p,
                              const std::vector<Eigen::Vector2d>& points) {
  double best = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& q : points) best = std::min(best, (q - p).norm());
  return best;
}

}  // namespace dgap::baselines::test
