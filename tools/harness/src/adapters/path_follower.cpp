// SPDX-License-Identifier: MIT
#include "dgap/tools/adapters/path_follower.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

namespace dgap::tools {

namespace {

/// Parameter of the point of segment a→b closest to p, clamped to [0, 1].
double ClosestParameter(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                        const Eigen::Vector2d& p) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 <= 0.0) return 0.0;
  return std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
}

}  // namespace

namespace {

std::unique_ptr<Controller> MakePath(const sim::Scenario& /*scenario*/,
                                     const sim::SimConfig& sim_config) {
  PathFollowerConfig config;
  config.speed = sim_config.robot.max_speed;
  return std::make_unique<PathFollower>(config);
}

}  // namespace

PlannerEntry PathPlannerEntry() {
  return {"path",
          {},
          &MakePath,
          nullptr,
          "lower bound: follows the A* global path at full speed, no obstacle avoidance"};
}

PathFollower::PathFollower(const PathFollowerConfig& config) : config_(config) {}

sim::VelocityCommand PathFollower::Control(const Observation& obs) {
  const Eigen::Vector2d p = obs.robot->p_W;
  const auto& path = obs.global_path;
  Eigen::Vector2d target = obs.goal;
  if (path.size() >= 2) {
    // Advance while the next segment is at least as close (monotone progress, no backtracking).
    auto distance_to = [&](std::size_t i) {
      const double t = ClosestParameter(path[i], path[i + 1], p);
      return (path[i] + t * (path[i + 1] - path[i]) - p).norm();
    };
    while (segment_ + 2 < path.size() && distance_to(segment_ + 1) <= distance_to(segment_)) {
      ++segment_;
    }
    // Carrot: walk `lookahead` metres along the path from the closest point.
    std::size_t i = segment_;
    const double t = ClosestParameter(path[i], path[i + 1], p);
    Eigen::Vector2d q = path[i] + t * (path[i + 1] - path[i]);
    double remaining = config_.lookahead;
    while (true) {
      const double left = (path[i + 1] - q).norm();
      if (remaining <= left || i + 2 >= path.size()) {
        target = left > 0.0
                     ? Eigen::Vector2d(q + std::min(remaining, left) / left * (path[i + 1] - q))
                     : Eigen::Vector2d(path[i + 1]);
        break;
      }
      remaining -= left;
      q = path[++i];
    }
  }
  const Eigen::Vector2d to_target = target - p;
  const double dist_goal = (obs.goal - p).norm();
  const double speed = config_.speed * std::min(1.0, dist_goal / config_.slow_radius + 0.3);
  sim::VelocityCommand cmd;
  const double n = to_target.norm();
  if (n > 1e-9) cmd.v_W = to_target / n * speed;
  return cmd;
}

}  // namespace dgap::tools
