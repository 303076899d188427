// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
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

TEST(PedestrianDistanceMetric, SurfaceDistanceUsesEachPedestriansOwnRadius) {
  // The nearer centre (1.0 m, radius 0.2) is not the nearer surface: a 0.8 m wide person at
  // 1.2 m is 1.2 − 0.2 − 0.8 = 0.2 m away, the other 1.0 − 0.2 − 0.2 = 0.6 m.
  Trajectory t;
  sim::PedestrianState small = Pedestrian({1.0, 0});
  small.radius = 0.2;
  sim::PedestrianState wide = Pedestrian({0, 1.2});
  wide.radius = 0.8;
  t.Add({0, 0});
  t.Add({0, 0}).pedestrians = {small, wide};
  const nlohmann::json j = RunMetric("min_pedestrian_distance", t);
  EXPECT_DOUBLE_EQ(j["min_pedestrian_distance"].get<double>(), 1.0);
  EXPECT_NEAR(j["min_pedestrian_surface_distance"].get<double>(), 0.2, 1e-12);
  EXPECT_NEAR(NearestSurfaceDistance({0, 0}, 0.2, t.instants[1].pedestrians), 0.2, 1e-12);
  EXPECT_EQ(NearestSurfaceDistance({0, 0}, 0.2, {}), std::numeric_limits<double>::infinity());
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
