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
  config.pure_pursuit = sim_config.robot.model == sim::RobotModel::kDiffDrive;
  config.max_yaw_rate = sim_config.robot.max_yaw_rate;
  return std::make_unique<PathFollower>(config);
}

}  // namespace

PlannerEntry PathPlannerEntry() {
  return {"path",
          {},
          &MakePath,
          nullptr,
          "lower bound: follows the A* global path at full speed, no obstacle avoidance",
          PlannerEntry::DiffDrive::kNative};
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
  if (config_.pure_pursuit) return PurePursuit(*obs.robot, to_target, speed);
  sim::VelocityCommand cmd;
  const double n = to_target.norm();
  if (n > 1e-9) cmd.v_W = to_target / n * speed;
  return cmd;
}

sim::VelocityCommand PathFollower::PurePursuit(const sim::RobotState& robot,
                                               const Eigen::Vector2d& to_target_W,
                                               double speed) const {
  const Eigen::Vector2d h(std::cos(robot.yaw), std::sin(robot.yaw));
  const double x = h.dot(to_target_W);
  const double y = h.x() * to_target_W.y() - h.y() * to_target_W.x();
  const double d2 = to_target_W.squaredNorm();
  sim::VelocityCommand cmd;
  if (!(d2 > 1e-18)) return cmd;
  if (x <= 0.0) {
    // The carrot is behind: no forward arc reaches it, turn in place toward it.
    cmd.yaw_rate = y >= 0.0 ? config_.max_yaw_rate : -config_.max_yaw_rate;
    return cmd;
  }
  const double kappa = 2.0 * y / d2;
  const double v = std::abs(kappa) * speed > config_.max_yaw_rate
                       ? config_.max_yaw_rate / std::abs(kappa)
                       : speed;
  cmd.v_W = v * h;
  cmd.yaw_rate = v * kappa;
  return cmd;
}

}  // namespace dgap::tools
