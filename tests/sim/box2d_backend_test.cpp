// SPDX-License-Identifier: MIT
#include "../../sim/src/box2d_backend.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace dgap::sim {
namespace {

constexpr double kDt = 0.005;

/// A 10 m × 10 m square room with its lower-left corner at the origin.
std::vector<Segment> Room() {
  const Eigen::Vector2d p00(0, 0), p10(10, 0), p11(10, 10), p01(0, 10);
  return {{p00, p10}, {p10, p11}, {p11, p01}, {p01, p00}};
}

TEST(Box2DBackendTest, TheRobotMovesAtItsSetVelocityInFreeSpace) {
  Box2DBackend backend(Room(), RobotConfig{}, {5.0, 5.0}, PedestrianConfig{}, {});
  backend.SetRobotVelocity({0.5, -0.25});
  for (int i = 0; i < 200; ++i) backend.Step(kDt);  // 1 s
  // Box2D computes in float.
  EXPECT_NEAR(backend.RobotPosition().x(), 5.5, 1e-4);
  EXPECT_NEAR(backend.RobotPosition().y(), 4.75, 1e-4);
  EXPECT_NEAR(backend.RobotVelocity().x(), 0.5, 1e-5);
  EXPECT_NEAR(backend.RobotVelocity().y(), -0.25, 1e-5);
}

TEST(Box2DBackendTest, AWallStopsTheRobotAtItsRadius) {
  const RobotConfig robot;
  Box2DBackend backend(Room(), robot, {9.0, 5.0}, PedestrianConfig{}, {});
  for (int i = 0; i < 400; ++i) {
    backend.SetRobotVelocity({1.0, 0.0});  // into the east wall
    backend.Step(kDt);
  }
  // At most Box2D's linear slop (5 mm) into the wall, never through it.
  EXPECT_LE(backend.RobotPosition().x(), 10.0 - robot.radius + 0.006);
  EXPECT_GE(backend.RobotPosition().x(), 10.0 - robot.radius - 0.01);
  EXPECT_NEAR(backend.RobotPosition().y(), 5.0, 1e-4);
}

TEST(Box2DBackendTest, TheRobotDrivesThroughPedestriansWhoKeepTheirCourse) {
  PedestrianState pedestrian;
  pedestrian.p_W = {6.0, 5.0};
  Box2DBackend backend(Room(), RobotConfig{}, {4.0, 5.0}, PedestrianConfig{}, {&pedestrian, 1});
  for (int i = 0; i < 800; ++i) {  // 4 s at 1 m/s: through the pedestrian and beyond
    backend.SetRobotVelocity({1.0, 0.0});
    backend.SetPedestrian(0, {0.0, 0.0}, 0.0);
    backend.Step(kDt);
  }
  EXPECT_NEAR(backend.RobotPosition().x(), 8.0, 1e-3);
  EXPECT_NEAR(backend.PedestrianPosition(0).x(), 6.0, 1e-6);
  EXPECT_NEAR(backend.PedestrianPosition(0).y(), 5.0, 1e-6);
}

TEST(Box2DBackendTest, PedestriansMoveAtTheirSetVelocity) {
  PedestrianState pedestrian;
  pedestrian.p_W = {2.0, 2.0};
  Box2DBackend backend(Room(), RobotConfig{}, {8.0, 8.0}, PedestrianConfig{}, {&pedestrian, 1});
  for (int i = 0; i < 200; ++i) {
    backend.SetPedestrian(0, {0.0, 1.0}, std::numbers::pi / 2.0);
    backend.Step(kDt);
  }
  EXPECT_NEAR(backend.PedestrianPosition(0).y(), 3.0, 1e-4);
  EXPECT_NEAR(backend.PedestrianVelocity(0).y(), 1.0, 1e-5);
}

TEST(Box2DBackendTest, RayCastHitsWallsAndPedestriansButNeverTheRobot) {
  PedestrianState pedestrian;
  pedestrian.p_W = {5.0, 8.0};
  const PedestrianConfig config;  // disc body of config.radius
  Box2DBackend backend(Room(), RobotConfig{}, {5.0, 5.0}, config, {&pedestrian, 1});
  const Eigen::Vector2d origin(5.0, 5.0);
  // East: the wall 5 m away (the ray starts inside the robot's own disc).
  EXPECT_NEAR(backend.RayCast(origin, {1.0, 0.0}, 20.0), 5.0, 1e-4);
  // North: the pedestrian's disc before the wall.
  EXPECT_NEAR(backend.RayCast(origin, {0.0, 1.0}, 20.0), 3.0 - config.radius, 1e-4);
  // Shorter than the wall: no hit.
  EXPECT_EQ(backend.RayCast(origin, {-1.0, 0.0}, 4.0), std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace dgap::sim
