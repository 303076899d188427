// SPDX-License-Identifier: MIT
#include "dgap/tools/adapters/path_follower.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace dgap::tools {
namespace {

/// The command for a robot at `p` on `path` to `goal`.
Eigen::Vector2d CommandAt(PathFollower& follower, const Eigen::Vector2d& p,
                          const std::vector<Eigen::Vector2d>& path, const Eigen::Vector2d& goal) {
  sim::RobotState robot;
  robot.p_W = p;
  Observation obs;
  obs.robot = &robot;
  obs.global_path = path;
  obs.goal = goal;
  return follower.Control(obs).v_W;
}

TEST(PathFollowerTest, DrivesAlongAStraightPathAtCruiseSpeed) {
  PathFollower follower(PathFollowerConfig{.speed = 0.8});
  const std::vector<Eigen::Vector2d> path = {{0, 0}, {10, 0}};
  const Eigen::Vector2d v = CommandAt(follower, {2.0, 0.0}, path, {10, 0});
  EXPECT_NEAR(v.x(), 0.8, 1e-12);
  EXPECT_NEAR(v.y(), 0.0, 1e-12);
  EXPECT_EQ(follower.name(), "path");
}

TEST(PathFollowerTest, SteersBackToThePathTowardsTheCarrot) {
  PathFollower follower;
  const std::vector<Eigen::Vector2d> path = {{0, 0}, {10, 0}};
  // 0.6 m to the side: the carrot is 0.6 m ahead of the closest point, at 45°.
  const Eigen::Vector2d v = CommandAt(follower, {3.0, 0.6}, path, {10, 0});
  EXPECT_NEAR(v.norm(), 1.0, 1e-12);
  EXPECT_NEAR(v.x(), -v.y(), 1e-12);
  EXPECT_GT(v.x(), 0.0);
}

TEST(PathFollowerTest, TheCarrotTurnsTheCornerAhead) {
  PathFollower follower;
  const std::vector<Eigen::Vector2d> path = {{0, 0}, {5, 0}, {5, 5}};
  // 0.3 m before the corner: the carrot is 0.3 m past it, up the second segment.
  const Eigen::Vector2d v = CommandAt(follower, {4.7, 0.0}, path, {5, 5});
  EXPECT_NEAR(v.x(), v.y(), 1e-12);
}

TEST(PathFollowerTest, SlowsDownNearTheGoalButNeverBelowAThird) {
  PathFollower follower;
  const std::vector<Eigen::Vector2d> path = {{0, 0}, {10, 0}};
  EXPECT_NEAR(CommandAt(follower, {9.5, 0.0}, path, {10, 0}).norm(), 0.8, 1e-12);
  PathFollower at_goal;
  EXPECT_NEAR(CommandAt(at_goal, {9.99, 0.0}, path, {10, 0}).norm(), 0.31, 1e-9);
}

TEST(PathFollowerTest, ProgressAlongThePathNeverGoesBack) {
  PathFollower follower;
  // A hairpin: after reaching the second leg, the robot keeps following it even where the first
  // leg is as close.
  const std::vector<Eigen::Vector2d> path = {{0, 0}, {5, 0}, {5, 1}, {0, 1}};
  CommandAt(follower, {5.0, 0.5}, path, {0, 1});
  const Eigen::Vector2d v = CommandAt(follower, {2.0, 0.5}, path, {0, 1});
  EXPECT_LT(v.x(), 0.0);
  EXPECT_GT(v.y(), 0.0);
  // A follower that never got there follows the first leg from the same point.
  PathFollower fresh;
  EXPECT_GT(CommandAt(fresh, {2.0, 0.5}, path, {0, 1}).x(), 0.0);
}

TEST(PathFollowerTest, WithoutAPathItDrivesStraightToTheGoal) {
  PathFollower follower;
  const Eigen::Vector2d v = CommandAt(follower, {0.0, 0.0}, {}, {0, -4});
  EXPECT_NEAR(v.x(), 0.0, 1e-12);
  EXPECT_NEAR(v.y(), -1.0, 1e-12);
}

/// The pure-pursuit command of a diff-drive robot at `p` heading `yaw`.
sim::VelocityCommand PursuitAt(PathFollower& follower, const Eigen::Vector2d& p, double yaw,
                               const std::vector<Eigen::Vector2d>& path,
                               const Eigen::Vector2d& goal) {
  sim::RobotState robot;
  robot.p_W = p;
  robot.yaw = yaw;
  Observation obs;
  obs.robot = &robot;
  obs.global_path = path;
  obs.goal = goal;
  return follower.Control(obs);
}

PathFollowerConfig PurePursuit() {
  return PathFollowerConfig{.speed = 0.4, .pure_pursuit = true, .max_yaw_rate = 0.8};
}

TEST(PathFollowerTest, PurePursuitDrivesTheArcThroughTheCarrot) {
  PathFollower follower(PurePursuit());
  const std::vector<Eigen::Vector2d> path = {{0, 0}, {10, 0}};
  // 0.3 m left of the path heading along it: the carrot is 0.6 m ahead, 0.3 m to the right.
  const sim::VelocityCommand c = PursuitAt(follower, {3.0, 0.3}, 0.0, path, {10, 0});
  const double d2 = 0.6 * 0.6 + 0.3 * 0.3;
  const double kappa = 2.0 * -0.3 / d2;
  // Never sideways: the command lies along the heading.
  EXPECT_NEAR(c.v_W.y(), 0.0, 1e-12);
  const double v = std::min(0.4, 0.8 / std::abs(kappa));
  EXPECT_NEAR(c.v_W.x(), v, 1e-12);
  EXPECT_NEAR(c.yaw_rate, v * kappa, 1e-12);
  EXPECT_LE(std::abs(c.yaw_rate), 0.8 + 1e-12);
}

TEST(PathFollowerTest, PurePursuitOnThePathDrivesStraight) {
  PathFollower follower(PurePursuit());
  const std::vector<Eigen::Vector2d> path = {{0, 0}, {0, 10}};
  const sim::VelocityCommand c = PursuitAt(follower, {0.0, 2.0}, 0.5 * M_PI, path, {0, 10});
  EXPECT_NEAR(c.v_W.norm(), 0.4, 1e-12);
  EXPECT_NEAR(c.v_W.y(), 0.4, 1e-12);
  EXPECT_NEAR(c.yaw_rate, 0.0, 1e-12);
}

TEST(PathFollowerTest, PurePursuitTurnsInPlaceTowardACarrotBehind) {
  PathFollower follower(PurePursuit());
  const std::vector<Eigen::Vector2d> path = {{0, 0}, {10, 0}};
  // Facing −x just right of the path: the carrot (3.6, 0) is behind, to the robot's right.
  const sim::VelocityCommand c = PursuitAt(follower, {3.0, -0.1}, M_PI, path, {10, 0});
  EXPECT_EQ(c.v_W, Eigen::Vector2d::Zero());
  EXPECT_EQ(c.yaw_rate, -0.8);
}

}  // namespace
}  // namespace dgap::tools
