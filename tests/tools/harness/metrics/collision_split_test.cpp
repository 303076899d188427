// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "support/metric_test_support.hpp"

namespace dgap::tools {
namespace {

using test::Pedestrian;
using test::RunMetric;
using test::Trajectory;

sim::ContactEvent Contact(sim::ContactBody other, double robot, double pedestrian) {
  sim::ContactEvent c;
  c.other = other;
  c.robot_closing = robot;
  c.other_closing = pedestrian;
  return c;
}

TEST(CollisionSplitMetric, TheFasterClosingSideHitTheOther) {
  Trajectory t;
  t.Add({0, 0});
  t.Add({0, 0}).contacts = {Contact(sim::ContactBody::kWall, 0.5, 0.0)};
  t.Add({0, 0}).contacts = {Contact(sim::ContactBody::kPedestrian, 1.0, 0.5)};
  t.Add({0, 0}).contacts = {Contact(sim::ContactBody::kPedestrian, 0.0, 1.0)};
  t.Add({0, 0}).contacts = {Contact(sim::ContactBody::kPedestrian, 0.3, 0.3)};  // tie: robot
  const nlohmann::json j = RunMetric("robot_on_person", t);
  EXPECT_EQ(j["robot_on_person"].get<int>(), 2);
  EXPECT_EQ(j["person_on_robot"].get<int>(), 1);
  EXPECT_EQ(j["wall_collisions"].get<int>(), 1);
}

}  // namespace
}  // namespace dgap::tools
