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

TEST(HeadingChangeMetric, SumsTurnsWhileMovingPerMetre) {
  Trajectory t;  // east, north, west (two quarter turns), a stop, then east again
  t.Add({0, 0}, {1, 0});
  t.Add({1, 0}, {0, 1});
  t.Add({2, 0}, {-1, 0});
  t.Add({3, 0}, {0, 0});  // standing: its direction is undefined, the turn after it not counted
  t.Add({4, 0}, {1, 0});
  const nlohmann::json j = RunMetric("heading_change", t);
  EXPECT_NEAR(j["heading_change"].get<double>(), std::numbers::pi, 1e-12);
  EXPECT_NEAR(j["heading_change_per_metre"].get<double>(), std::numbers::pi / 4.0, 1e-12);
}

TEST(HeadingChangeMetric, OnlyTheRecordedSamplesCount) {
  Trajectory t;
  t.sample_every = 2;  // the odd steps point north; the samples all point east
  for (int k = 0; k < 5; ++k)
    t.Add({k, 0}, k % 2 == 0 ? Eigen::Vector2d(1, 0) : Eigen::Vector2d(0, 1));
  EXPECT_DOUBLE_EQ(RunMetric("heading_change", t)["heading_change"].get<double>(), 0.0);
}

TEST(HeadingChangeMetric, TurnsAcrossMinusPiAreShort) {
  Trajectory t;  // 170° → −170° is a 20° turn
  const double a = 170.0 * std::numbers::pi / 180.0;
  t.Add({0, 0}, {std::cos(a), std::sin(a)});
  t.Add({1, 0}, {std::cos(-a), std::sin(-a)});
  EXPECT_NEAR(RunMetric("heading_change", t)["heading_change"].get<double>(),
              20.0 * std::numbers::pi / 180.0, 1e-12);
}

}  // namespace
}  // namespace dgap::tools
