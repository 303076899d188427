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

TEST(TimeToGoalMetric, TheTimeOfArrivalOrNull) {
  Trajectory t;
  t.Add({0, 0});
  t.Add({1, 0});
  EXPECT_DOUBLE_EQ(
      RunMetric("time_to_goal", t, {.reached_goal = true, .time_to_goal = 12.5})["time_to_goal"]
          .get<double>(),
      12.5);
  EXPECT_TRUE(RunMetric("time_to_goal", t, {.reached_goal = false})["time_to_goal"].is_null());
}

}  // namespace
}  // namespace dgap::tools
