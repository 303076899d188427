// SPDX-License-Identifier: MIT
// The differential-drive robot model of World (RobotModel::kDiffDrive): unicycle kinematics,
// its limits and its validation.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dgap/sim/input_error.hpp"
#include "dgap/sim/world.hpp"

namespace dgap::sim {
namespace {

StaticMap Room(double w, double h) {
  StaticMap map;
  map.name = "room";
  map.min = {0, 0};
  map.max = {w, h};
  const Eigen::Vector2d p00(0, 0), p10(w, 0), p11(w, h), p01(0, h);
  map.walls = {{p00, p10}, {p10, p11}, {p11, p01}, {p01, p00}};
  return map;
}

Scenario Robot(Eigen::Vector2d start, double yaw) {
  Scenario s;
  s.name = "test";
  s.source = "test.yaml";
  s.start = start;
  s.start_yaw = yaw;
  s.goal = start;
  s.seed = 1;
  return s;
}

/// A unicycle whose tracker reaches any commanded (v, ω) within one step (the limits are far).
SimConfig StiffDiffDrive() {
  SimConfig c;
  c.robot.model = RobotModel::kDiffDrive;
  c.robot.max_speed = 2.0;
  c.robot.min_speed = -2.0;
  c.robot.max_yaw_rate = 4.0;
  c.robot.velocity_gain = 1.0 / c.physics_dt;  // a = (v_cmd − v)/dt: v_cmd in one step
  c.robot.max_accel = 1e6;
  c.robot.max_yaw_accel = 1e6;
  return c;
}

/// The command a diff-drive base reads as (v, ω): v along the heading `yaw`.
VelocityCommand Unicycle(double v, double w, double yaw) {
  return VelocityCommand{v * Eigen::Vector2d(std::cos(yaw), std::sin(yaw)), w};
}

TEST(WorldDiffDriveTest, ArcEndsWhereTheClosedFormSays) {
  const double yaw0 = 0.3;
  const Eigen::Vector2d p0(5.0, 5.0);
  World world(Room(20, 20), Robot(p0, yaw0), StiffDiffDrive());
  const double v = 0.8;
  const double w = 0.5;
  const int steps = 600;  // 3 s
  for (int k = 0; k < steps; ++k) world.Step(Unicycle(v, w, world.robot().yaw));
  const double t = steps * world.config().physics_dt;
  // Constant (v, ω) from the first step on: x = x0 + v/ω·(sin(θ0 + ωt) − sin θ0), …
  const double yaw = yaw0 + w * t;
  const Eigen::Vector2d expected =
      p0 + v / w * Eigen::Vector2d(std::sin(yaw) - std::sin(yaw0), std::cos(yaw0) - std::cos(yaw));
  EXPECT_NEAR(world.robot().yaw, yaw, 1e-9);
  // Box2D integrates in float: millimetre agreement over a 2.4 m arc.
  EXPECT_NEAR((world.robot().p_W - expected).norm(), 0.0, 1e-4);
  EXPECT_NEAR(world.robot().v_W.norm(), v, 1e-4);
}

TEST(WorldDiffDriveTest, TurningInPlaceChangesNoPosition) {
  const Eigen::Vector2d p0(5.0, 5.0);
  World world(Room(20, 20), Robot(p0, 0.0), StiffDiffDrive());
  for (int k = 0; k < 400; ++k) world.Step(Unicycle(0.0, 1.5, world.robot().yaw));
  EXPECT_EQ(world.robot().p_W, p0);
  EXPECT_NEAR(world.robot().yaw, std::remainder(400 * 0.005 * 1.5, 2 * std::numbers::pi), 1e-9);
}

TEST(WorldDiffDriveTest, DropsTheLateralPartOfTheCommand) {
  World world(Room(20, 20), Robot({5, 5}, 0.5 * std::numbers::pi), StiffDiffDrive());
  // Facing +y, a command along +x has no component along the heading: the robot stays.
  for (int k = 0; k < 100; ++k) world.Step(VelocityCommand{Eigen::Vector2d(1.0, 0.0), 0.0});
  EXPECT_NEAR((world.robot().p_W - Eigen::Vector2d(5, 5)).norm(), 0.0, 1e-6);
}

TEST(WorldDiffDriveTest, LimitsHold) {
  SimConfig c;
  c.robot.model = RobotModel::kDiffDrive;
  c.robot.max_speed = 0.4;
  c.robot.min_speed = -0.1;
  c.robot.max_yaw_rate = 0.8;
  c.robot.max_accel = 1.0;
  c.robot.max_yaw_accel = 2.0;
  World world(Room(20, 20), Robot({10, 10}, 0.0), c);
  double last_speed = 0.0;
  double last_yaw_rate = 0.0;
  const double dt = c.physics_dt;
  for (int k = 0; k < 1200; ++k) {
    // Far beyond every limit, forward then backward, turning both ways.
    const double v = k < 600 ? 5.0 : -5.0;
    const double w = k % 400 < 200 ? 10.0 : -10.0;
    world.Step(Unicycle(v, w, world.robot().yaw));
    const RobotState& r = world.robot();
    const Eigen::Vector2d heading(std::cos(r.yaw), std::sin(r.yaw));
    const double speed = r.v_W.dot(heading);
    ASSERT_LE(speed, 0.4 + 1e-6) << k;
    ASSERT_GE(speed, -0.1 - 1e-6) << k;
    ASSERT_LE(std::abs(r.yaw_rate), 0.8 + 1e-12) << k;
    ASSERT_LE(std::abs(speed - last_speed), dt * 1.0 + 1e-5) << k;
    ASSERT_LE(std::abs(r.yaw_rate - last_yaw_rate), dt * 2.0 + 1e-12) << k;
    // Never sideways: the velocity lies along the heading (within half a step's turn).
    ASSERT_LE(std::abs(r.v_W.x() * heading.y() - r.v_W.y() * heading.x()),
              std::abs(speed) * 0.5 * dt * 0.8 + 1e-6)
        << k;
    last_speed = speed;
    last_yaw_rate = r.yaw_rate;
  }
  const Eigen::Vector2d heading(std::cos(world.robot().yaw), std::sin(world.robot().yaw));
  EXPECT_NEAR(world.robot().v_W.dot(heading), -0.1, 1e-5);  // reversing at min_speed
}

TEST(WorldDiffDriveTest, StartYawIsTheInitialHeading) {
  World world(Room(20, 20), Robot({5, 5}, 1.0), StiffDiffDrive());
  for (int k = 0; k < 200; ++k) world.Step(Unicycle(1.0, 0.0, world.robot().yaw));
  const Eigen::Vector2d moved = world.robot().p_W - Eigen::Vector2d(5, 5);
  // Box2D's float positions: 1e-4 over the metre driven.
  EXPECT_NEAR(std::atan2(moved.y(), moved.x()), 1.0, 1e-4);
  EXPECT_NEAR(moved.norm(), 1.0, 1e-4);
}

TEST(WorldDiffDriveTest, ValidateNamesTheReverseLimit) {
  SimConfig c;
  c.robot.model = RobotModel::kDiffDrive;
  c.robot.min_speed = 0.2;
  Violations v = Validate(c);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].key, "robot.min_speed");
  c.robot.min_speed = -2.0;  // below −max_speed
  v = Validate(c);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].key, "robot.min_speed");
  c.robot.min_speed = std::nan("");
  EXPECT_FALSE(Validate(c).empty());
  c.robot.min_speed = -0.5;
  EXPECT_TRUE(Validate(c).empty());
  c.robot.model = RobotModel::kHolonomic;  // reverse is a diff-drive limit only
  v = Validate(c);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].key, "robot.min_speed");
}

TEST(WorldDiffDriveTest, HolonomicIgnoresHeading) {
  // The default model moves along the command whatever its yaw (unchanged behaviour).
  World world(Room(20, 20), Robot({5, 5}, 0.5 * std::numbers::pi), SimConfig{});
  for (int k = 0; k < 200; ++k) world.Step(VelocityCommand{Eigen::Vector2d(0.5, 0.0), 0.0});
  EXPECT_GT(world.robot().p_W.x(), 5.3);
  EXPECT_NEAR(world.robot().p_W.y(), 5.0, 1e-9);
}

}  // namespace
}  // namespace dgap::sim
