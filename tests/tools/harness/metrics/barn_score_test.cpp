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

double Score(bool success, double time_to_goal) {
  Trajectory t;
  t.Add({0, 0});
  // Optimal time 10 m / 1 m/s = 10 s: the score is 10 / clip(AT, 20, 80).
  return RunMetric("barn_score", t,
                   {.success = success,
                    .time_to_goal = time_to_goal,
                    .global_path_length = 10.0,
                    .max_speed = 1.0})["barn_score"]
      .get<double>();
}

TEST(BarnScoreMetric, OptimalTimeOverTheClippedActualTime) {
  EXPECT_DOUBLE_EQ(Score(true, 25.0), 0.4);
  EXPECT_DOUBLE_EQ(Score(true, 15.0), 0.5);     // faster than 2·OT counts as 2·OT
  EXPECT_DOUBLE_EQ(Score(true, 100.0), 0.125);  // slower than 8·OT counts as 8·OT
  EXPECT_DOUBLE_EQ(Score(false, 25.0), 0.0);
}

}  // namespace
}  // namespace dgap::tools
