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

TEST(AccelerationJerkMetric, FiniteDifferencesOfTheSampledVelocity) {
  Trajectory t;  // samples every 0.1 s: v = 0, 1, 1, 0 m/s along x
  for (const double v : {0.0, 1.0, 1.0, 0.0}) t.Add({0, 0}, {v, 0});
  const nlohmann::json j = RunMetric("mean_acceleration", t);
  EXPECT_DOUBLE_EQ(j["mean_acceleration"].get<double>(), 20.0 / 3.0);  // 10, 0, 10 m/s²
  EXPECT_DOUBLE_EQ(j["max_acceleration"].get<double>(), 10.0);
  EXPECT_DOUBLE_EQ(j["mean_jerk"].get<double>(), 100.0);  // |−1|/0.01 twice
  EXPECT_DOUBLE_EQ(j["max_jerk"].get<double>(), 100.0);
}

TEST(AccelerationJerkMetric, OnlyTheRecordedSamplesCount) {
  Trajectory t;
  t.sample_every = 2;  // samples at steps 0, 2, 4: v = 0, 1, 1 (the odd steps are spikes)
  for (const double v : {0.0, 9.0, 1.0, -9.0, 1.0}) t.Add({0, 0}, {v, 0});
  const nlohmann::json j = RunMetric("mean_acceleration", t);
  EXPECT_DOUBLE_EQ(j["max_acceleration"].get<double>(), 5.0);  // 1 m/s in 0.2 s
  EXPECT_DOUBLE_EQ(j["mean_jerk"].get<double>(), 25.0);        // |1 − 2 + 0| / 0.04
}

}  // namespace
}  // namespace dgap::tools
