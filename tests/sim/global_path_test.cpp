// SPDX-License-Identifier: MIT
// A* on the inflated grid plus line-of-sight pruning.

#include "dgap/sim/global_path.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "dgap/sim/static_map.hpp"
#include "support/test_paths.hpp"

namespace dgap::sim {
namespace {

/// A 10 × 6 m room split by a wall at x = 5 with a doorway y ∈ [door_lo, door_hi].
StaticMap RoomWithDoor(const std::string& test, double door_lo, double door_hi) {
  const std::string path = test::TempDir(test) + "/world.yaml";
  std::ofstream(path) << "bounds: {min: [0, 0], max: [10, 6]}\nresolution: 0.05\nwalls:\n"
                      << "  - polyline: [[0, 0], [10, 0], [10, 6], [0, 6]]\n    closed: true\n"
                      << "  - rect: {min: [4.9, 0], max: [5.1, " << door_lo << "]}\n"
                      << "  - rect: {min: [4.9, " << door_hi << "], max: [5.1, 6]}\n"
                      << "  - rect: {min: [1.5, 3.5], max: [2.5, 5.5]}\n";
  return LoadWorld(path);
}

double Length(const std::vector<Eigen::Vector2d>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

/// y where the path first crosses the vertical line x = 5 (NaN if it never does).
double CrossingAtX5(const std::vector<Eigen::Vector2d>& path) {
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Eigen::Vector2d& a = path[i - 1];
    const Eigen::Vector2d& b = path[i];
    if ((a.x() - 5.0) * (b.x() - 5.0) <= 0.0 && a.x() != b.x()) {
      return a.y() + (5.0 - a.x()) / (b.x() - a.x()) * (b.y() - a.y());
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

TEST(GlobalPathTest, WithoutProximityCostTheTautPathKeepsClearanceWithFewWaypoints) {
  const StaticMap map = RoomWithDoor("path_door", 1.0, 2.0);
  const Eigen::Vector2d start(1.0, 5.0);
  const Eigen::Vector2d goal(9.0, 5.0);
  const double clearance = 0.3;
  GlobalPathConfig config;
  config.clearance = clearance;
  config.proximity_cost = 0.0;
  const std::vector<Eigen::Vector2d> path = PlanGlobalPath(map, start, goal, config);
  ASSERT_GE(path.size(), 3u);
  EXPECT_LE(path.size(), 6u);
  EXPECT_EQ(path.front(), start);
  EXPECT_EQ(path.back(), goal);
  bool through_door = false;
  for (std::size_t i = 1; i < path.size(); ++i) {
    EXPECT_TRUE(map.SegmentClear(path[i - 1], path[i], clearance))
        << path[i - 1].transpose() << " → " << path[i].transpose();
    through_door |= (path[i - 1].x() - 5.0) * (path[i].x() - 5.0) <= 0.0 &&
                    std::min(path[i - 1].y(), path[i].y()) < 2.0;
  }
  EXPECT_TRUE(through_door);
  // Taut path: around the block's lower-left corner, through the door's upper corner (both
  // with clearance), then straight to the goal: about 10.97 m. Greedy pruning is near it.
  const double taut = (Eigen::Vector2d(1.29, 3.29) - start).norm() +
                      (Eigen::Vector2d(4.9, 1.7) - Eigen::Vector2d(1.29, 3.29)).norm() + 0.2 +
                      (goal - Eigen::Vector2d(5.1, 1.7)).norm();
  EXPECT_GT(Length(path), taut - 0.05);
  EXPECT_LT(Length(path), 1.05 * taut);
  EXPECT_EQ(path, PlanGlobalPath(map, start, goal, config));  // deterministic
}

TEST(GlobalPathTest, RunsThroughTheMiddleOfTheDoorway) {
  const StaticMap map = RoomWithDoor("path_door_middle", 1.0, 2.0);
  const Eigen::Vector2d start(1.0, 5.0);
  const Eigen::Vector2d goal(9.0, 5.0);
  const std::vector<Eigen::Vector2d> path = PlanGlobalPath(map, start, goal, 0.3);
  ASSERT_GE(path.size(), 3u);
  for (std::size_t i = 1; i < path.size(); ++i) {
    EXPECT_TRUE(map.SegmentClear(path[i - 1], path[i], 0.3));
  }
  const double y = CrossingAtX5(path);
  EXPECT_GT(y, 1.35);  // the taut path would cross at 1.7, 0.3 m from the upper post
  EXPECT_LT(y, 1.65);
  EXPECT_LT(Length(path), 12.5);                           // the taut path is about 10.97 m
  EXPECT_EQ(path, PlanGlobalPath(map, start, goal, 0.3));  // deterministic
}

TEST(GlobalPathTest, PrefersAWideDoorwayToANarrowOneForAShortDetour) {
  // Wall at x = 5 with a 0.6 m door (y ∈ [2.0, 2.6]) on the straight line and a 1.6 m door
  // (y ∈ [4.0, 5.6]) about 1.5 m of detour away.
  const std::string file = test::TempDir("path_two_doors") + "/world.yaml";
  std::ofstream(file) << "bounds: {min: [0, 0], max: [10, 6]}\nresolution: 0.05\nwalls:\n"
                      << "  - polyline: [[0, 0], [10, 0], [10, 6], [0, 6]]\n    closed: true\n"
                      << "  - rect: {min: [4.9, 0], max: [5.1, 2.0]}\n"
                      << "  - rect: {min: [4.9, 2.6], max: [5.1, 4.0]}\n"
                      << "  - rect: {min: [4.9, 5.6], max: [5.1, 6]}\n";
  const StaticMap map = LoadWorld(file);
  const Eigen::Vector2d start(1.0, 2.3);
  const Eigen::Vector2d goal(9.0, 2.3);
  EXPECT_GT(CrossingAtX5(PlanGlobalPath(map, start, goal, 0.225)), 4.0);
  GlobalPathConfig taut;
  taut.proximity_cost = 0.0;
  const double y = CrossingAtX5(PlanGlobalPath(map, start, goal, taut));
  EXPECT_GT(y, 2.0);
  EXPECT_LT(y, 2.6);
}

TEST(GlobalPathTest, DirectLineOfSightGivesTwoPoints) {
  const StaticMap map = RoomWithDoor("path_direct", 1.0, 2.0);
  const std::vector<Eigen::Vector2d> path = PlanGlobalPath(map, {1, 1}, {4, 2.5}, 0.3);
  ASSERT_EQ(path.size(), 2u);
  EXPECT_EQ(path[0], Eigen::Vector2d(1, 1));
  EXPECT_EQ(path[1], Eigen::Vector2d(4, 2.5));
}

TEST(GlobalPathTest, EmptyWhenTheDoorIsNarrowerThanTheRobot) {
  const StaticMap map = RoomWithDoor("path_narrow", 1.0, 1.5);  // 0.5 m doorway
  EXPECT_FALSE(PlanGlobalPath(map, {1, 1}, {9, 1}, 0.2).empty());
  EXPECT_TRUE(PlanGlobalPath(map, {1, 1}, {9, 1}, 0.3).empty());
}

TEST(GlobalPathTest, EmptyWhenWalledOff) {
  const StaticMap map = RoomWithDoor("path_closed", 1.0, 1.0 + 1e-6);
  EXPECT_TRUE(PlanGlobalPath(map, {1, 1}, {9, 1}, 0.0).empty());
}

TEST(GlobalPathTest, SnapsAStartTooCloseToAWall) {
  const StaticMap map = RoomWithDoor("path_snap", 1.0, 2.0);
  const Eigen::Vector2d start(0.1, 3.0);  // 0.1 m from the west wall, clearance 0.3
  const std::vector<Eigen::Vector2d> path = PlanGlobalPath(map, start, {3, 1}, 0.3);
  ASSERT_GE(path.size(), 3u);
  EXPECT_EQ(path.front(), start);
  EXPECT_GE(map.WallDistance(path[1]), 0.3);
  EXPECT_LT((path[1] - start).norm(), 0.5);
}

TEST(GlobalPathTest, EmptyWhenStartIsDeepInsideAnObstacle) {
  const StaticMap map = RoomWithDoor("path_inside", 1.0, 2.0);
  EXPECT_TRUE(PlanGlobalPath(map, {2.0, 4.5}, {3, 1}, 0.2).empty());   // centre of the 1 × 2 block
  EXPECT_TRUE(PlanGlobalPath(map, {-3.0, 1.0}, {3, 1}, 0.2).empty());  // outside the map
}

}  // namespace
}  // namespace dgap::sim
