// SPDX-License-Identifier: MIT
// Closed-form candidate trajectories: spacing in time, speed, stopping rules, capacity.

#include "dgap/trajectory_generator.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace dgap {
namespace {

std::vector<TrajectoryPose> Buffer(const PlannerConfig& config) {
  std::vector<TrajectoryPose> poses;
  poses.reserve(static_cast<std::size_t>(MaxTrajectoryPoses(config)));
  return poses;
}

TEST(TrajectoryGeneratorTest, CapacityIsTheGridPlusOneStopPose) {
  PlannerConfig config;
  config.propagation.integrate_maxt = 5.0;
  config.propagation.integrate_stept = 0.5;
  EXPECT_EQ(MaxTrajectoryPoses(config), 12);
}

TEST(TrajectoryGeneratorTest, GoToGoalRunsAtPlanningSpeedAndStopsNearTheGoal) {
  const PlannerConfig config;
  std::vector<TrajectoryPose> poses = Buffer(config);
  const Eigen::Vector2d goal(2.0, 1.0);
  GenerateGoToGoal(config, goal, &poses);
  ASSERT_GE(poses.size(), 3u);
  EXPECT_EQ(poses.front().time, 0.0);
  EXPECT_EQ(poses.front().p, Eigen::Vector2d::Zero());
  const double v = config.robot.max_vel_x;
  for (std::size_t i = 1; i + 1 < poses.size(); ++i) {
    const double dt = poses[i].time - poses[i - 1].time;
    EXPECT_NEAR(dt, config.propagation.integrate_stept, 1e-12);
    EXPECT_NEAR((poses[i].p - poses[i - 1].p).norm(), v * dt, 1e-9);
    // On the line to the goal.
    EXPECT_NEAR(poses[i].p.x() * goal.y() - poses[i].p.y() * goal.x(), 0.0, 1e-9);
  }
  EXPECT_LE((poses.back().p - goal).norm(), config.trajectory.go_to_goal_stop_radius + 1e-9);
  EXPECT_LE(poses.back().time, config.propagation.integrate_maxt + 1e-12);
}

TEST(TrajectoryGeneratorTest, FarGoalIsCutAtTheHorizonAndStandStillHolds) {
  const PlannerConfig config;
  std::vector<TrajectoryPose> poses = Buffer(config);
  GenerateGoToGoal(config, Eigen::Vector2d(100.0, 0.0), &poses);
  ASSERT_FALSE(poses.empty());
  EXPECT_NEAR(poses.back().time, config.propagation.integrate_maxt, 1e-9);
  EXPECT_NEAR(poses.back().p.x(), config.robot.max_vel_x * config.propagation.integrate_maxt, 1e-9);

  GenerateStandStill(config, &poses);
  ASSERT_FALSE(poses.empty());
  for (const TrajectoryPose& pose : poses) EXPECT_EQ(pose.p, Eigen::Vector2d::Zero());
  EXPECT_NEAR(poses.back().time, config.propagation.integrate_maxt, 1e-9);
}

}  // namespace
}  // namespace dgap
