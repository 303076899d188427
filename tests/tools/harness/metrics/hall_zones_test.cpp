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

TEST(HallZonesMetric, TimeSharesBySurfaceDistanceAndPersonalZoneEntries) {
  Trajectory t;
  t.dt = 1.0;
  // Surface distance = centre distance − 0.5 m: 5 (public), then 0.3 (intimate: entry 1),
  // 1.0 (personal), 2.0 (social), 5 (public), 0.3 (intimate: entry 2).
  for (const double surface : {5.0, 0.3, 1.0, 2.0, 5.0, 0.3}) {
    t.Add({0, 0}).pedestrians = {Pedestrian({surface + 0.5, 0})};
  }
  const nlohmann::json j = RunMetric("intimate_share", t);
  EXPECT_DOUBLE_EQ(j["intimate_share"].get<double>(), 0.4);
  EXPECT_DOUBLE_EQ(j["personal_share"].get<double>(), 0.2);
  EXPECT_DOUBLE_EQ(j["social_share"].get<double>(), 0.2);
  EXPECT_EQ(j["personal_intrusions"].get<int>(), 2);
}

TEST(HallZonesMetric, InsideAtTheStartCountsOnce) {
  Trajectory t;
  t.Add({0, 0}).pedestrians = {Pedestrian({1.0, 0})};
  t.Add({0, 0}).pedestrians = {Pedestrian({1.0, 0})};
  EXPECT_EQ(RunMetric("intimate_share", t)["personal_intrusions"].get<int>(), 1);
}

}  // namespace
}  // namespace dgap::tools
