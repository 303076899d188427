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

TEST(ProgressFailuresMetric, CountsTheCompleteWindowsWithTooLittleProgress) {
  Trajectory t;
  t.dt = 1.0;  // 5 s windows are 5 steps
  t.goal = {100, 0};
  double x = 0.0;
  t.Add({x, 0});
  const double per_step[] = {1.0, 0.0, 0.05, 0.01};  // progress 5, 0, 0.25, 0.05 m per window
  for (const double step : per_step) {
    for (int k = 0; k < 5; ++k) t.Add({x += step, 0});
  }
  for (int k = 0; k < 3; ++k) t.Add({x, 0});  // an incomplete window does not count
  EXPECT_EQ(RunMetric("progress_failures", t)["progress_failures"].get<int>(), 2);
}

}  // namespace
}  // namespace dgap::tools
