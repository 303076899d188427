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

TEST(StalledTimeMetric, CountsTheStepsBelowTheStallSpeed) {
  Trajectory t;  // dt 0.1 s; steps at 0.01, 1, 1, 0.04 m/s: two are below 0.05 m/s
  t.Add({0, 0}, {0, 0});
  t.Add({0, 0}, {0.01, 0});
  t.Add({0, 0}, {1, 0});
  t.Add({0, 0}, {0, 1});
  t.Add({0, 0}, {0, 0.04});
  EXPECT_NEAR(RunMetric("stalled_time", t)["stalled_time"].get<double>(), 0.2, 1e-12);
}

}  // namespace
}  // namespace dgap::tools
