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

TEST(PedestrianDistanceMetric, SmallestCentreAndSurfaceDistanceAndTimeNear) {
  Trajectory t;                                        // radii 0.2 + 0.3 m; personal_space 1 m
  t.Add({0, 0}).pedestrians = {Pedestrian({0.1, 0})};  // the initial state is not a step
  t.Add({0, 0}).pedestrians = {Pedestrian({2, 0}), Pedestrian({0, 3})};
  t.Add({0, 0}).pedestrians = {Pedestrian({0.8, 0}), Pedestrian({0, 3})};
  t.Add({0, 0}).pedestrians = {Pedestrian({1.5, 0}), Pedestrian({0, 3})};
  const nlohmann::json j = RunMetric("min_pedestrian_distance", t);
  EXPECT_DOUBLE_EQ(j["min_pedestrian_distance"].get<double>(), 0.8);
  EXPECT_NEAR(j["min_pedestrian_surface_distance"].get<double>(), 0.3, 1e-12);
  EXPECT_NEAR(j["time_near_pedestrians"].get<double>(), 0.1, 1e-12);
}

TEST(PedestrianDistanceMetric, NullWithoutPedestrians) {
  Trajectory t;
  t.Add({0, 0});
  t.Add({1, 0});
  const nlohmann::json j = RunMetric("min_pedestrian_distance", t);
  EXPECT_TRUE(j["min_pedestrian_distance"].is_null());
  EXPECT_TRUE(j["min_pedestrian_surface_distance"].is_null());
}

}  // namespace
}  // namespace dgap::tools
