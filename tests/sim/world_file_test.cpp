// SPDX-License-Identifier: MIT
// Our three hand-drawn worlds: extents, free-space structure and connectivity (every Arena
// start/goal pair and every room reachable by the robot).

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "dgap/sim/global_path.hpp"
#include "dgap/sim/static_map.hpp"
#include "support/test_paths.hpp"

namespace dgap::sim {
namespace {

constexpr double kRobotRadius = 0.225;  // Arena's rto [m]

struct Box {
  double x0, y0, x1, y1;
};

Box WallBox(const StaticMap& map) {
  Eigen::Vector2d lo = map.walls.front().a;
  Eigen::Vector2d hi = lo;
  for (const Segment& s : map.walls) {
    lo = lo.cwiseMin(s.a).cwiseMin(s.b);
    hi = hi.cwiseMax(s.a).cwiseMax(s.b);
  }
  return {lo.x(), lo.y(), hi.x(), hi.y()};
}

/// Every pair is joined by a path that keeps the robot radius from the walls.
void ExpectConnected(const StaticMap& map, const std::vector<Eigen::Vector2d>& from,
                     const std::vector<Eigen::Vector2d>& to) {
  for (const Eigen::Vector2d& a : from) {
    ASSERT_TRUE(map.IsFree(a, kRobotRadius)) << a.transpose();
    for (const Eigen::Vector2d& b : to) {
      const std::vector<Eigen::Vector2d> path = PlanGlobalPath(map, a, b, kRobotRadius);
      ASSERT_GE(path.size(), 2u) << a.transpose() << " → " << b.transpose();
      for (std::size_t i = 1; i < path.size(); ++i) {
        ASSERT_TRUE(map.SegmentClear(path[i - 1], path[i], kRobotRadius - 1e-9))
            << a.transpose() << " → " << b.transpose() << " leg " << i;
      }
    }
  }
}

TEST(WorldsTest, EmptyIsOneRoomWithArenaCoordinates) {
  const StaticMap map = LoadWorld(test::SourcePath("worlds/empty.yaml"));
  EXPECT_EQ(map.name, "empty");
  EXPECT_DOUBLE_EQ(map.max.x(), 31.3);
  EXPECT_DOUBLE_EQ(map.max.y(), 24.05);
  EXPECT_TRUE(map.IsFree({0.61 + kRobotRadius, 0.51 + kRobotRadius}, kRobotRadius));
  EXPECT_TRUE(map.IsFree({30.89 - kRobotRadius, 23.44 - kRobotRadius}, kRobotRadius));
  EXPECT_FALSE(map.IsFree({0.59, 5.0}, 0.0));
  EXPECT_FALSE(map.IsFree({10.0, 23.46}, 0.0));
  EXPECT_TRUE(map.SegmentClear({0.6 + 0.5, 0.5 + 0.5}, {30.9 - 0.5, 23.45 - 0.5}, 0.49));
  ExpectConnected(map, {{1.5, 2}, {1.5, 14}, {1.5, 22}}, {{30, 2}, {30, 10}, {30, 22}});
}

TEST(WorldsTest, FactoryHasTheHallAislesAndBays) {
  const StaticMap map = LoadWorld(test::SourcePath("worlds/factory.yaml"));
  EXPECT_EQ(map.name, "factory");
  const Box box = WallBox(map);
  EXPECT_NEAR(box.x0, -9.0, 1e-9);
  EXPECT_NEAR(box.x1, 29.7, 1e-9);
  EXPECT_NEAR(box.y0, -9.5, 1e-9);
  EXPECT_NEAR(box.y1, 9.9, 1e-9);
  // Two aisles over the whole length of the hall.
  EXPECT_TRUE(map.SegmentClear({-8.5, 0.25}, {29.2, 0.25}, 0.45));
  EXPECT_TRUE(map.SegmentClear({-8.5, 4.25}, {29.2, 4.25}, 0.45));
  // Arena's robot starts and goals, and the three narrow bays.
  const std::vector<Eigen::Vector2d> starts = {
      {0.5, -7.5}, {-8, 6.6}, {-7.5, -1.5}, {-7.5, -4.5}, {-7.5, 0}};
  const std::vector<Eigen::Vector2d> goals = {{11, 8},    {27, 1},   {27, 5},   {20, 8},
                                              {27.5, -4}, {3.3, -8}, {5.1, -8}, {6.9, -8}};
  ExpectConnected(map, starts, goals);
  for (const Eigen::Vector2d& bay : {Eigen::Vector2d(3.3, -8), {5.1, -8}, {6.9, -8}}) {
    EXPECT_LE(map.WallDistance(bay), 0.55) << "bays are about 1 m wide";
  }
}

TEST(WorldsTest, HospitalHasCorridorsAndReachableRooms) {
  const StaticMap map = LoadWorld(test::SourcePath("worlds/hospital.yaml"));
  EXPECT_EQ(map.name, "hospital");
  const Box box = WallBox(map);
  EXPECT_NEAR(box.x1 - box.x0, 35.0, 1e-9);  // 34.6 m floor inside 0.2 m outer walls
  EXPECT_NEAR(box.y1 - box.y0, 25.0, 1e-9);
  EXPECT_TRUE(map.IsFree({-17.3 + 0.01, 0.0}, 0.0));
  EXPECT_FALSE(map.IsFree({-17.3 - 0.01, 0.0}, 0.0));
  // Main corridor (1.2 m) end to end, east corridor top to bottom, the upper band.
  EXPECT_TRUE(map.SegmentClear({-16.7, -5.6}, {16.7, -5.6}, 0.55));
  EXPECT_FALSE(map.SegmentClear({-16.7, -5.6}, {16.7, -5.6}, 0.65));
  EXPECT_TRUE(map.SegmentClear({15.65, -12.0}, {15.65, 12.0}, 0.25));
  EXPECT_TRUE(map.SegmentClear({-16.9, 5.95}, {4.0, 5.95}, 0.4));
  const std::vector<Eigen::Vector2d> path =
      PlanGlobalPath(map, {-16.9, -5.6}, {16.9, -5.6}, kRobotRadius);
  ASSERT_EQ(path.size(), 2u) << "the main corridor is straight";

  const std::vector<Eigen::Vector2d> starts = {
      {15.6, -11}, {-15.5, -7.8}, {8.32, -9.83}, {-10.3, -10}, {-2.2, -10.5}};
  const std::vector<Eigen::Vector2d> goals = {
      {-14.9, 11}, {6.85, 11.4}, {-5.31, 10.4}, {15.6, 10.6}, {0.357, 11}};
  ExpectConnected(map, starts, goals);
  const std::vector<Eigen::Vector2d> rooms = {
      {-14.9, 11},  {-9.8, 9.5},   {-5.31, 10.4}, {0.357, 11}, {6.85, 11.4},  {11.3, 9.5},  // top
      {-12, 4},     {-2, 0},       {2.5, 0},      {6.5, 3.5},  {11.5, 4},     {6.5, -2},
      {11.5, -2},   {-15.5, -7.8}, {-10.3, -10},  {-5, -9},    {-2.2, -10.5}, {4.5, -9},
      {8.32, -9.83}};
  ExpectConnected(map, {{0.0, -5.6}}, rooms);
}

TEST(WorldsTest, FreeHintsAreFreeForTheRobot) {
  for (const char* name : {"empty", "factory", "hospital"}) {
    SCOPED_TRACE(name);
    const StaticMap map = LoadWorld(test::SourcePath(std::string("worlds/") + name + ".yaml"));
    ASSERT_FALSE(map.free_hints.empty());
    for (const Eigen::Vector2d& p : map.free_hints) {
      EXPECT_TRUE(map.IsFree(p, kRobotRadius)) << p.transpose();
    }
  }
}

}  // namespace
}  // namespace dgap::sim
