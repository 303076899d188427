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

TEST(PathLengthMetric, SumsTheStepsAndDividesByTheDuration) {
  Trajectory t;  // (0,0) → (3,0) → (3,4): 3 + 4 m
  t.Add({0, 0});
  t.Add({3, 0});
  t.Add({3, 4});
  const nlohmann::json j = RunMetric("path_length", t, {.duration = 10.0});
  EXPECT_DOUBLE_EQ(j["path_length"].get<double>(), 7.0);
  EXPECT_DOUBLE_EQ(j["mean_speed"].get<double>(), 0.7);
  EXPECT_DOUBLE_EQ(RunMetric("path_length", t, {.duration = 0.0})["mean_speed"].get<double>(), 0.0);
}

}  // namespace
}  // namespace dgap::tools
