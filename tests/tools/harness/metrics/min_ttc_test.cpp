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

double Ttc(const sim::PedestrianState& pedestrian, const Eigen::Vector2d& robot_v) {
  Trajectory t;  // radii 0.2 + 0.3 m
  t.Add({0, 0});
  t.Add({0, 0}, robot_v).pedestrians = {pedestrian};
  return RunMetric("min_ttc", t)["min_ttc"].get<double>();
}

TEST(MinTtcMetric, ConstantVelocityTimeUntilTheDiscsTouch) {
  // Head-on at 1 m/s each from 5 m: the 4.5 m gap closes at 2 m/s.
  EXPECT_DOUBLE_EQ(Ttc(Pedestrian({5, 0}, {-1, 0}), {1, 0}), 2.25);
  // Already overlapping.
  EXPECT_DOUBLE_EQ(Ttc(Pedestrian({0.4, 0}), {0, 0}), 0.0);
}

TEST(MinTtcMetric, EachPedestrianCountsWithItsOwnRadius) {
  // A child (0.15 m) head-on from 5 m: 5 − 0.2 − 0.15 = 4.65 m close at 2 m/s.
  sim::PedestrianState child = Pedestrian({5, 0}, {-1, 0});
  child.radius = 0.15;
  EXPECT_DOUBLE_EQ(Ttc(child, {1, 0}), 2.325);
}

TEST(MinTtcMetric, NoCollisionCourseReadsAsTheCap) {
  EXPECT_DOUBLE_EQ(Ttc(Pedestrian({5, 1}, {-1, 0}), {1, 0}), 10.0);    // passes 1 m aside
  EXPECT_DOUBLE_EQ(Ttc(Pedestrian({5, 0}, {1, 0}), {-1, 0}), 10.0);    // moving apart
  EXPECT_DOUBLE_EQ(Ttc(Pedestrian({100, 0}, {-1, 0}), {1, 0}), 10.0);  // later than the cap
  EXPECT_DOUBLE_EQ(Ttc(Pedestrian({5, 0}), {0, 0}), 10.0);             // nobody moves
}

}  // namespace
}  // namespace dgap::tools
