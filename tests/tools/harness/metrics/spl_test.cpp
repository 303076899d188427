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

Trajectory LShape() {  // 7 m driven where the A* path is 5 m
  Trajectory t;
  t.Add({0, 0});
  t.Add({3, 0});
  t.Add({3, 4});
  return t;
}

TEST(SplMetric, ShortestOverDrivenOnSuccessZeroOtherwise) {
  EXPECT_DOUBLE_EQ(
      RunMetric("spl", LShape(), {.success = true, .global_path_length = 5.0})["spl"].get<double>(),
      5.0 / 7.0);
  EXPECT_DOUBLE_EQ(RunMetric("spl", LShape(), {.success = false, .global_path_length = 5.0})["spl"]
                       .get<double>(),
                   0.0);
  // Driving less than the global path (the goal radius cuts it short) counts as 1.
  EXPECT_DOUBLE_EQ(
      RunMetric("spl", LShape(), {.success = true, .global_path_length = 9.0})["spl"].get<double>(),
      1.0);
}

}  // namespace
}  // namespace dgap::tools
